<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="StewartPlatform"
  instantiationToken="9f836143-6f89-8303-b226-9bd85f3d8dab"
  description="Semi-regular Stewart platform under computed-torque trajectory tracking (Anwar &amp; Bandyopadhyay): cubic path, PD with feedback linearisation, constrained-Lagrangian or reduced dynamics"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi3 0.2.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="StewartPlatform"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    needsCompletedIntegratorStep="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="StewartPlatform"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="ControlMode" description="Which generalized forces the controller may use (docs/model.md, &quot;Control modes&quot;)">
      <Item name="actuated" value="1" description="Only the six prismatic joints are driven"/>
      <Item name="eq17" value="2" description="Eq 17 as printed: B^# of the inertial part, C q&apos; + G added in full"/>
      <Item name="min_norm" value="3" description="The minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)"/>
    </EnumerationType>
    <EnumerationType name="Formulation" description="Which equations of motion the plant integrates">
      <Item name="reduced" value="1" description="6 platform coordinates"/>
      <Item name="paper" value="2" description="The paper&apos;s 18 coordinates with 12 loop closures"/>
    </EnumerationType>
    <EnumerationType name="TrajectorySource" description="What the controller tracks">
      <Item name="cubic" value="1" description="The built-in cubic path (trajectory.*)"/>
      <Item name="target" value="2" description="The target inputs (target.*, target_rate.*, target_acc.*)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages with status fmi3Error or fmi3Fatal (always sent)"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning (always sent when a run ends)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (always sent)"/>
    <Category name="logAll" description="All messages, including information"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64
      name="geometry.r_b"
      valueReference="0"
      description="Base radius r_b"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="1e-6"
      max="1000.0"
      start="1.0"/>
    <Float64
      name="geometry.r_t"
      valueReference="1"
      description="Platform radius r_t"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="1e-6"
      max="1000.0"
      start="0.5803"/>
    <Float64
      name="geometry.gamma_b"
      valueReference="2"
      description="Half the angular separation of a base pair"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad"
      min="5e-7"
      max="1.0471970511965978"
      start="0.2985"/>
    <Float64
      name="geometry.gamma_t"
      valueReference="3"
      description="Half the angular separation of a platform pair"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad"
      min="5e-7"
      max="1.0471970511965978"
      start="0.6573"/>
    <Float64
      name="platform.mass"
      valueReference="4"
      description="Platform mass"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg"
      min="1e-12"
      max="1000000.0"
      start="24.5846"/>
    <Float64
      name="platform.Ixx"
      valueReference="5"
      description="Platform inertia about its centre, platform x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="1e-12"
      max="1000000.0"
      start="1.7249"/>
    <Float64
      name="platform.Iyy"
      valueReference="6"
      description="Platform inertia about its centre, platform y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="1e-12"
      max="1000000.0"
      start="1.7249"/>
    <Float64
      name="platform.Izz"
      valueReference="7"
      description="Platform inertia about its centre, platform z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="1e-12"
      max="1000000.0"
      start="3.4494"/>
    <Float64
      name="leg.lower.mass"
      valueReference="8"
      description="Mass of the lower leg part (moves with the U-joint)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg"
      min="1e-12"
      max="1000000.0"
      start="2.31437"/>
    <Float64
      name="leg.lower.com"
      valueReference="9"
      description="Centre of mass of the lower part, from the base joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="0.0"
      max="1000.0"
      start="0.5"/>
    <Float64
      name="leg.lower.Ixx"
      valueReference="10"
      description="Lower part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.193273"/>
    <Float64
      name="leg.lower.Iyy"
      valueReference="11"
      description="Lower part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.193273"/>
    <Float64
      name="leg.lower.Izz"
      valueReference="12"
      description="Lower part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.000817263"/>
    <Float64
      name="leg.upper.mass"
      valueReference="13"
      description="Mass of the upper leg part (slides with the platform joint)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg"
      min="1e-12"
      max="1000000.0"
      start="11.3404"/>
    <Float64
      name="leg.upper.com"
      valueReference="14"
      description="Centre of mass of the upper part, below the top joint along the leg"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="0.0"
      max="1000.0"
      start="0.75"/>
    <Float64
      name="leg.upper.Ixx"
      valueReference="15"
      description="Upper part inertia about its centre, leg x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="2.12719"/>
    <Float64
      name="leg.upper.Iyy"
      valueReference="16"
      description="Upper part inertia about its centre, leg y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="2.12719"/>
    <Float64
      name="leg.upper.Izz"
      valueReference="17"
      description="Upper part inertia about its centre, leg axis"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.0017365"/>
    <Float64
      name="gravity"
      valueReference="18"
      description="Gravity along -z of the base frame"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m/s2"
      min="-1000.0"
      max="1000.0"
      start="9.81"/>
    <Float64
      name="leg.stroke.min"
      valueReference="19"
      description="Shortest leg length; a leg reaching it ends the run (fmi2Discard, terminated)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="1e-6"
      max="1000.0"
      start="1.55"/>
    <Float64
      name="leg.stroke.max"
      valueReference="20"
      description="Longest leg length; a leg reaching it ends the run (fmi2Discard, terminated)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="1e-6"
      max="1000.0"
      start="2.4"/>
    <Float64
      name="leg.velocity.max"
      valueReference="21"
      description="Largest leg extension rate |dl/dt|; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m/s"
      min="0.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="mrp.x"
      valueReference="22"
      description="Motion reference point in the platform frame: x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="mrp.y"
      valueReference="23"
      description="Motion reference point in the platform frame: y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="mrp.z"
      valueReference="24"
      description="Motion reference point in the platform frame: z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="trajectory.start.x"
      valueReference="25"
      description="Start pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.352"/>
    <Float64
      name="trajectory.start.y"
      valueReference="26"
      description="Start pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.704"/>
    <Float64
      name="trajectory.start.z"
      valueReference="27"
      description="Start pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="1.704"/>
    <Float64
      name="trajectory.start.c1"
      valueReference="28"
      description="Start pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.2056"/>
    <Float64
      name="trajectory.start.c2"
      valueReference="29"
      description="Start pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.3408"/>
    <Float64
      name="trajectory.start.c3"
      valueReference="30"
      description="Start pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.576"/>
    <Float64
      name="trajectory.end.x"
      valueReference="31"
      description="End pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.352"/>
    <Float64
      name="trajectory.end.y"
      valueReference="32"
      description="End pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.704"/>
    <Float64
      name="trajectory.end.z"
      valueReference="33"
      description="End pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="1.704"/>
    <Float64
      name="trajectory.end.c1"
      valueReference="34"
      description="End pose: Rodrigues parameter c1 (the paper&apos;s end pose: 0.4)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.3028"/>
    <Float64
      name="trajectory.end.c2"
      valueReference="35"
      description="End pose: Rodrigues parameter c2 (the paper&apos;s end pose: 0.6)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.4704"/>
    <Float64
      name="trajectory.end.c3"
      valueReference="36"
      description="End pose: Rodrigues parameter c3 (the paper&apos;s end pose: 0.9)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.738"/>
    <Float64
      name="trajectory.duration"
      valueReference="37"
      description="Duration t_f of the cubic path (1 s fast, 2 s slow)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="1e-6"
      max="1000000000.0"
      start="1.0"/>
    <Float64
      name="initial.offset.x"
      valueReference="38"
      description="Actual pose at t = 0 minus the path&apos;s start: x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="initial.offset.y"
      valueReference="39"
      description="Actual pose at t = 0 minus the path&apos;s start: y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="initial.offset.z"
      valueReference="40"
      description="Actual pose at t = 0 minus the path&apos;s start: z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="initial.offset.c1"
      valueReference="41"
      description="Actual pose at t = 0 minus the path&apos;s start: c1"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="initial.offset.c2"
      valueReference="42"
      description="Actual pose at t = 0 minus the path&apos;s start: c2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="initial.offset.c3"
      valueReference="43"
      description="Actual pose at t = 0 minus the path&apos;s start: c3"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="control.kp"
      valueReference="44"
      description="Proportional gain, K_p = kp I (eq 23)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s2"
      min="1e-12"
      max="1000000000.0"
      start="2000.0"/>
    <Float64
      name="control.kv"
      valueReference="45"
      description="Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s"
      min="0.0"
      max="1000000000.0"
      start="89.44271909999159"/>
    <Enumeration
      name="control.mode"
      valueReference="46"
      declaredType="ControlMode"
      description="1 = actuated (only the six prismatic joints are driven), 2 = eq 17 as printed (B^# of the inertial part, C q&apos; + G added in full), 3 = the minimum-norm F over all 18 coordinates (argmin |F| subject to eq 18)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="1"
      max="3"
      start="1"/>
    <Enumeration
      name="model.formulation"
      valueReference="47"
      declaredType="Formulation"
      description="1 = reduced (6 platform coordinates), 2 = the paper&apos;s 18 coordinates with 12 loop closures"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="1"
      max="2"
      start="1"/>
    <Float64
      name="control.force_limit"
      valueReference="48"
      description="Leg force saturation; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="N"
      min="0.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="control.sample_period"
      valueReference="49"
      description="Control sample period (zero-order hold); 0 = continuous, else at least 1e-6 s"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="pose.x"
      valueReference="50"
      description="Platform pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.y"
      valueReference="51"
      description="Platform pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.z"
      valueReference="52"
      description="Platform pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.c1"
      valueReference="53"
      description="Platform pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose.c2"
      valueReference="54"
      description="Platform pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose.c3"
      valueReference="55"
      description="Platform pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="reference.x"
      valueReference="56"
      description="Planned pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="reference.y"
      valueReference="57"
      description="Planned pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="reference.z"
      valueReference="58"
      description="Planned pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="reference.c1"
      valueReference="59"
      description="Planned pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="reference.c2"
      valueReference="60"
      description="Planned pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="reference.c3"
      valueReference="61"
      description="Planned pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="leg[1].length"
      valueReference="62"
      description="Length of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[2].length"
      valueReference="63"
      description="Length of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[3].length"
      valueReference="64"
      description="Length of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[4].length"
      valueReference="65"
      description="Length of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[5].length"
      valueReference="66"
      description="Length of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[6].length"
      valueReference="67"
      description="Length of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[1].force"
      valueReference="68"
      description="Actuator force in leg 1, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="leg[2].force"
      valueReference="69"
      description="Actuator force in leg 2, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="leg[3].force"
      valueReference="70"
      description="Actuator force in leg 3, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="leg[4].force"
      valueReference="71"
      description="Actuator force in leg 4, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="leg[5].force"
      valueReference="72"
      description="Actuator force in leg 5, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="leg[6].force"
      valueReference="73"
      description="Actuator force in leg 6, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="error.position"
      valueReference="74"
      description="Tracking error |p - p_ref|"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="error.orientation"
      valueReference="75"
      description="Rotation angle of R_ref^T R"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad"/>
    <Float64
      name="error.p1_x"
      valueReference="76"
      description="x error of leg 1&apos;s top joint (the paper&apos;s Fig. 4d)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="effort.passive"
      valueReference="77"
      description="Norm of the generalized force on the 12 passive U-joint coordinates (N.m; zero in actuated mode)"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="jacobian.condition"
      valueReference="78"
      description="Condition number of the 6x6 leg Jacobian"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="constraint.residual"
      valueReference="79"
      description="Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose_rate.x"
      valueReference="80"
      description="Time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="50"/>
    <Float64
      name="pose_rate.y"
      valueReference="81"
      description="Time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="51"/>
    <Float64
      name="pose_rate.z"
      valueReference="82"
      description="Time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="52"/>
    <Float64
      name="pose_rate.c1"
      valueReference="83"
      description="Time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="53"/>
    <Float64
      name="pose_rate.c2"
      valueReference="84"
      description="Time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="54"/>
    <Float64
      name="pose_rate.c3"
      valueReference="85"
      description="Time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="55"/>
    <Float64
      name="pose_acc.x"
      valueReference="86"
      description="Second time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="80"/>
    <Float64
      name="pose_acc.y"
      valueReference="87"
      description="Second time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="81"/>
    <Float64
      name="pose_acc.z"
      valueReference="88"
      description="Second time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="82"/>
    <Float64
      name="pose_acc.c1"
      valueReference="89"
      description="Second time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="83"/>
    <Float64
      name="pose_acc.c2"
      valueReference="90"
      description="Second time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="84"/>
    <Float64
      name="pose_acc.c3"
      valueReference="91"
      description="Second time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="85"/>
    <Float64
      name="stroke.margin"
      valueReference="92"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="mrp.specific_force.x"
      valueReference="93"
      description="Specific force R^T (a - g) at the motion reference point, platform x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="mrp.specific_force.y"
      valueReference="94"
      description="Specific force R^T (a - g) at the motion reference point, platform y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="mrp.specific_force.z"
      valueReference="95"
      description="Specific force R^T (a - g) at the motion reference point, platform z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="platform.omega.x"
      valueReference="96"
      description="Angular velocity in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.omega.y"
      valueReference="97"
      description="Angular velocity in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.omega.z"
      valueReference="98"
      description="Angular velocity in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.alpha.x"
      valueReference="99"
      description="Angular acceleration in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="platform.alpha.y"
      valueReference="100"
      description="Angular acceleration in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="platform.alpha.z"
      valueReference="101"
      description="Angular acceleration in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="payload.mass"
      valueReference="102"
      description="Mass of a rigid payload fixed to the platform; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg"
      min="0.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.com.x"
      valueReference="103"
      description="Payload centre of mass in the platform frame, from the platform centre: x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="payload.com.y"
      valueReference="104"
      description="Payload centre of mass in the platform frame, from the platform centre: y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="payload.com.z"
      valueReference="105"
      description="Payload centre of mass in the platform frame, from the platform centre: z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="payload.Ixx"
      valueReference="106"
      description="Payload inertia tensor about its centre of mass, platform frame: xx"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.Iyy"
      valueReference="107"
      description="Payload inertia tensor about its centre of mass, platform frame: yy"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.Izz"
      valueReference="108"
      description="Payload inertia tensor about its centre of mass, platform frame: zz"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="0.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.Ixy"
      valueReference="109"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xy (= yx)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.Ixz"
      valueReference="110"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xz (= zx)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.Iyz"
      valueReference="111"
      description="Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Enumeration
      name="trajectory.source"
      valueReference="112"
      declaredType="TrajectorySource"
      description="1 = the built-in cubic path, 2 = the target inputs (target.*, target_rate.*, target_acc.*)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="1"
      max="2"
      start="1"/>
    <Boolean
      name="control.payload_known"
      valueReference="113"
      description="The controller&apos;s model includes the payload (false: the PD alone holds it)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="true"/>
    <Boolean
      name="control.wrench_feedforward"
      valueReference="114"
      description="The controller feeds the external wrench forward (false: the PD alone holds it)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="true"/>
    <Float64
      name="target.x"
      valueReference="115"
      description="External target (trajectory.source = 2): platform centre x"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.352"/>
    <Float64
      name="target.y"
      valueReference="116"
      description="External target (trajectory.source = 2): platform centre y"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.704"/>
    <Float64
      name="target.z"
      valueReference="117"
      description="External target (trajectory.source = 2): platform centre z"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="1.704"/>
    <Float64
      name="target.c1"
      valueReference="118"
      description="External target (trajectory.source = 2): Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.2056"/>
    <Float64
      name="target.c2"
      valueReference="119"
      description="External target (trajectory.source = 2): Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.3408"/>
    <Float64
      name="target.c3"
      valueReference="120"
      description="External target (trajectory.source = 2): Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.576"/>
    <Float64
      name="target_rate.x"
      valueReference="121"
      description="Time derivative of the target: platform centre x"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.y"
      valueReference="122"
      description="Time derivative of the target: platform centre y"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.z"
      valueReference="123"
      description="Time derivative of the target: platform centre z"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c1"
      valueReference="124"
      description="Time derivative of the target: Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c2"
      valueReference="125"
      description="Time derivative of the target: Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c3"
      valueReference="126"
      description="Time derivative of the target: Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_acc.x"
      valueReference="127"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre x"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.y"
      valueReference="128"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre y"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.z"
      valueReference="129"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre z"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c1"
      valueReference="130"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c2"
      valueReference="131"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c3"
      valueReference="132"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.x"
      valueReference="133"
      description="External force on the platform at its centre, base frame: x"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.y"
      valueReference="134"
      description="External force on the platform at its centre, base frame: y"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.z"
      valueReference="135"
      description="External force on the platform at its centre, base frame: z"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.x"
      valueReference="136"
      description="External moment on the platform about its centre, base frame: x"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.y"
      valueReference="137"
      description="External moment on the platform about its centre, base frame: y"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.z"
      valueReference="138"
      description="External moment on the platform about its centre, base frame: z"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="time"
      valueReference="139"
      description="Simulation time"
      causality="independent"
      variability="continuous"
      unit="s"/>
    <Float64
      name="eventIndicator[1]"
      valueReference="140"
      description="Event indicator 1: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="eventIndicator[2]"
      valueReference="141"
      description="Event indicator 2: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="eventIndicator[3]"
      valueReference="142"
      description="Event indicator 3: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="50" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="55" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="56" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="57" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="50 51 52 53 54 55 80 81 82 83 84 85 115 116 117 118 119 120" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="62" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="63" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="64" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="65" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="66" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="67" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="68"/>
    <Output valueReference="69"/>
    <Output valueReference="70"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <Output valueReference="75"/>
    <Output valueReference="76"/>
    <Output valueReference="77"/>
    <Output valueReference="78" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="79" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="80" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="81" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="82" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="83" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="84" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="85" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="86"/>
    <Output valueReference="87"/>
    <Output valueReference="88"/>
    <Output valueReference="89"/>
    <Output valueReference="90"/>
    <Output valueReference="91"/>
    <Output valueReference="92" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="93"/>
    <Output valueReference="94"/>
    <Output valueReference="95"/>
    <Output valueReference="96" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="97" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="98" dependencies="50 51 52 53 54 55 80 81 82 83 84 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="99"/>
    <Output valueReference="100"/>
    <Output valueReference="101"/>
    <ContinuousStateDerivative valueReference="80"/>
    <ContinuousStateDerivative valueReference="81"/>
    <ContinuousStateDerivative valueReference="82"/>
    <ContinuousStateDerivative valueReference="83"/>
    <ContinuousStateDerivative valueReference="84"/>
    <ContinuousStateDerivative valueReference="85"/>
    <ContinuousStateDerivative valueReference="86"/>
    <ContinuousStateDerivative valueReference="87"/>
    <ContinuousStateDerivative valueReference="88"/>
    <ContinuousStateDerivative valueReference="89"/>
    <ContinuousStateDerivative valueReference="90"/>
    <ContinuousStateDerivative valueReference="91"/>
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
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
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
    <EventIndicator valueReference="140"/>
    <EventIndicator valueReference="141"/>
    <EventIndicator valueReference="142"/>
  </ModelStructure>
</fmiModelDescription>
