<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HybridChassis" guid="{d00f984a-88ba-55ce-a843-701cfe59d674}" description="The HybridVehicle without its engine, motor and battery, for composite cars: shifting driver, torque-split strategies, fuzzy limits, clutch, belt, gearbox and 1-DOF car, wired to Engine, Motor and Battery FMUs (ours or another team&apos;s) by physical connectors" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HybridChassis" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="s2/m2">
      <BaseUnit m="-2" s="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="HybridStrategy" description="Torque-split strategy of thesis section 3.6.2.2">
      <Enumeration>
        <Item name="pureIce" value="1" description="1: the engine alone, always running (the reference)"/>
        <Item name="startStop" value="2" description="2: the engine alone, stopped while the car stands"/>
        <Item name="fullHybrid" value="3" description="3: engine at its best efficiency within the motor&apos;s reach, regenerative braking, start&amp;stop, full-electric mode"/>
        <Item name="simpleHybrid" value="4" description="4: start&amp;stop, regenerative braking, full-electric start"/>
        <Item name="fullHybridNoRegeneration" value="5" description="5: as 3 without regenerative braking"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="GearboxEfficiency" description="How the gearbox&apos;s efficiency is found">
      <Enumeration>
        <Item name="constant" value="1" description="gearbox.efficiency1 to 5, one per gear"/>
        <Item name="table" value="2" description="per gear over temperature, input torque and speed, from gearbox.efficiencyFile (empty: the shipped example)"/>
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
    <SimpleType name="ClutchState" description="What the clutch does">
      <Enumeration>
        <Item name="open" value="0" description="passes no torque (a gear change, the engine idling at a stop, cranking)"/>
        <Item name="slipping" value="1" description="passes the torque its controller sets (a launch, the end of a gear change)"/>
        <Item name="locked" value="2" description="crankshaft and gearbox turn as one"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DrivelineModel" description="The degrees of freedom of the driveline (thesis Figure 3.2.1)">
      <Enumeration>
        <Item name="rigid" value="1" description="(a) one shaft while the clutch is locked, all inertias at the crankshaft"/>
        <Item name="clutchCompliance" value="2" description="(b) the clutch&apos;s torsional stiffness and damping between the crankshaft and the gearbox"/>
        <Item name="tyreLinear" value="3" description="(c) the wheels on their own, on tyres of linear slip stiffness B C D (3.2.8 to 3.2.10)"/>
        <Item name="tyreMagicFormula" value="4" description="(c) the wheels on their own, on tyres of the longitudinal Magic Formula (3.2.5)"/>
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
    <ScalarVariable name="strategy" valueReference="0" description="Torque-split strategy of section 3.6.2.2" causality="parameter" variability="fixed">
      <Enumeration declaredType="HybridStrategy" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="strategy.alphaBoost" valueReference="0" description="Throttle above which the motor boosts, alpha_boost of equation 3.6.23" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="strategy.deltaTLinear" valueReference="1" description="Width of the linear transition out of full-electric mode, Delta T_linear of 3.6.22" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="electricMode.maxSpeed" valueReference="2" description="Highest speed of full-electric mode (Figure 3.6.8; the thesis sweeps it up to 120 km/h)" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="13.88888888888889"/>
    </ScalarVariable>
    <ScalarVariable name="electricMode.fullSpeed" valueReference="3" description="Speed up to which full-electric mode may use all of T_EMmax (below electricMode.maxSpeed)" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="12.5"/>
    </ScalarVariable>
    <ScalarVariable name="electricMode.socFull" valueReference="4" description="SOC from which full-electric mode may use all of T_EMmax (Figure 3.6.8)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.65"/>
    </ScalarVariable>
    <ScalarVariable name="electricMode.socNone" valueReference="5" description="SOC at and below which full-electric mode is not allowed" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="limits.socDriveFull" valueReference="6" description="Figure 3.6.3a: SOC above which the motor may drive with all its torque" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="limits.socDriveNone" valueReference="7" description="Figure 3.6.3a: SOC at which the motor may no longer drive" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="limits.socBrakeFull" valueReference="8" description="Figure 3.6.3b: SOC below which the motor may brake with all its torque" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="limits.socBrakeNone" valueReference="9" description="Figure 3.6.3b: SOC at which the motor may no longer brake (charge)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="limits.motorTemperatureFull" valueReference="10" description="Figure 3.6.3c: motor temperature up to which it may use all its torque" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="573.15" start="383.15"/>
    </ScalarVariable>
    <ScalarVariable name="limits.motorTemperatureNone" valueReference="11" description="Figure 3.6.3c: motor temperature at which it may no longer be used" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="573.15" start="403.15"/>
    </ScalarVariable>
    <ScalarVariable name="limits.batteryTemperatureFull" valueReference="12" description="Figure 3.6.3d: battery temperature up to which the motor may use all its torque" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="573.15" start="323.15"/>
    </ScalarVariable>
    <ScalarVariable name="limits.batteryTemperatureNone" valueReference="13" description="Figure 3.6.3d: battery temperature at which the motor may no longer be used" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="573.15" start="333.15"/>
    </ScalarVariable>
    <ScalarVariable name="engine.J" valueReference="14" description="Inertia of the connected engine, on the crankshaft (the Engine FMU&apos;s inertia)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idleSpeed" valueReference="15" description="Idle speed of the connected engine (the Engine FMU&apos;s idle.speed): below it the engine is cranked, declutched" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="1000" start="83.77580409572782"/>
    </ScalarVariable>
    <ScalarVariable name="EM.J" valueReference="16" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="10" start="0.0078"/>
    </ScalarVariable>
    <ScalarVariable name="EM.mass" valueReference="17" description="Mass of the connected motor" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="1000" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="belt.ratio" valueReference="18" description="tau_belt = w_ICE / w_EM (equation 3.2.4)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="belt.efficiency" valueReference="19" description="eta_belt (thesis: 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.5" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiencyModel" valueReference="1" description="The gearbox&apos;s efficiency: constant per gear, or a table over temperature, torque and speed" causality="parameter" variability="fixed">
      <Enumeration declaredType="GearboxEfficiency" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiencyFile" valueReference="0" description="CSV gear,temperature_K,torque_Nm,speed_rad_s,efficiency (empty: resources/gearbox_efficiency_example.csv, not measured)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.Rth" valueReference="20" description="Thermal resistance of the gearbox to the ambient (assumed 0.1 K/W)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="1e-6" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.tauTh" valueReference="21" description="Thermal time constant of the gearbox (assumed 1200 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" start="1200"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.gears" valueReference="2" description="Number of gears used (of gearbox.ratio1 to gearbox.ratio5)" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio1" valueReference="22" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="3.25"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency1" valueReference="23" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio2" valueReference="24" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="1.81"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency2" valueReference="25" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio3" valueReference="26" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="1.21"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency3" valueReference="27" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio4" valueReference="28" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="0.86"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency4" valueReference="29" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio5" valueReference="30" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="0.64"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency5" valueReference="31" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.finalDrive" valueReference="32" description="Final-drive ratio tau_final (ADVISOR TX_5SPD_SI: 4.06)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="20" start="4.06"/>
    </ScalarVariable>
    <ScalarVariable name="shift.upshiftSpeed" valueReference="33" description="Engine speed above which the driver shifts up (thesis: 2500 rpm)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="261.79938779914943"/>
    </ScalarVariable>
    <ScalarVariable name="shift.downshiftSpeed" valueReference="34" description="Engine speed below which the driver shifts down (thesis: 1000 rpm)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="shift.duration" valueReference="35" description="Duration of a gear change: clutch open for the first half, slipping shut in the second (thesis: 0.5 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.02" max="5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="launch.speed" valueReference="36" description="Engine speed held while the clutch slips from standstill" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="125.66370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="launch.declutchSpeed" valueReference="37" description="In first gear with the engine running and the throttle closed, the clutch opens below this engine speed (open: below idle)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="94.24777960769379"/>
    </ScalarVariable>
    <ScalarVariable name="launch.governorTime" valueReference="38" description="Time constant of the engine-speed governor at idle and launch" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="launch.engageTime" valueReference="39" description="Time in which a slipping clutch closes onto a moving gearbox outside a gear change" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="strategy.minEngineRunTime" valueReference="40" description="Once started, the engine runs at least this long unless the car stops" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.massWithoutMotor" valueReference="41" description="Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)" causality="parameter" variability="fixed">
      <Real unit="kg" min="100" max="10000" start="901"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelInertia" valueReference="42" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.radius" valueReference="43" description="Loaded rolling radius r_L" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="2" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.frontalArea" valueReference="44" description="Frontal area S" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cx" valueReference="45" description="Drag coefficient C_x" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f0" valueReference="46" description="Rolling coefficient f_0" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.013"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.K" valueReference="47" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed">
      <Real unit="s2/m2" min="0" start="6e-6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.airDensity" valueReference="48" description="Air density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.5" max="2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="driver.Kp" valueReference="49" description="Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver&apos;s 400 A s/m times 27.55 N/A)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="11018.181818181818"/>
    </ScalarVariable>
    <ScalarVariable name="driver.KI" valueReference="50" description="Driver PI integral gain (the chapter-2 driver&apos;s 0.25 A/m times 27.55 N/A)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" start="6.886363636363636"/>
    </ScalarVariable>
    <ScalarVariable name="speedSource" valueReference="3" description="Where the reference speed comes from" causality="parameter" variability="fixed">
      <Enumeration declaredType="SpeedSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycle" valueReference="4" description="Standard driving cycle" causality="parameter" variability="fixed">
      <Enumeration declaredType="Cycle" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycleFile" valueReference="1" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="repetitions" valueReference="5" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="51" description="Internal step of the car, its driver, strategy and machines, used everywhere; 0: the strategy&apos;s own, cruising (third gear and up) / elsewhere: 30 / 30 ms for the pure ICE and start&amp;stop cars, 40 / 20 ms for the simple and the full hybrid, 30 / 15 ms for the full hybrid without regeneration (25 ms in the first two gears while its engine pulls, or is off and clear of its start) (a HybridChassis takes the second everywhere)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="0.05" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internalStepInUse" valueReference="52" description="The longest internal step in use: internalStep, or the strategy&apos;s cruising step when it is 0" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltageScale" valueReference="53" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    </ScalarVariable>
    <ScalarVariable name="grade" valueReference="54" description="Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speedReference" valueReference="55" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="56" description="Ambient temperature of the motor and the battery" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="57" description="Vehicle speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="referenceSpeed" valueReference="58" description="Reference speed now" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="59" description="Distance travelled" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="6" description="Engaged gear (during a change: the new one)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="shifting" valueReference="0" description="A gear change is under way (the strategy&apos;s gear-shift signal)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="shifts" valueReference="7" description="Gear changes begun so far" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="clutch" valueReference="8" description="What the clutch does" causality="output" variability="discrete">
      <Enumeration declaredType="ClutchState"/>
    </ScalarVariable>
    <ScalarVariable name="clutchTorque" valueReference="60" description="Torque through the clutch over the last internal step" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="61" description="The driver&apos;s throttle alpha_driver" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="brakeRequest" valueReference="62" description="The driver&apos;s braking request at the wheels" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="requestedTorque" valueReference="63" description="T_req at the crankshaft, equation 3.6.23" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="electricLimit" valueReference="64" description="T_PEmax: full-electric mode while requestedTorque is below it (Figure 3.6.8)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motorMaxTorque" valueReference="65" description="T_EMmax at the crankshaft after the fuzzy limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motorMinTorque" valueReference="66" description="T_EMmin at the crankshaft after the fuzzy limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="limits.driveFactor" valueReference="67" description="Product of the fuzzy factors on the motor&apos;s driving torque" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="limits.brakeFactor" valueReference="68" description="Product of the fuzzy factors on the motor&apos;s braking torque" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.temperature" valueReference="69" description="Temperature of the gearbox&apos;s thermal node" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency" valueReference="70" description="Efficiency of the engaged gear over the last internal step" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="71" description="Brake torque the engine gives the crankshaft, negative over-running (from the Engine FMU&apos;s torque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fullLoadTorque" valueReference="72" description="Wide-open-throttle torque, running or not (from the Engine FMU&apos;s fullLoadTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overrunTorque" valueReference="73" description="Torque with which the engine resists being turned, throttle closed or off (from the Engine FMU&apos;s overrunTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.bestTorque" valueReference="74" description="Torque of best efficiency at this speed (from the Engine FMU&apos;s bestTorque); the full hybrids hold it within what the motor can balance" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM.torque" valueReference="75" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM.maxTorque" valueReference="76" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM.minTorque" valueReference="77" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM.electricPower" valueReference="78" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EM.temperature" valueReference="79" description="Temperature of the motor (from the Motor FMU&apos;s temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="0" max="673.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltage" valueReference="80" description="Terminal voltage of the pack (from the Battery FMU&apos;s voltage)" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10000" start="345.6"/>
    </ScalarVariable>
    <ScalarVariable name="battery.SOC" valueReference="81" description="State of charge of the pack (from the Battery FMU&apos;s SOC), for the limits that depend on it" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="battery.temperature" valueReference="82" description="Temperature of the pack (from the Battery FMU&apos;s temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="0" max="673.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="engine.throttle" valueReference="83" description="Throttle the strategy asks of the engine: its torque over fullLoadTorque (to the Engine FMU&apos;s throttle)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="engine.engineOn" valueReference="1" description="Whether the strategy runs the engine (to the Engine FMU&apos;s engineOn): false when start&amp;stop switches it off" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="engine.speed" valueReference="84" description="Crankshaft speed (to the Engine FMU&apos;s speed)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="EM.torqueReference" valueReference="85" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM.speed" valueReference="86" description="Motor shaft speed, the crankshaft&apos;s over belt.ratio (to the Motor FMU&apos;s speed)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="EM.dcVoltage" valueReference="87" description="battery.voltage times battery.voltageScale, the pack as the motor&apos;s inverter sees it (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="battery.current" valueReference="88" description="Current the pack is to give, positive discharging: the motor&apos;s power over battery.voltage (to the Battery FMU&apos;s current)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="energyMotorDriving" valueReference="89" description="E_diss EM, drive (3.6.6)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMotorBraking" valueReference="90" description="E_diss EM, brake (3.6.6)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBeltDriving" valueReference="91" description="E_diss belt, EM drive (3.6.4)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBeltBraking" valueReference="92" description="E_diss belt, EM brake (3.6.4)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchPositive" valueReference="93" description="E_clutch pos: work given to the clutch while driving" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchNegative" valueReference="94" description="|E_clutch neg|: work taken from the clutch while braking" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchSlip" valueReference="95" description="Dissipated in the slipping clutch (launches, gear changes)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGearbox" valueReference="96" description="Dissipated in the gearbox and final drive" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyFrictionBrakes" valueReference="97" description="Dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrag" valueReference="98" description="Work against aerodynamic drag" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyRolling" valueReference="99" description="Work against rolling resistance" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGrade" valueReference="100" description="Work against the grade" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="101" description="Kinetic energy of the car and its wheels" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyEngineShaft" valueReference="102" description="Work of the engine on the crankshaft (at the mid-step speed of each internal step)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMotorShaft" valueReference="103" description="Work of the motor on its shaft, before the belt (at the mid-step speed of each internal step)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="shaftBalanceResidual" valueReference="104" description="Residual of the shafts&apos; side: the engine&apos;s and the motor&apos;s shaft work against the belt, the crankshaft&apos;s kinetic energy and everything after the clutch" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="EM.electricEnergy" valueReference="105" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBattery" valueReference="106" description="Energy asked of the pack: battery.current times battery.voltage over each step" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="vehicleBalanceResidual" valueReference="107" description="Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorMax" valueReference="108" description="Largest |v - v_ref| so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorRms" valueReference="109" description="Root mean square of v - v_ref so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="110" description="Vehicle mass with the belt motor" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="driveline" valueReference="9" description="The driveline&apos;s degrees of freedom (thesis Figure 3.2.1)" causality="parameter" variability="fixed">
      <Enumeration declaredType="DrivelineModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.stiffness" valueReference="111" description="k_c: torsional stiffness of the locked clutch (driveline = clutchCompliance; assumed, the thesis gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="1000000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.damping" valueReference="112" description="c_c: torsional damping of the locked clutch (driveline = clutchCompliance)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.B" valueReference="113" description="B_x of the longitudinal Magic Formula, 3.2.5 (dry tarmac, after MathWorks&apos; table)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.C" valueReference="114" description="C_x of 3.2.5" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1.9"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.D" valueReference="115" description="D_x of 3.2.5: the peak force coefficient F_x / F_z" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.E" valueReference="116" description="E_x of 3.2.5" causality="parameter" variability="fixed">
      <Real unit="1" min="-10" max="1" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.relaxationLength" valueReference="117" description="a of 3.2.10: half the contact length, the slip&apos;s relaxation length (derived for the car&apos;s tyres)" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-5" max="1" start="0.033"/>
    </ScalarVariable>
    <ScalarVariable name="wheelSpeed" valueReference="118" description="Speed of the wheels&apos; rim, w_W r_L (the car&apos;s speed unless driveline is tyre*)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.slip" valueReference="119" description="The tyres&apos; transient longitudinal slip (in steady rolling w_W r_L / V - 1, 3.2.6)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.force" valueReference="120" description="The tyres&apos; longitudinal force on the car" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="energyTyreSlip" valueReference="121" description="Dissipated in the tyres&apos; slip" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="battery.maxPower" valueReference="122" description="Largest power the pack can give now (from the Battery FMU&apos;s maxPower); 1 GW, no limit, when not connected" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="battery.minPower" valueReference="123" description="Largest power it can take now, negative (from the Battery FMU&apos;s minPower); -1 GW, no limit, when not connected" causality="input" variability="continuous">
      <Real unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="EM.maxElectricPower" valueReference="124" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="EM.minElectricPower" valueReference="125" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="strategyNumber" valueReference="10" description="strategy as its item&apos;s number (1 to 5 as in section 3.6.2.2), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="4"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies="64" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies="93" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="91 93" dependenciesKind="dependent dependent"/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61"/>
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
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
