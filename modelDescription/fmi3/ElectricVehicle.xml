<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ElectricVehicle" instantiationToken="{8e2a8d32-3a9f-1982-beee-5b79a8b73adb}" description="The small urban full-electric car of the thesis&apos; chapter 2: one or two PM motors on one shaft, a transmission ratio, a PI driver following a cycle, torque split and friction brakes, every energy booked" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ElectricVehicle" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="MotorChoice" description="A motor of thesis Table 2.6.1, or none">
      <Item name="none" value="0" description="no motor"/>
      <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050"/>
      <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100"/>
      <Item name="custom" value="3" description="the EMk.custom.* parameters"/>
    </EnumerationType>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="EM1" valueReference="1" description="Motor EM1" causality="parameter" variability="fixed" declaredType="MotorChoice" start="2"/>
    <Enumeration name="EM2" valueReference="2" description="Motor EM2, on the same shaft" causality="parameter" variability="fixed" declaredType="MotorChoice" start="0"/>
    <Enumeration name="strategy" valueReference="3" description="Torque split between EM1 and EM2" causality="parameter" variability="fixed" declaredType="TorqueSplit" start="1"/>
    <Float64 name="transmissionRatio" valueReference="4" description="Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)" causality="parameter" variability="fixed" unit="1" min="0.5" max="30" start="4.5"/>
    <Float64 name="vehicle.massWithoutMotors" valueReference="5" description="Vehicle mass with three passengers, without the motors (thesis: 901 kg)" causality="parameter" variability="fixed" unit="kg" min="100" max="10000" start="901"/>
    <Float64 name="vehicle.wheelInertia" valueReference="6" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.31"/>
    <Float64 name="vehicle.radius" valueReference="7" description="Loaded rolling radius r_L" causality="parameter" variability="fixed" unit="m" min="0.05" max="2" start="0.33"/>
    <Float64 name="vehicle.frontalArea" valueReference="8" description="Frontal area S" causality="parameter" variability="fixed" unit="m2" min="0" start="2"/>
    <Float64 name="vehicle.cx" valueReference="9" description="Drag coefficient C_x" causality="parameter" variability="fixed" unit="1" min="0" start="0.35"/>
    <Float64 name="vehicle.f0" valueReference="10" description="Rolling coefficient f_0" causality="parameter" variability="fixed" unit="1" min="0" start="0.013"/>
    <Float64 name="vehicle.K" valueReference="11" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed" unit="s2/m2" min="0" start="6e-6"/>
    <Float64 name="vehicle.airDensity" valueReference="12" description="Air density" causality="parameter" variability="fixed" unit="kg/m3" min="0.5" max="2" start="1.2"/>
    <Float64 name="dcVoltage" valueReference="13" description="Voltage of the ideal DC bus (the thesis&apos; infinite battery), mono-phase equivalent" causality="parameter" variability="fixed" unit="V" min="1" max="10000" start="850"/>
    <Float64 name="regeneration" valueReference="14" description="Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="1"/>
    <Float64 name="driver.Kp" valueReference="15" description="Driver PI proportional gain (thesis: 400 A s/m)" causality="parameter" variability="fixed" unit="A.s/m" min="0" start="400"/>
    <Float64 name="driver.KI" valueReference="16" description="Driver PI integral gain (thesis: 0.25 A/m)" causality="parameter" variability="fixed" unit="A/m" min="0" start="0.25"/>
    <Enumeration name="speedSource" valueReference="17" description="Where the reference speed comes from" causality="parameter" variability="fixed" declaredType="SpeedSource" start="1"/>
    <Enumeration name="cycle" valueReference="18" description="Standard driving cycle" causality="parameter" variability="fixed" declaredType="Cycle" start="1"/>
    <String name="cycleFile" valueReference="19" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="repetitions" valueReference="20" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Float64 name="internalStep" valueReference="21" description="Internal step of the vehicle, its driver and its motors; 0: chosen from the dynamics (see the documentation), else at least 1e-4 s" causality="parameter" variability="fixed" unit="s" min="0" max="0.1" start="0"/>
    <Float64 name="theta0" valueReference="22" description="Initial temperature of the motors" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Enumeration name="dcBus" valueReference="23" description="Ideal DC bus at dcVoltage, or the Tremblay battery" causality="parameter" variability="fixed" declaredType="DcBus" start="1"/>
    <Float64 name="battery.SOC0" valueReference="24" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    <Int32 name="battery.pack.nSeries" valueReference="25" description="Number of cells in series" causality="parameter" variability="fixed" min="1" max="10000" start="96"/>
    <Int32 name="battery.pack.nParallel" valueReference="26" description="Number of cells in parallel" causality="parameter" variability="fixed" min="1" max="10000" start="10"/>
    <Float64 name="battery.voltageScale" valueReference="27" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed" unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    <Enumeration name="mission" valueReference="28" description="A mission of section 2.5 (it sets the slope and the reference), or none" causality="parameter" variability="fixed" declaredType="Mission" start="0"/>
    <Float64 name="grade" valueReference="29" description="Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %); ignored by the missions, which set their own" causality="input" variability="continuous" unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    <Float64 name="speedReference" valueReference="30" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    <Float64 name="ambientTemperature" valueReference="31" description="Ambient temperature of the motors" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    <Float64 name="speed" valueReference="32" description="Vehicle speed" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="referenceSpeed" valueReference="33" description="Reference speed now" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="distance" valueReference="34" description="Distance travelled" causality="output" variability="continuous" unit="m"/>
    <Float64 name="acceleration" valueReference="35" description="Mean acceleration of the last internal step" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="frictionBrakePower" valueReference="36" description="Power dissipated in the friction brakes" causality="output" variability="continuous" unit="W"/>
    <Float64 name="busPower" valueReference="37" description="Mean electric power at the DC bus over the last internal step, positive drawn" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="energyBus" valueReference="38" description="Energy from the bus, counting returned energy times &apos;regeneration&apos;" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrawn" valueReference="39" description="Energy drawn from the bus, no regeneration (thesis case a)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyNet" valueReference="40" description="Net bus energy with all returned energy stored (thesis case b)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="consumption" valueReference="41" description="energyBus per distance" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="consumptionNoRegeneration" valueReference="42" description="energyDrawn per distance (thesis case a)" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="consumptionFullRegeneration" valueReference="43" description="energyNet per distance (thesis case b)" causality="output" variability="continuous" unit="J/m" displayUnit="Wh/km"/>
    <Float64 name="energyFrictionBrakes" valueReference="44" description="Energy dissipated in the friction brakes" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyDrag" valueReference="45" description="Work against aerodynamic drag" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyRolling" valueReference="46" description="Work against rolling resistance" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="energyGrade" valueReference="47" description="Work against the grade (potential energy gained)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="kineticEnergy" valueReference="48" description="Kinetic energy, translating and rotating, J_eq w^2 / 2" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="powertrainEfficiency" valueReference="49" description="Road-load and brake work plus kinetic and potential energy gained, over energyNet" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="traceErrorMax" valueReference="50" description="Largest |v - v_ref| so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="traceErrorRms" valueReference="51" description="Root mean square of v - v_ref so far" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.maxSpeed" valueReference="52" description="Highest speed reached" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.steadySpeed" valueReference="53" description="Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)" causality="output" variability="continuous" unit="m/s" displayUnit="km/h"/>
    <Float64 name="mission.timeAtTarget" valueReference="54" description="Longest time held without a break within 1 km/h of the mission&apos;s target speed" causality="output" variability="continuous" unit="s"/>
    <Float64 name="mission.time0to60" valueReference="55" description="Time at which 60 km/h was first reached in the acceleration mission (0 before)" causality="output" variability="continuous" unit="s"/>
    <Float64 name="battery.SOC" valueReference="56" description="State of charge (equation 3.3.5)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="battery.voltage" valueReference="57" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="battery.current" valueReference="58" description="Battery current over the last internal step, positive discharging" causality="output" variability="continuous" unit="A"/>
    <Float64 name="battery.temperature" valueReference="59" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="battery.energyLoss" valueReference="60" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="mass" valueReference="61" description="Vehicle mass with its motors" causality="calculatedParameter" variability="fixed" unit="kg"/>
    <Float64 name="equivalentInertia" valueReference="62" description="J_eq of equation 2.2.2 at the motor shaft" causality="calculatedParameter" variability="fixed" unit="kg.m2"/>
    <Float64 name="EM1.custom.Km" valueReference="63" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="N.m/A" min="0" start="2.02"/>
    <Float64 name="EM1.custom.Ra0" valueReference="64" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="0.483"/>
    <Float64 name="EM1.custom.La" valueReference="65" description="Armature inductance (custom motor)" causality="parameter" variability="fixed" unit="H" displayUnit="mH" min="0" start="0.00415"/>
    <Float64 name="EM1.custom.Rf" valueReference="66" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="972"/>
    <Float64 name="EM1.custom.Lf" valueReference="67" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed" unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    <Float64 name="EM1.custom.T0" valueReference="68" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="EM1.custom.T2" valueReference="69" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed" unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    <Float64 name="EM1.custom.Rth" valueReference="70" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.0352"/>
    <Float64 name="EM1.custom.tauTh" valueReference="71" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed" unit="s" min="0" start="82"/>
    <Float64 name="EM1.custom.iPeak" valueReference="72" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="A" min="0" start="81.18811881188118"/>
    <Float64 name="EM1.custom.J" valueReference="73" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.014"/>
    <Float64 name="EM1.custom.mass" valueReference="74" description="Mass (custom motor)" causality="parameter" variability="fixed" unit="kg" min="0" start="24"/>
    <Float64 name="EM1.custom.omegaMax" valueReference="75" description="Maximum speed (custom motor)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    <Float64 name="EM2.custom.Km" valueReference="76" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="N.m/A" min="0" start="2.02"/>
    <Float64 name="EM2.custom.Ra0" valueReference="77" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="0.483"/>
    <Float64 name="EM2.custom.La" valueReference="78" description="Armature inductance (custom motor)" causality="parameter" variability="fixed" unit="H" displayUnit="mH" min="0" start="0.00415"/>
    <Float64 name="EM2.custom.Rf" valueReference="79" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed" unit="Ohm" min="0" start="972"/>
    <Float64 name="EM2.custom.Lf" valueReference="80" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed" unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    <Float64 name="EM2.custom.T0" valueReference="81" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="EM2.custom.T2" valueReference="82" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed" unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    <Float64 name="EM2.custom.Rth" valueReference="83" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.0352"/>
    <Float64 name="EM2.custom.tauTh" valueReference="84" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed" unit="s" min="0" start="82"/>
    <Float64 name="EM2.custom.iPeak" valueReference="85" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed" unit="A" min="0" start="81.18811881188118"/>
    <Float64 name="EM2.custom.J" valueReference="86" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.014"/>
    <Float64 name="EM2.custom.mass" valueReference="87" description="Mass (custom motor)" causality="parameter" variability="fixed" unit="kg" min="0" start="24"/>
    <Float64 name="EM2.custom.omegaMax" valueReference="88" description="Maximum speed (custom motor)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    <Float64 name="EM1.torque" valueReference="89" description="Shaft torque, positive driving forward" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM1.current" valueReference="90" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="EM1.temperature" valueReference="91" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="EM1.lossPower" valueReference="92" description="All losses, the power heating the thermal node" causality="output" variability="continuous" unit="W"/>
    <Float64 name="EM1.energyCopper" valueReference="93" description="Integral of the copper loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM1.energyIron" valueReference="94" description="Integral of the iron loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM1.energyMechanicalLoss" valueReference="95" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM1.maxTemperature" valueReference="96" description="Highest temperature of the motor so far" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="EM1.energyMagnetic" valueReference="97" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous" unit="J"/>
    <Float64 name="EM2.torque" valueReference="98" description="Shaft torque, positive driving forward" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="EM2.current" valueReference="99" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous" unit="A"/>
    <Float64 name="EM2.temperature" valueReference="100" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="EM2.lossPower" valueReference="101" description="All losses, the power heating the thermal node" causality="output" variability="continuous" unit="W"/>
    <Float64 name="EM2.energyCopper" valueReference="102" description="Integral of the copper loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM2.energyIron" valueReference="103" description="Integral of the iron loss" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM2.energyMechanicalLoss" valueReference="104" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="EM2.maxTemperature" valueReference="105" description="Highest temperature of the motor so far" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Float64 name="EM2.energyMagnetic" valueReference="106" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energyShaft" valueReference="107" description="Work of the motors on the shaft (at the mid-step speed of each internal step)" causality="output" variability="continuous" unit="J" displayUnit="Wh"/>
    <Float64 name="internalStepInUse" valueReference="108" description="The internal step in use: internalStep, or the one chosen from the dynamics when it is 0" causality="calculatedParameter" variability="fixed" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies="30" dependenciesKind="dependent"/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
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
    <Output valueReference="89" dependencies=""/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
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
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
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
  </ModelStructure>
</fmiModelDescription>
