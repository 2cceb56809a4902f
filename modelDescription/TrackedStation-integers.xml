<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrackedStation" guid="{7c07ee9c-2b5a-deb4-f42b-8506d2df57bd}" description="Ride dynamics of one road-wheel station of a tracked vehicle with a trailing-arm hydro-gas suspension; the variant whose enumeration parameters are declared as Integer, for engines that ignore FMI 2.0 enumerations" generationTool="TrackedStation build_fmu 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="8">
  <ModelExchange modelIdentifier="TrackedStation" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="TrackedStation" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-05"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
    </Unit>
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
    </Unit>
    <Unit name="m4/s7">
      <BaseUnit m="4" s="-7"/>
    </Unit>
    <Unit name="m4/s8">
      <BaseUnit m="4" s="-8"/>
    </Unit>
    <Unit name="m/s1.75">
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
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-06" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="hull.mass" valueReference="0" description="sprung-mass share of this station" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="1000000.0" nominal="3700.0" start="3700.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.mass" valueReference="1" description="road wheel with hub (point mass at the wheel centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="100000.0" nominal="180.0" start="180.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.radius" valueReference="2" description="road-wheel radius R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="arm.mass" valueReference="3" description="road-arm mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="100000.0" start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm.length" valueReference="4" description="pivot to wheel centre, L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="arm.cgDistance" valueReference="5" description="pivot to arm centre of mass, Lc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="arm.inertia" valueReference="6" description="arm moment of inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="100000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm.bumpStopAngle" valueReference="7" description="arm angle below which the bump stop acts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="arm.reboundStopAngle" valueReference="8" description="arm angle above which the rebound stop acts; also the HSU charging position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.8726646259971648"/>
    </ScalarVariable>
    <ScalarVariable name="stop.stiffness" valueReference="9" description="rubber stop stiffness on the arm angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1.0" max="1000000000000.0" nominal="5000000.0" start="5000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="stop.damping" valueReference="10" description="rubber stop damping on the arm angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000.0" nominal="20000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.crankRadius" valueReference="11" description="pivot to crank point B, r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.crankAngle" valueReference="12" description="angle of the crank PB from the arm, gamma" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.mountX" valueReference="13" description="HSU cylinder mount A, x from the pivot (forward)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.mountZ" valueReference="14" description="HSU cylinder mount A, z from the pivot (up)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.13"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.pistonDiameter" valueReference="15" description="piston diameter D" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1.0" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.chargePressure" valueReference="16" description="absolute gas charging pressure at full rebound" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000.0" max="10000000000.0" nominal="11000000.0" start="11000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.chargeVolume" valueReference="17" description="gas volume at full rebound" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="1.0" nominal="0.0012" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.polytropicIndex" valueReference="18" description="polytropic index n of the gas" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="2.0" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.atmosphericPressure" valueReference="19" description="atmospheric pressure acting on the piston&apos;s rod side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000.0" max="1000000.0" nominal="101325.0" start="101325.0"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.dampingBump" valueReference="20" description="equivalent viscous damping along the strut while it shortens" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" nominal="150000.0" start="150000.0"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.dampingRebound" valueReference="21" description="equivalent viscous damping along the strut while it lengthens" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" nominal="150000.0" start="150000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.stiffness" valueReference="22" description="radial stiffness of road-wheel rubber and track pad" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="1000000000000.0" nominal="2000000.0" start="2000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.damping" valueReference="23" description="damping of road-wheel rubber and track pad" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" nominal="2000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="24" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="model" valueReference="25" description="equations of motion: trailing arm or equivalent vertical spring (1 = trailingArm, 2 = equivalentVertical)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="coupling" valueReference="26" description="hull as a free mass, or hull motion given as input (1 = freeHull, 2 = hullDriven)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.profile" valueReference="27" description="road excitation under the wheel (0 = input, 1 = sine, 2 = bump, 3 = random, 4 = halfRound, 5 = measured)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.speed" valueReference="28" description="vehicle speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="200.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.start" valueReference="29" description="distance to the start of the profile" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.offset" valueReference="30" description="station position ahead of the vehicle reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.amplitude" valueReference="31" description="sine road amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="road.wavelength" valueReference="32" description="sine road wavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.bumpHeight" valueReference="33" description="height of the (1 - cos) bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="road.bumpLength" valueReference="34" description="length of the (1 - cos) bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.isoClass" valueReference="35" description="ISO 8608 road class of the random road, 1 to 8 = A to H" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="36" description="seed of the random road&apos;s phases (SplitMix64)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="init.hullOffset" valueReference="37" description="initial hull displacement from equilibrium (the station moves with it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="init.hullVelocity" valueReference="38" description="initial hull velocity (the station moves with it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="39" description="integration method (1 = adaptive, 2 = fixedStep)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.relTol" valueReference="40" description="relative tolerance of the adaptive solver when the importer sets none" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.01" nominal="1e-6" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.fixedStep" valueReference="41" description="step of the fixed-step RK4 solver" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="10.0" nominal="0.0001" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="road.zIn" valueReference="42" description="road height under the wheel when road.profile = input" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.dzIn" valueReference="43" description="rate of road.zIn (used by the contact damping)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.zIn" valueReference="44" description="hull vertical displacement at the pivot when coupling = hullDriven" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.vIn" valueReference="45" description="hull vertical velocity at the pivot when coupling = hullDriven" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.aIn" valueReference="46" description="hull vertical acceleration at the pivot when coupling = hullDriven" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="static.armAngle" valueReference="47" description="static arm angle theta_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="static.gasPressure" valueReference="48" description="absolute gas pressure at theta_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="static.wheelLoad" valueReference="49" description="static wheel load M g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="equiv.stiffness" valueReference="50" description="equivalent vertical wheel rate k_eq at theta_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="equiv.dampingBump" valueReference="51" description="equivalent vertical damping in bump" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="equiv.dampingRebound" valueReference="52" description="equivalent vertical damping in rebound" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="equiv.naturalFrequency" valueReference="53" description="hull natural frequency of the equivalent model, sqrt(k_eq/Ms)/2pi" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="hull.z" valueReference="54" description="hull (sprung mass CG) vertical displacement from static" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hull.v" valueReference="55" description="hull vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hull.a" valueReference="56" description="hull vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="arm.angle" valueReference="57" description="arm angle theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm.angularVelocity" valueReference="58" description="arm angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="59" description="wheel centre vertical displacement from static" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.travel" valueReference="60" description="wheel centre relative to the hull from static, positive in bump" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.length" valueReference="61" description="strut length l" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.velocity" valueReference="62" description="strut velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.gasPressure" valueReference="63" description="absolute gas pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.gasVolume" valueReference="64" description="gas volume" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.force" valueReference="65" description="strut force F_s (gas + damper), positive extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hsu.wheelRate" valueReference="66" description="slope of the static vertical wheel-load curve at the current arm angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="track.force" valueReference="67" description="contact force on the wheel, upward" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="track.inContact" valueReference="68" description="true while the contact force is positive" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="stop.torque" valueReference="69" description="stop torque on the arm, positive in the +theta sense" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="road.z" valueReference="70" description="road height actually applied" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.dz" valueReference="71" description="road rate actually applied" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hull.force" valueReference="72" description="vertical load of the station on the hull at the pivot" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hull.forceX" valueReference="73" description="horizontal load of the station on the hull at the pivot" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hull.moment" valueReference="74" description="moment of the station on the hull about the pivot, nose-up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="ride.aw" valueReference="75" description="hull acceleration weighted with ISO 2631-1 Wk" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.awRms" valueReference="76" description="running r.m.s. of ride.aw since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.vdv" valueReference="77" description="vibration dose value of ride.aw since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="ride.absorbedPower" valueReference="78" description="vertical absorbed power (6-watt criterion), running mean since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.mechanical" valueReference="79" description="kinetic + gravity + gas + contact + stop energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="80" description="work dissipated by the damper, the contact and the stops" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.externalWork" valueReference="81" description="work done on the station by the road (and in hullDriven by the hull)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="state.hull.z" valueReference="82" description="hull displacement from static (held in hullDriven, where hull.zIn is used)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.hull.v" valueReference="83" description="hull velocity (held in hullDriven, where hull.vIn is used)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.arm.angle" valueReference="84" description="arm angle theta (trailingArm; held at the static angle in equivalentVertical)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.arm.angularVelocity" valueReference="85" description="arm angular velocity (trailingArm; held at 0 in equivalentVertical)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.unsprung.z" valueReference="86" description="unsprung displacement z_u (equivalentVertical; held at 0 in trailingArm)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.unsprung.v" valueReference="87" description="unsprung velocity (equivalentVertical; held at 0 in trailingArm)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.dissipated" valueReference="88" description="work dissipated by the damper, the contact and the stops" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.energy.externalWork" valueReference="89" description="work done on the station by the road and, in hullDriven, the hull" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk1.re" valueReference="90" description="Wk filter, mode of the a-v transition H_t, real part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk1.im" valueReference="91" description="Wk filter, mode of H_t, imaginary part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk2.re" valueReference="92" description="Wk filter, mode of the upward step H_s, real part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk2.im" valueReference="93" description="Wk filter, mode of H_s, imaginary part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk3.re" valueReference="94" description="Wk filter, mode of the high-pass band limit H_h, real part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk3.im" valueReference="95" description="Wk filter, mode of H_h, imaginary part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk4.re" valueReference="96" description="Wk filter, mode of the low-pass band limit H_l (100 Hz), real part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.wk4.im" valueReference="97" description="Wk filter, mode of H_l, imaginary part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.ap1" valueReference="98" description="absorbed-power filter, real mode (s + 63)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.ap2.re" valueReference="99" description="absorbed-power filter, mode of s^2 + 24 s + 750, real part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.ap2.im" valueReference="100" description="absorbed-power filter, mode of s^2 + 24 s + 750, imaginary part" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.aw2Integral" valueReference="101" description="integral of ride.aw squared" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.aw4Integral" valueReference="102" description="integral of ride.aw to the fourth power" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s7" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.ride.ap2Integral" valueReference="103" description="integral of the absorbed-power filter&apos;s output squared" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="hull.force0" valueReference="104" description="hull.force at zero pivot acceleration: hull.force = hull.force0 + hull.forceSlope * hull.aIn (no direct feedthrough)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hull.forceX0" valueReference="105" description="hull.forceX at zero pivot acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hull.moment0" valueReference="106" description="hull.moment at zero pivot acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hull.forceSlope" valueReference="107" description="derivative of hull.force with respect to the pivot&apos;s vertical acceleration (the arm and wheel inertia the hull feels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="hull.forceXSlope" valueReference="108" description="derivative of hull.forceX with respect to the pivot&apos;s vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="hull.momentSlope" valueReference="109" description="derivative of hull.moment with respect to the pivot&apos;s vertical acceleration (0: the moment is the strut&apos;s and the stop&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rmsElevation" valueReference="110" description="random road: RMS elevation of its wavelengths up to 60 ft (18.288 m); &gt; 0 rescales the ISO 8608 spectrum to it and road.isoClass is ignored; 0 keeps the class" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.envelope" valueReference="111" description="the contact follows the geometric envelope of the road wheel (a disc of radius wheel.radius) over the profile rather than the point under its centre; halfRound always uses it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.hull.z)" valueReference="112" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.hull.v)" valueReference="113" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.arm.angle)" valueReference="114" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.arm.angularVelocity)" valueReference="115" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.unsprung.z)" valueReference="116" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.unsprung.v)" valueReference="117" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.dissipated)" valueReference="118" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.energy.externalWork)" valueReference="119" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk1.re)" valueReference="120" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk1.im)" valueReference="121" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk2.re)" valueReference="122" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk2.im)" valueReference="123" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk3.re)" valueReference="124" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk3.im)" valueReference="125" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk4.re)" valueReference="126" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.wk4.im)" valueReference="127" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="98"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.ap1)" valueReference="128" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="99"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.ap2.re)" valueReference="129" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.ap2.im)" valueReference="130" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.aw2Integral)" valueReference="131" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.aw4Integral)" valueReference="132" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="m4/s8" derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ride.ap2Integral)" valueReference="133" description="derivative of the continuous state" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="coupling.order" valueReference="134" description="coupling = hullDriven: the pivot&apos;s acceleration over a communication step; 1 holds hull.aIn (first order in the step), 2 extends it linearly, along the input derivative the importer gives where it gives one, otherwise through its values at the last two communication points (second order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.track" valueReference="135" description="random road on two tracks: 1 = the left track (the reference), 2 = the right track, road.trackSpacing to its right, whose profile is coherent with the left&apos;s as on an isotropic surface" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.trackSpacing" valueReference="136" description="random road on two tracks: the lateral distance between the tracks&apos; centre lines; 0 puts both on one profile" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="55" dependencies="45 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="43 44 45 46 47 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="45 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="45 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="43 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="43 44 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="43 44 45 46 47 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="43 44 45 46 47 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="43 44 45 46 47 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="43 44 45 46 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="113" dependencies="84" dependenciesKind="dependent"/>
      <Unknown index="114" dependencies="43 44 45 46 47 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="43 44 45 46 47 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="118" dependencies="43 44 45 46 47 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="43 44 45 46 47 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="43 44 45 46 47 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="43 44 45 46 47 83 84 85 86 87 88 91 92" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="43 44 45 46 47 83 84 85 86 87 88 91 92" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="43 44 45 46 47 83 84 85 86 87 88 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="43 44 45 46 47 83 84 85 86 87 88 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="43 44 45 46 47 83 84 85 86 87 88 95 96" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="43 44 45 46 47 83 84 85 86 87 88 95 96" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="43 44 45 46 47 83 84 85 86 87 88 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="43 44 45 46 47 83 84 85 86 87 88 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="43 44 45 46 47 83 84 85 86 87 88 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="43 44 45 46 47 83 84 85 86 87 88 100 101" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="43 44 45 46 47 83 84 85 86 87 88 100 101" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="99 100 101" dependenciesKind="dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 111 112 135 136 137"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 111 112 135 136 137"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 111 112 135 136 137"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 111 112 135 136 137"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
