<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="StewartPlatformPlant"
  instantiationToken="8eccadc4-e428-858a-b81a-4fe262dfb837"
  description="Semi-regular Stewart platform (Anwar &amp; Bandyopadhyay) driven by six leg forces: the paper&apos;s constrained-Lagrangian 18-coordinate dynamics or the reduced 6-coordinate form"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi3 0.2.0"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="StewartPlatformPlant"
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
    modelIdentifier="StewartPlatformPlant"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="2"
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
    <EnumerationType name="Formulation" description="Which equations of motion the plant integrates">
      <Item name="reduced" value="1" description="6 platform coordinates"/>
      <Item name="paper" value="2" description="The paper&apos;s 18 coordinates with 12 loop closures"/>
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
    <Enumeration
      name="model.formulation"
      valueReference="25"
      declaredType="Formulation"
      description="1 = reduced (6 platform coordinates), 2 = the paper&apos;s 18 coordinates with 12 loop closures"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="1"
      max="2"
      start="1"/>
    <Float64
      name="initial.x"
      valueReference="26"
      description="Initial pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.352"/>
    <Float64
      name="initial.y"
      valueReference="27"
      description="Initial pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="0.704"/>
    <Float64
      name="initial.z"
      valueReference="28"
      description="Initial pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="-1000.0"
      max="1000.0"
      start="1.704"/>
    <Float64
      name="initial.c1"
      valueReference="29"
      description="Initial pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.2056"/>
    <Float64
      name="initial.c2"
      valueReference="30"
      description="Initial pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.3408"/>
    <Float64
      name="initial.c3"
      valueReference="31"
      description="Initial pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact"
      min="-1000000.0"
      max="1000000.0"
      start="0.576"/>
    <Float64
      name="initial.rate.x"
      valueReference="32"
      description="Initial rate of the platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="initial.rate.y"
      valueReference="33"
      description="Initial rate of the platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="initial.rate.z"
      valueReference="34"
      description="Initial rate of the platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="initial.rate.c1"
      valueReference="35"
      description="Initial rate of c1"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="initial.rate.c2"
      valueReference="36"
      description="Initial rate of c2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="initial.rate.c3"
      valueReference="37"
      description="Initial rate of c3"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1/s"
      min="-1000.0"
      max="1000.0"
      start="0.0"/>
    <Float64
      name="force[1]"
      valueReference="38"
      description="Actuator force in leg 1, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="force[2]"
      valueReference="39"
      description="Actuator force in leg 2, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="force[3]"
      valueReference="40"
      description="Actuator force in leg 3, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="force[4]"
      valueReference="41"
      description="Actuator force in leg 4, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="force[5]"
      valueReference="42"
      description="Actuator force in leg 5, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="force[6]"
      valueReference="43"
      description="Actuator force in leg 6, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="pose.x"
      valueReference="44"
      description="Platform pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.y"
      valueReference="45"
      description="Platform pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.z"
      valueReference="46"
      description="Platform pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="pose.c1"
      valueReference="47"
      description="Platform pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose.c2"
      valueReference="48"
      description="Platform pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose.c3"
      valueReference="49"
      description="Platform pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose_rate.x"
      valueReference="50"
      description="Time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="44"/>
    <Float64
      name="pose_rate.y"
      valueReference="51"
      description="Time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="45"/>
    <Float64
      name="pose_rate.z"
      valueReference="52"
      description="Time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"
      derivative="46"/>
    <Float64
      name="pose_rate.c1"
      valueReference="53"
      description="Time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="47"/>
    <Float64
      name="pose_rate.c2"
      valueReference="54"
      description="Time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="48"/>
    <Float64
      name="pose_rate.c3"
      valueReference="55"
      description="Time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s"
      derivative="49"/>
    <Float64
      name="leg[1].length"
      valueReference="56"
      description="Length of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[2].length"
      valueReference="57"
      description="Length of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[3].length"
      valueReference="58"
      description="Length of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[4].length"
      valueReference="59"
      description="Length of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[5].length"
      valueReference="60"
      description="Length of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[6].length"
      valueReference="61"
      description="Length of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="leg[1].velocity"
      valueReference="62"
      description="Extension rate of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="leg[2].velocity"
      valueReference="63"
      description="Extension rate of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="leg[3].velocity"
      valueReference="64"
      description="Extension rate of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="leg[4].velocity"
      valueReference="65"
      description="Extension rate of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="leg[5].velocity"
      valueReference="66"
      description="Extension rate of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="leg[6].velocity"
      valueReference="67"
      description="Extension rate of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s"/>
    <Float64
      name="jacobian.condition"
      valueReference="68"
      description="Condition number of the 6x6 leg Jacobian"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="constraint.residual"
      valueReference="69"
      description="Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)"
      causality="output"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="pose_acc.x"
      valueReference="70"
      description="Second time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="50"/>
    <Float64
      name="pose_acc.y"
      valueReference="71"
      description="Second time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="51"/>
    <Float64
      name="pose_acc.z"
      valueReference="72"
      description="Second time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"
      derivative="52"/>
    <Float64
      name="pose_acc.c1"
      valueReference="73"
      description="Second time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="53"/>
    <Float64
      name="pose_acc.c2"
      valueReference="74"
      description="Second time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="54"/>
    <Float64
      name="pose_acc.c3"
      valueReference="75"
      description="Second time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1/s2"
      derivative="55"/>
    <Float64
      name="stroke.margin"
      valueReference="76"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m"/>
    <Float64
      name="mrp.specific_force.x"
      valueReference="77"
      description="Specific force R^T (a - g) at the motion reference point, platform x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="mrp.specific_force.y"
      valueReference="78"
      description="Specific force R^T (a - g) at the motion reference point, platform y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="mrp.specific_force.z"
      valueReference="79"
      description="Specific force R^T (a - g) at the motion reference point, platform z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="m/s2"/>
    <Float64
      name="platform.omega.x"
      valueReference="80"
      description="Angular velocity in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.omega.y"
      valueReference="81"
      description="Angular velocity in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.omega.z"
      valueReference="82"
      description="Angular velocity in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s"/>
    <Float64
      name="platform.alpha.x"
      valueReference="83"
      description="Angular acceleration in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="platform.alpha.y"
      valueReference="84"
      description="Angular acceleration in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="platform.alpha.z"
      valueReference="85"
      description="Angular acceleration in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="rad/s2"/>
    <Float64
      name="payload.mass"
      valueReference="86"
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
      valueReference="87"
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
      valueReference="88"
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
      valueReference="89"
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
      valueReference="90"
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
      valueReference="91"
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
      valueReference="92"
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
      valueReference="93"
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
      valueReference="94"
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
      valueReference="95"
      description="Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg.m2"
      min="-1000000.0"
      max="1000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.x"
      valueReference="96"
      description="External force on the platform at its centre, base frame: x"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.y"
      valueReference="97"
      description="External force on the platform at its centre, base frame: y"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.force.z"
      valueReference="98"
      description="External force on the platform at its centre, base frame: z"
      causality="input"
      variability="continuous"
      unit="N"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.x"
      valueReference="99"
      description="External moment on the platform about its centre, base frame: x"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.y"
      valueReference="100"
      description="External moment on the platform about its centre, base frame: y"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="payload.moment.z"
      valueReference="101"
      description="External moment on the platform about its centre, base frame: z"
      causality="input"
      variability="continuous"
      unit="N.m"
      min="-1000000000.0"
      max="1000000000.0"
      start="0.0"/>
    <Float64
      name="time"
      valueReference="102"
      description="Simulation time"
      causality="independent"
      variability="continuous"
      unit="s"/>
    <Float64
      name="eventIndicator[1]"
      valueReference="103"
      description="Event indicator 1: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="eventIndicator[2]"
      valueReference="104"
      description="Event indicator 2: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="eventIndicator[3]"
      valueReference="105"
      description="Event indicator 3: a state event where it changes sign (Model Exchange)"
      causality="local"
      variability="continuous"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="44" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="50" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="55" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="56" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="57" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="62" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="63" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="64" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="65" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="66" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="67" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="68" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="69" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="70"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <Output valueReference="75"/>
    <Output valueReference="76" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="77"/>
    <Output valueReference="78"/>
    <Output valueReference="79"/>
    <Output valueReference="80" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="81" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="82" dependencies="44 45 46 47 48 49 50 51 52 53 54 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="83"/>
    <Output valueReference="84"/>
    <Output valueReference="85"/>
    <ContinuousStateDerivative valueReference="50"/>
    <ContinuousStateDerivative valueReference="51"/>
    <ContinuousStateDerivative valueReference="52"/>
    <ContinuousStateDerivative valueReference="53"/>
    <ContinuousStateDerivative valueReference="54"/>
    <ContinuousStateDerivative valueReference="55"/>
    <ContinuousStateDerivative valueReference="70"/>
    <ContinuousStateDerivative valueReference="71"/>
    <ContinuousStateDerivative valueReference="72"/>
    <ContinuousStateDerivative valueReference="73"/>
    <ContinuousStateDerivative valueReference="74"/>
    <ContinuousStateDerivative valueReference="75"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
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
    <EventIndicator valueReference="103"/>
    <EventIndicator valueReference="104"/>
    <EventIndicator valueReference="105"/>
  </ModelStructure>
</fmiModelDescription>
