<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartPlatform"
  guid="{19bcf099-c948-8b60-9418-e7e92ff3a511}"
  description="Semi-regular Stewart platform under computed-torque trajectory tracking (Anwar &amp; Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics"
  author="SRSPM contributors"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi2 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="1">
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages with status fmi2Error or fmi2Fatal (always sent)"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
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
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="geometry.r_t"
      valueReference="1"
      description="Platform radius r_t"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.5803" unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="geometry.gamma_b"
      valueReference="2"
      description="Half the angular separation of a base pair"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2985" unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="geometry.gamma_t"
      valueReference="3"
      description="Half the angular separation of a platform pair"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.6573" unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="platform.mass"
      valueReference="4"
      description="Platform mass"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="24.5846" unit="kg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="platform.Ixx"
      valueReference="5"
      description="Platform inertia about its centre, platform x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.7249" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="platform.Iyy"
      valueReference="6"
      description="Platform inertia about its centre, platform y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.7249" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="platform.Izz"
      valueReference="7"
      description="Platform inertia about its centre, platform z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="3.4494" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="leg.lower.mass"
      valueReference="8"
      description="Mass of the lower leg part (moves with the U-joint)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.31437" unit="kg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="leg.lower.com"
      valueReference="9"
      description="Centre of mass of the lower part, from the base joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="leg.lower.Ixx"
      valueReference="10"
      description="Lower part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.193273" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="leg.lower.Iyy"
      valueReference="11"
      description="Lower part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.193273" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="leg.lower.Izz"
      valueReference="12"
      description="Lower part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.000817263" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="leg.upper.mass"
      valueReference="13"
      description="Mass of the upper leg part (slides with the platform joint)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="11.3404" unit="kg"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="leg.upper.com"
      valueReference="14"
      description="Centre of mass of the upper part, below the top joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.75" unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="leg.upper.Ixx"
      valueReference="15"
      description="Upper part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.12719" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="leg.upper.Iyy"
      valueReference="16"
      description="Upper part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2.12719" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="leg.upper.Izz"
      valueReference="17"
      description="Upper part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0017365" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="gravity"
      valueReference="18"
      description="Gravity along -z of the base frame"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="trajectory.start.x"
      valueReference="19"
      description="Start pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="trajectory.start.y"
      valueReference="20"
      description="Start pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="trajectory.start.z"
      valueReference="21"
      description="Start pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="trajectory.start.c1"
      valueReference="22"
      description="Start pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2056"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="trajectory.start.c2"
      valueReference="23"
      description="Start pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3408"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="trajectory.start.c3"
      valueReference="24"
      description="Start pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.576"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="trajectory.end.x"
      valueReference="25"
      description="End pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="trajectory.end.y"
      valueReference="26"
      description="End pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="trajectory.end.z"
      valueReference="27"
      description="End pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="trajectory.end.c1"
      valueReference="28"
      description="End pose: Rodrigues parameter c1 (the paper&apos;s end pose: 0.4)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3028"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="trajectory.end.c2"
      valueReference="29"
      description="End pose: Rodrigues parameter c2 (the paper&apos;s end pose: 0.6)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.4704"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="trajectory.end.c3"
      valueReference="30"
      description="End pose: Rodrigues parameter c3 (the paper&apos;s end pose: 0.9)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.738"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="trajectory.duration"
      valueReference="31"
      description="Duration t_f of the cubic path (1 s fast, 2 s slow)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.0" unit="s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="initial.offset.x"
      valueReference="32"
      description="Actual pose at t = 0 minus the path&apos;s start: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="initial.offset.y"
      valueReference="33"
      description="Actual pose at t = 0 minus the path&apos;s start: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="initial.offset.z"
      valueReference="34"
      description="Actual pose at t = 0 minus the path&apos;s start: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="initial.offset.c1"
      valueReference="35"
      description="Actual pose at t = 0 minus the path&apos;s start: c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="initial.offset.c2"
      valueReference="36"
      description="Actual pose at t = 0 minus the path&apos;s start: c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="initial.offset.c3"
      valueReference="37"
      description="Actual pose at t = 0 minus the path&apos;s start: c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="control.kp"
      valueReference="38"
      description="Proportional gain, K_p = kp I (eq 23)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2000.0" unit="1/s2"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="control.kv"
      valueReference="39"
      description="Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="89.44271909999159" unit="1/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="control.mode"
      valueReference="40"
      description="1 = actuated (only the six prismatic joints are driven), 2 = eq 17 as printed (B^# of the inertial part, C q&apos; + G added in full), 3 = the minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="model.formulation"
      valueReference="41"
      description="1 = reduced (6 platform coordinates), 2 = the paper&apos;s 18 coordinates with 12 loop closures"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="control.force_limit"
      valueReference="42"
      description="Leg force saturation; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="control.sample_period"
      valueReference="43"
      description="Control sample period (zero-order hold); 0 = continuous"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="s" min="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="pose.x"
      valueReference="44"
      description="Platform pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="pose.y"
      valueReference="45"
      description="Platform pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="pose.z"
      valueReference="46"
      description="Platform pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="pose.c1"
      valueReference="47"
      description="Platform pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="pose.c2"
      valueReference="48"
      description="Platform pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="pose.c3"
      valueReference="49"
      description="Platform pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="reference.x"
      valueReference="50"
      description="Planned pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="reference.y"
      valueReference="51"
      description="Planned pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="reference.z"
      valueReference="52"
      description="Planned pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="reference.c1"
      valueReference="53"
      description="Planned pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="reference.c2"
      valueReference="54"
      description="Planned pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="reference.c3"
      valueReference="55"
      description="Planned pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="leg[1].length"
      valueReference="56"
      description="Length of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="leg[2].length"
      valueReference="57"
      description="Length of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="leg[3].length"
      valueReference="58"
      description="Length of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="leg[4].length"
      valueReference="59"
      description="Length of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="leg[5].length"
      valueReference="60"
      description="Length of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="leg[6].length"
      valueReference="61"
      description="Length of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="leg[1].force"
      valueReference="62"
      description="Actuator force in leg 1, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="leg[2].force"
      valueReference="63"
      description="Actuator force in leg 2, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="leg[3].force"
      valueReference="64"
      description="Actuator force in leg 3, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="leg[4].force"
      valueReference="65"
      description="Actuator force in leg 4, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="leg[5].force"
      valueReference="66"
      description="Actuator force in leg 5, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="leg[6].force"
      valueReference="67"
      description="Actuator force in leg 6, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="error.position"
      valueReference="68"
      description="Tracking error |p - p_ref|"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="error.orientation"
      valueReference="69"
      description="Rotation angle of R_ref^T R"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="error.p1_x"
      valueReference="70"
      description="x error of leg 1&apos;s top joint (the paper&apos;s Fig. 4d)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="effort.passive"
      valueReference="71"
      description="Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="jacobian.condition"
      valueReference="72"
      description="Condition number of the 6x6 leg Jacobian"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="constraint.residual"
      valueReference="73"
      description="Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="pose_rate.x"
      valueReference="74"
      description="Time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="pose_rate.y"
      valueReference="75"
      description="Time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="pose_rate.z"
      valueReference="76"
      description="Time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="pose_rate.c1"
      valueReference="77"
      description="Time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="48"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="pose_rate.c2"
      valueReference="78"
      description="Time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="49"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="pose_rate.c3"
      valueReference="79"
      description="Time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="50"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="pose_acc.x"
      valueReference="80"
      description="Second time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="75"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="pose_acc.y"
      valueReference="81"
      description="Second time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="76"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="pose_acc.z"
      valueReference="82"
      description="Second time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="77"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="pose_acc.c1"
      valueReference="83"
      description="Second time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="78"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="pose_acc.c2"
      valueReference="84"
      description="Second time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="79"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="pose_acc.c3"
      valueReference="85"
      description="Second time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="80"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="45 46 47 48 49 50 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
    </Outputs>
    <Derivatives>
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
    </Derivatives>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
