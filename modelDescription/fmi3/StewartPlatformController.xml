<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="StewartPlatformController"
  instantiationToken="dbd70fa3-75aa-8c9b-8207-8009918c95e2"
  description="Computed-torque trajectory-tracking controller for the semi-regular Stewart platform (Anwar &amp; Bandyopadhyay, eqs 18-23): cubic path, PD with feedback linearisation, six leg forces"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi3 0.2.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="StewartPlatformController"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="1"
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
      name="trajectory.start.x"
      valueReference="22"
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
      valueReference="23"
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
      valueReference="24"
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
      valueReference="25"
      description="Start pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.2056"/>
    <Float64
      name="trajectory.start.c2"
      valueReference="26"
      description="Start pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.3408"/>
    <Float64
      name="trajectory.start.c3"
      valueReference="27"
      description="Start pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.576"/>
    <Float64
      name="trajectory.end.x"
      valueReference="28"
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
      valueReference="29"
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
      valueReference="30"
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
      valueReference="31"
      description="End pose: Rodrigues parameter c1 (the paper&apos;s end pose: 0.4)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.3028"/>
    <Float64
      name="trajectory.end.c2"
      valueReference="32"
      description="End pose: Rodrigues parameter c2 (the paper&apos;s end pose: 0.6)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.4704"/>
    <Float64
      name="trajectory.end.c3"
      valueReference="33"
      description="End pose: Rodrigues parameter c3 (the paper&apos;s end pose: 0.9)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.738"/>
    <Float64
      name="trajectory.duration"
      valueReference="34"
      description="Duration t_f of the cubic path (1 s fast, 2 s slow)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="1e-6"
      max="1000000000.0"
      start="1.0"/>
    <Float64
      name="control.kp"
      valueReference="35"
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
      valueReference="36"
      description="Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s"
      min="0.0"
      max="1000000000.0"
      start="89.44271909999159"/>
    <Float64
      name="control.force_limit"
      valueReference="37"
      description="Leg force saturation; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="N"
      min="0.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="pose.x"
      valueReference="38"
      description="Measured pose: platform centre x"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.352"/>
    <Float64
      name="pose.y"
      valueReference="39"
      description="Measured pose: platform centre y"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.704"/>
    <Float64
      name="pose.z"
      valueReference="40"
      description="Measured pose: platform centre z"
      causality="input"
      variability="continuous"
      unit="m"
      start="1.704"/>
    <Float64
      name="pose.c1"
      valueReference="41"
      description="Measured pose: Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      start="0.2056"/>
    <Float64
      name="pose.c2"
      valueReference="42"
      description="Measured pose: Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      start="0.3408"/>
    <Float64
      name="pose.c3"
      valueReference="43"
      description="Measured pose: Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      start="0.576"/>
    <Float64
      name="pose_rate.x"
      valueReference="44"
      description="Measured time derivative of the pose: platform centre x"
      causality="input"
      variability="continuous"
      unit="m/s"
      start="0.0"/>
    <Float64
      name="pose_rate.y"
      valueReference="45"
      description="Measured time derivative of the pose: platform centre y"
      causality="input"
      variability="continuous"
      unit="m/s"
      start="0.0"/>
    <Float64
      name="pose_rate.z"
      valueReference="46"
      description="Measured time derivative of the pose: platform centre z"
      causality="input"
      variability="continuous"
      unit="m/s"
      start="0.0"/>
    <Float64
      name="pose_rate.c1"
      valueReference="47"
      description="Measured time derivative of the pose: Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      unit="1/s"
      start="0.0"/>
    <Float64
      name="pose_rate.c2"
      valueReference="48"
      description="Measured time derivative of the pose: Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      unit="1/s"
      start="0.0"/>
    <Float64
      name="pose_rate.c3"
      valueReference="49"
      description="Measured time derivative of the pose: Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      unit="1/s"
      start="0.0"/>
    <Float64
      name="force[1]"
      valueReference="50"
      description="Commanded actuator force in leg 1, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="force[2]"
      valueReference="51"
      description="Commanded actuator force in leg 2, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="force[3]"
      valueReference="52"
      description="Commanded actuator force in leg 3, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="force[4]"
      valueReference="53"
      description="Commanded actuator force in leg 4, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="force[5]"
      valueReference="54"
      description="Commanded actuator force in leg 5, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="force[6]"
      valueReference="55"
      description="Commanded actuator force in leg 6, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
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
      name="error.position"
      valueReference="62"
      description="Tracking error |p - p_ref| of the measured pose"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="stroke.margin"
      valueReference="63"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="payload.mass"
      valueReference="64"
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
      valueReference="65"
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
      valueReference="66"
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
      valueReference="67"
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
      valueReference="68"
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
      valueReference="69"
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
      valueReference="70"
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
      valueReference="71"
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
      valueReference="72"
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
      valueReference="73"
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
      valueReference="74"
      declaredType="TrajectorySource"
      description="1 = the built-in cubic path, 2 = the target inputs (target.*, target_rate.*, target_acc.*)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="1"
      max="2"
      start="1"/>
    <Float64
      name="target.x"
      valueReference="75"
      description="External target (trajectory.source = 2): platform centre x"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.352"/>
    <Float64
      name="target.y"
      valueReference="76"
      description="External target (trajectory.source = 2): platform centre y"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.704"/>
    <Float64
      name="target.z"
      valueReference="77"
      description="External target (trajectory.source = 2): platform centre z"
      causality="input"
      variability="continuous"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="1.704"/>
    <Float64
      name="target.c1"
      valueReference="78"
      description="External target (trajectory.source = 2): Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.2056"/>
    <Float64
      name="target.c2"
      valueReference="79"
      description="External target (trajectory.source = 2): Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.3408"/>
    <Float64
      name="target.c3"
      valueReference="80"
      description="External target (trajectory.source = 2): Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      min="-1000000.0"
      max="1000000.0"
      start="0.576"/>
    <Float64
      name="target_rate.x"
      valueReference="81"
      description="Time derivative of the target: platform centre x"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.y"
      valueReference="82"
      description="Time derivative of the target: platform centre y"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.z"
      valueReference="83"
      description="Time derivative of the target: platform centre z"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c1"
      valueReference="84"
      description="Time derivative of the target: Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c2"
      valueReference="85"
      description="Time derivative of the target: Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_rate.c3"
      valueReference="86"
      description="Time derivative of the target: Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="target_acc.x"
      valueReference="87"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre x"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.y"
      valueReference="88"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre y"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.z"
      valueReference="89"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre z"
      causality="input"
      variability="continuous"
      unit="m/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c1"
      valueReference="90"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c1"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c2"
      valueReference="91"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c2"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="target_acc.c3"
      valueReference="92"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c3"
      causality="input"
      variability="continuous"
      unit="1/s2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.x"
      valueReference="93"
      description="Measured external force on the platform at its centre, base frame (fed forward): x"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.y"
      valueReference="94"
      description="Measured external force on the platform at its centre, base frame (fed forward): y"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.z"
      valueReference="95"
      description="Measured external force on the platform at its centre, base frame (fed forward): z"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.x"
      valueReference="96"
      description="Measured external moment on the platform about its centre, base frame (fed forward): x"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.y"
      valueReference="97"
      description="Measured external moment on the platform about its centre, base frame (fed forward): y"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.z"
      valueReference="98"
      description="Measured external moment on the platform about its centre, base frame (fed forward): z"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="time"
      valueReference="99"
      description="Simulation time"
      causality="independent"
      variability="continuous"
      unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="50" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="55" dependencies="38 39 40 41 42 43 44 45 46 47 48 49 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="56" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="57" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="62" dependencies="38 39 40 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="63" dependencies="38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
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
  </ModelStructure>
</fmiModelDescription>
