<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HybridVehicle" instantiationToken="{53490dcd-7d50-e2af-836a-2ccf9567410b}" description="The parallel hybrid city car of the thesis&apos; chapter 3: engine and belt motor/alternator on the crankshaft, clutch, five-speed gearbox, shifting PI driver, fuzzy motor limits, five torque-split strategies, every energy booked" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HybridVehicle" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="C">
      <BaseUnit s="1" A="1"/>
      <DisplayUnit name="Ah" factor="0.0002777777777777778"/>
      <DisplayUnit name="mAh" factor="0.2777777777777778"/>
    </Unit>
    <Unit name="1/C">
      <BaseUnit s="-1" A="-1"/>
      <DisplayUnit name="1/Ah" factor="3600"/>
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
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="g/s" factor="1000"/>
    </Unit>
    <Unit name="kg/J">
      <BaseUnit m="-2" s="2"/>
      <DisplayUnit name="g/kWh" factor="3600000000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="l" factor="1000"/>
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
    <Unit name="m3/m">
      <BaseUnit m="2"/>
      <DisplayUnit name="l/100km" factor="100000000"/>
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
    <EnumerationType name="MotorChoice" description="A motor of thesis Table 2.6.1, or none">
      <Item name="none" value="0" description="no motor"/>
      <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050"/>
      <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100"/>
      <Item name="custom" value="3" description="the EMk.custom.* parameters"/>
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
    <EnumerationType name="OverrunModel" description="The resistant torque when the engine is driven with the throttle closed or switched off">
      <Item name="fraction" value="1" description="overrun.fraction of the wide-open-throttle torque (the thesis studies 0, 10 % and 22 %)"/>
      <Item name="closedThrottle" value="2" description="ADVISOR&apos;s closed-throttle motoring correlation for this displacement"/>
    </EnumerationType>
    <EnumerationType name="FuelModel" description="Where the fuel consumption comes from">
      <Item name="map" value="1" description="BSFC map over speed and pme, bilinear, clamped at its edges (thesis 3.4)"/>
      <Item name="willans" value="2" description="Willans line: T = e T_fuel - (T0 + T2 w^2)"/>
    </EnumerationType>
    <EnumerationType name="MotorModel" description="Analytic mono-phase model or map-based model">
      <Item name="analytic" value="1" description="mono-phase equivalent with copper, iron and mechanical losses (thesis 2.3)"/>
      <Item name="map" value="2" description="maximum torque curves and efficiency map (thesis 3.5)"/>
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
    <EnumerationType name="EngineMap" description="Which engine&apos;s maps the FMU reads from its resources when map.bsfcFile and map.torqueFile are empty">
      <Item name="FC_SI41" value="1" description="ADVISOR&apos;s FC_SI41: 1991 Geo Metro 1.0 L, 41 kW, best BSFC 248 g/kWh (34 %)"/>
      <Item name="FC_INSIGHT" value="2" description="ADVISOR&apos;s FC_INSIGHT: Honda Insight 1.0 L VTEC-E lean burn, 50 kW, best BSFC 213 g/kWh (40 %), ANL test data"/>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="1"/>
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
    <Enumeration name="EM" valueReference="16" description="The motor/alternator on the belt" causality="parameter" variability="fixed" declaredType="MotorChoice" start="1"/>
    <Float64 name="belt.ratio" valueReference="17" description="tau_belt = w_ICE / w_EM (equation 3.2.4)" causality="parameter" variability="fixed" unit="1" min="0.1" max="10" start="1.2"/>
    <Float64 name="belt.efficiency" valueReference="18" description="eta_belt (thesis: 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.5" max="1" start="0.95"/>
    <Enumeration name="gearbox.efficiencyModel" valueReference="19" description="The gearbox&apos;s efficiency: constant per gear, or a table over temperature, torque and speed" causality="parameter" variability="fixed" declaredType="GearboxEfficiency" start="1"/>
    <String name="gearbox.efficiencyFile" valueReference="20" description="CSV gear,temperature_K,torque_Nm,speed_rad_s,efficiency (empty: resources/gearbox_efficiency_example.csv, not measured)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="gearbox.Rth" valueReference="21" description="Thermal resistance of the gearbox to the ambient (assumed 0.1 K/W)" causality="parameter" variability="fixed" unit="K/W" min="1e-6" start="0.1"/>
    <Float64 name="gearbox.tauTh" valueReference="22" description="Thermal time constant of the gearbox (assumed 1200 s)" causality="parameter" variability="fixed" unit="s" min="0.001" start="1200"/>
    <Int32 name="gearbox.gears" valueReference="23" description="Number of gears used (of gearbox.ratio1 to gearbox.ratio5)" causality="parameter" variability="fixed" min="1" max="5" start="5"/>
    <Float64 name="gearbox.ratio1" valueReference="24" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="3.25"/>
    <Float64 name="gearbox.efficiency1" valueReference="25" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio2" valueReference="26" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="1.81"/>
    <Float64 name="gearbox.efficiency2" valueReference="27" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio3" valueReference="28" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="1.21"/>
    <Float64 name="gearbox.efficiency3" valueReference="29" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio4" valueReference="30" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="0.86"/>
    <Float64 name="gearbox.efficiency4" valueReference="31" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.ratio5" valueReference="32" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed" unit="1" min="0.1" max="20" start="0.64"/>
    <Float64 name="gearbox.efficiency5" valueReference="33" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    <Float64 name="gearbox.finalDrive" valueReference="34" description="Final-drive ratio tau_final (ADVISOR TX_5SPD_SI: 4.06)" causality="parameter" variability="fixed" unit="1" min="0.5" max="20" start="4.06"/>
    <Float64 name="shift.upshiftSpeed" valueReference="35" description="Engine speed above which the driver shifts up (thesis: 2500 rpm)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="261.79938779914943"/>
    <Float64 name="shift.downshiftSpeed" valueReference="36" description="Engine speed below which the driver shifts down (thesis: 1000 rpm)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="104.71975511965977"/>
    <Float64 name="shift.duration" valueReference="37" description="Duration of a gear change: clutch open for the first half, slipping shut in the second (thesis: 0.5 s)" causality="parameter" variability="fixed" unit="s" min="0.02" max="5" start="0.5"/>
    <Float64 name="launch.speed" valueReference="38" description="Engine speed held while the clutch slips from standstill" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="125.66370614359172"/>
    <Float64 name="launch.declutchSpeed" valueReference="39" description="In first gear with the engine running and the throttle closed, the clutch opens below this engine speed (open: below idle)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="1" start="94.24777960769379"/>
    <Float64 name="launch.governorTime" valueReference="40" description="Time constant of the engine-speed governor at idle and launch" causality="parameter" variability="fixed" unit="s" min="0.001" max="10" start="0.1"/>
    <Float64 name="launch.engageTime" valueReference="41" description="Time in which a slipping clutch closes onto a moving gearbox outside a gear change" causality="parameter" variability="fixed" unit="s" min="0.001" max="10" start="0.25"/>
    <Float64 name="strategy.minEngineRunTime" valueReference="42" description="Once started, the engine runs at least this long unless the car stops" causality="parameter" variability="fixed" unit="s" min="0" max="100" start="2"/>
    <Float64 name="vehicle.massWithoutMotor" valueReference="43" description="Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)" causality="parameter" variability="fixed" unit="kg" min="100" max="10000" start="901"/>
    <Float64 name="vehicle.wheelInertia" valueReference="44" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.31"/>
    <Float64 name="vehicle.radius" valueReference="45" description="Loaded rolling radius r_L" causality="parameter" variability="fixed" unit="m" min="0.05" max="2" start="0.33"/>
    <Float64 name="vehicle.frontalArea" valueReference="46" description="Frontal area S" causality="parameter" variability="fixed" unit="m2" min="0" start="2"/>
    <Float64 name="vehicle.cx" valueReference="47" description="Drag coefficient C_x" causality="parameter" variability="fixed" unit="1" min="0" start="0.35"/>
    <Float64 name="vehicle.f0" valueReference="48" description="Rolling coefficient f_0" causality="parameter" variability="fixed" unit="1" min="0" start="0.013"/>
    <Float64 name="vehicle.K" valueReference="49" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed" unit="s2/m2" min="0" start="6e-6"/>
    <Float64 name="vehicle.airDensity" valueReference="50" description="Air density" causality="parameter" variability="fixed" unit="kg/m3" min="0.5" max="2" start="1.2"/>
    <Float64 name="driver.Kp" valueReference="51" description="Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver&apos;s 400 A s/m times 27.55 N/A)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="11018.181818181818"/>
    <Float64 name="driver.KI" valueReference="52" description="Driver PI integral gain (the chapter-2 driver&apos;s 0.25 A/m times 27.55 N/A)" causality="parameter" variability="fixed" unit="N/m" min="0" start="6.886363636363636"/>
    <Enumeration name="speedSource" valueReference="53" description="Where the reference speed comes from" causality="parameter" variability="fixed" declaredType="SpeedSource" start="1"/>
    <Enumeration name="cycle" valueReference="54" description="Standard driving cycle" causality="parameter" variability="fixed" declaredType="Cycle" start="1"/>
    <String name="cycleFile" valueReference="55" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="repetitions" valueReference="56" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Float64 name="internalStep" valueReference="57" description="Internal step of the car, its driver, strategy and machines, used everywhere; 0: the strategy&apos;s own, cruising (third gear and up) / elsewhere: 30 / 30 ms for the pure ICE and start&amp;stop cars, 40 / 20 ms for the simple and the full hybrid, 30 / 15 ms for the full hybrid without regeneration (25 ms in the first two gears while its engine pulls, or is off and clear of its start) (a HybridChassis takes the second everywhere)" causality="parameter" variability="fixed" unit="s" min="0" max="0.05" start="0"/>
    <Float64 name="internalStepInUse" valueReference="58" description="The longest internal step in use: internalStep, or the strategy&apos;s cruising step when it is 0" causality="calculatedParameter" variability="fixed" unit="s"/>
    <Float64 name="theta0" valueReference="59" description="Initial temperature of the motor" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="battery.voltageScale" valueReference="60" description="Mono-phase-equivalent volts at the motor per battery terminal volt" causality="parameter" variability="fixed" unit="1" min="0.01" max="100" start="4.292929292929293"/>
    <Enumeration name="engine.overrun.model" valueReference="61" description="Resistant torque in over-running: a fraction of the WOT torque, or the closed-throttle curve" causality="parameter" variability="fixed" declaredType="OverrunModel" start="1"/>
    <Float64 name="engine.overrun.fraction" valueReference="62" description="Over-running resistant torque as a fraction of the wide-open-throttle torque" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.1"/>
    <Boolean name="engine.idle.fuelOn" valueReference="63" description="Count idle fuel (engine on, no positive power): the thesis&apos; switch" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="engine.idle.fuelRate" valueReference="64" description="Fuel flow with the engine on and no positive brake power" causality="parameter" variability="fixed" unit="kg/s" displayUnit="g/s" min="0" start="4.89e-5"/>
    <Float64 name="engine.idle.speed" valueReference="65" description="Idle speed: with the throttle closed the engine idles at or below it and brakes above it" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="83.77580409572782"/>
    <Float64 name="engine.fuel.perRestart" valueReference="66" description="Fuel used by each restart (start&amp;stop); the thesis leaves it out for lack of data" causality="parameter" variability="fixed" unit="kg" displayUnit="g" min="0" start="0"/>
    <Enumeration name="engine.fuelModel" valueReference="67" description="BSFC map (thesis 3.4) or Willans line" causality="parameter" variability="fixed" declaredType="FuelModel" start="1"/>
    <Float64 name="engine.inertia" valueReference="68" description="Rotating inertia of the engine, for the driveline that owns the speed" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.1"/>
    <String name="engine.map.bsfcFile" valueReference="69" description="CSV of the BSFC map (g/kWh over speed and torque); empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="engine.map.torqueFile" valueReference="70" description="CSV of the wide-open-throttle torque; empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Enumeration name="EM.modelType" valueReference="71" description="Analytic model (thesis 2.3) or map-based model (thesis 3.5)" causality="parameter" variability="fixed" declaredType="MotorModel" start="1"/>
    <String name="EM.map.torqueFile" valueReference="72" description="CSV of the maximum torque curves for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="EM.map.efficiencyFile" valueReference="73" description="CSV of the efficiency map for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="EM.custom.Km" valueReference="74" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="N.m/A" min="0" start="1.93"/>
    <Float64 name="EM.custom.Ra0" valueReference="75" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="1.08"/>
    <Float64 name="EM.custom.La" valueReference="76" description="Armature inductance (custom motor)" causality="parameter" variability="fixed" unit="H" displayUnit="mH" min="0" start="0.00762"/>
    <Float64 name="EM.custom.Rf" valueReference="77" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="1750"/>
    <Float64 name="EM.custom.Lf" valueReference="78" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed" unit="H" displayUnit="uH" min="0" start="7.62e-6"/>
    <Float64 name="EM.custom.T0" valueReference="79" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="EM.custom.T2" valueReference="80" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed" unit="N.m.s2" min="0" start="1.0460455706195867e-5"/>
    <Float64 name="EM.custom.Rth" valueReference="81" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.0643"/>
    <Float64 name="EM.custom.tauTh" valueReference="82" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed" unit="s" min="0" start="100"/>
    <Float64 name="EM.custom.iPeak" valueReference="83" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="A" min="0" start="41.45077720207254"/>
    <Float64 name="EM.custom.J" valueReference="84" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.0078"/>
    <Float64 name="EM.custom.mass" valueReference="85" description="Mass (custom motor)" causality="parameter" variability="fixed" unit="kg" min="0" start="15"/>
    <Float64 name="EM.custom.omegaMax" valueReference="86" description="Maximum speed (custom motor)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="541.401133968641"/>
    <Float64 name="battery.SOC0" valueReference="87" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.8"/>
    <Int32 name="battery.pack.nSeries" valueReference="88" description="Number of cells in series" causality="parameter" variability="fixed" min="1" max="10000" start="60"/>
    <Int32 name="battery.pack.nParallel" valueReference="89" description="Number of cells in parallel" causality="parameter" variability="fixed" min="1" max="10000" start="1"/>
    <Boolean name="battery.thermal.enabled" valueReference="90" description="Use the thermal node; when false the temperature follows the ambient temperature" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="grade" valueReference="91" description="Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)" causality="input" variability="continuous" unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    <Float64 name="speedReference" valueReference="92" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    <Float64 name="ambientTemperature" valueReference="93" description="Ambient temperature of the motor and the battery" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="speed" valueReference="94" description="Vehicle speed" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="referenceSpeed" valueReference="95" description="Reference speed now" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="distance" valueReference="96" description="Distance travelled" causality="output" variability="continuous" unit="m"/>
    <Int32 name="gear" valueReference="97" description="Engaged gear (during a change: the new one)" causality="output" variability="discrete"/>
    <Boolean name="shifting" valueReference="98" description="A gear change is under way (the strategy&apos;s gear-shift signal)" causality="output" variability="discrete"/>
    <Int32 name="shifts" valueReference="99" description="Gear changes begun so far" causality="output" variability="discrete"/>
    <Enumeration name="clutch" valueReference="100" description="What the clutch does" causality="output" variability="discrete" declaredType="ClutchState"/>
    <Float64 name="clutchTorque" valueReference="101" description="Torque through the clutch over the last internal step" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="throttle" valueReference="102" description="The driver&apos;s throttle alpha_driver" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="brakeRequest" valueReference="103" description="The driver&apos;s braking request at the wheels" causality="output" variability="continuous" unit="N"/>
    <Float64 name="requestedTorque" valueReference="104" description="T_req at the crankshaft, equation 3.6.23" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="electricLimit" valueReference="105" description="T_PEmax: full-electric mode while requestedTorque is below it (Figure 3.6.8)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="motorMaxTorque" valueReference="106" description="T_EMmax at the crankshaft after the fuzzy limits" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="motorMinTorque" valueReference="107" description="T_EMmin at the crankshaft after the fuzzy limits" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="limits.driveFactor" valueReference="108" description="Product of the fuzzy factors on the motor&apos;s driving torque" causality="output" variability="continuous" unit="1"/>
    <Float64 name="limits.brakeFactor" valueReference="109" description="Product of the fuzzy factors on the motor&apos;s braking torque" causality="output" variability="continuous" unit="1"/>
    <Float64 name="gearbox.temperature" valueReference="110" description="Temperature of the gearbox&apos;s thermal node" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="gearbox.efficiency" valueReference="111" description="Efficiency of the engaged gear over the last internal step" causality="output" variability="continuous" unit="1"/>
    <Boolean name="engine.on" valueReference="112" description="The engine runs (false: stopped, or turned by the car or the motor)" causality="output" variability="discrete"/>
    <Float64 name="engine.speed" valueReference="113" description="Crankshaft speed" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="engine.torque" valueReference="114" description="Brake torque; negative in over-running" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="engine.maxTorque" valueReference="115" description="Wide-open-throttle torque at this speed (0 when off or stalled)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="engine.power" valueReference="116" description="Brake power, torque * speed" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="engine.fuelMassFlow" valueReference="117" description="Fuel mass flow, equation 3.4.2 (idle rate with no positive power)" causality="output" variability="continuous" unit="kg/s" displayUnit="g/s"/>
    <Float64 name="engine.BSFC" valueReference="118" description="Brake-specific fuel consumption in use (0 with no positive power)" causality="output" variability="continuous" unit="kg/J" displayUnit="g/kWh"/>
    <Float64 name="engine.efficiency" valueReference="119" description="Brake power / fuel chemical power, equation 3.4.4 (0 with no positive power)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="engine.fuelMass" valueReference="120" description="Cumulative fuel mass, equation 3.4.3" causality="output" variability="continuous" unit="kg" displayUnit="g"/>
    <Float64 name="engine.fuelVolume" valueReference="121" description="Cumulative fuel volume" causality="output" variability="continuous" unit="m3" displayUnit="l"/>
    <Float64 name="engine.fuelEnergy" valueReference="122" description="Cumulative chemical energy of the fuel" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="engine.positiveEnergy" valueReference="123" description="Cumulative positive brake energy" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="engine.overrunEnergy" valueReference="124" description="Cumulative energy absorbed in over-running (thesis 3.6.7)" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Int32 name="engine.restarts" valueReference="125" description="Number of restarts (engineOn from false to true)" causality="output" variability="discrete"/>
    <Float64 name="EM.torque" valueReference="126" description="Shaft torque, positive driving forward" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM.current" valueReference="127" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="EM.temperature" valueReference="128" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="EM.lossPower" valueReference="129" description="All losses, the power heating the thermal node" causality="output" variability="continuous" unit="W"/>
    <Float64 name="EM.energyCopper" valueReference="130" description="Integral of the copper loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM.energyIron" valueReference="131" description="Integral of the iron loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM.energyMechanicalLoss" valueReference="132" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM.energyMagnetic" valueReference="133" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous" unit="J"/>
    <Float64 name="EM.maxTemperature" valueReference="134" description="Highest temperature of the motor so far" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="battery.SOC" valueReference="135" description="State of charge (equation 3.3.5)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="battery.voltage" valueReference="136" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="battery.temperature" valueReference="137" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="battery.energyLoss" valueReference="138" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="battery.energyChemical" valueReference="139" description="Integral of E i: energy taken from the open-circuit source since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="battery.current" valueReference="140" description="Battery current over the last internal step, positive discharging" causality="output" variability="continuous" unit="A"/>
    <Float64 name="fuelConsumption" valueReference="141" description="Fuel volume per distance" causality="output" variability="continuous" unit="m3/m" displayUnit="l/100km"/>
    <Float64 name="fuelCorrected" valueReference="142" description="Fuel mass corrected to an unchanged battery: plus the net chemical energy drawn from it at the run&apos;s mean engine efficiency" causality="output" variability="continuous" unit="kg" displayUnit="g"/>
    <Float64 name="fuelConsumptionCorrected" valueReference="143" description="fuelCorrected as volume per distance" causality="output" variability="continuous" unit="m3/m" displayUnit="l/100km"/>
    <Float64 name="socChange" valueReference="144" description="SOC now minus SOC at the start" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="energyFuel" valueReference="145" description="E_fuel, equation 3.6.9 (restarts included)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyEngineDriving" valueReference="146" description="E_diss ICE, drive: fuel energy less positive brake work (3.6.7)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyEngineOverrunning" valueReference="147" description="E_diss ICE, brake: work absorbed over-running (3.6.7)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMotorDriving" valueReference="148" description="E_diss EM, drive (3.6.6)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyMotorBraking" valueReference="149" description="E_diss EM, brake (3.6.6)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBeltDriving" valueReference="150" description="E_diss belt, EM drive (3.6.4)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBeltBraking" valueReference="151" description="E_diss belt, EM brake (3.6.4)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyBattery" valueReference="152" description="E_diss batt, equation 3.6.3" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyPowertrain" valueReference="153" description="E_diss pwt, equation 3.6.8" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchPositive" valueReference="154" description="E_clutch pos: work given to the clutch while driving" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchNegative" valueReference="155" description="|E_clutch neg|: work taken from the clutch while braking" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyClutchSlip" valueReference="156" description="Dissipated in the slipping clutch (launches, gear changes)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGearbox" valueReference="157" description="Dissipated in the gearbox and final drive" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyFrictionBrakes" valueReference="158" description="Dissipated in the friction brakes" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrag" valueReference="159" description="Work against aerodynamic drag" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyRolling" valueReference="160" description="Work against rolling resistance" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGrade" valueReference="161" description="Work against the grade" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="kineticEnergy" valueReference="162" description="Kinetic energy of the car and its wheels" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="engineMeanEfficiency" valueReference="163" description="Positive brake work over fuel energy so far" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="powertrainEfficiency" valueReference="164" description="eta_hyb pwt, equation 3.6.11: E_clutch pos over E_fuel" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="balanceResidual" valueReference="165" description="Residual of equation 3.6.10 with the battery, crankshaft and field energies it assumes unchanged" causality="output" variability="continuous" unit="J"/>
    <Float64 name="vehicleBalanceResidual" valueReference="166" description="Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy" causality="output" variability="continuous" unit="J"/>
    <Float64 name="traceErrorMax" valueReference="167" description="Largest |v - v_ref| so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="traceErrorRms" valueReference="168" description="Root mean square of v - v_ref so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mass" valueReference="169" description="Vehicle mass with the belt motor" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Enumeration name="driveline" valueReference="170" description="The driveline&apos;s degrees of freedom (thesis Figure 3.2.1)" causality="parameter" variability="fixed" declaredType="DrivelineModel" start="1"/>
    <Float64 name="clutch.stiffness" valueReference="171" description="k_c: torsional stiffness of the locked clutch (driveline = clutchCompliance; assumed, the thesis gives none)" causality="parameter" variability="fixed" unit="N.m/rad" min="1" max="1000000000" start="1000"/>
    <Float64 name="clutch.damping" valueReference="172" description="c_c: torsional damping of the locked clutch (driveline = clutchCompliance)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    <Float64 name="tyre.B" valueReference="173" description="B_x of the longitudinal Magic Formula, 3.2.5 (dry tarmac, after MathWorks&apos; table)" causality="parameter" variability="fixed" unit="1" min="0.01" max="100000" start="10"/>
    <Float64 name="tyre.C" valueReference="174" description="C_x of 3.2.5" causality="parameter" variability="fixed" unit="1" min="0.01" max="10" start="1.9"/>
    <Float64 name="tyre.D" valueReference="175" description="D_x of 3.2.5: the peak force coefficient F_x / F_z" causality="parameter" variability="fixed" unit="1" min="0.01" max="10" start="1"/>
    <Float64 name="tyre.E" valueReference="176" description="E_x of 3.2.5" causality="parameter" variability="fixed" unit="1" min="-10" max="1" start="0.97"/>
    <Float64 name="tyre.relaxationLength" valueReference="177" description="a of 3.2.10: half the contact length, the slip&apos;s relaxation length (derived for the car&apos;s tyres)" causality="parameter" variability="fixed" unit="m" min="1e-5" max="1" start="0.033"/>
    <Float64 name="wheelSpeed" valueReference="178" description="Speed of the wheels&apos; rim, w_W r_L (the car&apos;s speed unless driveline is tyre*)" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="tyre.slip" valueReference="179" description="The tyres&apos; transient longitudinal slip (in steady rolling w_W r_L / V - 1, 3.2.6)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="tyre.force" valueReference="180" description="The tyres&apos; longitudinal force on the car" causality="output" variability="continuous" unit="N"/>
    <Float64 name="energyTyreSlip" valueReference="181" description="Dissipated in the tyres&apos; slip" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="battery.cell.E0" valueReference="182" description="Battery constant voltage E0 of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="3.336156164621851"/>
    <Float64 name="battery.cell.K" valueReference="183" description="Polarization voltage K of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="0.01710094840344388"/>
    <Float64 name="battery.cell.Q" valueReference="184" description="Maximum capacity Q of one cell" causality="parameter" variability="fixed" unit="C" displayUnit="Ah" min="0" start="9360"/>
    <Float64 name="battery.cell.A" valueReference="185" description="Exponential zone amplitude A of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="0.15594478378159266"/>
    <Float64 name="battery.cell.B" valueReference="186" description="Exponential zone time constant inverse B of one cell" causality="parameter" variability="fixed" unit="1/C" displayUnit="1/Ah" min="0" start="0.0033333333333333335"/>
    <Float64 name="battery.cell.R" valueReference="187" description="Internal resistance R of one cell (constant, as the thesis assumes)" causality="parameter" variability="fixed" unit="Ohm" displayUnit="mOhm" min="0" start="0.01"/>
    <Float64 name="battery.cell.Ecutoff" valueReference="188" description="Open-circuit voltage of one cell at which it counts as empty and the model stops; 0 V is the model&apos;s own limit" causality="parameter" variability="fixed" unit="V" min="0" start="2.5"/>
    <String name="battery.cellName" valueReference="189" description="Name of the cell the parameters describe (a label only)" causality="parameter" variability="fixed">
      <Start value="A123 Systems ANR26650M1-B"/>
    </String>
    <Float64 name="battery.cell.iMaxDischarge" valueReference="190" description="Largest discharge current of one cell (datasheet)" causality="parameter" variability="fixed" unit="A" min="0" start="120"/>
    <Float64 name="battery.cell.iMaxCharge" valueReference="191" description="Largest charge current of one cell, a magnitude (datasheet)" causality="parameter" variability="fixed" unit="A" min="0" start="50"/>
    <Float64 name="battery.cell.Vmax" valueReference="192" description="Charge voltage of one cell: its terminal voltage is not taken above it" causality="parameter" variability="fixed" unit="V" min="0" start="3.6"/>
    <Float64 name="battery.cell.Vmin" valueReference="193" description="Discharge cut-off voltage of one cell: its terminal voltage is not taken below it" causality="parameter" variability="fixed" unit="V" min="0" start="2"/>
    <Float64 name="battery.thermal.T0" valueReference="194" description="Initial pack temperature" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="battery.thermal.Rth" valueReference="195" description="Thermal resistance from the pack to the ambient" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.05"/>
    <Float64 name="battery.thermal.tau" valueReference="196" description="Thermal time constant of the pack" causality="parameter" variability="fixed" unit="s" min="0" start="2000"/>
    <Float64 name="battery.maxPower" valueReference="197" description="Largest terminal power the pack can give now: the cells&apos; discharge current, the cut-off voltage and 0.9 of E^2 / 4R, whichever is tightest" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="battery.minPower" valueReference="198" description="Largest terminal power it can take now, negative: the cells&apos; charge current and the charge voltage (0 when full)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="battery.pack.capacity" valueReference="199" description="Capacity of the pack, nParallel * Q" causality="calculatedParameter" variability="fixed" unit="C" displayUnit="Ah"/>
    <Float64 name="battery.pack.resistance" valueReference="200" description="Internal resistance of the pack, nSeries / nParallel * R" causality="calculatedParameter" variability="fixed" unit="Ohm" displayUnit="mOhm"/>
    <Enumeration name="engine.map.engine" valueReference="201" description="The engine whose maps are read from resources/ when map.bsfcFile and map.torqueFile are empty" causality="parameter" variability="fixed" declaredType="EngineMap" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies="92" dependenciesKind="dependent"/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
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
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="137" dependencies=""/>
    <Output valueReference="138" dependencies=""/>
    <Output valueReference="139" dependencies=""/>
    <Output valueReference="140" dependencies=""/>
    <Output valueReference="141" dependencies=""/>
    <Output valueReference="142" dependencies=""/>
    <Output valueReference="143" dependencies=""/>
    <Output valueReference="144" dependencies=""/>
    <Output valueReference="145" dependencies=""/>
    <Output valueReference="146" dependencies=""/>
    <Output valueReference="147" dependencies=""/>
    <Output valueReference="148" dependencies=""/>
    <Output valueReference="149" dependencies=""/>
    <Output valueReference="150" dependencies=""/>
    <Output valueReference="151" dependencies=""/>
    <Output valueReference="152" dependencies=""/>
    <Output valueReference="153" dependencies=""/>
    <Output valueReference="154" dependencies=""/>
    <Output valueReference="155" dependencies=""/>
    <Output valueReference="156" dependencies=""/>
    <Output valueReference="157" dependencies=""/>
    <Output valueReference="158" dependencies=""/>
    <Output valueReference="159" dependencies=""/>
    <Output valueReference="160" dependencies=""/>
    <Output valueReference="161" dependencies=""/>
    <Output valueReference="162" dependencies=""/>
    <Output valueReference="163" dependencies=""/>
    <Output valueReference="164" dependencies=""/>
    <Output valueReference="165" dependencies=""/>
    <Output valueReference="166" dependencies=""/>
    <Output valueReference="167" dependencies=""/>
    <Output valueReference="168" dependencies=""/>
    <Output valueReference="178" dependencies=""/>
    <Output valueReference="179" dependencies=""/>
    <Output valueReference="180" dependencies=""/>
    <Output valueReference="181" dependencies=""/>
    <Output valueReference="197" dependencies=""/>
    <Output valueReference="198" dependencies=""/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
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
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
  </ModelStructure>
</fmiModelDescription>
