<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HybridVehicle" guid="{53490dcd-7d50-e2af-836a-2ccf9567410b}" description="The parallel hybrid city car of the thesis&apos; chapter 3: engine and belt motor/alternator on the crankshaft, clutch, five-speed gearbox, shifting PI driver, fuzzy motor limits, five torque-split strategies, every energy booked" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HybridVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="HybridStrategy" description="Torque-split strategy of thesis section 3.6.2.2">
      <Enumeration>
        <Item name="pureIce" value="1" description="1: the engine alone, always running (the reference)"/>
        <Item name="startStop" value="2" description="2: the engine alone, stopped while the car stands"/>
        <Item name="fullHybrid" value="3" description="3: engine at its best efficiency within the motor&apos;s reach, regenerative braking, start&amp;stop, full-electric mode"/>
        <Item name="simpleHybrid" value="4" description="4: start&amp;stop, regenerative braking, full-electric start"/>
        <Item name="fullHybridNoRegeneration" value="5" description="5: as 3 without regenerative braking"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MotorChoice" description="A motor of thesis Table 2.6.1, or none">
      <Enumeration>
        <Item name="none" value="0" description="no motor"/>
        <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050"/>
        <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100"/>
        <Item name="custom" value="3" description="the EMk.custom.* parameters"/>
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
    <SimpleType name="OverrunModel" description="The resistant torque when the engine is driven with the throttle closed or switched off">
      <Enumeration>
        <Item name="fraction" value="1" description="overrun.fraction of the wide-open-throttle torque (the thesis studies 0, 10 % and 22 %)"/>
        <Item name="closedThrottle" value="2" description="ADVISOR&apos;s closed-throttle motoring correlation for this displacement"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FuelModel" description="Where the fuel consumption comes from">
      <Enumeration>
        <Item name="map" value="1" description="BSFC map over speed and pme, bilinear, clamped at its edges (thesis 3.4)"/>
        <Item name="willans" value="2" description="Willans line: T = e T_fuel - (T0 + T2 w^2)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MotorModel" description="Analytic mono-phase model or map-based model">
      <Enumeration>
        <Item name="analytic" value="1" description="mono-phase equivalent with copper, iron and mechanical losses (thesis 2.3)"/>
        <Item name="map" value="2" description="maximum torque curves and efficiency map (thesis 3.5)"/>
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
    <SimpleType name="EngineMap" description="Which engine&apos;s maps the FMU reads from its resources when map.bsfcFile and map.torqueFile are empty">
      <Enumeration>
        <Item name="FC_SI41" value="1" description="ADVISOR&apos;s FC_SI41: 1991 Geo Metro 1.0 L, 41 kW, best BSFC 248 g/kWh (34 %)"/>
        <Item name="FC_INSIGHT" value="2" description="ADVISOR&apos;s FC_INSIGHT: Honda Insight 1.0 L VTEC-E lean burn, 50 kW, best BSFC 213 g/kWh (40 %), ANL test data"/>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="1"/>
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
    <ScalarVariable name="EM" valueReference="1" description="The motor/alternator on the belt" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorChoice" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="belt.ratio" valueReference="14" description="tau_belt = w_ICE / w_EM (equation 3.2.4)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="belt.efficiency" valueReference="15" description="eta_belt (thesis: 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.5" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiencyModel" valueReference="2" description="The gearbox&apos;s efficiency: constant per gear, or a table over temperature, torque and speed" causality="parameter" variability="fixed">
      <Enumeration declaredType="GearboxEfficiency" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiencyFile" valueReference="0" description="CSV gear,temperature_K,torque_Nm,speed_rad_s,efficiency (empty: resources/gearbox_efficiency_example.csv, not measured)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.Rth" valueReference="16" description="Thermal resistance of the gearbox to the ambient (assumed 0.1 K/W)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="1e-6" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.tauTh" valueReference="17" description="Thermal time constant of the gearbox (assumed 1200 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" start="1200"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.gears" valueReference="3" description="Number of gears used (of gearbox.ratio1 to gearbox.ratio5)" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio1" valueReference="18" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="3.25"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency1" valueReference="19" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio2" valueReference="20" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="1.81"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency2" valueReference="21" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio3" valueReference="22" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="1.21"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency3" valueReference="23" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio4" valueReference="24" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="0.86"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency4" valueReference="25" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio5" valueReference="26" description="Gearbox ratio of this gear, input over output speed (ADVISOR TX_5SPD_SI)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="20" start="0.64"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency5" valueReference="27" description="Gearbox efficiency in this gear, either way of the power (assumed 95 %)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.finalDrive" valueReference="28" description="Final-drive ratio tau_final (ADVISOR TX_5SPD_SI: 4.06)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="20" start="4.06"/>
    </ScalarVariable>
    <ScalarVariable name="shift.upshiftSpeed" valueReference="29" description="Engine speed above which the driver shifts up (thesis: 2500 rpm)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="261.79938779914943"/>
    </ScalarVariable>
    <ScalarVariable name="shift.downshiftSpeed" valueReference="30" description="Engine speed below which the driver shifts down (thesis: 1000 rpm)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="shift.duration" valueReference="31" description="Duration of a gear change: clutch open for the first half, slipping shut in the second (thesis: 0.5 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.02" max="5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="launch.speed" valueReference="32" description="Engine speed held while the clutch slips from standstill" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="125.66370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="launch.declutchSpeed" valueReference="33" description="In first gear with the engine running and the throttle closed, the clutch opens below this engine speed (open: below idle)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="1" start="94.24777960769379"/>
    </ScalarVariable>
    <ScalarVariable name="launch.governorTime" valueReference="34" description="Time constant of the engine-speed governor at idle and launch" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="launch.engageTime" valueReference="35" description="Time in which a slipping clutch closes onto a moving gearbox outside a gear change" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="strategy.minEngineRunTime" valueReference="36" description="Once started, the engine runs at least this long unless the car stops" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.massWithoutMotor" valueReference="37" description="Vehicle mass with three passengers, without the belt motor (Table 2.2.1: 901 kg)" causality="parameter" variability="fixed">
      <Real unit="kg" min="100" max="10000" start="901"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelInertia" valueReference="38" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.radius" valueReference="39" description="Loaded rolling radius r_L" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="2" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.frontalArea" valueReference="40" description="Frontal area S" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cx" valueReference="41" description="Drag coefficient C_x" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f0" valueReference="42" description="Rolling coefficient f_0" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.013"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.K" valueReference="43" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed">
      <Real unit="s2/m2" min="0" start="6e-6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.airDensity" valueReference="44" description="Air density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.5" max="2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="driver.Kp" valueReference="45" description="Driver PI proportional gain, force at the wheels per speed error (the chapter-2 driver&apos;s 400 A s/m times 27.55 N/A)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="11018.181818181818"/>
    </ScalarVariable>
    <ScalarVariable name="driver.KI" valueReference="46" description="Driver PI integral gain (the chapter-2 driver&apos;s 0.25 A/m times 27.55 N/A)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" start="6.886363636363636"/>
    </ScalarVariable>
    <ScalarVariable name="speedSource" valueReference="4" description="Where the reference speed comes from" causality="parameter" variability="fixed">
      <Enumeration declaredType="SpeedSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycle" valueReference="5" description="Standard driving cycle" causality="parameter" variability="fixed">
      <Enumeration declaredType="Cycle" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycleFile" valueReference="1" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="repetitions" valueReference="6" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="47" description="Internal step of the car, its driver, strategy and machines, used everywhere; 0: the strategy&apos;s own, cruising (third gear and up) / elsewhere: 30 / 30 ms for the pure ICE and start&amp;stop cars, 40 / 20 ms for the simple and the full hybrid, 30 / 15 ms for the full hybrid without regeneration (25 ms in the first two gears while its engine pulls, or is off and clear of its start) (a HybridChassis takes the second everywhere)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="0.05" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internalStepInUse" valueReference="48" description="The longest internal step in use: internalStep, or the strategy&apos;s cruising step when it is 0" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="49" description="Initial temperature of the motor" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltageScale" valueReference="50" description="Mono-phase-equivalent volts at the motor per battery terminal volt" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100" start="4.292929292929293"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overrun.model" valueReference="7" description="Resistant torque in over-running: a fraction of the WOT torque, or the closed-throttle curve" causality="parameter" variability="fixed">
      <Enumeration declaredType="OverrunModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overrun.fraction" valueReference="51" description="Over-running resistant torque as a fraction of the wide-open-throttle torque" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle.fuelOn" valueReference="0" description="Count idle fuel (engine on, no positive power): the thesis&apos; switch" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle.fuelRate" valueReference="52" description="Fuel flow with the engine on and no positive brake power" causality="parameter" variability="fixed">
      <Real unit="kg/s" displayUnit="g/s" min="0" start="4.89e-5"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle.speed" valueReference="53" description="Idle speed: with the throttle closed the engine idles at or below it and brakes above it" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="83.77580409572782"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuel.perRestart" valueReference="54" description="Fuel used by each restart (start&amp;stop); the thesis leaves it out for lack of data" causality="parameter" variability="fixed">
      <Real unit="kg" displayUnit="g" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelModel" valueReference="8" description="BSFC map (thesis 3.4) or Willans line" causality="parameter" variability="fixed">
      <Enumeration declaredType="FuelModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.inertia" valueReference="55" description="Rotating inertia of the engine, for the driveline that owns the speed" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.map.bsfcFile" valueReference="2" description="CSV of the BSFC map (g/kWh over speed and torque); empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="engine.map.torqueFile" valueReference="3" description="CSV of the wide-open-throttle torque; empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="EM.modelType" valueReference="9" description="Analytic model (thesis 2.3) or map-based model (thesis 3.5)" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="EM.map.torqueFile" valueReference="4" description="CSV of the maximum torque curves for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="EM.map.efficiencyFile" valueReference="5" description="CSV of the efficiency map for the map-based model; empty: the preset&apos;s file in resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.Km" valueReference="56" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0" start="1.93"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.Ra0" valueReference="57" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="1.08"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.La" valueReference="58" description="Armature inductance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="mH" min="0" start="0.00762"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.Rf" valueReference="59" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="1750"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.Lf" valueReference="60" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="uH" min="0" start="7.62e-6"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.T0" valueReference="61" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.T2" valueReference="62" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0" start="1.0460455706195867e-5"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.Rth" valueReference="63" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.0643"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.tauTh" valueReference="64" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.iPeak" valueReference="65" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="41.45077720207254"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.J" valueReference="66" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.0078"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.mass" valueReference="67" description="Mass (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="EM.custom.omegaMax" valueReference="68" description="Maximum speed (custom motor)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="541.401133968641"/>
    </ScalarVariable>
    <ScalarVariable name="battery.SOC0" valueReference="69" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.nSeries" valueReference="10" description="Number of cells in series" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.nParallel" valueReference="11" description="Number of cells in parallel" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="battery.thermal.enabled" valueReference="1" description="Use the thermal node; when false the temperature follows the ambient temperature" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="grade" valueReference="70" description="Road grade as a slope: 0.1 means tan(alpha) = 0.1 (10 %)" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speedReference" valueReference="71" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="72" description="Ambient temperature of the motor and the battery" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="73" description="Vehicle speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="referenceSpeed" valueReference="74" description="Reference speed now" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="75" description="Distance travelled" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="12" description="Engaged gear (during a change: the new one)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="shifting" valueReference="2" description="A gear change is under way (the strategy&apos;s gear-shift signal)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="shifts" valueReference="13" description="Gear changes begun so far" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="clutch" valueReference="14" description="What the clutch does" causality="output" variability="discrete">
      <Enumeration declaredType="ClutchState"/>
    </ScalarVariable>
    <ScalarVariable name="clutchTorque" valueReference="76" description="Torque through the clutch over the last internal step" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="77" description="The driver&apos;s throttle alpha_driver" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="brakeRequest" valueReference="78" description="The driver&apos;s braking request at the wheels" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="requestedTorque" valueReference="79" description="T_req at the crankshaft, equation 3.6.23" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="electricLimit" valueReference="80" description="T_PEmax: full-electric mode while requestedTorque is below it (Figure 3.6.8)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motorMaxTorque" valueReference="81" description="T_EMmax at the crankshaft after the fuzzy limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motorMinTorque" valueReference="82" description="T_EMmin at the crankshaft after the fuzzy limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="limits.driveFactor" valueReference="83" description="Product of the fuzzy factors on the motor&apos;s driving torque" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="limits.brakeFactor" valueReference="84" description="Product of the fuzzy factors on the motor&apos;s braking torque" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.temperature" valueReference="85" description="Temperature of the gearbox&apos;s thermal node" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency" valueReference="86" description="Efficiency of the engaged gear over the last internal step" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.on" valueReference="3" description="The engine runs (false: stopped, or turned by the car or the motor)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="engine.speed" valueReference="87" description="Crankshaft speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="88" description="Brake torque; negative in over-running" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="engine.maxTorque" valueReference="89" description="Wide-open-throttle torque at this speed (0 when off or stalled)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="engine.power" valueReference="90" description="Brake power, torque * speed" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelMassFlow" valueReference="91" description="Fuel mass flow, equation 3.4.2 (idle rate with no positive power)" causality="output" variability="continuous">
      <Real unit="kg/s" displayUnit="g/s"/>
    </ScalarVariable>
    <ScalarVariable name="engine.BSFC" valueReference="92" description="Brake-specific fuel consumption in use (0 with no positive power)" causality="output" variability="continuous">
      <Real unit="kg/J" displayUnit="g/kWh"/>
    </ScalarVariable>
    <ScalarVariable name="engine.efficiency" valueReference="93" description="Brake power / fuel chemical power, equation 3.4.4 (0 with no positive power)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelMass" valueReference="94" description="Cumulative fuel mass, equation 3.4.3" causality="output" variability="continuous">
      <Real unit="kg" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelVolume" valueReference="95" description="Cumulative fuel volume" causality="output" variability="continuous">
      <Real unit="m3" displayUnit="l"/>
    </ScalarVariable>
    <ScalarVariable name="engine.fuelEnergy" valueReference="96" description="Cumulative chemical energy of the fuel" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="engine.positiveEnergy" valueReference="97" description="Cumulative positive brake energy" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overrunEnergy" valueReference="98" description="Cumulative energy absorbed in over-running (thesis 3.6.7)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="engine.restarts" valueReference="15" description="Number of restarts (engineOn from false to true)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="EM.torque" valueReference="99" description="Shaft torque, positive driving forward" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM.current" valueReference="100" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="EM.temperature" valueReference="101" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="EM.lossPower" valueReference="102" description="All losses, the power heating the thermal node" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="EM.energyCopper" valueReference="103" description="Integral of the copper loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM.energyIron" valueReference="104" description="Integral of the iron loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM.energyMechanicalLoss" valueReference="105" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM.energyMagnetic" valueReference="106" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="EM.maxTemperature" valueReference="107" description="Highest temperature of the motor so far" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="battery.SOC" valueReference="108" description="State of charge (equation 3.3.5)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltage" valueReference="109" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="battery.temperature" valueReference="110" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="battery.energyLoss" valueReference="111" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="battery.energyChemical" valueReference="112" description="Integral of E i: energy taken from the open-circuit source since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="battery.current" valueReference="113" description="Battery current over the last internal step, positive discharging" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="fuelConsumption" valueReference="114" description="Fuel volume per distance" causality="output" variability="continuous">
      <Real unit="m3/m" displayUnit="l/100km"/>
    </ScalarVariable>
    <ScalarVariable name="fuelCorrected" valueReference="115" description="Fuel mass corrected to an unchanged battery: plus the net chemical energy drawn from it at the run&apos;s mean engine efficiency" causality="output" variability="continuous">
      <Real unit="kg" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="fuelConsumptionCorrected" valueReference="116" description="fuelCorrected as volume per distance" causality="output" variability="continuous">
      <Real unit="m3/m" displayUnit="l/100km"/>
    </ScalarVariable>
    <ScalarVariable name="socChange" valueReference="117" description="SOC now minus SOC at the start" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="energyFuel" valueReference="118" description="E_fuel, equation 3.6.9 (restarts included)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyEngineDriving" valueReference="119" description="E_diss ICE, drive: fuel energy less positive brake work (3.6.7)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyEngineOverrunning" valueReference="120" description="E_diss ICE, brake: work absorbed over-running (3.6.7)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMotorDriving" valueReference="121" description="E_diss EM, drive (3.6.6)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyMotorBraking" valueReference="122" description="E_diss EM, brake (3.6.6)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBeltDriving" valueReference="123" description="E_diss belt, EM drive (3.6.4)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBeltBraking" valueReference="124" description="E_diss belt, EM brake (3.6.4)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyBattery" valueReference="125" description="E_diss batt, equation 3.6.3" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyPowertrain" valueReference="126" description="E_diss pwt, equation 3.6.8" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchPositive" valueReference="127" description="E_clutch pos: work given to the clutch while driving" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchNegative" valueReference="128" description="|E_clutch neg|: work taken from the clutch while braking" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyClutchSlip" valueReference="129" description="Dissipated in the slipping clutch (launches, gear changes)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGearbox" valueReference="130" description="Dissipated in the gearbox and final drive" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyFrictionBrakes" valueReference="131" description="Dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrag" valueReference="132" description="Work against aerodynamic drag" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyRolling" valueReference="133" description="Work against rolling resistance" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGrade" valueReference="134" description="Work against the grade" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="135" description="Kinetic energy of the car and its wheels" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="engineMeanEfficiency" valueReference="136" description="Positive brake work over fuel energy so far" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="powertrainEfficiency" valueReference="137" description="eta_hyb pwt, equation 3.6.11: E_clutch pos over E_fuel" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="balanceResidual" valueReference="138" description="Residual of equation 3.6.10 with the battery, crankshaft and field energies it assumes unchanged" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="vehicleBalanceResidual" valueReference="139" description="Residual of the car side: net clutch work against slip, gearbox, road, brakes and kinetic energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorMax" valueReference="140" description="Largest |v - v_ref| so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorRms" valueReference="141" description="Root mean square of v - v_ref so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="142" description="Vehicle mass with the belt motor" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="driveline" valueReference="16" description="The driveline&apos;s degrees of freedom (thesis Figure 3.2.1)" causality="parameter" variability="fixed">
      <Enumeration declaredType="DrivelineModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.stiffness" valueReference="143" description="k_c: torsional stiffness of the locked clutch (driveline = clutchCompliance; assumed, the thesis gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="1000000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.damping" valueReference="144" description="c_c: torsional damping of the locked clutch (driveline = clutchCompliance)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.B" valueReference="145" description="B_x of the longitudinal Magic Formula, 3.2.5 (dry tarmac, after MathWorks&apos; table)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.C" valueReference="146" description="C_x of 3.2.5" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1.9"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.D" valueReference="147" description="D_x of 3.2.5: the peak force coefficient F_x / F_z" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.E" valueReference="148" description="E_x of 3.2.5" causality="parameter" variability="fixed">
      <Real unit="1" min="-10" max="1" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.relaxationLength" valueReference="149" description="a of 3.2.10: half the contact length, the slip&apos;s relaxation length (derived for the car&apos;s tyres)" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-5" max="1" start="0.033"/>
    </ScalarVariable>
    <ScalarVariable name="wheelSpeed" valueReference="150" description="Speed of the wheels&apos; rim, w_W r_L (the car&apos;s speed unless driveline is tyre*)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.slip" valueReference="151" description="The tyres&apos; transient longitudinal slip (in steady rolling w_W r_L / V - 1, 3.2.6)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.force" valueReference="152" description="The tyres&apos; longitudinal force on the car" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="energyTyreSlip" valueReference="153" description="Dissipated in the tyres&apos; slip" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.E0" valueReference="154" description="Battery constant voltage E0 of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="3.336156164621851"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.K" valueReference="155" description="Polarization voltage K of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="0.01710094840344388"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.Q" valueReference="156" description="Maximum capacity Q of one cell" causality="parameter" variability="fixed">
      <Real unit="C" displayUnit="Ah" min="0" start="9360"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.A" valueReference="157" description="Exponential zone amplitude A of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="0.15594478378159266"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.B" valueReference="158" description="Exponential zone time constant inverse B of one cell" causality="parameter" variability="fixed">
      <Real unit="1/C" displayUnit="1/Ah" min="0" start="0.0033333333333333335"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.R" valueReference="159" description="Internal resistance R of one cell (constant, as the thesis assumes)" causality="parameter" variability="fixed">
      <Real unit="Ohm" displayUnit="mOhm" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.Ecutoff" valueReference="160" description="Open-circuit voltage of one cell at which it counts as empty and the model stops; 0 V is the model&apos;s own limit" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cellName" valueReference="6" description="Name of the cell the parameters describe (a label only)" causality="parameter" variability="fixed">
      <String start="A123 Systems ANR26650M1-B"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.iMaxDischarge" valueReference="161" description="Largest discharge current of one cell (datasheet)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="120"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.iMaxCharge" valueReference="162" description="Largest charge current of one cell, a magnitude (datasheet)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.Vmax" valueReference="163" description="Charge voltage of one cell: its terminal voltage is not taken above it" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="3.6"/>
    </ScalarVariable>
    <ScalarVariable name="battery.cell.Vmin" valueReference="164" description="Discharge cut-off voltage of one cell: its terminal voltage is not taken below it" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="battery.thermal.T0" valueReference="165" description="Initial pack temperature" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="battery.thermal.Rth" valueReference="166" description="Thermal resistance from the pack to the ambient" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="battery.thermal.tau" valueReference="167" description="Thermal time constant of the pack" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="battery.maxPower" valueReference="168" description="Largest terminal power the pack can give now: the cells&apos; discharge current, the cut-off voltage and 0.9 of E^2 / 4R, whichever is tightest" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="battery.minPower" valueReference="169" description="Largest terminal power it can take now, negative: the cells&apos; charge current and the charge voltage (0 when full)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.capacity" valueReference="170" description="Capacity of the pack, nParallel * Q" causality="calculatedParameter" variability="fixed">
      <Real unit="C" displayUnit="Ah"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.resistance" valueReference="171" description="Internal resistance of the pack, nSeries / nParallel * R" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm" displayUnit="mOhm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.map.engine" valueReference="17" description="The engine whose maps are read from resources/ when map.bsfcFile and map.torqueFile are empty" causality="parameter" variability="fixed">
      <Enumeration declaredType="EngineMap" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies="92" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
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
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="58"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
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
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
