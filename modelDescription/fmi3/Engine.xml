<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Engine" instantiationToken="{8a0ed1c5-dbf0-c8fc-99bb-f599f82da49d}" description="Map-based combustion engine: throttle-scaled wide-open-throttle torque, BSFC map in pme or Willans line, fuel accounting, idle, start&amp;stop and over-running torque" version="0.1.0" generationTool="powertrain 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Engine" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="h" factor="0.0002777777777777778"/>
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
    <EnumerationType name="FuelModel" description="Where the fuel consumption comes from">
      <Item name="map" value="1" description="BSFC map over speed and pme, bilinear, clamped at its edges (thesis 3.4)"/>
      <Item name="willans" value="2" description="Willans line: T = e T_fuel - (T0 + T2 w^2)"/>
    </EnumerationType>
    <EnumerationType name="OverrunModel" description="The resistant torque when the engine is driven with the throttle closed or switched off">
      <Item name="fraction" value="1" description="overrun.fraction of the wide-open-throttle torque (the thesis studies 0, 10 % and 22 %)"/>
      <Item name="closedThrottle" value="2" description="ADVISOR&apos;s closed-throttle motoring correlation for this displacement"/>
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
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="fuelModel" valueReference="1" description="BSFC map (thesis 3.4) or Willans line" causality="parameter" variability="fixed" declaredType="FuelModel" start="1"/>
    <Float64 name="willans.e" valueReference="2" description="Willans line: indicated efficiency e" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.01" max="1" start="0.33"/>
    <Float64 name="willans.T0" valueReference="3" description="Willans line: friction torque at standstill" causality="parameter" variability="fixed" unit="N.m" min="0" start="8.05"/>
    <Float64 name="willans.T2" valueReference="4" description="Willans line: friction torque rising with speed squared" causality="parameter" variability="fixed" unit="N.m.s2" min="0" start="2.25e-5"/>
    <Float64 name="displacement" valueReference="5" description="Total displacement V of equation 3.4.1" causality="parameter" variability="fixed" unit="m3" displayUnit="l" min="1e-5" max="0.1" start="0.001"/>
    <Int32 name="strokes" valueReference="6" description="2 or 4 strokes (i = 1 or 2 in equation 3.4.1)" causality="parameter" variability="fixed" min="2" max="4" start="4"/>
    <Float64 name="fuel.lowerHeatingValue" valueReference="7" description="Lower heating value H_L of the fuel (equation 3.4.4)" causality="parameter" variability="fixed" unit="J/kg" displayUnit="MJ/kg" min="1000000" start="42600000"/>
    <Float64 name="fuel.density" valueReference="8" description="Fuel density, for the fuel volume" causality="parameter" variability="fixed" unit="kg/m3" min="100" max="2000" start="749"/>
    <Float64 name="inertia" valueReference="9" description="Rotating inertia of the engine, for the driveline that owns the speed" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.1"/>
    <Boolean name="idle.fuelOn" valueReference="10" description="Count idle fuel (engine on, no positive power): the thesis&apos; switch" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="idle.fuelRate" valueReference="11" description="Fuel flow with the engine on and no positive brake power" causality="parameter" variability="fixed" unit="kg/s" displayUnit="g/s" min="0" start="4.89e-5"/>
    <Float64 name="idle.speed" valueReference="12" description="Idle speed: with the throttle closed the engine idles at or below it and brakes above it" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="83.77580409572782"/>
    <Float64 name="stallSpeed" valueReference="13" description="Below this speed a running engine stalls: no torque, no fuel, the stalled flag" causality="parameter" variability="fixed" unit="rad/s" displayUnit="rpm" min="0" start="50"/>
    <Enumeration name="overrun.model" valueReference="14" description="Resistant torque in over-running: a fraction of the WOT torque, or the closed-throttle curve" causality="parameter" variability="fixed" declaredType="OverrunModel" start="1"/>
    <Float64 name="overrun.fraction" valueReference="15" description="Over-running resistant torque as a fraction of the wide-open-throttle torque" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" max="1" start="0.1"/>
    <Float64 name="fuel.perRestart" valueReference="16" description="Fuel used by each restart (start&amp;stop); the thesis leaves it out for lack of data" causality="parameter" variability="fixed" unit="kg" displayUnit="g" min="0" start="0"/>
    <String name="map.bsfcFile" valueReference="17" description="CSV of the BSFC map (g/kWh over speed and torque); empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="map.torqueFile" valueReference="18" description="CSV of the wide-open-throttle torque; empty: map.engine&apos;s from resources/" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="throttle" valueReference="19" description="Throttle: 0 closed, 1 wide open" causality="input" variability="continuous" unit="1" displayUnit="%" min="0" max="1" start="0"/>
    <Float64 name="speed" valueReference="20" description="Engine speed, from the driveline that owns the inertia" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" min="0" max="1200" start="83.77580409572782"/>
    <Boolean name="engineOn" valueReference="21" description="Engine running (false: switched off by start&amp;stop, it only resists when turned)" causality="input" variability="discrete" start="true"/>
    <Float64 name="torque" valueReference="22" description="Brake torque; negative in over-running" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="maxTorque" valueReference="23" description="Wide-open-throttle torque at this speed (0 when off or stalled)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="pme" valueReference="24" description="Brake mean effective pressure, equation 3.4.1" causality="output" variability="continuous" unit="Pa" displayUnit="bar"/>
    <Float64 name="power" valueReference="25" description="Brake power, torque * speed" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="fuelMassFlow" valueReference="26" description="Fuel mass flow, equation 3.4.2 (idle rate with no positive power)" causality="output" variability="continuous" unit="kg/s" displayUnit="g/s"/>
    <Float64 name="BSFC" valueReference="27" description="Brake-specific fuel consumption in use (0 with no positive power)" causality="output" variability="continuous" unit="kg/J" displayUnit="g/kWh"/>
    <Float64 name="efficiency" valueReference="28" description="Brake power / fuel chemical power, equation 3.4.4 (0 with no positive power)" causality="output" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="fuelPower" valueReference="29" description="Chemical power of the fuel flow, mass flow * H_L" causality="output" variability="continuous" unit="W" displayUnit="kW"/>
    <Float64 name="fuelMass" valueReference="30" description="Cumulative fuel mass, equation 3.4.3" causality="output" variability="continuous" unit="kg" displayUnit="g"/>
    <Float64 name="fuelVolume" valueReference="31" description="Cumulative fuel volume" causality="output" variability="continuous" unit="m3" displayUnit="l"/>
    <Float64 name="fuelEnergy" valueReference="32" description="Cumulative chemical energy of the fuel" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="positiveEnergy" valueReference="33" description="Cumulative positive brake energy" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Float64 name="overrunEnergy" valueReference="34" description="Cumulative energy absorbed in over-running (thesis 3.6.7)" causality="output" variability="continuous" unit="J" displayUnit="kWh"/>
    <Boolean name="stalled" valueReference="35" description="True when the engine is on below stallSpeed" causality="output" variability="discrete"/>
    <Int32 name="restarts" valueReference="36" description="Number of restarts (engineOn from false to true)" causality="output" variability="discrete"/>
    <Float64 name="bestEfficiency" valueReference="37" description="Best efficiency of the fuel model, 1 / (H_L min BSFC) for the map" causality="calculatedParameter" variability="fixed" unit="1" displayUnit="%"/>
    <Float64 name="fullLoadTorque" valueReference="38" description="Wide-open-throttle torque at this speed or at idle.speed, whichever is higher, running or not: what a controller that may start the engine can count on" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="overrunTorque" valueReference="39" description="Torque (&lt;= 0) with which the engine resists being turned at this speed with the throttle closed or switched off" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="bestTorque" valueReference="40" description="Torque of lowest BSFC at the speed of fullLoadTorque, up to fullLoadTorque (thesis 3.6.14; the Willans line: fullLoadTorque)" causality="output" variability="continuous" unit="N.m"/>
    <Enumeration name="map.engine" valueReference="41" description="The engine whose maps are read from resources/ when map.bsfcFile and map.torqueFile are empty" causality="parameter" variability="fixed" declaredType="EngineMap" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="22" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="23" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="24" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="25" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="26" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="27" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="28" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="29" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="38" dependencies="20" dependenciesKind="dependent"/>
    <Output valueReference="39" dependencies="20" dependenciesKind="dependent"/>
    <Output valueReference="40" dependencies="20" dependenciesKind="dependent"/>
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
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
  </ModelStructure>
</fmiModelDescription>
