<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartPlatformPlant"
  guid="{8eccadc4-e428-858a-b81a-4fe262dfb837}"
  description="Semi-regular Stewart platform (Anwar &amp; Bandyopadhyay) driven by six leg forces: the paper&apos;s constrained-Lagrangian 18-coordinate dynamics or the reduced 6-coordinate form"
  author="SRSPM contributors"
  version="0.2.0"
  license="MIT OR Apache-2.0"
  generationTool="srspm fmi2 0.2.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="3">
  <ModelExchange
    modelIdentifier="StewartPlatformPlant"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="StewartPlatformPlant"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="2"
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
    <SimpleType name="Formulation" description="Which equations of motion the plant integrates">
      <Enumeration>
        <Item name="reduced" value="1" description="6 platform coordinates"/>
        <Item name="paper" value="2" description="The paper&apos;s 18 coordinates with 12 loop closures"/>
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
      name="model.formulation"
      valueReference="25"
      description="1 = reduced (6 platform coordinates), 2 = the paper&apos;s 18 coordinates with 12 loop closures"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="Formulation" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="initial.x"
      valueReference="26"
      description="Initial pose: platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.352" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="initial.y"
      valueReference="27"
      description="Initial pose: platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="initial.z"
      valueReference="28"
      description="Initial pose: platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="1.704" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="initial.c1"
      valueReference="29"
      description="Initial pose: Rodrigues parameter c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.2056" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="initial.c2"
      valueReference="30"
      description="Initial pose: Rodrigues parameter c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.3408" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="initial.c3"
      valueReference="31"
      description="Initial pose: Rodrigues parameter c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.576" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="initial.rate.x"
      valueReference="32"
      description="Initial rate of the platform centre x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="initial.rate.y"
      valueReference="33"
      description="Initial rate of the platform centre y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="initial.rate.z"
      valueReference="34"
      description="Initial rate of the platform centre z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="initial.rate.c1"
      valueReference="35"
      description="Initial rate of c1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="initial.rate.c2"
      valueReference="36"
      description="Initial rate of c2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="initial.rate.c3"
      valueReference="37"
      description="Initial rate of c3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="1/s" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="force[1]"
      valueReference="38"
      description="Actuator force in leg 1, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="force[2]"
      valueReference="39"
      description="Actuator force in leg 2, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="force[3]"
      valueReference="40"
      description="Actuator force in leg 3, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="force[4]"
      valueReference="41"
      description="Actuator force in leg 4, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="force[5]"
      valueReference="42"
      description="Actuator force in leg 5, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="force[6]"
      valueReference="43"
      description="Actuator force in leg 6, positive extending, held over the step (or on its derivatives)"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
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
      name="pose_rate.x"
      valueReference="50"
      description="Time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="pose_rate.y"
      valueReference="51"
      description="Time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="pose_rate.z"
      valueReference="52"
      description="Time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="pose_rate.c1"
      valueReference="53"
      description="Time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="48"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="pose_rate.c2"
      valueReference="54"
      description="Time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="49"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="pose_rate.c3"
      valueReference="55"
      description="Time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s" derivative="50"/>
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
      name="leg[1].velocity"
      valueReference="62"
      description="Extension rate of leg 1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="leg[2].velocity"
      valueReference="63"
      description="Extension rate of leg 2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="leg[3].velocity"
      valueReference="64"
      description="Extension rate of leg 3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="leg[4].velocity"
      valueReference="65"
      description="Extension rate of leg 4"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="leg[5].velocity"
      valueReference="66"
      description="Extension rate of leg 5"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="leg[6].velocity"
      valueReference="67"
      description="Extension rate of leg 6"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="jacobian.condition"
      valueReference="68"
      description="Condition number of the 6x6 leg Jacobian"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="constraint.residual"
      valueReference="69"
      description="Norm of the 12 loop-closure residuals (zero by construction in the reduced formulation)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="pose_acc.x"
      valueReference="70"
      description="Second time derivative of the pose: platform centre x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="51"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="pose_acc.y"
      valueReference="71"
      description="Second time derivative of the pose: platform centre y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="52"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="pose_acc.z"
      valueReference="72"
      description="Second time derivative of the pose: platform centre z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="53"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="pose_acc.c1"
      valueReference="73"
      description="Second time derivative of the pose: Rodrigues parameter c1"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="54"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="pose_acc.c2"
      valueReference="74"
      description="Second time derivative of the pose: Rodrigues parameter c2"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="55"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="pose_acc.c3"
      valueReference="75"
      description="Second time derivative of the pose: Rodrigues parameter c3"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1/s2" derivative="56"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="stroke.margin"
      valueReference="76"
      description="Smallest distance of any leg to a stroke limit (negative outside)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="mrp.specific_force.x"
      valueReference="77"
      description="Specific force R^T (a - g) at the motion reference point, platform x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="mrp.specific_force.y"
      valueReference="78"
      description="Specific force R^T (a - g) at the motion reference point, platform y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="mrp.specific_force.z"
      valueReference="79"
      description="Specific force R^T (a - g) at the motion reference point, platform z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="platform.omega.x"
      valueReference="80"
      description="Angular velocity in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="platform.omega.y"
      valueReference="81"
      description="Angular velocity in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="platform.omega.z"
      valueReference="82"
      description="Angular velocity in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="platform.alpha.x"
      valueReference="83"
      description="Angular acceleration in the platform frame: x"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="platform.alpha.y"
      valueReference="84"
      description="Angular acceleration in the platform frame: y"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="platform.alpha.z"
      valueReference="85"
      description="Angular acceleration in the platform frame: z"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="payload.mass"
      valueReference="86"
      description="Mass of a rigid payload fixed to the platform; 0 = none"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="payload.com.x"
      valueReference="87"
      description="Payload centre of mass in the platform frame, from the platform centre: x"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="payload.com.y"
      valueReference="88"
      description="Payload centre of mass in the platform frame, from the platform centre: y"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="payload.com.z"
      valueReference="89"
      description="Payload centre of mass in the platform frame, from the platform centre: z"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="m" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="payload.Ixx"
      valueReference="90"
      description="Payload inertia tensor about its centre of mass, platform frame: xx"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="payload.Iyy"
      valueReference="91"
      description="Payload inertia tensor about its centre of mass, platform frame: yy"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="payload.Izz"
      valueReference="92"
      description="Payload inertia tensor about its centre of mass, platform frame: zz"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="payload.Ixy"
      valueReference="93"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xy (= yx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="payload.Ixz"
      valueReference="94"
      description="Payload inertia tensor about its centre of mass, platform frame: the element xz (= zx)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="payload.Iyz"
      valueReference="95"
      description="Payload inertia tensor about its centre of mass, platform frame: the element yz (= zy)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real start="0.0" unit="kg.m2" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="payload.force.x"
      valueReference="96"
      description="External force on the platform at its centre, base frame: x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="payload.force.y"
      valueReference="97"
      description="External force on the platform at its centre, base frame: y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="payload.force.z"
      valueReference="98"
      description="External force on the platform at its centre, base frame: z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable
      name="payload.moment.x"
      valueReference="99"
      description="External moment on the platform about its centre, base frame: x"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable
      name="payload.moment.y"
      valueReference="100"
      description="External moment on the platform about its centre, base frame: y"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable
      name="payload.moment.z"
      valueReference="101"
      description="External moment on the platform about its centre, base frame: z"
      causality="input"
      variability="continuous">
      <Real start="0.0" unit="N.m" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="45 46 47 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
    </Outputs>
    <Derivatives>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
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
