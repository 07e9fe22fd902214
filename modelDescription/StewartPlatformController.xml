<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartPlatformController"
  guid="{dbd70fa3-75aa-8c9b-8207-8009918c95e2}"
  description="Computed-torque trajectory-tracking controller for the semi-regular Stewart platform (Anwar &amp; Bandyopadhyay, eqs 18-23): cubic path, PD with feedback linearisation, six leg forces"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi2 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="StewartPlatformController"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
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
      name="trajectory.start.x"
      valueReference="22"
      description="Start pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="trajectory.start.y"
      valueReference="23"
      description="Start pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="trajectory.start.z"
      valueReference="24"
      description="Start pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="trajectory.start.c1"
      valueReference="25"
      description="Start pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2056" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="trajectory.start.c2"
      valueReference="26"
      description="Start pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3408" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="trajectory.start.c3"
      valueReference="27"
      description="Start pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.576" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="trajectory.end.x"
      valueReference="28"
      description="End pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="trajectory.end.y"
      valueReference="29"
      description="End pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="trajectory.end.z"
      valueReference="30"
      description="End pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="trajectory.end.c1"
      valueReference="31"
      description="End pose: Rodrigues parameter c1 (the paper&apos;s end pose: 0.4)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3028" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="trajectory.end.c2"
      valueReference="32"
      description="End pose: Rodrigues parameter c2 (the paper&apos;s end pose: 0.6)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.4704" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="trajectory.end.c3"
      valueReference="33"
      description="End pose: Rodrigues parameter c3 (the paper&apos;s end pose: 0.9)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.738" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="trajectory.duration"
      valueReference="34"
      description="Duration t_f of the cubic path (1 s fast, 2 s slow)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.0" unit="s" min="1e-6" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="control.kp"
      valueReference="35"
      description="Proportional gain, K_p = kp I (eq 23)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="2000.0" unit="1/s2" min="1e-12" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="control.kv"
      valueReference="36"
      description="Derivative gain, K_v = kv I; critically damped at 2 sqrt(kp)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="89.44271909999159" unit="1/s" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="control.force_limit"
      valueReference="37"
      description="Leg force saturation; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="N" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="pose.x"
      valueReference="38"
      description="Measured pose: platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.352" unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="pose.y"
      valueReference="39"
      description="Measured pose: platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.704" unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="pose.z"
      valueReference="40"
      description="Measured pose: platform centre z"
      causality="input"
      variability="continuous">
      <Real start="1.704" unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="pose.c1"
      valueReference="41"
      description="Measured pose: Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.2056"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="pose.c2"
      valueReference="42"
      description="Measured pose: Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.3408"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="pose.c3"
      valueReference="43"
      description="Measured pose: Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.576"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="pose_rate.x"
      valueReference="44"
      description="Measured time derivative of the pose: platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="pose_rate.y"
      valueReference="45"
      description="Measured time derivative of the pose: platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="pose_rate.z"
      valueReference="46"
      description="Measured time derivative of the pose: platform centre z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="pose_rate.c1"
      valueReference="47"
      description="Measured time derivative of the pose: Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="pose_rate.c2"
      valueReference="48"
      description="Measured time derivative of the pose: Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="pose_rate.c3"
      valueReference="49"
      description="Measured time derivative of the pose: Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="force[1]"
      valueReference="50"
      description="Commanded actuator force in leg 1, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="force[2]"
      valueReference="51"
      description="Commanded actuator force in leg 2, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="force[3]"
      valueReference="52"
      description="Commanded actuator force in leg 3, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="force[4]"
      valueReference="53"
      description="Commanded actuator force in leg 4, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="force[5]"
      valueReference="54"
      description="Commanded actuator force in leg 5, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="force[6]"
      valueReference="55"
      description="Commanded actuator force in leg 6, positive extending"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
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
      name="error.position"
      valueReference="62"
      description="Tracking error |p - p_ref| of the measured pose"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="stroke.margin"
      valueReference="63"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="payload.mass"
      valueReference="64"
      description="Mass of a rigid payload fixed to the platform; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="payload.com.x"
      valueReference="65"
      description="Payload centre of mass in the platform frame, from the platform centre: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="payload.com.y"
      valueReference="66"
      description="Payload centre of mass in the platform frame, from the platform centre: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="payload.com.z"
      valueReference="67"
      description="Payload centre of mass in the platform frame, from the platform centre: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="payload.Ixx"
      valueReference="68"
      description="Payload inertia tensor about its centre of mass, platform frame: xx"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="payload.Iyy"
      valueReference="69"
      description="Payload inertia tensor about its centre of mass, platform frame: yy"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="payload.Izz"
      valueReference="70"
      description="Payload inertia tensor about its centre of mass, platform frame: zz"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="payload.Ixy"
      valueReference="71"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xy (= yx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="payload.Ixz"
      valueReference="72"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xz (= zx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="payload.Iyz"
      valueReference="73"
      description="Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="trajectory.source"
      valueReference="74"
      description="1 = the built-in cubic path, 2 = the target inputs (target.*, target_rate.*, target_acc.*)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="TrajectorySource" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="target.x"
      valueReference="75"
      description="External target (trajectory.source = 2): platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="target.y"
      valueReference="76"
      description="External target (trajectory.source = 2): platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="target.z"
      valueReference="77"
      description="External target (trajectory.source = 2): platform centre z"
      causality="input"
      variability="continuous">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="target.c1"
      valueReference="78"
      description="External target (trajectory.source = 2): Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.2056" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="target.c2"
      valueReference="79"
      description="External target (trajectory.source = 2): Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.3408" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="target.c3"
      valueReference="80"
      description="External target (trajectory.source = 2): Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.576" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="target_rate.x"
      valueReference="81"
      description="Time derivative of the target: platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="target_rate.y"
      valueReference="82"
      description="Time derivative of the target: platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="target_rate.z"
      valueReference="83"
      description="Time derivative of the target: platform centre z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="target_rate.c1"
      valueReference="84"
      description="Time derivative of the target: Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="target_rate.c2"
      valueReference="85"
      description="Time derivative of the target: Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="target_rate.c3"
      valueReference="86"
      description="Time derivative of the target: Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="target_acc.x"
      valueReference="87"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="target_acc.y"
      valueReference="88"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="target_acc.z"
      valueReference="89"
      description="Second time derivative of the target (the law&apos;s feed-forward): platform centre z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="m/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="target_acc.c1"
      valueReference="90"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c1"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="target_acc.c2"
      valueReference="91"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c2"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="target_acc.c3"
      valueReference="92"
      description="Second time derivative of the target (the law&apos;s feed-forward): Rodrigues parameter c3"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="1/s2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="payload.force.x"
      valueReference="93"
      description="Measured external force on the platform at its centre, base frame (fed forward): x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="payload.force.y"
      valueReference="94"
      description="Measured external force on the platform at its centre, base frame (fed forward): y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="payload.force.z"
      valueReference="95"
      description="Measured external force on the platform at its centre, base frame (fed forward): z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="payload.moment.x"
      valueReference="96"
      description="Measured external moment on the platform about its centre, base frame (fed forward): x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="payload.moment.y"
      valueReference="97"
      description="Measured external moment on the platform about its centre, base frame (fed forward): y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="payload.moment.z"
      valueReference="98"
      description="Measured external moment on the platform about its centre, base frame (fed forward): z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="51" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="39 40 41 42 43 44 45 46 47 48 49 50 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="39 40 41 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
