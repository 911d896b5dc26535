<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ElectricChassis" guid="{e89ec5ad-e21f-d484-6108-39e6fed9ae40}" description="The ElectricVehicle without its motors and its battery, for composite cars: driver, torque split, friction brakes, 1-DOF car and DC link, wired to Motor and Battery FMUs (ours or another team&apos;s) by physical connectors" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ElectricChassis" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="TorqueSplit" description="Torque split between EM1 and EM2 (thesis section 2.4)">
      <Enumeration>
        <Item name="em1First" value="1" description="strategy 1: saturate EM1 first, then EM2"/>
        <Item name="proportional" value="2" description="strategy 2: in proportion to each motor&apos;s maximum torque"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SpeedSource" description="Where the reference speed comes from">
      <Enumeration>
        <Item name="cycle" value="1" description="the standard cycle named by &apos;cycle&apos;, repeated &apos;repetitions&apos; times"/>
        <Item name="file" value="2" description="the CSV named by cycleFile (time_s,speed_kmh)"/>
        <Item name="input" value="3" description="the speedReference input, from another team&apos;s driver or route model"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Cycle" description="Standard driving cycles shipped in resources/">
      <Enumeration>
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
      </Enumeration>
    </SimpleType>
    <SimpleType name="DcBus" description="What feeds the motors">
      <Enumeration>
        <Item name="ideal" value="1" description="an ideal DC bus at dcVoltage: the thesis&apos; infinite battery"/>
        <Item name="battery" value="2" description="the Battery FMU&apos;s Tremblay pack, its terminal voltage scaled by battery.voltageScale"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Mission" description="A mission of thesis section 2.5, or none (follow speedSource on the grade input)">
      <Enumeration>
        <Item name="none" value="0" description="follow speedSource on the grade input"/>
        <Item name="hillStart" value="1" description="25 % slope, ramp of 1 km/h/s to 30 km/h, then hold"/>
        <Item name="hillTravel" value="2" description="15 % slope, ramp of 1 km/h/s to 50 km/h, then hold"/>
        <Item name="maxSpeed" value="3" description="flat road, full request"/>
        <Item name="acceleration" value="4" description="flat road, full request from standstill: the 0-60 km/h time"/>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="EM1.connected" valueReference="0" description="Whether a motor is connected at this place" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.J" valueReference="0" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="10" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.mass" valueReference="1" description="Mass of the connected motor" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="1000" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.connected" valueReference="1" description="Whether a motor is connected at this place" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.J" valueReference="2" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="10" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.mass" valueReference="3" description="Mass of the connected motor" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="1000" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="driver.torquePerAmpere" valueReference="4" description="N m of total torque per A of the driver&apos;s current request: the monolithic car takes EM1&apos;s Km (TMK0175-100: 2.02 N m/A)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0.01" max="100" start="2.02"/>
    </ScalarVariable>
    <ScalarVariable name="strategy" valueReference="0" description="Torque split between EM1 and EM2" causality="parameter" variability="fixed">
      <Enumeration declaredType="TorqueSplit" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="transmissionRatio" valueReference="5" description="Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="30" start="4.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.massWithoutMotors" valueReference="6" description="Vehicle mass with three passengers, without the motors (thesis: 901 kg)" causality="parameter" variability="fixed">
      <Real unit="kg" min="100" max="10000" start="901"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelInertia" valueReference="7" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.radius" valueReference="8" description="Loaded rolling radius r_L" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="2" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.frontalArea" valueReference="9" description="Frontal area S" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cx" valueReference="10" description="Drag coefficient C_x" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f0" valueReference="11" description="Rolling coefficient f_0" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.013"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.K" valueReference="12" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed">
      <Real unit="s2/m2" min="0" start="6e-6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.airDensity" valueReference="13" description="Air density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.5" max="2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="dcVoltage" valueReference="14" description="Voltage of the ideal DC bus (dcBus = ideal), mono-phase equivalent" causality="parameter" variability="fixed">
      <Real unit="V" min="1" max="10000" start="850"/>
    </ScalarVariable>
    <ScalarVariable name="regeneration" valueReference="15" description="Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driver.Kp" valueReference="16" description="Driver PI proportional gain (thesis: 400 A s/m)" causality="parameter" variability="fixed">
      <Real unit="A.s/m" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="driver.KI" valueReference="17" description="Driver PI integral gain (thesis: 0.25 A/m)" causality="parameter" variability="fixed">
      <Real unit="A/m" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="speedSource" valueReference="1" description="Where the reference speed comes from" causality="parameter" variability="fixed">
      <Enumeration declaredType="SpeedSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycle" valueReference="2" description="Standard driving cycle" causality="parameter" variability="fixed">
      <Enumeration declaredType="Cycle" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycleFile" valueReference="0" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="repetitions" valueReference="3" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="18" description="Internal step of the vehicle, its driver and its motors; 0: chosen from the dynamics (see the documentation), else at least 1e-4 s" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dcBus" valueReference="4" description="The battery FMU at battery.voltage, or an ideal bus at dcVoltage (battery.current then stays 0)" causality="parameter" variability="fixed">
      <Enumeration declaredType="DcBus" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltageScale" valueReference="19" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    </ScalarVariable>
    <ScalarVariable name="mission" valueReference="5" description="A mission of section 2.5 (it sets the slope and the reference), or none" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mission" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="grade" valueReference="20" description="Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %); ignored by the missions, which set their own" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speedReference" valueReference="21" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="22" description="Ambient temperature of the motors" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.torque" valueReference="23" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.maxTorque" valueReference="24" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.minTorque" valueReference="25" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.electricPower" valueReference="26" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.torque" valueReference="27" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.maxTorque" valueReference="28" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.minTorque" valueReference="29" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.electricPower" valueReference="30" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltage" valueReference="31" description="Terminal voltage of the pack (from the Battery FMU&apos;s voltage)" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10000" start="345.6"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.torqueReference" valueReference="32" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.torqueReference" valueReference="33" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.speed" valueReference="34" description="Shaft speed (to the Motor FMU&apos;s speed)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.speed" valueReference="35" description="Shaft speed (to the Motor FMU&apos;s speed)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.dcVoltage" valueReference="36" description="Voltage at the motor&apos;s inverter, mono-phase equivalent (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.dcVoltage" valueReference="37" description="Voltage at the motor&apos;s inverter, mono-phase equivalent (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="battery.current" valueReference="38" description="Current the pack is to give, positive discharging: the motors&apos; power (returned power times &apos;regeneration&apos;) over battery.voltage (to the Battery FMU&apos;s current)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="39" description="Vehicle speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="referenceSpeed" valueReference="40" description="Reference speed now" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="41" description="Distance travelled" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="42" description="Mean acceleration of the last internal step" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frictionBrakePower" valueReference="43" description="Power dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="busPower" valueReference="44" description="Mean electric power at the DC bus over the last internal step, positive drawn" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="energyBus" valueReference="45" description="Energy from the bus, counting returned energy times &apos;regeneration&apos;" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrawn" valueReference="46" description="Energy drawn from the bus, no regeneration (thesis case a)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyNet" valueReference="47" description="Net bus energy with all returned energy stored (thesis case b)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="consumption" valueReference="48" description="energyBus per distance" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="consumptionNoRegeneration" valueReference="49" description="energyDrawn per distance (thesis case a)" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="consumptionFullRegeneration" valueReference="50" description="energyNet per distance (thesis case b)" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="energyFrictionBrakes" valueReference="51" description="Energy dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrag" valueReference="52" description="Work against aerodynamic drag" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyRolling" valueReference="53" description="Work against rolling resistance" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGrade" valueReference="54" description="Work against the grade (potential energy gained)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="55" description="Kinetic energy, translating and rotating, J_eq w^2 / 2" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="powertrainEfficiency" valueReference="56" description="Road-load and brake work plus kinetic and potential energy gained, over energyNet" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorMax" valueReference="57" description="Largest |v - v_ref| so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorRms" valueReference="58" description="Root mean square of v - v_ref so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.maxSpeed" valueReference="59" description="Highest speed reached" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.steadySpeed" valueReference="60" description="Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.timeAtTarget" valueReference="61" description="Longest time held without a break within 1 km/h of the mission&apos;s target speed" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="mission.time0to60" valueReference="62" description="Time at which 60 km/h was first reached in the acceleration mission (0 before)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="energyShaft" valueReference="63" description="Work of the motors on the shaft (at the mid-step speed of each internal step)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.electricEnergy" valueReference="64" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.electricEnergy" valueReference="65" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBattery" valueReference="66" description="Energy asked of the pack: battery.current times battery.voltage over each step" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="67" description="Vehicle mass with its motors" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="equivalentInertia" valueReference="68" description="J_eq of equation 2.2.2 at the motor shaft" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="battery.resistance" valueReference="69" description="Internal resistance of the pack, with which the motors balance their draw against it (the SSP files set the Battery FMU&apos;s pack.resistance); 0: the motors see the pack&apos;s voltage of the last communication point" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="battery.openCircuitVoltage" valueReference="70" description="Open-circuit voltage of the pack (from the Battery FMU&apos;s openCircuitVoltage); 0 when not connected" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.dcResistance" valueReference="71" description="Resistance of the source behind dcVoltage, mono-phase equivalent (to the Motor FMU&apos;s dcResistance): voltageScale^2 battery.resistance times the number of connected motors, and dcVoltage is then voltageScale times the pack&apos;s open-circuit voltage; 0 and the pack&apos;s voltage when battery.resistance is 0 or battery.openCircuitVoltage is not connected" causality="output" variability="continuous">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.dcResistance" valueReference="72" description="Resistance of the source behind dcVoltage, mono-phase equivalent (to the Motor FMU&apos;s dcResistance): voltageScale^2 battery.resistance times the number of connected motors, and dcVoltage is then voltageScale times the pack&apos;s open-circuit voltage; 0 and the pack&apos;s voltage when battery.resistance is 0 or battery.openCircuitVoltage is not connected" causality="output" variability="continuous">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <ScalarVariable name="internalStepInUse" valueReference="73" description="The internal step in use: internalStep, or the one chosen from the dynamics when it is 0" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="battery.maxPower" valueReference="74" description="Largest power the pack can give now (from the Battery FMU&apos;s maxPower); 1 GW, no limit, when not connected" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="battery.minPower" valueReference="75" description="Largest power it can take now, negative (from the Battery FMU&apos;s minPower); -1 GW, no limit, when not connected" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.maxElectricPower" valueReference="76" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.minElectricPower" valueReference="77" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.maxElectricPower" valueReference="78" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.minElectricPower" valueReference="79" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="strategyNumber" valueReference="6" description="strategy as its item&apos;s number (1 em1First, 2 proportional), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies="34 35 38 39 31" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="34 35 38 39 31" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="41 80" dependenciesKind="dependent dependent"/>
      <Unknown index="47" dependencies="41 80" dependenciesKind="dependent dependent"/>
      <Unknown index="48" dependencies="36 40 41" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="81" dependencies="41 80" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies="41 80" dependenciesKind="dependent dependent"/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
