<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Battery" instantiationToken="{bac5a128-a8f2-57ad-50ca-769016538ca3}" description="Tremblay&apos;s generic battery model: a pack of Li-ion cells with SOC, open-circuit voltage, internal resistance, dissipation and an optional thermal node" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Battery" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: a limit reached, a mode changed"/>
    <Category name="logStatusWarning" description="Warnings: something is not quite right, the computation goes on"/>
    <Category name="logStatusDiscard" description="A step the model could not complete (fmi2Discard), with the time and the reason"/>
    <Category name="logStatusError" description="Errors: a call refused or failed, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance can no longer be used"/>
    <Category name="logCalls" description="Every call of the FMI interface, with the state it finds"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3600" stepSize="1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="cell.E0" valueReference="1" description="Battery constant voltage E0 of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="4.065917231453278"/>
    <Float64 name="cell.K" valueReference="2" description="Polarization voltage K of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="0.06719657642049197"/>
    <Float64 name="cell.Q" valueReference="3" description="Maximum capacity Q of one cell" causality="parameter" variability="fixed" unit="C" displayUnit="Ah" min="0" start="12060"/>
    <Float64 name="cell.A" valueReference="4" description="Exponential zone amplitude A of one cell" causality="parameter" variability="fixed" unit="V" min="0" start="0.20402934496721423"/>
    <Float64 name="cell.B" valueReference="5" description="Exponential zone time constant inverse B of one cell" causality="parameter" variability="fixed" unit="1/C" displayUnit="1/Ah" min="0" start="0.002976190476190476"/>
    <Float64 name="cell.R" valueReference="6" description="Internal resistance R of one cell (constant, as the thesis assumes)" causality="parameter" variability="fixed" unit="Ohm" displayUnit="mOhm" min="0" start="0.035"/>
    <Int32 name="pack.nSeries" valueReference="7" description="Number of cells in series" causality="parameter" variability="fixed" min="1" max="10000" start="96"/>
    <Int32 name="pack.nParallel" valueReference="8" description="Number of cells in parallel" causality="parameter" variability="fixed" min="1" max="10000" start="10"/>
    <Float64 name="cell.Ecutoff" valueReference="9" description="Open-circuit voltage of one cell at which it counts as empty and the model stops; 0 V is the model&apos;s own limit" causality="parameter" variability="fixed" unit="V" min="0" start="2.5"/>
    <Float64 name="SOC0" valueReference="10" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    <Boolean name="thermal.enabled" valueReference="11" description="Use the thermal node; when false the temperature follows the ambient temperature" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="thermal.Rth" valueReference="12" description="Thermal resistance from the pack to the ambient" causality="parameter" variability="fixed" unit="K/W" min="0" start="0.05"/>
    <Float64 name="thermal.tau" valueReference="13" description="Thermal time constant of the pack" causality="parameter" variability="fixed" unit="s" min="0" start="2000"/>
    <Float64 name="thermal.T0" valueReference="14" description="Initial pack temperature" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="173.15" max="473.15" start="298.15"/>
    <String name="cellName" valueReference="15" description="Name of the cell the parameters describe (a label only)" causality="parameter" variability="fixed">
      <Start value="Panasonic NCR18650B"/>
    </String>
    <Float64 name="current" valueReference="16" description="Pack current, positive when discharging" causality="input" variability="continuous" unit="A" start="0"/>
    <Float64 name="ambientTemperature" valueReference="17" description="Ambient temperature" causality="input" variability="continuous" unit="K" displayUnit="degC" min="173.15" max="473.15" start="298.15"/>
    <Float64 name="voltage" valueReference="18" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="openCircuitVoltage" valueReference="19" description="Open-circuit voltage E of the pack (equation 3.3.4)" causality="output" variability="continuous" unit="V"/>
    <Float64 name="SOC" valueReference="20" description="State of charge (equation 3.3.5)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="chargeDrawn" valueReference="21" description="Charge drawn from the pack since the start, the integral of the current" causality="output" variability="continuous" unit="C" displayUnit="Ah"/>
    <Float64 name="power" valueReference="22" description="Electric power at the terminals, positive when drawn from the battery" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="lossPower" valueReference="23" description="Power dissipated in the internal resistance, R i^2" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="energyChemical" valueReference="24" description="Integral of E i: energy taken from the open-circuit source since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="energyTerminal" valueReference="25" description="Integral of V i: electric energy delivered at the terminals since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="energyLoss" valueReference="26" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="temperature" valueReference="27" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous" unit="K" displayUnit="degC"/>
    <Boolean name="empty" valueReference="28" description="True when the open-circuit voltage of a cell has reached cell.Ecutoff: the end of discharge" causality="output" variability="discrete"/>
    <Boolean name="full" valueReference="29" description="True at SOC = 1: the model&apos;s end on charge" causality="output" variability="discrete"/>
    <Float64 name="pack.capacity" valueReference="30" description="Capacity of the pack, nParallel * Q" causality="calculatedParameter" variability="fixed" unit="C" displayUnit="Ah"/>
    <Float64 name="pack.resistance" valueReference="31" description="Internal resistance of the pack, nSeries / nParallel * R" causality="calculatedParameter" variability="fixed" unit="Ohm" displayUnit="mOhm"/>
    <Float64 name="pack.voltageFull" valueReference="32" description="Open-circuit voltage of the full pack, nSeries * (E0 - K + A)" causality="calculatedParameter" variability="fixed" unit="V"/>
    <Float64 name="cell.iMaxDischarge" valueReference="33" description="Largest discharge current of one cell (datasheet)" causality="parameter" variability="fixed" unit="A" min="0" start="6.5"/>
    <Float64 name="cell.iMaxCharge" valueReference="34" description="Largest charge current of one cell, a magnitude (datasheet)" causality="parameter" variability="fixed" unit="A" min="0" start="3.25"/>
    <Float64 name="cell.Vmax" valueReference="35" description="Charge voltage of one cell: its terminal voltage is not taken above it" causality="parameter" variability="fixed" unit="V" min="0" start="4.2"/>
    <Float64 name="cell.Vmin" valueReference="36" description="Discharge cut-off voltage of one cell: its terminal voltage is not taken below it" causality="parameter" variability="fixed" unit="V" min="0" start="2.5"/>
    <Float64 name="maxPower" valueReference="37" description="Largest terminal power the pack can give now: the cells&apos; discharge current, the cut-off voltage and 0.9 of E^2 / 4R, whichever is tightest" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="minPower" valueReference="38" description="Largest terminal power it can take now, negative: the cells&apos; charge current and the charge voltage (0 when full)" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="18" dependencies="16" dependenciesKind="dependent"/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies="16" dependenciesKind="dependent"/>
    <Output valueReference="23" dependencies="16" dependenciesKind="dependent"/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies="17" dependenciesKind="dependent"/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
  </ModelStructure>
</fmiModelDescription>
