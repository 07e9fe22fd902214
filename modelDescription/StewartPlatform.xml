<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartPlatform"
  guid="{9f836143-6f89-8303-b226-9bd85f3d8dab}"
  description="Semi-regular Stewart platform under computed-torque trajectory tracking (Anwar &amp; Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi2 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="3">
  <ModelExchange
    modelIdentifier="StewartPlatform"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="StewartPlatform"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ControlMode" description="Which generalized forces the controller may use (docs/model.md, &quot;Control modes&quot;)">
      <Enumeration>
        <Item name="actuated" value="1" description="Only the six prismatic joints are driven"/>
        <Item name="eq17" value="2" description="Eq 17 as printed: B^# of the inertial part, C q&apos; + G added in full"/>
        <Item name="min_norm" value="3" description="The minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Formulation" description="Which equations of motion the plant integrates">
      <Enumeration>
        <Item name="reduced" value="1" description="6 platform coordinates"/>
        <Item name="paper" value="2" description="The paper&apos;s 18 coordinates with 12 loop closures"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrajectorySource" description="What the controller tracks">
      <Enumeration>
        <Item name="cubic" value="1" description="The built-in cubic path (trajectory.*)"/>
        <Item name="target" value="2" description="The target inputs (target.*, target_rate.*, target_acc.*)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages with status fmi2Error or fmi2Fatal (always sent)"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always sent when a run ends)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (always sent)"/>
    <Category name="logAll" description="All messages, including information"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="geometry.r_b"
      valueReference="0"
      description="Base radius r_b"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.0" unit="m" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="geometry.r_t"
      valueReference="1"
      description="Platform radius r_t"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.5803" unit="m" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="geometry.gamma_b"
      valueReference="2"
      description="Half the angular separation of a base pair"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2985" unit="rad" min="5e-7" max="1.0471970511965978"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="geometry.gamma_t"
      valueReference="3"
      description="Half the angular separation of a platform pair"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.6573" unit="rad" min="5e-7" max="1.0471970511965978"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="platform.mass"
      valueReference="4"
      description="Platform mass"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="24.5846" unit="kg" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="platform.Ixx"
      valueReference="5"
      description="Platform inertia about its centre, platform x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.7249" unit="kg.m2" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="platform.Iyy"
      valueReference="6"
      description="Platform inertia about its centre, platform y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.7249" unit="kg.m2" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="platform.Izz"
      valueReference="7"
      description="Platform inertia about its centre, platform z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="3.4494" unit="kg.m2" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="leg.lower.mass"
      valueReference="8"
      description="Mass of the lower leg part (moves with the U-joint)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.31437" unit="kg" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="leg.lower.com"
      valueReference="9"
      description="Centre of mass of the lower part, from the base joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.5" unit="m" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="leg.lower.Ixx"
      valueReference="10"
      description="Lower part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.193273" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="leg.lower.Iyy"
      valueReference="11"
      description="Lower part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.193273" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="leg.lower.Izz"
      valueReference="12"
      description="Lower part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.000817263" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="leg.upper.mass"
      valueReference="13"
      description="Mass of the upper leg part (slides with the platform joint)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="11.3404" unit="kg" min="1e-12" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="leg.upper.com"
      valueReference="14"
      description="Centre of mass of the upper part, below the top joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.75" unit="m" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="leg.upper.Ixx"
      valueReference="15"
      description="Upper part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.12719" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="leg.upper.Iyy"
      valueReference="16"
      description="Upper part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.12719" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="leg.upper.Izz"
      valueReference="17"
      description="Upper part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0017365" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="gravity"
      valueReference="18"
      description="Gravity along -z of the base frame"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="9.81" unit="m/s2" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="leg.stroke.min"
      valueReference="19"
      description="Shortest leg length; a leg reaching it ends the run (fmi2Discard, terminated)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.55" unit="m" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="leg.stroke.max"
      valueReference="20"
      description="Longest leg length; a leg reaching it ends the run (fmi2Discard, terminated)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.4" unit="m" min="1e-6" max="1000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="leg.velocity.max"
      valueReference="21"
      description="Largest leg extension rate |dl/dt|; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m/s" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="mrp.x"
      valueReference="22"
      description="Motion reference point in the platform frame: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="mrp.y"
      valueReference="23"
      description="Motion reference point in the platform frame: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="mrp.z"
      valueReference="24"
      description="Motion reference point in the platform frame: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="trajectory.start.x"
      valueReference="25"
      description="Start pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="trajectory.start.y"
      valueReference="26"
      description="Start pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="trajectory.start.z"
      valueReference="27"
      description="Start pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="trajectory.start.c1"
      valueReference="28"
      description="Start pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2056" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="trajectory.start.c2"
      valueReference="29"
      description="Start pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3408" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="trajectory.start.c3"
      valueReference="30"
      description="Start pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.576" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="trajectory.end.x"
      valueReference="31"
      description="End pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="trajectory.end.y"
      valueReference="32"
      description="End pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="trajectory.end.z"
      valueReference="33"
      description="End pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="trajectory.end.c1"
      valueReference="34"
      description="End pose: Rodrigues parameter c1 (the paper&apos;s end pose: 0.4)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3028" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="trajectory.end.c2"
      valueReference="35"
      description="End pose: Rodrigues parameter c2 (the paper&apos;s end pose: 0.6)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.4704" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="trajectory.end.c3"
      valueReference="36"
      description="End pose: Rodrigues parameter c3 (the paper&apos;s end pose: 0.9)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.738" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="trajectory.duration"
      valueReference="37"
      description="Duration t_f of the cubic path (1 s fast, 2 s slow)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.0" unit="s" min="1e-6" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="initial.offset.x"
      valueReference="38"
      description="Actual pose at t = 0 minus the path&apos;s start: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="initial.offset.y"
      valueReference="39"
      description="Actual pose at t = 0 minus the path&apos;s start: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="initial.offset.z"
      valueReference="40"
      description="Actual pose at t = 0 minus the path&apos;s start: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="initial.offset.c1"
      valueReference="41"
      description="Actual pose at t = 0 minus the path&apos;s start: c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="initial.offset.c2"
      valueReference="42"
      description="Actual pose at t = 0 minus the path&apos;s start: c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="initial.offset.c3"
      valueReference="43"
      description="Actual pose at t = 0 minus the path&apos;s start: c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="control.kp"
      valueReference="44"
      description="Proportional gain, K_p = kp I (eq 23)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2000.0" unit="1/s2" min="1e-12" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="control.kv"
      valueReference="45"
      description="Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="89.44271909999159" unit="1/s" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="control.mode"
      valueReference="46"
      description="1 = actuated (only the six prismatic joints are driven), 2 = eq 17 as printed (B^# of the inertial part, C q&apos; + G added in full), 3 = the minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="ControlMode" start="1" min="1" max="3"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="model.formulation"
      valueReference="47"
      description="1 = reduced (6 platform coordinates), 2 = the paper&apos;s 18 coordinates with 12 loop closures"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="Formulation" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="control.force_limit"
      valueReference="48"
      description="Leg force saturation; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="N" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="control.sample_period"
      valueReference="49"
      description="Control sample period (zero-order hold); 0 = continuous, else at least 1e-6 s"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="s" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="pose.x"
      valueReference="50"
      description="Platform pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="pose.y"
      valueReference="51"
      description="Platform pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="pose.z"
      valueReference="52"
      description="Platform pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="pose.c1"
      valueReference="53"
      description="Platform pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="pose.c2"
      valueReference="54"
      description="Platform pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="pose.c3"
      valueReference="55"
      description="Platform pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="reference.x"
      valueReference="56"
      description="Planned pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="reference.y"
      valueReference="57"
      description="Planned pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="reference.z"
      valueReference="58"
      description="Planned pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="reference.c1"
      valueReference="59"
      description="Planned pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="reference.c2"
      valueReference="60"
      description="Planned pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="reference.c3"
      valueReference="61"
      description="Planned pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="leg[1].length"
      valueReference="62"
      description="Length of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="leg[2].length"
      valueReference="63"
      description="Length of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="leg[3].length"
      valueReference="64"
      description="Length of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="leg[4].length"
      valueReference="65"
      description="Length of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="leg[5].length"
      valueReference="66"
      description="Length of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="leg[6].length"
      valueReference="67"
      description="Length of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="leg[1].force"
      valueReference="68"
      description="Actuator force in leg 1, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="leg[2].force"
      valueReference="69"
      description="Actuator force in leg 2, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="leg[3].force"
      valueReference="70"
      description="Actuator force in leg 3, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="leg[4].force"
      valueReference="71"
      description="Actuator force in leg 4, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="leg[5].force"
      valueReference="72"
      description="Actuator force in leg 5, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="leg[6].force"
      valueReference="73"
      description="Actuator force in leg 6, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="error.position"
      valueReference="74"
      description="Tracking error |p - p_ref|"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="error.orientation"
      valueReference="75"
      description="Rotation angle of R_ref^T R"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="error.p1_x"
      valueReference="76"
      description="x error of leg 1&apos;s top joint (the paper&apos;s Fig. 4d)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="effort.passive"
      valueReference="77"
      description="Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="jacobian.condition"
      valueReference="78"
      description="Condition number of the 6x6 leg Jacobian"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="constraint.residual"
      valueReference="79"
      description="Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="pose_rate.x"
      valueReference="80"
      description="Time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="51"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="pose_rate.y"
      valueReference="81"
      description="Time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="52"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="pose_rate.z"
      valueReference="82"
      description="Time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="53"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="pose_rate.c1"
      valueReference="83"
      description="Time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="54"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="pose_rate.c2"
      valueReference="84"
      description="Time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="55"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="pose_rate.c3"
      valueReference="85"
      description="Time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="56"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="pose_acc.x"
      valueReference="86"
      description="Second time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="81"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="pose_acc.y"
      valueReference="87"
      description="Second time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="82"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="pose_acc.z"
      valueReference="88"
      description="Second time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="83"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="pose_acc.c1"
      valueReference="89"
      description="Second time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="84"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="pose_acc.c2"
      valueReference="90"
      description="Second time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="85"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="pose_acc.c3"
      valueReference="91"
      description="Second time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="86"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="stroke.margin"
      valueReference="92"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="mrp.specific_force.x"
      valueReference="93"
      description="Specific force R^T (a - g) at the motion reference point, platform x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="mrp.specific_force.y"
      valueReference="94"
      description="Specific force R^T (a - g) at the motion reference point, platform y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="mrp.specific_force.z"
      valueReference="95"
      description="Specific force R^T (a - g) at the motion reference point, platform z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="platform.omega.x"
      valueReference="96"
      description="Angular velocity in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="platform.omega.y"
      valueReference="97"
      description="Angular velocity in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="platform.omega.z"
      valueReference="98"
      description="Angular velocity in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable
      name="platform.alpha.x"
      valueReference="99"
      description="Angular acceleration in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable
      name="platform.alpha.y"
      valueReference="100"
      description="Angular acceleration in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable
      name="platform.alpha.z"
      valueReference="101"
      description="Angular acceleration in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable
      name="payload.mass"
      valueReference="102"
      description="Mass of a rigid payload fixed to the platform; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable
      name="payload.com.x"
      valueReference="103"
      description="Payload centre of mass in the platform frame, from the platform centre: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable
      name="payload.com.y"
      valueReference="104"
      description="Payload centre of mass in the platform frame, from the platform centre: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable
      name="payload.com.z"
      valueReference="105"
      description="Payload centre of mass in the platform frame, from the platform centre: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable
      name="payload.Ixx"
      valueReference="106"
      description="Payload inertia tensor about its centre of mass, platform frame: xx"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable
      name="payload.Iyy"
      valueReference="107"
      description="Payload inertia tensor about its centre of mass, platform frame: yy"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable
      name="payload.Izz"
      valueReference="108"
      description="Payload inertia tensor about its centre of mass, platform frame: zz"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable
      name="payload.Ixy"
      valueReference="109"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xy (= yx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable
      name="payload.Ixz"
      valueReference="110"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xz (= zx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable
      name="payload.Iyz"
      valueReference="111"
      description="Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable
      name="trajectory.source"
      valueReference="112"
      description="1 = the built-in cubic path, 2 = the target inputs (target.*, target_rate.*, target_acc.*)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="TrajectorySource" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable
      name="control.payload_known"
      valueReference="113"
      description="The controller&apos;s model includes the payload (false: the PD alone holds it)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable
      name="control.wrench_feedforward"
      valueReference="114"
      description="The controller feeds the external wrench forward (false: the PD alone holds it)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable
      name="target.x"
      valueReference="115"
      description="External target (trajectory.source = 2): platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable
      name="target.y"
      valueReference="116"
      description="External target (trajectory.source = 2): platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable
      name="target.z"
      valueReference="117"
      description="External target (trajectory.source = 2): platform centre z"
      causality="input"
      variability="continuous">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable
      name="target.c1"
      valueReference="118"
      description="External target (trajectory.source = 2): Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.2056" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable
      name="target.c2"
      valueReference="119"
      description="External target (trajectory.source = 2): Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.3408" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable
      name="target.c3"
      valueReference="120"
      description="External target (trajectory.source = 2): Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.576" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable
      name="target_rate.x"
      valueReference="121"
      description="Time derivative of the target: platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable
      name="target_rate.y"
      valueReference="122"
      description="Time derivative of the target: platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable
      name="target_rate.z"
      valueReference="123"
      description="Time derivative of the target: platform centre z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable
      name="target_rate.c1"
      valueReference="124"
      description="Time derivative of the target: Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable
      name="target_rate.c2"
      valueReference="125"
      description="Time derivative of the target: Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable
      name="target_rate.c3"
      valueReference="126"
      description="Time derivative of the target: Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable
      name="target_acc.x"
      valueReference="127"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable
      name="target_acc.y"
      valueReference="128"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable
      name="target_acc.z"
      valueReference="129"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable
      name="target_acc.c1"
      valueReference="130"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable
      name="target_acc.c2"
      valueReference="131"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable
      name="target_acc.c3"
      valueReference="132"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable
      name="payload.force.x"
      valueReference="133"
      description="External force on the platform at its centre, base frame: x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable
      name="payload.force.y"
      valueReference="134"
      description="External force on the platform at its centre, base frame: y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable
      name="payload.force.z"
      valueReference="135"
      description="External force on the platform at its centre, base frame: z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable
      name="payload.moment.x"
      valueReference="136"
      description="External moment on the platform about its centre, base frame: x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable
      name="payload.moment.y"
      valueReference="137"
      description="External moment on the platform about its centre, base frame: y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable
      name="payload.moment.z"
      valueReference="138"
      description="External moment on the platform about its centre, base frame: z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="51" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="51 52 53 54 55 56 81 82 83 84 85 86 116 117 118 119 120 121" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="51 52 53 54 55 56 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
    </Outputs>
    <Derivatives>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
