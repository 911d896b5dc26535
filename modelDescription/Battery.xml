<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Battery" guid="{bac5a128-a8f2-57ad-50ca-769016538ca3}" description="Tremblay&apos;s generic battery model: a pack of Li-ion cells with SOC, open-circuit voltage, internal resistance, dissipation and an optional thermal node" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Battery" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="cell.E0" valueReference="0" description="Battery constant voltage E0 of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="4.065917231453278"/>
    </ScalarVariable>
    <ScalarVariable name="cell.K" valueReference="1" description="Polarization voltage K of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="0.06719657642049197"/>
    </ScalarVariable>
    <ScalarVariable name="cell.Q" valueReference="2" description="Maximum capacity Q of one cell" causality="parameter" variability="fixed">
      <Real unit="C" displayUnit="Ah" min="0" start="12060"/>
    </ScalarVariable>
    <ScalarVariable name="cell.A" valueReference="3" description="Exponential zone amplitude A of one cell" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="0.20402934496721423"/>
    </ScalarVariable>
    <ScalarVariable name="cell.B" valueReference="4" description="Exponential zone time constant inverse B of one cell" causality="parameter" variability="fixed">
      <Real unit="1/C" displayUnit="1/Ah" min="0" start="0.002976190476190476"/>
    </ScalarVariable>
    <ScalarVariable name="cell.R" valueReference="5" description="Internal resistance R of one cell (constant, as the thesis assumes)" causality="parameter" variability="fixed">
      <Real unit="Ohm" displayUnit="mOhm" min="0" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="pack.nSeries" valueReference="0" description="Number of cells in series" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="96"/>
    </ScalarVariable>
    <ScalarVariable name="pack.nParallel" valueReference="1" description="Number of cells in parallel" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="cell.Ecutoff" valueReference="6" description="Open-circuit voltage of one cell at which it counts as empty and the model stops; 0 V is the model&apos;s own limit" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="SOC0" valueReference="7" description="Initial state of charge (equation 3.3.3); must be above the SOC at which E reaches 0" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.enabled" valueReference="0" description="Use the thermal node; when false the temperature follows the ambient temperature" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.Rth" valueReference="8" description="Thermal resistance from the pack to the ambient" causality="parameter" variability="fixed">
      <Real unit="K/W" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.tau" valueReference="9" description="Thermal time constant of the pack" causality="parameter" variability="fixed">
      <Real unit="s" min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="thermal.T0" valueReference="10" description="Initial pack temperature" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="cellName" valueReference="0" description="Name of the cell the parameters describe (a label only)" causality="parameter" variability="fixed">
      <String start="Panasonic NCR18650B"/>
    </ScalarVariable>
    <ScalarVariable name="current" valueReference="11" description="Pack current, positive when discharging" causality="input" variability="continuous">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="12" description="Ambient temperature" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="173.15" max="473.15" start="298.15"/>
    </ScalarVariable>
    <ScalarVariable name="voltage" valueReference="13" description="Terminal voltage of the pack, V = E - R i (equation 3.3.2)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="openCircuitVoltage" valueReference="14" description="Open-circuit voltage E of the pack (equation 3.3.4)" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="SOC" valueReference="15" description="State of charge (equation 3.3.5)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="chargeDrawn" valueReference="16" description="Charge drawn from the pack since the start, the integral of the current" causality="output" variability="continuous">
      <Real unit="C" displayUnit="Ah"/>
    </ScalarVariable>
    <ScalarVariable name="power" valueReference="17" description="Electric power at the terminals, positive when drawn from the battery" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="lossPower" valueReference="18" description="Power dissipated in the internal resistance, R i^2" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="energyChemical" valueReference="19" description="Integral of E i: energy taken from the open-circuit source since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="energyTerminal" valueReference="20" description="Integral of V i: electric energy delivered at the terminals since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="energyLoss" valueReference="21" description="Integral of R i^2: energy dissipated since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="temperature" valueReference="22" description="Pack temperature (thermal node, equation 2.3.9 heated by R i^2)" causality="output" variability="continuous">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="empty" valueReference="1" description="True when the open-circuit voltage of a cell has reached cell.Ecutoff: the end of discharge" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="full" valueReference="2" description="True at SOC = 1: the model&apos;s end on charge" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pack.capacity" valueReference="23" description="Capacity of the pack, nParallel * Q" causality="calculatedParameter" variability="fixed">
      <Real unit="C" displayUnit="Ah"/>
    </ScalarVariable>
    <ScalarVariable name="pack.resistance" valueReference="24" description="Internal resistance of the pack, nSeries / nParallel * R" causality="calculatedParameter" variability="fixed">
      <Real unit="Ohm" displayUnit="mOhm"/>
    </ScalarVariable>
    <ScalarVariable name="pack.voltageFull" valueReference="25" description="Open-circuit voltage of the full pack, nSeries * (E0 - K + A)" causality="calculatedParameter" variability="fixed">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="cell.iMaxDischarge" valueReference="26" description="Largest discharge current of one cell (datasheet)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="6.5"/>
    </ScalarVariable>
    <ScalarVariable name="cell.iMaxCharge" valueReference="27" description="Largest charge current of one cell, a magnitude (datasheet)" causality="parameter" variability="fixed">
      <Real unit="A" min="0" start="3.25"/>
    </ScalarVariable>
    <ScalarVariable name="cell.Vmax" valueReference="28" description="Charge voltage of one cell: its terminal voltage is not taken above it" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="4.2"/>
    </ScalarVariable>
    <ScalarVariable name="cell.Vmin" valueReference="29" description="Discharge cut-off voltage of one cell: its terminal voltage is not taken below it" causality="parameter" variability="fixed">
      <Real unit="V" min="0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="maxPower" valueReference="30" description="Largest terminal power the pack can give now: the cells&apos; discharge current, the cut-off voltage and 0.9 of E^2 / 4R, whichever is tightest" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="minPower" valueReference="31" description="Largest terminal power it can take now, negative: the cells&apos; charge current and the charge voltage (0 when full)" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
