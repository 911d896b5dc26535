<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Motor" guid="{843e0c97-bac1-d99d-3afb-4c097bfbf2ba}" description="Permanent-magnet motor: analytic mono-phase model with copper, iron and mechanical losses, thermal node, current PI and temperature derating, or a map-based variant" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Motor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="MotorType" description="Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters">
      <Enumeration>
        <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050 (15.9 kW, 80 N.m)"/>
        <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100 (30.9 kW, 164 N.m)"/>
        <Item name="custom" value="3" description="the custom.* parameters"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MotorModel" description="Analytic mono-phase model or map-based model">
      <Enumeration>
        <Item name="analytic" value="1" description="mono-phase equivalent with copper, iron and mechanical losses (thesis 2.3)"/>
        <Item name="map" value="2" description="maximum torque curves and efficiency map (thesis 3.5)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ReferenceType" description="What the controller follows">
      <Enumeration>
        <Item name="torque" value="1" description="torqueReference, shaft torque"/>
        <Item name="current" value="2" description="currentReference, torque-producing current"/>
      </Enumeration>
    </SimpleType>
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
    <ScalarVariable name="motorType" valueReference="0" description="Which motor: a preset of thesis Table 2.6.1, or the custom.* parameters" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorType" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="modelType" valueReference="1" description="Analytic model (thesis 2.3) or map-based model (thesis 3.5)" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="referenceType" valueReference="2" description="Follow torqueReference (shaft torque) or currentReference (torque-producing current)" causality="parameter" variability="fixed">
      <Enumeration declaredType="ReferenceType" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="custom.Km" valueReference="0" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0" start="2.02"/>
    </ScalarVariable>
    <ScalarVariable name="custom.Ra0" valueReference="1" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="0.483"/>
    </ScalarVariable>
    <ScalarVariable name="custom.La" valueReference="2" description="Armature inductance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="mH" min="0" start="0.00415"/>
    </ScalarVariable>
    <ScalarVariable name="custom.Rf" valueReference="3" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="972"/>
    </ScalarVariable>
    <ScalarVariable name="custom.Lf" valueReference="4" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    </ScalarVariable>
    <ScalarVariable name="custom.T0" valueReference="5" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="custom.T2" valueReference="6" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    </ScalarVariable>
    <ScalarVariable name="custom.Rth" valueReference="7" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.0352"/>
    </ScalarVariable>
    <ScalarVariable name="custom.tauTh" valueReference="8" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="82"/>
    </ScalarVariable>
    <ScalarVariable name="custom.iPeak" valueReference="9" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="81.18811881188118"/>
    </ScalarVariable>
    <ScalarVariable name="custom.J" valueReference="10" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="custom.mass" valueReference="11" description="Mass (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="custom.omegaMax" valueReference="12" description="Maximum speed (custom motor)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    </ScalarVariable>
    <ScalarVariable name="control.bandwidth" valueReference="13" description="Bandwidth of the current loop: Kp = La 2 pi f, Ki = Kp Ra0 / La" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.1" max="10000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="control.thetaMax" valueReference="14" description="Temperature above which the current limit is zero (thesis: 130 degC)" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="273.15" max="573.15" start="403.15"/>
    </ScalarVariable>
    <ScalarVariable name="control.deltaTheta" valueReference="15" description="Width of the linear derating band below thetaMax" causality="parameter" variability="fixed">
      <Real unit="K" min="0.01" max="200" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="16" description="Initial motor temperature" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="573.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="17" description="Longest internal step of the analytic model (its solution is exact within a regime)" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="map.torqueFile" valueReference="0" description="CSV of the maximum torque curves for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="map.efficiencyFile" valueReference="1" description="CSV of the efficiency map for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="torqueReference" valueReference="18" description="Shaft torque requested (referenceType = torque), positive driving forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="currentReference" valueReference="19" description="Torque-producing current requested (referenceType = current)" causality="input" variability="continuous">
      <Real unit="A" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="20" description="Shaft speed, from the driveline" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-2000" max="2000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dcVoltage" valueReference="21" description="DC-bus voltage that limits the inverter output (mono-phase equivalent)" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10000" start="850"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="22" description="Ambient temperature" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="23" description="Shaft torque, positive driving forward" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="current" valueReference="24" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="torqueCurrent" valueReference="25" description="Torque-producing current i3 = i1 - i2" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="voltage" valueReference="26" description="Inverter output voltage of the mono-phase equivalent (map model: 0, not modelled)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="electricPower" valueReference="27" description="Electric power drawn, positive when motoring" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="mechanicalPower" valueReference="28" description="Mechanical power at the shaft, torque * speed" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="copperLoss" valueReference="29" description="Copper loss Ra i1^2 (map model: 0, see lossPower)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="ironLoss" valueReference="30" description="Iron loss Rf i2^2 (map model: 0, see lossPower)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="mechanicalLoss" valueReference="31" description="Friction and windage loss w (T0 + T2 w^2) (map model: 0, see lossPower)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="lossPower" valueReference="32" description="All losses, the power heating the thermal node" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="temperature" valueReference="33" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="efficiency" valueReference="34" description="Mechanical / electric power motoring, electric / mechanical braking, 0 otherwise" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="currentLimit" valueReference="35" description="Current limit in force: iPeak times the derating factor" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="derating" valueReference="36" description="Temperature controller factor: 1 below thetaMax - deltaTheta, 0 above thetaMax" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="maxTorque" valueReference="37" description="Largest driving torque available now, at this speed, temperature and DC voltage" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="minTorque" valueReference="38" description="Largest braking torque available now (negative)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="energyElectric" valueReference="39" description="Integral of the electric power" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMechanical" valueReference="40" description="Integral of the mechanical power" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyCopper" valueReference="41" description="Integral of the copper loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyIron" valueReference="42" description="Integral of the iron loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMechanicalLoss" valueReference="43" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMagnetic" valueReference="44" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="Km" valueReference="45" description="Torque constant in use" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m/A"/>
    </ScalarVariable>
    <ScalarVariable name="iPeak" valueReference="46" description="Peak current in use" causality="calculatedParameter" variability="fixed">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="peakTorque" valueReference="47" description="Km * iPeak: the torque at the peak current, before losses" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="48" description="Rotor inertia in use, for the driveline" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="49" description="Motor mass in use, for the vehicle" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="dcResistance" valueReference="50" description="Resistance of the DC source behind dcVoltage, mono-phase equivalent: 0 for a stiff bus; above 0 dcVoltage is the source&apos;s open-circuit voltage and the inverter works at the voltage where the source gives what the motor draws" causality="input" variability="continuous">
      <Real unit="Ohm" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="busVoltage" valueReference="51" description="Voltage the inverter works with: dcVoltage less the source&apos;s drop (dcVoltage for a stiff bus)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="maxElectricPower" valueReference="52" description="Electric power the source allows the motor to draw now (a pack&apos;s maxPower); the current is held where the steady power meets it. 1 GW: no limit" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="minElectricPower" valueReference="53" description="Electric power the source allows the motor to return now, negative (a pack&apos;s minPower). -1 GW: no limit" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="motorTypeNumber" valueReference="3" description="motorType as its item&apos;s number (1 TMK0175_050, 2 TMK0175_100, 3 custom), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="57" dependencies="24 25 26 27 56 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
