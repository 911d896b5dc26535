<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ElectricChassis" instantiationToken="{e89ec5ad-e21f-d484-6108-39e6fed9ae40}" description="The ElectricVehicle without its motors and its battery, for composite cars: driver, torque split, friction brakes, 1-DOF car and DC link, wired to Motor and Battery FMUs (ours or another team&apos;s) by physical connectors" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ElectricChassis" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s2/m2">
      <BaseUnit m="-2" s="2"/>
    </Unit>
    <Unit name="A.s/m">
      <BaseUnit m="-1" s="1" A="1"/>
    </Unit>
    <Unit name="A/m">
      <BaseUnit m="-1" A="1"/>
    </Unit>
    <Unit name="J/m">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="Wh/km" factor="0.2777777777777778"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="TorqueSplit" description="Torque split between EM1 and EM2 (thesis section 2.4)">
      <Item name="em1First" value="1" description="strategy 1: saturate EM1 first, then EM2"/>
      <Item name="proportional" value="2" description="strategy 2: in proportion to each motor&apos;s maximum torque"/>
    </EnumerationType>
    <EnumerationType name="SpeedSource" description="Where the reference speed comes from">
      <Item name="cycle" value="1" description="the standard cycle named by &apos;cycle&apos;, repeated &apos;repetitions&apos; times"/>
      <Item name="file" value="2" description="the CSV named by cycleFile (time_s,speed_kmh)"/>
      <Item name="input" value="3" description="the speedReference input, from another team&apos;s driver or route model"/>
    </EnumerationType>
    <EnumerationType name="Cycle" description="Standard driving cycles shipped in resources/">
      <Item name="NEDC" value="1" description="New European Driving Cycle, 1180 s"/>
      <Item name="ECE15" value="2" description="ECE-15 urban cycle, 195 s"/>
      <Item name="EUDC" value="3" description="extra-urban cycle, 400 s"/>
      <Item name="NYCC" value="4" description="New York City Cycle, 598 s"/>
      <Item name="FTP75" value="5" description="EPA FTP-75, 1874 s"/>
      <Item name="JPN15" value="6" description="Japanese 15-mode, 231 s"/>
      <Item name="UDDS" value="7" description="EPA UDDS, 1369 s"/>
      <Item name="HWFET" value="8" description="EPA highway cycle, 765 s"/>
      <Item name="US06" value="9" description="EPA US06, 600 s"/>
      <Item name="WLTC3b" value="10" description="WLTC class 3b, 1800 s"/>
      <Item name="JPN1015" value="11" description="Japanese 10-15 mode, 660 s"/>
    </EnumerationType>
    <EnumerationType name="DcBus" description="What feeds the motors">
      <Item name="ideal" value="1" description="an ideal DC bus at dcVoltage: the thesis&apos; infinite battery"/>
      <Item name="battery" value="2" description="the Battery FMU&apos;s Tremblay pack, its terminal voltage scaled by battery.voltageScale"/>
    </EnumerationType>
    <EnumerationType name="Mission" description="A mission of thesis section 2.5, or none (follow speedSource on the grade input)">
      <Item name="none" value="0" description="follow speedSource on the grade input"/>
      <Item name="hillStart" value="1" description="25 % slope, ramp of 1 km/h/s to 30 km/h, then hold"/>
      <Item name="hillTravel" value="2" description="15 % slope, ramp of 1 km/h/s to 50 km/h, then hold"/>
      <Item name="maxSpeed" value="3" description="flat road, full request"/>
      <Item name="acceleration" value="4" description="flat road, full request from standstill: the 0-60 km/h time"/>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Boolean name="EM1.connected" valueReference="1" description="Whether a motor is connected at this place" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="EM1.J" valueReference="2" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="10" start="0.014"/>
    <Float64 name="EM1.mass" valueReference="3" description="Mass of the connected motor" causality="parameter" variability="fixed" unit="kg" min="0" max="1000" start="24"/>
    <Boolean name="EM2.connected" valueReference="4" description="Whether a motor is connected at this place" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="EM2.J" valueReference="5" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="10" start="0.014"/>
    <Float64 name="EM2.mass" valueReference="6" description="Mass of the connected motor" causality="parameter" variability="fixed" unit="kg" min="0" max="1000" start="24"/>
    <Float64 name="driver.torquePerAmpere" valueReference="7" description="N m of total torque per A of the driver&apos;s current request: the monolithic car takes EM1&apos;s Km (TMK0175-100: 2.02 N m/A)" causality="parameter" variability="fixed" unit="N.m/A" min="0.01" max="100" start="2.02"/>
    <Enumeration name="strategy" valueReference="8" description="Torque split between EM1 and EM2" causality="parameter" variability="fixed" declaredType="TorqueSplit" start="1"/>
    <Float64 name="transmissionRatio" valueReference="9" description="Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)" causality="parameter" variability="fixed" unit="1" min="0.5" max="30" start="4.5"/>
    <Float64 name="vehicle.massWithoutMotors" valueReference="10" description="Vehicle mass with three passengers, without the motors (thesis: 901 kg)" causality="parameter" variability="fixed" unit="kg" min="100" max="10000" start="901"/>
    <Float64 name="vehicle.wheelInertia" valueReference="11" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.31"/>
    <Float64 name="vehicle.radius" valueReference="12" description="Loaded rolling radius r_L" causality="parameter" variability="fixed" unit="m" min="0.05" max="2" start="0.33"/>
    <Float64 name="vehicle.frontalArea" valueReference="13" description="Frontal area S" causality="parameter" variability="fixed" unit="m2" min="0" start="2"/>
    <Float64 name="vehicle.cx" valueReference="14" description="Drag coefficient C_x" causality="parameter" variability="fixed" unit="1" min="0" start="0.35"/>
    <Float64 name="vehicle.f0" valueReference="15" description="Rolling coefficient f_0" causality="parameter" variability="fixed" unit="1" min="0" start="0.013"/>
    <Float64 name="vehicle.K" valueReference="16" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed" unit="s2/m2" min="0" start="6e-6"/>
    <Float64 name="vehicle.airDensity" valueReference="17" description="Air density" causality="parameter" variability="fixed" unit="kg/m3" min="0.5" max="2" start="1.2"/>
    <Float64 name="dcVoltage" valueReference="18" description="Voltage of the ideal DC bus (dcBus = ideal), mono-phase equivalent" causality="parameter" variability="fixed" unit="V" min="1" max="10000" start="850"/>
    <Float64 name="regeneration" valueReference="19" description="Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="1"/>
    <Float64 name="driver.Kp" valueReference="20" description="Driver PI proportional gain (thesis: 400 A s/m)" causality="parameter" variability="fixed" unit="A.s/m" min="0" start="400"/>
    <Float64 name="driver.KI" valueReference="21" description="Driver PI integral gain (thesis: 0.25 A/m)" causality="parameter" variability="fixed" unit="A/m" min="0" start="0.25"/>
    <Enumeration name="speedSource" valueReference="22" description="Where the reference speed comes from" causality="parameter" variability="fixed" declaredType="SpeedSource" start="1"/>
    <Enumeration name="cycle" valueReference="23" description="Standard driving cycle" causality="parameter" variability="fixed" declaredType="Cycle" start="1"/>
    <String name="cycleFile" valueReference="24" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="repetitions" valueReference="25" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Float64 name="internalStep" valueReference="26" description="Internal step of the vehicle, its driver and its motors; 0: chosen from the dynamics (see the documentation), else at least 1e-4 s" causality="parameter" variability="fixed" unit="s" min="0" max="0.1" start="0"/>
    <Enumeration name="dcBus" valueReference="27" description="The battery FMU at battery.voltage, or an ideal bus at dcVoltage (battery.current then stays 0)" causality="parameter" variability="fixed" declaredType="DcBus" start="2"/>
    <Float64 name="battery.voltageScale" valueReference="28" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed" unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    <Enumeration name="mission" valueReference="29" description="A mission of section 2.5 (it sets the slope and the reference), or none" causality="parameter" variability="fixed" declaredType="Mission" start="0"/>
    <Float64 name="grade" valueReference="30" description="Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %); ignored by the missions, which set their own" causality="input" variability="continuous" unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    <Float64 name="speedReference" valueReference="31" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    <Float64 name="ambientTemperature" valueReference="32" description="Ambient temperature of the motors" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="EM1.torque" valueReference="33" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM1.maxTorque" valueReference="34" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM1.minTorque" valueReference="35" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM1.electricPower" valueReference="36" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    <Float64 name="EM2.torque" valueReference="37" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM2.maxTorque" valueReference="38" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM2.minTorque" valueReference="39" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM2.electricPower" valueReference="40" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    <Float64 name="battery.voltage" valueReference="41" description="Terminal voltage of the pack (from the Battery FMU&apos;s voltage)" causality="input" variability="continuous" unit="V" min="0" max="10000" start="345.6"/>
    <Float64 name="EM1.torqueReference" valueReference="42" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM2.torqueReference" valueReference="43" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM1.speed" valueReference="44" description="Shaft speed (to the Motor FMU&apos;s speed)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="EM2.speed" valueReference="45" description="Shaft speed (to the Motor FMU&apos;s speed)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="EM1.dcVoltage" valueReference="46" description="Voltage at the motor&apos;s inverter, mono-phase equivalent (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="EM2.dcVoltage" valueReference="47" description="Voltage at the motor&apos;s inverter, mono-phase equivalent (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="battery.current" valueReference="48" description="Current the pack is to give, positive discharging: the motors&apos; power (returned power times &apos;regeneration&apos;) over battery.voltage (to the Battery FMU&apos;s current)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="speed" valueReference="49" description="Vehicle speed" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="referenceSpeed" valueReference="50" description="Reference speed now" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="distance" valueReference="51" description="Distance travelled" causality="output" variability="continuous" unit="m"/>
    <Float64 name="acceleration" valueReference="52" description="Mean acceleration of the last internal step" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="frictionBrakePower" valueReference="53" description="Power dissipated in the friction brakes" causality="output" variability="continuous" unit="W"/>
    <Float64 name="busPower" valueReference="54" description="Mean electric power at the DC bus over the last internal step, positive drawn" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="energyBus" valueReference="55" description="Energy from the bus, counting returned energy times &apos;regeneration&apos;" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrawn" valueReference="56" description="Energy drawn from the bus, no regeneration (thesis case a)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyNet" valueReference="57" description="Net bus energy with all returned energy stored (thesis case b)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="consumption" valueReference="58" description="energyBus per distance" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="consumptionNoRegeneration" valueReference="59" description="energyDrawn per distance (thesis case a)" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="consumptionFullRegeneration" valueReference="60" description="energyNet per distance (thesis case b)" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="energyFrictionBrakes" valueReference="61" description="Energy dissipated in the friction brakes" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrag" valueReference="62" description="Work against aerodynamic drag" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyRolling" valueReference="63" description="Work against rolling resistance" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGrade" valueReference="64" description="Work against the grade (potential energy gained)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="kineticEnergy" valueReference="65" description="Kinetic energy, translating and rotating, J_eq w^2 / 2" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="powertrainEfficiency" valueReference="66" description="Road-load and brake work plus kinetic and potential energy gained, over energyNet" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="traceErrorMax" valueReference="67" description="Largest |v - v_ref| so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="traceErrorRms" valueReference="68" description="Root mean square of v - v_ref so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.maxSpeed" valueReference="69" description="Highest speed reached" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.steadySpeed" valueReference="70" description="Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.timeAtTarget" valueReference="71" description="Longest time held without a break within 1 km/h of the mission&apos;s target speed" causality="output" variability="continuous" unit="s"/>
    <Float64 name="mission.time0to60" valueReference="72" description="Time at which 60 km/h was first reached in the acceleration mission (0 before)" causality="output" variability="continuous" unit="s"/>
    <Float64 name="energyShaft" valueReference="73" description="Work of the motors on the shaft (at the mid-step speed of each internal step)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM1.electricEnergy" valueReference="74" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM2.electricEnergy" valueReference="75" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBattery" valueReference="76" description="Energy asked of the pack: battery.current times battery.voltage over each step" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="mass" valueReference="77" description="Vehicle mass with its motors" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="equivalentInertia" valueReference="78" description="J_eq of equation 2.2.2 at the motor shaft" causality="calculatedParameter" variability="fixed" unit="kg.m2"/>
    <Float64 name="battery.resistance" valueReference="79" description="Internal resistance of the pack, with which the motors balance their draw against it (the SSP files set the Battery FMU&apos;s pack.resistance); 0: the motors see the pack&apos;s voltage of the last communication point" causality="parameter" variability="fixed" unit="Ohm" min="0" max="100" start="0"/>
    <Float64 name="battery.openCircuitVoltage" valueReference="80" description="Open-circuit voltage of the pack (from the Battery FMU&apos;s openCircuitVoltage); 0 when not connected" causality="input" variability="continuous" unit="V" min="0" max="10000" start="0"/>
    <Float64 name="EM1.dcResistance" valueReference="81" description="Resistance of the source behind dcVoltage, mono-phase equivalent (to the Motor FMU&apos;s dcResistance): voltageScale^2 battery.resistance times the number of connected motors, and dcVoltage is then voltageScale times the pack&apos;s open-circuit voltage; 0 and the pack&apos;s voltage when battery.resistance is 0 or battery.openCircuitVoltage is not connected" causality="output" variability="continuous" unit="Ohm"/>
    <Float64 name="EM2.dcResistance" valueReference="82" description="Resistance of the source behind dcVoltage, mono-phase equivalent (to the Motor FMU&apos;s dcResistance): voltageScale^2 battery.resistance times the number of connected motors, and dcVoltage is then voltageScale times the pack&apos;s open-circuit voltage; 0 and the pack&apos;s voltage when battery.resistance is 0 or battery.openCircuitVoltage is not connected" causality="output" variability="continuous" unit="Ohm"/>
    <Float64 name="internalStepInUse" valueReference="83" description="The internal step in use: internalStep, or the one chosen from the dynamics when it is 0" causality="calculatedParameter" variability="fixed" unit="s"/>
    <Float64 name="battery.maxPower" valueReference="84" description="Largest power the pack can give now (from the Battery FMU&apos;s maxPower); 1 GW, no limit, when not connected" causality="input" variability="continuous" unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    <Float64 name="battery.minPower" valueReference="85" description="Largest power it can take now, negative (from the Battery FMU&apos;s minPower); -1 GW, no limit, when not connected" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    <Float64 name="EM1.maxElectricPower" valueReference="86" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="EM1.minElectricPower" valueReference="87" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="EM2.maxElectricPower" valueReference="88" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="EM2.minElectricPower" valueReference="89" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Int32 name="strategyNumber" valueReference="90" description="strategy as its item&apos;s number (1 em1First, 2 proportional), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="42" dependencies="34 35 38 39 31" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="43" dependencies="34 35 38 39 31" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies="41 80" dependenciesKind="dependent dependent"/>
    <Output valueReference="47" dependencies="41 80" dependenciesKind="dependent dependent"/>
    <Output valueReference="48" dependencies="36 40 41" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies="31" dependenciesKind="dependent"/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="81" dependencies="41 80" dependenciesKind="dependent dependent"/>
    <Output valueReference="82" dependencies="41 80" dependenciesKind="dependent dependent"/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies=""/>
    <Output valueReference="88" dependencies=""/>
    <Output valueReference="89" dependencies=""/>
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
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
  </ModelStructure>
</fmiModelDescription>
