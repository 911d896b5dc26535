<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HybridChassis" instantiationToken="{d00f984a-88ba-55ce-a843-701cfe59d674}" description="The HybridVehicle without its engine, motor and battery, for composite cars: shifting driver, torque-split strategies, fuzzy limits, clutch, belt, gearbox and 1-DOF car, wired to Engine, Motor and Battery FMUs (ours or another team&apos;s) by physical connectors" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HybridChassis" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="HybridStrategy" description="Torque-split strategy of thesis section 3.6.2.2">
      <Item name="pureIce" value="1" description="1: the engine alone, always running (the reference)"/>
      <Item name="startStop" value="2" description="2: the engine alone, stopped while the car stands"/>
      <Item name="fullHybrid" value="3" description="3: engine at its best efficiency within the motor&apos;s reach, regenerative braking, start&amp;stop, full-electric mode"/>
      <Item name="simpleHybrid" value="4" description="4: start&amp;stop, regenerative braking, full-electric start"/>
      <Item name="fullHybridNoRegeneration" value="5" description="5: as 3 without regenerative braking"/>
    </EnumerationType>
    <EnumerationType name="GearboxEfficiency" description="How the gearbox&apos;s efficiency is found">
      <Item name="constant" value="1" description="gearbox.efficiency1 to 5, one per gear"/>
      <Item name="table" value="2" description="per gear over temperature, input torque and speed, from gearbox.efficiencyFile (empty: the shipped example)"/>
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
    <EnumerationType name="ClutchState" description="What the clutch does">
      <Item name="open" value="0" description="passes no torque (a gear change, the engine idling at a stop, cranking)"/>
      <Item name="slipping" value="1" description="passes the torque its controller sets (a launch, the end of a gear change)"/>
      <Item name="locked" value="2" description="crankshaft and gearbox turn as one"/>
    </EnumerationType>
    <EnumerationType name="DrivelineModel" description="The degrees of freedom of the driveline (thesis Figure 3.2.1)">
      <Item name="rigid" value="1" description="(a) one shaft while the clutch is locked, all inertias at the crankshaft"/>
      <Item name="clutchCompliance" value="2" description="(b) the clutch&apos;s torsional stiffness and damping between the crankshaft and the gearbox"/>
      <Item name="tyreLinear" value="3" description="(c) the wheels on their own, on tyres of linear slip stiffness B C D (3.2.8 to 3.2.10)"/>
      <Item name="tyreMagicFormula" value="4" description="(c) the wheels on their own, on tyres of the longitudinal Magic Formula (3.2.5)"/>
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
    <Enumeration name="strategy" valueReference="1" description="Torque-split strategy of section 3.6.2.2" causality="parameter" variability="fixed" declaredType="HybridStrategy" start="4"/>
    <Float64 name="strategy.alphaBoost" valueReference="2" description="Throttle above which the motor boosts, alpha_boost of equation 3.6.23" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.9"/>
    <Float64 name="strategy.deltaTLinear" valueReference="3" description="Width of the linear transition out of full-electric mode, Delta T_linear of 3.6.22" causality="parameter" variability="fixed" unit="N.m" min="0" start="3"/>
    <Float64 name="electricMode.maxSpeed" valueReference="4" description="Highest speed of full-electric mode (Figure 3.6.8; the thesis sweeps it up to 120 km/h)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" max="100" start="13.88888888888889"/>
    <Float64 name="electricMode.fullSpeed" valueReference="5" description="Speed up to which full-electric mode may use all of T_EMmax (below electricMode.maxSpeed)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" max="100" start="12.5"/>
    <Float64 name="electricMode.socFull" valueReference="6" description="SOC from which full-electric mode may use all of T_EMmax (Figure 3.6.8)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.65"/>
    <Float64 name="electricMode.socNone" valueReference="7" description="SOC at and below which full-electric mode is not allowed" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    <Float64 name="limits.socDriveFull" valueReference="8" description="Figure 3.6.3a: SOC above which the motor may drive with all its torque" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    <Float64 name="limits.socDriveNone" valueReference="9" description="Figure 3.6.3a: SOC at which the motor may no longer drive" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.5"/>
    <Float64 name="limits.socBrakeFull" valueReference="10" description="Figure 3.6.3b: SOC below which the motor may brake with all its torque" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.8"/>
    <Float64 name="limits.socBrakeNone" valueReference="11" description="Figure 3.6.3b: SOC at which the motor may no longer brake (charge)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    <Float64 name="limits.motorTemperatureFull" valueReference="12" description="Figure 3.6.3c: motor temperature up to which it may use all its torque" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="573.15" start="383.15"/>
    <Float64 name="limits.motorTemperatureNone" valueReference="13" description="Figure 3.6.3c: motor temperature at which it may no longer be used" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="573.15" start="403.15"/>
    <Float64 name="limits.batteryTemperatureFull" valueReference="14" description="Figure 3.6.3d: battery temperature up to which the motor may use all its torque" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="573.15" start="323.15"/>
    <Float64 name="limits.batteryTemperatureNone" valueReference="15" description="Figure 3.6.3d: battery temperature at which the motor may no longer be used" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="573.15" start="333.15"/>
    <Float64 name="engine.J" valueReference="16" description="Inertia of the connected engine, on the crankshaft (the Engine FMU&apos;s inertia)" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="10" start="0.1"/>
    <Float64 name="engine.idleSpeed" valueReference="17" description="Idle speed of the connected engine (the Engine FMU&apos;s idle.speed): below it the engine is cranked, declutched" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" max="1000" start="83.77580409572782"/>
    <Float64 name="EM.J" valueReference="18" description="Inertia of the connected motor&apos;s rotor, on the shaft" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="10" start="0.0078"/>
    <Float64 name="EM.mass" valueReference="19" description="Mass of the connected motor" causality="parameter" variability="fixed" unit="kg" min="0" max="1000" start="15"/>
    <Float64 name="belt.ratio" valueReference="20" description="tau_belt = w_ICE / w_EM (equation 3.2.4)" causality="parameter" variability="fixed" unit="1" min="0.1" max="10" start="1.2"/>
    <Float64 name="belt.efficiency" valueReference="21" description="eta_belt (thesis: 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.5" max="1" start="0.95"/>
    <Enumeration name="gearbox.efficiencyModel" valueReference="22" description="The gearbox&apos;s efficiency: constant per gear, or a table over temperature, torque and speed" causality="parameter" variability="fixed" declaredType="GearboxEfficiency" start="1"/>
    <String name="gearbox.efficiencyFile" valueReference="23" description="CSV gear,temperature_K,torque_Nm,speed_rad_s,efficiency (empty: resources/gearbox_efficiency_example.csv, not measured)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="gearbox.Rth" valueReference="24" description="Thermal resistance of the gearbox to the ambient (assumed 0.1 K/W)" causality="parameter" variability="fixed" unit="K/W" min="1e-6" start="0.1"/>
    <Float64 name="gearbox.tauTh" valueReference="25" description="Thermal time constant of the gearbox (assumed 1200 s)" causality="parameter" variability="fixed" unit="s" min="0.001" start="1200"/>
    <Int32 name="gearbox.gears" valueReference="26" description="Number of gears used (of gearbox.ratio1 to gearbox.ratio5)" causality="parameter" variability="fixed" min="1" max="5" start="5"/>
    <Float64 name="gearbox.ratio1" valueReference="27" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="3.25"/>
    <Float64 name="gearbox.efficiency1" valueReference="28" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio2" valueReference="29" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="1.81"/>
    <Float64 name="gearbox.efficiency2" valueReference="30" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio3" valueReference="31" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="1.21"/>
    <Float64 name="gearbox.efficiency3" valueReference="32" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio4" valueReference="33" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="0.86"/>
    <Float64 name="gearbox.efficiency4" valueReference="34" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio5" valueReference="35" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="0.64"/>
    <Float64 name="gearbox.efficiency5" valueReference="36" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.finalDrive" valueReference="37" description="Final-drive ratio tau_final (ADVISOR TX_5SPD_SI: 4.06)" causality="parameter" variability="fixed" unit="1" min="0.5" max="20" start="4.06"/>
    <Float64 name="shift.upshiftSpeed" valueReference="38" description="Engine speed above which the driver shifts up (thesis: 2500 rpm)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="261.79938779914943"/>
    <Float64 name="shift.downshiftSpeed" valueReference="39" description="Engine speed below which the driver shifts down (thesis: 1000 rpm)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="104.71975511965977"/>
    <Float64 name="shift.duration" valueReference="40" description="Duration of a gear change: clutch open for the first half, slipping shut in the second (thesis: 0.5 s)" causality="parameter" variability="fixed" unit="s" min="0.02" max="5" start="0.5"/>
    <Float64 name="launch.speed" valueReference="41" description="Engine speed held while the clutch slips from standstill" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="125.66370614359172"/>
    <Float64 name="launch.declutchSpeed" valueReference="42" description="In first gear with the engine running and the throttle closed, the clutch opens below this engine speed (open: below idle)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="94.24777960769379"/>
    <Float64 name="launch.governorTime" valueReference="43" description="Time constant of the engine-speed governor at idle and launch" causality="parameter" variability="fixed" unit="s" min="0.001" max="10" start="0.1"/>
    <Float64 name="launch.engageTime" valueReference="44" description="Time in which a slipping clutch closes onto a moving gearbox outside a gear change" causality="parameter" variability="fixed" unit="s" min="0.001" max="10" start="0.25"/>
    <Float64 name="strategy.minEngineRunTime" valueReference="45" description="Once started, the engine runs at least this long unless the car stops" causality="parameter" variability="fixed" unit="s" min="0" max="100" start="2"/>
    <Float64 name="vehicle.massWithoutMotor" valueReference="46" description="Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)" causality="parameter" variability="fixed" unit="kg" min="100" max="10000" start="901"/>
    <Float64 name="vehicle.wheelInertia" valueReference="47" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.31"/>
    <Float64 name="vehicle.radius" valueReference="48" description="Loaded rolling radius r_L" causality="parameter" variability="fixed" unit="m" min="0.05" max="2" start="0.33"/>
    <Float64 name="vehicle.frontalArea" valueReference="49" description="Frontal area S" causality="parameter" variability="fixed" unit="m2" min="0" start="2"/>
    <Float64 name="vehicle.cx" valueReference="50" description="Drag coefficient C_x" causality="parameter" variability="fixed" unit="1" min="0" start="0.35"/>
    <Float64 name="vehicle.f0" valueReference="51" description="Rolling coefficient f_0" causality="parameter" variability="fixed" unit="1" min="0" start="0.013"/>
    <Float64 name="vehicle.K" valueReference="52" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed" unit="s2/m2" min="0" start="6e-6"/>
    <Float64 name="vehicle.airDensity" valueReference="53" description="Air density" causality="parameter" variability="fixed" unit="kg/m3" min="0.5" max="2" start="1.2"/>
    <Float64 name="driver.Kp" valueReference="54" description="Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver&apos;s 400 A s/m times 27.55 N/A)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="11018.181818181818"/>
    <Float64 name="driver.KI" valueReference="55" description="Driver PI integral gain (the chapter-2 driver&apos;s 0.25 A/m times 27.55 N/A)" causality="parameter" variability="fixed" unit="N/m" min="0" start="6.886363636363636"/>
    <Enumeration name="speedSource" valueReference="56" description="Where the reference speed comes from" causality="parameter" variability="fixed" declaredType="SpeedSource" start="1"/>
    <Enumeration name="cycle" valueReference="57" description="Standard driving cycle" causality="parameter" variability="fixed" declaredType="Cycle" start="1"/>
    <String name="cycleFile" valueReference="58" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="repetitions" valueReference="59" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Float64 name="internalStep" valueReference="60" description="Internal step of the car, its driver, strategy and machines, used everywhere; 0: the strategy&apos;s own, cruising (third gear and up) / elsewhere: 30 / 30 ms for the pure ICE and start&amp;stop cars, 40 / 20 ms for the simple and the full hybrid, 30 / 15 ms for the full hybrid without regeneration (25 ms in the first two gears while its engine pulls, or is off and clear of its start) (a HybridChassis takes the second everywhere)" causality="parameter" variability="fixed" unit="s" min="0" max="0.05" start="0"/>
    <Float64 name="internalStepInUse" valueReference="61" description="The longest internal step in use: internalStep, or the strategy&apos;s cruising step when it is 0" causality="calculatedParameter" variability="fixed" unit="s"/>
    <Float64 name="battery.voltageScale" valueReference="62" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed" unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    <Float64 name="grade" valueReference="63" description="Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)" causality="input" variability="continuous" unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    <Float64 name="speedReference" valueReference="64" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    <Float64 name="ambientTemperature" valueReference="65" description="Ambient temperature of the motor and the battery" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="speed" valueReference="66" description="Vehicle speed" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="referenceSpeed" valueReference="67" description="Reference speed now" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="distance" valueReference="68" description="Distance travelled" causality="output" variability="continuous" unit="m"/>
    <Int32 name="gear" valueReference="69" description="Engaged gear (during a change: the new one)" causality="output" variability="discrete"/>
    <Boolean name="shifting" valueReference="70" description="A gear change is under way (the strategy&apos;s gear-shift signal)" causality="output" variability="discrete"/>
    <Int32 name="shifts" valueReference="71" description="Gear changes begun so far" causality="output" variability="discrete"/>
    <Enumeration name="clutch" valueReference="72" description="What the clutch does" causality="output" variability="discrete" declaredType="ClutchState"/>
    <Float64 name="clutchTorque" valueReference="73" description="Torque through the clutch over the last internal step" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="throttle" valueReference="74" description="The driver&apos;s throttle alpha_driver" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="brakeRequest" valueReference="75" description="The driver&apos;s braking request at the wheels" causality="output" variability="continuous" unit="N"/>
    <Float64 name="requestedTorque" valueReference="76" description="T_req at the crankshaft, equation 3.6.23" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="electricLimit" valueReference="77" description="T_PEmax: full-electric mode while requestedTorque is below it (Figure 3.6.8)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="motorMaxTorque" valueReference="78" description="T_EMmax at the crankshaft after the fuzzy limits" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="motorMinTorque" valueReference="79" description="T_EMmin at the crankshaft after the fuzzy limits" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="limits.driveFactor" valueReference="80" description="Product of the fuzzy factors on the motor&apos;s driving torque" causality="output" variability="continuous" unit="1"/>
    <Float64 name="limits.brakeFactor" valueReference="81" description="Product of the fuzzy factors on the motor&apos;s braking torque" causality="output" variability="continuous" unit="1"/>
    <Float64 name="gearbox.temperature" valueReference="82" description="Temperature of the gearbox&apos;s thermal node" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="gearbox.efficiency" valueReference="83" description="Efficiency of the engaged gear over the last internal step" causality="output" variability="continuous" unit="1"/>
    <Float64 name="engine.torque" valueReference="84" description="Brake torque the engine gives the crankshaft, negative over-running (from the Engine FMU&apos;s torque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="engine.fullLoadTorque" valueReference="85" description="Wide-open-throttle torque, running or not (from the Engine FMU&apos;s fullLoadTorque)" causality="input" variability="continuous" unit="N.m" min="0" max="10000" start="0"/>
    <Float64 name="engine.overrunTorque" valueReference="86" description="Torque with which the engine resists being turned, throttle closed or off (from the Engine FMU&apos;s overrunTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="0" start="0"/>
    <Float64 name="engine.bestTorque" valueReference="87" description="Torque of best efficiency at this speed (from the Engine FMU&apos;s bestTorque); the full hybrids hold it within what the motor can balance" causality="input" variability="continuous" unit="N.m" min="0" max="10000" start="0"/>
    <Float64 name="EM.torque" valueReference="88" description="Torque the motor gives the shaft, positive driving (from the Motor FMU&apos;s torque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM.maxTorque" valueReference="89" description="Largest driving torque the motor can give now (from the Motor FMU&apos;s maxTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM.minTorque" valueReference="90" description="Largest braking torque, negative (from the Motor FMU&apos;s minTorque)" causality="input" variability="continuous" unit="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="EM.electricPower" valueReference="91" description="Electric power the motor draws, positive drawn (from the Motor FMU&apos;s electricPower)" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000" max="1000000" start="0"/>
    <Float64 name="EM.temperature" valueReference="92" description="Temperature of the motor (from the Motor FMU&apos;s temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)" causality="input" variability="continuous" unit="K" displayUnit="degC" min="0" max="673.15" start="293.15"/>
    <Float64 name="battery.voltage" valueReference="93" description="Terminal voltage of the pack (from the Battery FMU&apos;s voltage)" causality="input" variability="continuous" unit="V" min="0" max="10000" start="345.6"/>
    <Float64 name="battery.SOC" valueReference="94" description="State of charge of the pack (from the Battery FMU&apos;s SOC), for the limits that depend on it" causality="input" variability="continuous" unit="1" displayUnit="%" min="0" max="1" start="0.7"/>
    <Float64 name="battery.temperature" valueReference="95" description="Temperature of the pack (from the Battery FMU&apos;s temperature), for the limits that depend on it (from 0 K: an importer may pass 0 before the first exchange)" causality="input" variability="continuous" unit="K" displayUnit="degC" min="0" max="673.15" start="293.15"/>
    <Float64 name="engine.throttle" valueReference="96" description="Throttle the strategy asks of the engine: its torque over fullLoadTorque (to the Engine FMU&apos;s throttle)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Boolean name="engine.engineOn" valueReference="97" description="Whether the strategy runs the engine (to the Engine FMU&apos;s engineOn): false when start&amp;stop switches it off" causality="output" variability="discrete"/>
    <Float64 name="engine.speed" valueReference="98" description="Crankshaft speed (to the Engine FMU&apos;s speed)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="EM.torqueReference" valueReference="99" description="Torque the driver&apos;s split asks of the motor (to the Motor FMU&apos;s torqueReference)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM.speed" valueReference="100" description="Motor shaft speed, the crankshaft&apos;s over belt.ratio (to the Motor FMU&apos;s speed)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="EM.dcVoltage" valueReference="101" description="battery.voltage times battery.voltageScale, the pack as the motor&apos;s inverter sees it (to the Motor FMU&apos;s dcVoltage)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="battery.current" valueReference="102" description="Current the pack is to give, positive discharging: the motor&apos;s power over battery.voltage (to the Battery FMU&apos;s current)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="energyMotorDriving" valueReference="103" description="E_diss EM, drive (3.6.6)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMotorBraking" valueReference="104" description="E_diss EM, brake (3.6.6)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBeltDriving" valueReference="105" description="E_diss belt, EM drive (3.6.4)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBeltBraking" valueReference="106" description="E_diss belt, EM brake (3.6.4)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchPositive" valueReference="107" description="E_clutch pos: work given to the clutch while driving" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchNegative" valueReference="108" description="|E_clutch neg|: work taken from the clutch while braking" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchSlip" valueReference="109" description="Dissipated in the slipping clutch (launches, gear changes)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGearbox" valueReference="110" description="Dissipated in the gearbox and final drive" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyFrictionBrakes" valueReference="111" description="Dissipated in the friction brakes" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrag" valueReference="112" description="Work against aerodynamic drag" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyRolling" valueReference="113" description="Work against rolling resistance" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGrade" valueReference="114" description="Work against the grade" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="kineticEnergy" valueReference="115" description="Kinetic energy of the car and its wheels" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyEngineShaft" valueReference="116" description="Work of the engine on the crankshaft (at the mid-step speed of each internal step)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMotorShaft" valueReference="117" description="Work of the motor on its shaft, before the belt (at the mid-step speed of each internal step)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="shaftBalanceResidual" valueReference="118" description="Residual of the shafts&apos; side: the engine&apos;s and the motor&apos;s shaft work against the belt, the crankshaft&apos;s kinetic energy and everything after the clutch" causality="output" variability="continuous" unit="J"/>
    <Float64 name="EM.electricEnergy" valueReference="119" description="Electric energy the motor drew, its electricPower held over each step" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBattery" valueReference="120" description="Energy asked of the pack: battery.current times battery.voltage over each step" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="vehicleBalanceResidual" valueReference="121" description="Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy" causality="output" variability="continuous" unit="J"/>
    <Float64 name="traceErrorMax" valueReference="122" description="Largest |v - v_ref| so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="traceErrorRms" valueReference="123" description="Root mean square of v - v_ref so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mass" valueReference="124" description="Vehicle mass with the belt motor" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Enumeration name="driveline" valueReference="125" description="The driveline&apos;s degrees of freedom (thesis Figure 3.2.1)" causality="parameter" variability="fixed" declaredType="DrivelineModel" start="1"/>
    <Float64 name="clutch.stiffness" valueReference="126" description="k_c: torsional stiffness of the locked clutch (driveline = clutchCompliance; assumed, the thesis gives none)" causality="parameter" variability="fixed" unit="N.m/rad" min="1" max="1000000000" start="1000"/>
    <Float64 name="clutch.damping" valueReference="127" description="c_c: torsional damping of the locked clutch (driveline = clutchCompliance)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    <Float64 name="tyre.B" valueReference="128" description="B_x of the longitudinal Magic Formula, 3.2.5 (dry tarmac, after MathWorks&apos; table)" causality="parameter" variability="fixed" unit="1" min="0.01" max="100000" start="10"/>
    <Float64 name="tyre.C" valueReference="129" description="C_x of 3.2.5" causality="parameter" variability="fixed" unit="1" min="0.01" max="10" start="1.9"/>
    <Float64 name="tyre.D" valueReference="130" description="D_x of 3.2.5: the peak force coefficient F_x / F_z" causality="parameter" variability="fixed" unit="1" min="0.01" max="10" start="1"/>
    <Float64 name="tyre.E" valueReference="131" description="E_x of 3.2.5" causality="parameter" variability="fixed" unit="1" min="-10" max="1" start="0.97"/>
    <Float64 name="tyre.relaxationLength" valueReference="132" description="a of 3.2.10: half the contact length, the slip&apos;s relaxation length (derived for the car&apos;s tyres)" causality="parameter" variability="fixed" unit="m" min="1e-5" max="1" start="0.033"/>
    <Float64 name="wheelSpeed" valueReference="133" description="Speed of the wheels&apos; rim, w_W r_L (the car&apos;s speed unless driveline is tyre*)" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="tyre.slip" valueReference="134" description="The tyres&apos; transient longitudinal slip (in steady rolling w_W r_L / V - 1, 3.2.6)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="tyre.force" valueReference="135" description="The tyres&apos; longitudinal force on the car" causality="output" variability="continuous" unit="N"/>
    <Float64 name="energyTyreSlip" valueReference="136" description="Dissipated in the tyres&apos; slip" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="battery.maxPower" valueReference="137" description="Largest power the pack can give now (from the Battery FMU&apos;s maxPower); 1 GW, no limit, when not connected" causality="input" variability="continuous" unit="W" displayUnit="kW" min="0" max="1000000000" start="1000000000"/>
    <Float64 name="battery.minPower" valueReference="138" description="Largest power it can take now, negative (from the Battery FMU&apos;s minPower); -1 GW, no limit, when not connected" causality="input" variability="continuous" unit="W" displayUnit="kW" min="-1000000000" max="0" start="-1000000000"/>
    <Float64 name="EM.maxElectricPower" valueReference="139" description="Electric power the pack lets this motor draw now, its share of battery.maxPower (to the Motor FMU&apos;s maxElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="EM.minElectricPower" valueReference="140" description="Electric power the pack lets this motor return now, negative, its share of battery.minPower (to the Motor FMU&apos;s minElectricPower)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Int32 name="strategyNumber" valueReference="141" description="strategy as its item&apos;s number (1 to 5 as in section 3.6.2.2), for importers and system files that set no Enumeration (libcosim, Ecos); setting either sets both" causality="parameter" variability="fixed" min="1" max="5" start="4"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies="64" dependenciesKind="dependent"/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies="93" dependenciesKind="dependent"/>
    <Output valueReference="102" dependencies="91 93" dependenciesKind="dependent dependent"/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="139" dependencies=""/>
    <Output valueReference="140" dependencies=""/>
    <InitialUnknown valueReference="61"/>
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
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
  </ModelStructure>
</fmiModelDescription>
