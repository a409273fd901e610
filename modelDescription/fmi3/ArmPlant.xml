<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmPlant"
  instantiationToken="{abd64ccb-1f30-e9de-b7b7-5f2b9d73fbdc}"
  description="2-DOF planar robot arm with friction, disturbance and injected actuator faults (Tran et al., Actuators 2024, 13, 207), integrated with RK4 substeps between communication points"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ArmPlant"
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
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi3Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>

  <ModelVariables>
    <Float64 name="time" valueReference="1" causality="independent" variability="continuous" unit="s" description="Simulation time"/>
    <Float64 name="tau" valueReference="2" description="Torque applied at joint i, held over the step" causality="input" variability="continuous" unit="N.m" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="q" valueReference="3" description="Measured position of joint i: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="qdot" valueReference="4" description="True velocity of joint i (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="zeta" valueReference="5" description="True lumped unknown input D + Phi acting on the acceleration of joint i, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[i]" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="kappa" valueReference="6" description="Fault activation kappa of joint i: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="m1" valueReference="7" description="Mass of link 1" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="m2" valueReference="8" description="Mass of link 2" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="l1" valueReference="9" description="Length of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="l2" valueReference="10" description="Length of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="r1" valueReference="11" description="Distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="r2" valueReference="12" description="Distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="I1" valueReference="13" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="I2" valueReference="14" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="g" valueReference="15" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Float64 name="q0" valueReference="16" description="Initial position of joint i" causality="parameter" variability="fixed" unit="rad" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="qdot0" valueReference="17" description="Initial velocity of joint i" causality="parameter" variability="fixed" unit="rad/s" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Boolean name="friction" valueReference="18" description="Joint friction Fr(qdot) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="disturbance" valueReference="19" description="External disturbance tau_d(q, t) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="fault" valueReference="20" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="incipient.Tf" valueReference="21" description="Onset time of the incipient fault on joint i" causality="parameter" variability="fixed" unit="s" min="0" start="15 20">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="incipient.rate" valueReference="22" description="Growth rate of the incipient fault on joint i" causality="parameter" variability="fixed" unit="1/s" min="0" start="8 8">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="abrupt.Tf" valueReference="23" description="Onset time of the abrupt fault on joint i" causality="parameter" variability="fixed" unit="s" min="0" start="10 10">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="abrupt.rate" valueReference="24" description="Growth rate of the abrupt fault on joint i" causality="parameter" variability="fixed" unit="1/s" min="0" start="12 12">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="abrupt.theta" valueReference="25" description="Size Theta of the abrupt fault on joint i (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-8 -9">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="fault_scale" valueReference="26" description="Multiplier on the fault function Theta of joint i; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1 1">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="q_true" valueReference="27" description="True position of joint i (q[i] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="sensor.noise_std" valueReference="28" description="Standard deviation of the white Gaussian noise on the measured position of joint i (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Int32 name="sensor.seed" valueReference="29" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="sensor.resolution" valueReference="30" description="Encoder resolution of joint i: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Boolean name="actuator.saturate" valueReference="31" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="actuator.tau_max" valueReference="32" description="Torque limit of the actuator of joint i (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150 150">
      <Dimension start="2"/>
    </Float64>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="3" dependencies="28 29 30" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies="1 7 8 9 10 11 12 13 14 15 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="1 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies="16 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4" dependencies="17" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="5" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="1 20 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="16" dependenciesKind="dependent"/>
  </ModelStructure>

</fmiModelDescription>
