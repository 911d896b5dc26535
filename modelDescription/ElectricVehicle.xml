<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ElectricVehicle" guid="{8e2a8d32-3a9f-1982-beee-5b79a8b73adb}" description="The small urban full-electric car of the thesis&apos; chapter 2: one or two PM motors on one shaft, a transmission ratio, a PI driver following a cycle, torque split and friction brakes, every energy booked" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ElectricVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="MotorChoice" description="A motor of thesis Table 2.6.1, or none">
      <Enumeration>
        <Item name="none" value="0" description="no motor"/>
        <Item name="TMK0175_050" value="1" description="ETEL TMK0175-050"/>
        <Item name="TMK0175_100" value="2" description="ETEL TMK0175-100"/>
        <Item name="custom" value="3" description="the EMk.custom.* parameters"/>
      </Enumeration>
    </SimpleType>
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
  <DefaultExperiment startTime="0" stopTime="1180" stepSize="1"/>
  <ModelVariables>
    <ScalarVariable name="EM1" valueReference="0" description="Motor EM1" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorChoice" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="EM2" valueReference="1" description="Motor EM2, on the same shaft" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotorChoice" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="strategy" valueReference="2" description="Torque split between EM1 and EM2" causality="parameter" variability="fixed">
      <Enumeration declaredType="TorqueSplit" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="transmissionRatio" valueReference="0" description="Transmission ratio tau_T = w_motor / w_wheel (equation 2.6.1)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="30" start="4.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.massWithoutMotors" valueReference="1" description="Vehicle mass with three passengers, without the motors (thesis: 901 kg)" causality="parameter" variability="fixed">
      <Real unit="kg" min="100" max="10000" start="901"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelInertia" valueReference="2" description="Inertia J_W of one of the four wheels" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.radius" valueReference="3" description="Loaded rolling radius r_L" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="2" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.frontalArea" valueReference="4" description="Frontal area S" causality="parameter" variability="fixed">
      <Real unit="m2" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cx" valueReference="5" description="Drag coefficient C_x" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f0" valueReference="6" description="Rolling coefficient f_0" causality="parameter" variability="fixed">
      <Real unit="1" min="0" start="0.013"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.K" valueReference="7" description="Speed-squared rolling coefficient K" causality="parameter" variability="fixed">
      <Real unit="s2/m2" min="0" start="6e-6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.airDensity" valueReference="8" description="Air density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.5" max="2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="dcVoltage" valueReference="9" description="Voltage of the ideal DC bus (the thesis&apos; infinite battery), mono-phase equivalent" causality="parameter" variability="fixed">
      <Real unit="V" min="1" max="10000" start="850"/>
    </ScalarVariable>
    <ScalarVariable name="regeneration" valueReference="10" description="Share of the braking energy the motors return that is stored (thesis cases a: 0, b: 1)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="driver.Kp" valueReference="11" description="Driver PI proportional gain (thesis: 400 A s/m)" causality="parameter" variability="fixed">
      <Real unit="A.s/m" min="0" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="driver.KI" valueReference="12" description="Driver PI integral gain (thesis: 0.25 A/m)" causality="parameter" variability="fixed">
      <Real unit="A/m" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="speedSource" valueReference="3" description="Where the reference speed comes from" causality="parameter" variability="fixed">
      <Enumeration declaredType="SpeedSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycle" valueReference="4" description="Standard driving cycle" causality="parameter" variability="fixed">
      <Enumeration declaredType="Cycle" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cycleFile" valueReference="0" description="A user&apos;s cycle, CSV time_s,speed_kmh (speedSource = file)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="repetitions" valueReference="5" description="Passes of the cycle back to back (the thesis drives three NEDCs)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="13" description="Internal step of the vehicle, its driver and its motors; 0: chosen from the dynamics (see the documentation), else at least 1e-4 s" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="14" description="Initial temperature of the motors" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="dcBus" valueReference="6" description="Ideal DC bus at dcVoltage, or the Tremblay battery" causality="parameter" variability="fixed">
      <Enumeration declaredType="DcBus" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="battery.SOC0" valueReference="15" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.nSeries" valueReference="7" description="Number of cells in series" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="96"/>
    </ScalarVariable>
    <ScalarVariable name="battery.pack.nParallel" valueReference="8" description="Number of cells in parallel" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltageScale" valueReference="16" description="Mono-phase-equivalent volts per battery terminal volt (default: 345.6 V nominal stands for 850 V)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="100" start="2.4594907407407405"/>
    </ScalarVariable>
    <ScalarVariable name="mission" valueReference="9" description="A mission of section 2.5 (it sets the slope and the reference), or none" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mission" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="grade" valueReference="17" description="Road grade as a slope: 0.25 means tan(alpha) = 0.25 (25 %); ignored by the missions, which set their own" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speedReference" valueReference="18" description="Reference speed from outside (speedSource = input)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="19" description="Ambient temperature of the motors" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="20" description="Vehicle speed" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="referenceSpeed" valueReference="21" description="Reference speed now" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="22" description="Distance travelled" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="23" description="Mean acceleration of the last internal step" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="frictionBrakePower" valueReference="24" description="Power dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="busPower" valueReference="25" description="Mean electric power at the DC bus over the last internal step, positive drawn" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="energyBus" valueReference="26" description="Energy from the bus, counting returned energy times &apos;regeneration&apos;" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrawn" valueReference="27" description="Energy drawn from the bus, no regeneration (thesis case a)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyNet" valueReference="28" description="Net bus energy with all returned energy stored (thesis case b)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="consumption" valueReference="29" description="energyBus per distance" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="consumptionNoRegeneration" valueReference="30" description="energyDrawn per distance (thesis case a)" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="consumptionFullRegeneration" valueReference="31" description="energyNet per distance (thesis case b)" causality="output" variability="continuous">
      <Real unit="J/m" displayUnit="Wh/km"/>
    </ScalarVariable>
    <ScalarVariable name="energyFrictionBrakes" valueReference="32" description="Energy dissipated in the friction brakes" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyDrag" valueReference="33" description="Work against aerodynamic drag" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyRolling" valueReference="34" description="Work against rolling resistance" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="energyGrade" valueReference="35" description="Work against the grade (potential energy gained)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="36" description="Kinetic energy, translating and rotating, J_eq w^2 / 2" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="powertrainEfficiency" valueReference="37" description="Road-load and brake work plus kinetic and potential energy gained, over energyNet" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorMax" valueReference="38" description="Largest |v - v_ref| so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="traceErrorRms" valueReference="39" description="Root mean square of v - v_ref so far" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.maxSpeed" valueReference="40" description="Highest speed reached" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.steadySpeed" valueReference="41" description="Speed once the acceleration has stayed below 0.005 m/s^2 for 10 s (0 before)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="mission.timeAtTarget" valueReference="42" description="Longest time held without a break within 1 km/h of the mission&apos;s target speed" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="mission.time0to60" valueReference="43" description="Time at which 60 km/h was first reached in the acceleration mission (0 before)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="battery.SOC" valueReference="44" description="State of charge (equation 3.3.5)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="battery.voltage" valueReference="45" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="battery.current" valueReference="46" description="Battery current over the last internal step, positive discharging" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="battery.temperature" valueReference="47" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="battery.energyLoss" valueReference="48" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="49" description="Vehicle mass with its motors" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="equivalentInertia" valueReference="50" description="J_eq of equation 2.2.2 at the motor shaft" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.Km" valueReference="51" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0" start="2.02"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.Ra0" valueReference="52" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="0.483"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.La" valueReference="53" description="Armature inductance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="mH" min="0" start="0.00415"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.Rf" valueReference="54" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="972"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.Lf" valueReference="55" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.T0" valueReference="56" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.T2" valueReference="57" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.Rth" valueReference="58" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.0352"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.tauTh" valueReference="59" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="82"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.iPeak" valueReference="60" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="81.18811881188118"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.J" valueReference="61" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.mass" valueReference="62" description="Mass (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.custom.omegaMax" valueReference="63" description="Maximum speed (custom motor)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.Km" valueReference="64" description="Torque and back-EMF constant of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m/A" min="0" start="2.02"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.Ra0" valueReference="65" description="Armature resistance at 20 degC (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="0.483"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.La" valueReference="66" description="Armature inductance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="mH" min="0" start="0.00415"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.Rf" valueReference="67" description="Iron-loss equivalent resistance (custom motor)" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="0" start="972"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.Lf" valueReference="68" description="Iron-loss equivalent inductance (custom motor); its branch is quasi-static" causality="parameter" variability="fixed">
      <Real unit="H" displayUnit="uH" min="0" start="4.15e-7"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.T0" valueReference="69" description="Dry-friction torque (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.T2" valueReference="70" description="Windage coefficient: loss torque T0 + T2 w^2 (custom motor)" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0" start="2.0766442580712073e-5"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.Rth" valueReference="71" description="Thermal resistance to the ambient (custom motor)" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.0352"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.tauTh" valueReference="72" description="Thermal time constant (custom motor)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="82"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.iPeak" valueReference="73" description="Peak current of the mono-phase equivalent (custom motor)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="81.18811881188118"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.J" valueReference="74" description="Rotor inertia (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.mass" valueReference="75" description="Mass (custom motor)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.custom.omegaMax" valueReference="76" description="Maximum speed (custom motor)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="519.4099853935124"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.torque" valueReference="77" description="Shaft torque, positive driving forward" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.current" valueReference="78" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.temperature" valueReference="79" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.lossPower" valueReference="80" description="All losses, the power heating the thermal node" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.energyCopper" valueReference="81" description="Integral of the copper loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.energyIron" valueReference="82" description="Integral of the iron loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.energyMechanicalLoss" valueReference="83" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.maxTemperature" valueReference="84" description="Highest temperature of the motor so far" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="EM1.energyMagnetic" valueReference="85" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.torque" valueReference="86" description="Shaft torque, positive driving forward" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.current" valueReference="87" description="Armature current i1 (map model: torque / Km)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.temperature" valueReference="88" description="Motor temperature (thermal node, equation 2.3.9)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.lossPower" valueReference="89" description="All losses, the power heating the thermal node" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.energyCopper" valueReference="90" description="Integral of the copper loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.energyIron" valueReference="91" description="Integral of the iron loss" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.energyMechanicalLoss" valueReference="92" description="Integral of friction and windage (map model: all losses are in energyCopper)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.maxTemperature" valueReference="93" description="Highest temperature of the motor so far" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="EM2.energyMagnetic" valueReference="94" description="Energy stored in the armature inductance, La i1^2 / 2: closes the energy balance" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energyShaft" valueReference="95" description="Work of the motors on the shaft (at the mid-step speed of each internal step)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="Wh"/>
    </ScalarVariable>
    <ScalarVariable name="internalStepInUse" valueReference="96" description="The internal step in use: internalStep, or the one chosen from the dynamics when it is 0" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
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
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
