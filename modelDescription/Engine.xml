<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Engine" guid="{8a0ed1c5-dbf0-c8fc-99bb-f599f82da49d}" description="Map-based combustion engine: throttle-scaled wide-open-throttle torque, BSFC map in pme or Willans line, fuel accounting, idle, start&amp;stop and over-running torque" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Engine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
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
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
      <DisplayUnit name="MJ/kg" factor="1e-6"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="FuelModel" description="Where the fuel consumption comes from">
      <Enumeration>
        <Item name="map" value="1" description="BSFC map over speed and pme, bilinear, clamped at its edges (thesis 3.4)"/>
        <Item name="willans" value="2" description="Willans line: T = e T_fuel - (T0 + T2 w^2)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="OverrunModel" description="The resistant torque when the engine is driven with the throttle closed or switched off">
      <Enumeration>
        <Item name="fraction" value="1" description="overrun.fraction of the wide-open-throttle torque (the thesis studies 0, 10 % and 22 %)"/>
        <Item name="closedThrottle" value="2" description="ADVISOR&apos;s closed-throttle motoring correlation for this displacement"/>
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
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="fuelModel" valueReference="0" description="BSFC map (thesis 3.4) or Willans line" causality="parameter" variability="fixed">
      <Enumeration declaredType="FuelModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="willans.e" valueReference="0" description="Willans line: indicated efficiency e" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.01" max="1" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="willans.T0" valueReference="1" description="Willans line: friction torque at standstill" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" start="8.05"/>
    </ScalarVariable>
    <ScalarVariable name="willans.T2" valueReference="2" description="Willans line: friction torque rising with speed squared" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0" start="2.25e-5"/>
    </ScalarVariable>
    <ScalarVariable name="displacement" valueReference="3" description="Total displacement V of equation 3.4.1" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="l" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="strokes" valueReference="1" description="2 or 4 strokes (i = 1 or 2 in equation 3.4.1)" causality="parameter" variability="fixed">
      <Integer min="2" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.lowerHeatingValue" valueReference="4" description="Lower heating value H_L of the fuel (equation 3.4.4)" causality="parameter" variability="fixed">
      <Real unit="J/kg" displayUnit="MJ/kg" min="1000000" start="42600000"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.density" valueReference="5" description="Fuel density, for the fuel volume" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="100" max="2000" start="749"/>
    </ScalarVariable>
    <ScalarVariable name="inertia" valueReference="6" description="Rotating inertia of the engine, for the driveline that owns the speed" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="idle.fuelOn" valueReference="0" description="Count idle fuel (engine on, no positive power): the thesis&apos; switch" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="idle.fuelRate" valueReference="7" description="Fuel flow with the engine on and no positive brake power" causality="parameter" variability="fixed">
      <Real unit="kg/s" displayUnit="g/s" min="0" start="4.89e-5"/>
    </ScalarVariable>
    <ScalarVariable name="idle.speed" valueReference="8" description="Idle speed: with the throttle closed the engine idles at or below it and brakes above it" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="83.77580409572782"/>
    </ScalarVariable>
    <ScalarVariable name="stallSpeed" valueReference="9" description="Below this speed a running engine stalls: no torque, no fuel, the stalled flag" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="overrun.model" valueReference="2" description="Resistant torque in over-running: a fraction of the WOT torque, or the closed-throttle curve" causality="parameter" variability="fixed">
      <Enumeration declaredType="OverrunModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="overrun.fraction" valueReference="10" description="Over-running resistant torque as a fraction of the wide-open-throttle torque" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="fuel.perRestart" valueReference="11" description="Fuel used by each restart (start&amp;stop); the thesis leaves it out for lack of data" causality="parameter" variability="fixed">
      <Real unit="kg" displayUnit="g" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="map.bsfcFile" valueReference="0" description="CSV of the BSFC map (g/kWh over speed and torque); empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="map.torqueFile" valueReference="1" description="CSV of the wide-open-throttle torque; empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="12" description="Throttle: 0 closed, 1 wide open" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="13" description="Engine speed, from the driveline that owns the inertia" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1200" start="83.77580409572782"/>
    </ScalarVariable>
    <ScalarVariable name="engineOn" valueReference="1" description="Engine running (false: switched off by start&amp;stop, it only resists when turned)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="14" description="Brake torque; negative in over-running" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="maxTorque" valueReference="15" description="Wide-open-throttle torque at this speed (0 when off or stalled)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pme" valueReference="16" description="Brake mean effective pressure, equation 3.4.1" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="power" valueReference="17" description="Brake power, torque * speed" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="fuelMassFlow" valueReference="18" description="Fuel mass flow, equation 3.4.2 (idle rate with no positive power)" causality="output" variability="continuous">
      <Real unit="kg/s" displayUnit="g/s"/>
    </ScalarVariable>
    <ScalarVariable name="BSFC" valueReference="19" description="Brake-specific fuel consumption in use (0 with no positive power)" causality="output" variability="continuous">
      <Real unit="kg/J" displayUnit="g/kWh"/>
    </ScalarVariable>
    <ScalarVariable name="efficiency" valueReference="20" description="Brake power / fuel chemical power, equation 3.4.4 (0 with no positive power)" causality="output" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fuelPower" valueReference="21" description="Chemical power of the fuel flow, mass flow * H_L" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="fuelMass" valueReference="22" description="Cumulative fuel mass, equation 3.4.3" causality="output" variability="continuous">
      <Real unit="kg" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="fuelVolume" valueReference="23" description="Cumulative fuel volume" causality="output" variability="continuous">
      <Real unit="m3" displayUnit="l"/>
    </ScalarVariable>
    <ScalarVariable name="fuelEnergy" valueReference="24" description="Cumulative chemical energy of the fuel" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="positiveEnergy" valueReference="25" description="Cumulative positive brake energy" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="overrunEnergy" valueReference="26" description="Cumulative energy absorbed in over-running (thesis 3.6.7)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="stalled" valueReference="2" description="True when the engine is on below stallSpeed" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="restarts" valueReference="3" description="Number of restarts (engineOn from false to true)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bestEfficiency" valueReference="27" description="Best efficiency of the fuel model, 1 / (H_L min BSFC) for the map" causality="calculatedParameter" variability="fixed">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="fullLoadTorque" valueReference="28" description="Wide-open-throttle torque at this speed or at idle.speed, whichever is higher, running or not: what a controller that may start the engine can count on" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="overrunTorque" valueReference="29" description="Torque (&lt;= 0) with which the engine resists being turned at this speed with the throttle closed or switched off" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="bestTorque" valueReference="30" description="Torque of lowest BSFC at the speed of fullLoadTorque, up to fullLoadTorque (thesis 3.6.14; the Willans line: fullLoadTorque)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="map.engine" valueReference="4" description="The engine whose maps are read from resources/ when map.bsfcFile and map.torqueFile are empty" causality="parameter" variability="fixed">
      <Enumeration declaredType="EngineMap" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="23" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="24" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="25" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="26" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="29" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="38" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="20" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
