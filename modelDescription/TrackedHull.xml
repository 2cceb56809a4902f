<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrackedHull" guid="{1f3cef88-8141-880e-242d-fa94ed105beb}" description="The rigid hull of a tracked vehicle in bounce and pitch (and roll, with its tracks apart), carried by TrackedStation FMUs (coupling = hullDriven) through their affine load outputs: the stations&apos; inertia enters the hull&apos;s equations exactly, without iteration" generationTool="TrackedStation build_fmu 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TrackedHull" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialisation, steps, resets and state handling"/>
    <Category name="logStatusWarning" description="messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="messages with status fmi2Error (refused calls, parameters and inputs)"/>
    <Category name="logStatusFatal" description="messages with status fmi2Fatal"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="hull.mass" valueReference="0" description="sprung mass the stations carry (the hull)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="10000000.0" start="51800.0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.pitchInertia" valueReference="1" description="pitch moment of inertia about the lateral axis through the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="1000000000.0" start="229998.9066666667"/>
    </ScalarVariable>
    <ScalarVariable name="hull.cgX" valueReference="2" description="CG position in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.474108740274502"/>
    </ScalarVariable>
    <ScalarVariable name="hull.cgZ" valueReference="3" description="CG height in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="driver.x" valueReference="4" description="the driver&apos;s seat in the datum frame, forward +, where driver.a is reported" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="2.125891259725498"/>
    </ScalarVariable>
    <ScalarVariable name="stationCount" valueReference="5" description="stations carried: station1 … stationN are used, the others ignored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="hull.z" valueReference="6" description="bounce of the CG from its start position, up +" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hull.v" valueReference="7" description="bounce velocity of the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hull.a" valueReference="8" description="bounce acceleration of the CG, from the stations&apos; loads of the instant" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hull.pitch" valueReference="9" description="pitch angle, nose up +" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="hull.pitchRate" valueReference="10" description="pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hull.pitchAcc" valueReference="11" description="pitch acceleration, from the stations&apos; loads of the instant" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="driver.a" valueReference="12" description="vertical acceleration at driver.x (hull.a + (driver.x - hull.cgX) * hull.pitchAcc)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="energy.mechanical" valueReference="13" description="the hull&apos;s kinetic and gravity energy, 0 at rest in the start position" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.stationWork" valueReference="14" description="work of the stations&apos; loads on the hull since the start; equals energy.mechanical&apos;s change" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="coupling.order" valueReference="15" description="the stations&apos; loads over a step: 1 holds them (first order in the step), 2 extends them linearly through their values at the last two communication points (second order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="hull.aStepStart" valueReference="16" description="hull.a at the start of the last step, from the stations&apos; loads set then (exact, one communication step late; before the first step: hull.a)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hull.pitchAccStepStart" valueReference="17" description="hull.pitchAcc at the start of the last step (exact, one communication step late)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="driver.aStepStart" valueReference="18" description="driver.a at the start of the last step (exact, one communication step late: for ride metrics, which a delay does not change, in engines that read the outputs right after a step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hull.rollInertia" valueReference="19" description="roll moment of inertia about the longitudinal axis through the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="1000000000.0" start="79988.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracks.spacing" valueReference="20" description="between the tracks&apos; centre lines; 0: the hull does not roll (bounce and pitch only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracks.leftStations" valueReference="21" description="stations on the left track, station1 on, at +tracks.spacing/2; the others on the right, at -tracks.spacing/2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="16" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="driver.y" valueReference="22" description="the driver&apos;s seat to the left of the CG, where driver.a is reported with roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.roll" valueReference="23" description="roll angle, the left side up +" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="hull.rollRate" valueReference="24" description="roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hull.rollAcc" valueReference="25" description="roll acceleration, from the stations&apos; loads of the instant" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="hull.rollAccStepStart" valueReference="26" description="hull.rollAcc at the start of the last step (exact, one communication step late)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station1.pivotX" valueReference="100" description="station 1&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="2.34"/>
    </ScalarVariable>
    <ScalarVariable name="station1.pivotZ" valueReference="101" description="station 1&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station1.force0" valueReference="102" description="station 1&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.forceX0" valueReference="103" description="station 1&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.moment0" valueReference="104" description="station 1&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.forceSlope" valueReference="105" description="station 1&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.forceXSlope" valueReference="106" description="station 1&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.momentSlope" valueReference="107" description="station 1&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station1.zOut" valueReference="108" description="vertical displacement of station 1&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station1.vOut" valueReference="109" description="vertical velocity of station 1&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station1.aOut" valueReference="110" description="vertical acceleration of station 1&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station2.pivotX" valueReference="120" description="station 2&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="1.56"/>
    </ScalarVariable>
    <ScalarVariable name="station2.pivotZ" valueReference="121" description="station 2&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station2.force0" valueReference="122" description="station 2&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.forceX0" valueReference="123" description="station 2&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.moment0" valueReference="124" description="station 2&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.forceSlope" valueReference="125" description="station 2&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.forceXSlope" valueReference="126" description="station 2&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.momentSlope" valueReference="127" description="station 2&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station2.zOut" valueReference="128" description="vertical displacement of station 2&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station2.vOut" valueReference="129" description="vertical velocity of station 2&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station2.aOut" valueReference="130" description="vertical acceleration of station 2&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station3.pivotX" valueReference="140" description="station 3&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.78"/>
    </ScalarVariable>
    <ScalarVariable name="station3.pivotZ" valueReference="141" description="station 3&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station3.force0" valueReference="142" description="station 3&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.forceX0" valueReference="143" description="station 3&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.moment0" valueReference="144" description="station 3&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.forceSlope" valueReference="145" description="station 3&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.forceXSlope" valueReference="146" description="station 3&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.momentSlope" valueReference="147" description="station 3&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station3.zOut" valueReference="148" description="vertical displacement of station 3&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station3.vOut" valueReference="149" description="vertical velocity of station 3&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station3.aOut" valueReference="150" description="vertical acceleration of station 3&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station4.pivotX" valueReference="160" description="station 4&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.pivotZ" valueReference="161" description="station 4&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station4.force0" valueReference="162" description="station 4&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.forceX0" valueReference="163" description="station 4&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.moment0" valueReference="164" description="station 4&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.forceSlope" valueReference="165" description="station 4&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.forceXSlope" valueReference="166" description="station 4&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.momentSlope" valueReference="167" description="station 4&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station4.zOut" valueReference="168" description="vertical displacement of station 4&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station4.vOut" valueReference="169" description="vertical velocity of station 4&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station4.aOut" valueReference="170" description="vertical acceleration of station 4&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station5.pivotX" valueReference="180" description="station 5&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.78"/>
    </ScalarVariable>
    <ScalarVariable name="station5.pivotZ" valueReference="181" description="station 5&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station5.force0" valueReference="182" description="station 5&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.forceX0" valueReference="183" description="station 5&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.moment0" valueReference="184" description="station 5&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.forceSlope" valueReference="185" description="station 5&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.forceXSlope" valueReference="186" description="station 5&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.momentSlope" valueReference="187" description="station 5&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station5.zOut" valueReference="188" description="vertical displacement of station 5&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station5.vOut" valueReference="189" description="vertical velocity of station 5&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station5.aOut" valueReference="190" description="vertical acceleration of station 5&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station6.pivotX" valueReference="200" description="station 6&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-1.56"/>
    </ScalarVariable>
    <ScalarVariable name="station6.pivotZ" valueReference="201" description="station 6&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station6.force0" valueReference="202" description="station 6&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.forceX0" valueReference="203" description="station 6&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.moment0" valueReference="204" description="station 6&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.forceSlope" valueReference="205" description="station 6&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.forceXSlope" valueReference="206" description="station 6&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.momentSlope" valueReference="207" description="station 6&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station6.zOut" valueReference="208" description="vertical displacement of station 6&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station6.vOut" valueReference="209" description="vertical velocity of station 6&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station6.aOut" valueReference="210" description="vertical acceleration of station 6&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station7.pivotX" valueReference="220" description="station 7&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-2.34"/>
    </ScalarVariable>
    <ScalarVariable name="station7.pivotZ" valueReference="221" description="station 7&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station7.force0" valueReference="222" description="station 7&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.forceX0" valueReference="223" description="station 7&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.moment0" valueReference="224" description="station 7&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.forceSlope" valueReference="225" description="station 7&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.forceXSlope" valueReference="226" description="station 7&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.momentSlope" valueReference="227" description="station 7&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station7.zOut" valueReference="228" description="vertical displacement of station 7&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station7.vOut" valueReference="229" description="vertical velocity of station 7&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station7.aOut" valueReference="230" description="vertical acceleration of station 7&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station8.pivotX" valueReference="240" description="station 8&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="2.34"/>
    </ScalarVariable>
    <ScalarVariable name="station8.pivotZ" valueReference="241" description="station 8&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station8.force0" valueReference="242" description="station 8&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.forceX0" valueReference="243" description="station 8&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.moment0" valueReference="244" description="station 8&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.forceSlope" valueReference="245" description="station 8&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.forceXSlope" valueReference="246" description="station 8&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.momentSlope" valueReference="247" description="station 8&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station8.zOut" valueReference="248" description="vertical displacement of station 8&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station8.vOut" valueReference="249" description="vertical velocity of station 8&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station8.aOut" valueReference="250" description="vertical acceleration of station 8&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station9.pivotX" valueReference="260" description="station 9&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="1.56"/>
    </ScalarVariable>
    <ScalarVariable name="station9.pivotZ" valueReference="261" description="station 9&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station9.force0" valueReference="262" description="station 9&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.forceX0" valueReference="263" description="station 9&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.moment0" valueReference="264" description="station 9&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.forceSlope" valueReference="265" description="station 9&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.forceXSlope" valueReference="266" description="station 9&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.momentSlope" valueReference="267" description="station 9&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station9.zOut" valueReference="268" description="vertical displacement of station 9&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station9.vOut" valueReference="269" description="vertical velocity of station 9&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station9.aOut" valueReference="270" description="vertical acceleration of station 9&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station10.pivotX" valueReference="280" description="station 10&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.78"/>
    </ScalarVariable>
    <ScalarVariable name="station10.pivotZ" valueReference="281" description="station 10&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station10.force0" valueReference="282" description="station 10&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.forceX0" valueReference="283" description="station 10&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.moment0" valueReference="284" description="station 10&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.forceSlope" valueReference="285" description="station 10&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.forceXSlope" valueReference="286" description="station 10&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.momentSlope" valueReference="287" description="station 10&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station10.zOut" valueReference="288" description="vertical displacement of station 10&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station10.vOut" valueReference="289" description="vertical velocity of station 10&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station10.aOut" valueReference="290" description="vertical acceleration of station 10&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station11.pivotX" valueReference="300" description="station 11&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.pivotZ" valueReference="301" description="station 11&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station11.force0" valueReference="302" description="station 11&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.forceX0" valueReference="303" description="station 11&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.moment0" valueReference="304" description="station 11&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.forceSlope" valueReference="305" description="station 11&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.forceXSlope" valueReference="306" description="station 11&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.momentSlope" valueReference="307" description="station 11&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station11.zOut" valueReference="308" description="vertical displacement of station 11&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station11.vOut" valueReference="309" description="vertical velocity of station 11&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station11.aOut" valueReference="310" description="vertical acceleration of station 11&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station12.pivotX" valueReference="320" description="station 12&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.78"/>
    </ScalarVariable>
    <ScalarVariable name="station12.pivotZ" valueReference="321" description="station 12&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station12.force0" valueReference="322" description="station 12&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.forceX0" valueReference="323" description="station 12&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.moment0" valueReference="324" description="station 12&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.forceSlope" valueReference="325" description="station 12&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.forceXSlope" valueReference="326" description="station 12&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.momentSlope" valueReference="327" description="station 12&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station12.zOut" valueReference="328" description="vertical displacement of station 12&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station12.vOut" valueReference="329" description="vertical velocity of station 12&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station12.aOut" valueReference="330" description="vertical acceleration of station 12&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station13.pivotX" valueReference="340" description="station 13&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-1.56"/>
    </ScalarVariable>
    <ScalarVariable name="station13.pivotZ" valueReference="341" description="station 13&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station13.force0" valueReference="342" description="station 13&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.forceX0" valueReference="343" description="station 13&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.moment0" valueReference="344" description="station 13&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.forceSlope" valueReference="345" description="station 13&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.forceXSlope" valueReference="346" description="station 13&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.momentSlope" valueReference="347" description="station 13&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station13.zOut" valueReference="348" description="vertical displacement of station 13&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station13.vOut" valueReference="349" description="vertical velocity of station 13&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station13.aOut" valueReference="350" description="vertical acceleration of station 13&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station14.pivotX" valueReference="360" description="station 14&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-2.34"/>
    </ScalarVariable>
    <ScalarVariable name="station14.pivotZ" valueReference="361" description="station 14&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station14.force0" valueReference="362" description="station 14&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.forceX0" valueReference="363" description="station 14&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.moment0" valueReference="364" description="station 14&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.forceSlope" valueReference="365" description="station 14&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.forceXSlope" valueReference="366" description="station 14&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.momentSlope" valueReference="367" description="station 14&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station14.zOut" valueReference="368" description="vertical displacement of station 14&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station14.vOut" valueReference="369" description="vertical velocity of station 14&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station14.aOut" valueReference="370" description="vertical acceleration of station 14&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station15.pivotX" valueReference="380" description="station 15&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.pivotZ" valueReference="381" description="station 15&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station15.force0" valueReference="382" description="station 15&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.forceX0" valueReference="383" description="station 15&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.moment0" valueReference="384" description="station 15&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.forceSlope" valueReference="385" description="station 15&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.forceXSlope" valueReference="386" description="station 15&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.momentSlope" valueReference="387" description="station 15&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station15.zOut" valueReference="388" description="vertical displacement of station 15&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station15.vOut" valueReference="389" description="vertical velocity of station 15&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station15.aOut" valueReference="390" description="vertical acceleration of station 15&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="station16.pivotX" valueReference="400" description="station 16&apos;s arm pivot in the datum frame, forward +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.pivotZ" valueReference="401" description="station 16&apos;s arm pivot in the datum frame, up +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-50.0" max="50.0" start="-0.6"/>
    </ScalarVariable>
    <ScalarVariable name="station16.force0" valueReference="402" description="station 16&apos;s hull.force0 (connect from its output hull.force0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.forceX0" valueReference="403" description="station 16&apos;s hull.forceX0 (connect from its output hull.forceX0)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.moment0" valueReference="404" description="station 16&apos;s hull.moment0 (connect from its output hull.moment0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.forceSlope" valueReference="405" description="station 16&apos;s hull.forceSlope (connect from its output hull.forceSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.forceXSlope" valueReference="406" description="station 16&apos;s hull.forceXSlope (connect from its output hull.forceXSlope)" causality="input" variability="continuous">
      <Real unit="kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.momentSlope" valueReference="407" description="station 16&apos;s hull.momentSlope (connect from its output hull.momentSlope)" causality="input" variability="continuous">
      <Real unit="kg.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station16.zOut" valueReference="408" description="vertical displacement of station 16&apos;s pivot (connect to its input hull.zIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station16.vOut" valueReference="409" description="vertical velocity of station 16&apos;s pivot (connect to its input hull.vIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="station16.aOut" valueReference="410" description="vertical acceleration of station 16&apos;s pivot (connect to its input hull.aIn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies="30 31 32 33 34 35 41 42 43 44 45 46 52 53 54 55 56 57 63 64 65 66 67 68 74 75 76 77 78 79 85 86 87 88 89 90 96 97 98 99 100 101 107 108 109 110 111 112 118 119 120 121 122 123 129 130 131 132 133 134 140 141 142 143 144 145 151 152 153 154 155 156 162 163 164 165 166 167 173 174 175 176 177 178 184 185 186 187 188 189 195 196 197 198 199 200" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="8" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 39 40 50 51 61 62 72 73 83 84 94 95 105 106 116 117 127 128 138 139 149 150 160 161 171 172 182 183 193 194"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 16 20 21 22 23 28 29 30 31 32 33 34 35 39 40 41 42 43 44 45 46 50 51 52 53 54 55 56 57 61 62 63 64 65 66 67 68 72 73 74 75 76 77 78 79 83 84 85 86 87 88 89 90 94 95 96 97 98 99 100 101 105 106 107 108 109 110 111 112 116 117 118 119 120 121 122 123 127 128 129 130 131 132 133 134 138 139 140 141 142 143 144 145 149 150 151 152 153 154 155 156 160 161 162 163 164 165 166 167 171 172 173 174 175 176 177 178 182 183 184 185 186 187 188 189 193 194 195 196 197 198 199 200"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
