<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Motor" instantiationToken="{843e0c97-bac1-d99d-3afb-4c097bfbf2ba}" description="Permanent-magnet motor: analytic mono-phase model with copper, iron and mechanical losses, thermal node, current PI and temperature derating, or a map-based variant" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Motor" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="h" factor="0.0002777777777777778"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
      <DisplayUnit name="mOhm" factor="1000"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="Wh" factor="0.0002777777777777778"/>
      <DisplayUnit name="kWh" factor="2.7777777777777776e-7"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="K/W">
      <BaseUnit kg="-1" m="-2" s="3" K="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
      <DisplayUnit name="mH" factor="1000"/>
      <DisplayUnit name="uH" factor="1000000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="MotorType" description="Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters">
      <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050 (15.9 kW, 80 N.m)"/>
      <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100 (30.9 kW, 164 N.m)"/>
      <Item name="custom" value="3" description="the custom.* parameters"/>
    </EnumerationType>
    <EnumerationType name="MotorModel" description="Analytic mono-phase model or map-based model">
      <Item name="analytic" value="1" description="mono-phase equivalent with copper, iron and mechanical losses (thesis 2.3)"/>
      <Item name="map" value="2" description="maximum torque curves and efficiency map (thesis 3.5)"/>
    </EnumerationType>
    <EnumerationType name="ReferenceType" description="What the controller follows">
      <Item name="torque" value="1" description="torqueReference, shaft torque"/>
      <Item name="current" value="2" description="currentReference, torque-producing current"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: a limit reached, a mode changed"/>
    <Category name="logStatusWarning" description="Warnings: something is not quite right, the computation goes on"/>
    <Category name="logStatusDiscard" description="A step the model could not complete (fmi2Discard), with the time and the reason"/>
    <Category name="logStatusError" description="Errors: a call refused or failed, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance can no longer be used"/>
    <Category name="logCalls" description="Every call of the FMI interface, with the state it finds"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="motorType" valueReference="1" description="Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters" causality="parameter" variability="fixed" declaredType="MotorType" start="2"/>
    <Enumeration name="modelType" valueReference="2" description="Analytic model (thesis 2.3) or map-based model (thesis 3.5)" causality="parameter" variability="fixed" declaredType="MotorModel" start="1"/>
    <Enumeration name="referenceType" valueReference="3" description="Follow torqueReference (shaft torque) or currentReference (torque-producing current)" causality="parameter" variability="fixed" declaredType="ReferenceType" start="1"/>
    <Float64 name="custom.Km" valueReference="4" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="N.m/A" min="0" start="2.02"/>
    <Float64 name="custom.Ra0" valueReference="5" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="0.483"/>
    <Float64 name="custom.La" valueReference="6" description="Armature inductance (custom motor)" causality="parameter" variability="fixed" unit="H" displayUnit="mH" min="0" start="0.00415"/>
    <Float64 name="custom.Rf" valueReference="7" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="972"/>
    <Float64 name="custom.Lf" valueReference="8" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed" unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    <Float64 name="custom.T0" valueReference="9" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="custom.T2" valueReference="10" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed" unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    <Float64 name="custom.Rth" valueReference="11" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.0352"/>
    <Float64 name="custom.tauTh" valueReference="12" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed" unit="s" min="0" start="82"/>
    <Float64 name="custom.iPeak" valueReference="13" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="A" min="0" start="81.18811881188118"/>
    <Float64 name="custom.J" valueReference="14" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.014"/>
    <Float64 name="custom.mass" valueReference="15" description="Mass (custom motor)" causality="parameter" variability="fixed" unit="kg" min="0" start="24"/>
    <Float64 name="custom.omegaMax" valueReference="16" description="Maximum speed (custom motor)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    <Float64 name="control.bandwidth" valueReference="17" description="Bandwidth of the current loop: Kp = La 2 pi f, Ki = Kp Ra0 / La" causality="parameter" variability="fixed" unit="Hz" min="0.1" max="10000" start="100"/>
    <Float64 name="control.thetaMax" valueReference="18" description="Temperature above which the current limit is zero (thesis: 130 degC)" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="273.15" max="573.15" start="403.15"/>
    <Float64 name="control.deltaTheta" valueReference="19" description="Width of the linear derating band below thetaMax" causality="parameter" variability="fixed" unit="K" min="0.01" max="200" start="10"/>
    <Float64 name="theta0" valueReference="20" description="Initial motor temperature" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="573.15" start="293.15"/>
    <Float64 name="internalStep" valueReference="21" description="Longest internal step of the analytic model (its solution is exact within a regime)" causality="parameter" variability="fixed" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="map.torqueFile" valueReference="22" description="CSV of the maximum torque curves for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="map.efficiencyFile" valueReference="23" description="CSV of the efficiency map for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="torqueReference" valueReference="24" description="Shaft torque requested (referenceType = torque), positive driving forward" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="currentReference" valueReference="25" description="Torque-producing current requested (referenceType = current)" causality="input" variability="continuous" unit="A" min="-10000" max="10000" start="0"/>
    <Float64 name="speed" valueReference="26" description="Shaft speed, from the driveline" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" min="-2000" max="2000" start="0"/>
    <Float64 name="dcVoltage" valueReference="27" description="DC-bus voltage that limits the inverter output (mono-phase equivalent)" causality="input" variability="continuous" unit="V" min="0" max="10000" start="850"/>
    <Float64 name="ambientTemperature" valueReference="28" description="Ambient temperature" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="torque" valueReference="29" description="Shaft torque, positive driving forward" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="current" valueReference="30" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="torqueCurrent" valueReference="31" description="Torque-producing current i3 = i1 - i2" causality="output" variability="continuous" unit="A"/>
    <Float64 name="voltage" valueReference="32" description="Inverter output voltage of the mono-phase equivalent (map model: 0, not modelled)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="electricPower" valueReference="33" description="Electric power drawn, positive when motoring" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="mechanicalPower" valueReference="34" description="Mechanical power at the shaft, torque * speed" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="copperLoss" valueReference="35" description="Copper loss Ra i1^2 (map model: 0, see lossPower)" causality="output" variability="continuous" unit="W"/>
    <Float64 name="ironLoss" valueReference="36" description="Iron loss Rf i2^2 (map model: 0, see lossPower)" causality="output" variability="continuous" unit="W"/>
    <Float64 name="mechanicalLoss" valueReference="37" description="Friction and windage loss w (T0 + T2 w^2) (map model: 0, see lossPower)" causality="output" variability="continuous" unit="W"/>
    <Float64 name="lossPower" valueReference="38" description="All losses, the power heating the thermal node" causality="output" variability="continuous" unit="W"/>
    <Float64 name="temperature" valueReference="39" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="efficiency" valueReference="40" description="Mechanical / electric power motoring, electric / mechanical braking, 0 otherwise" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="currentLimit" valueReference="41" description="Current limit in force: iPeak times the derating factor" causality="output" variability="continuous" unit="A"/>
    <Float64 name="derating" valueReference="42" description="Temperature controller factor: 1 below thetaMax - deltaTheta, 0 above thetaMax" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="maxTorque" valueReference="43" description="Largest driving torque available now, at this speed, temperature and DC voltage" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="minTorque" valueReference="44" description="Largest braking torque available now (negative)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="energyElectric" valueReference="45" description="Integral of the electric power" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMechanical" valueReference="46" description="Integral of the mechanical power" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyCopper" valueReference="47" description="Integral of the copper loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyIron" valueReference="48" description="Integral of the iron loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMechanicalLoss" valueReference="49" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMagnetic" valueReference="50" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous" unit="J"/>
    <Float64 name="Km" valueReference="51" description="Torque constant in use" causality="calculatedParameter" variability="fixed" unit="N.m/A"/>
    <Float64 name="iPeak" valueReference="52" description="Peak current in use" causality="calculatedParameter" variability="fixed" unit="A"/>
    <Float64 name="peakTorque" valueReference="53" description="Km * iPeak: the torque at the peak current, before losses" causality="calculatedParameter" variability="fixed" unit="N.m"/>
    <Float64 name="J" valueReference="54" description="Rotor inertia in use, for the driveline" causality="calculatedParameter" variability="fixed" unit="kg.m2"/>
    <Float64 name="mass" valueReference="55" description="Motor mass in use, for the vehicle" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="dcResistance" valueReference="56" description="Resistance of the DC source behind dcVoltage, mono-phase equivalent: 0 for a stiff bus; above 0 dcVoltage is the source&apos;s open-circuit voltage and the inverter works at the voltage where the source gives what the motor draws" causality="input" variability="continuous" unit="Ohm" min="0" max="1000" start="0"/>
    <Float64 name="busVoltage" valueReference="57" description="Voltage the inverter works with: dcVoltage less the source&apos;s drop (dcVoltage for a stiff bus)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="maxElectricPower" valueReference="58" description="Electric power the source allows the motor to draw now (a pack&apos;s maxPower); the current is held where the steady power meets it. 1 GW: no limit" causality="input" variability="continuous" unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    <Float64 name="minElectricPower" valueReference="59" description="Electric power the source allows the motor to return now, negative (a pack&apos;s minPower). -1 GW: no limit" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    <Int32 name="motorTypeNumber" valueReference="60" description="motorType as its item&apos;s number (1 TMK0175_050, 2 TMK0175_100, 3 custom), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed" min="1" max="3" start="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="29" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="30" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="31" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="32" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="33" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="34" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="35" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="36" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="37" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="38" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="57" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="57"/>
  </ModelStructure>
</fmiModelDescription>
