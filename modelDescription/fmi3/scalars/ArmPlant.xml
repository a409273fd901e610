<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmPlant"
  instantiationToken="{abd64ccb-1f30-e9de-b7b7-5f2b9d73fbdc}+scalars"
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
    <Float64 name="tau[1]" valueReference="2" description="Torque applied at joint 1, held over the step" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="tau[2]" valueReference="3" description="Torque applied at joint 2, held over the step" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="q[1]" valueReference="4" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q[2]" valueReference="5" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="qdot[1]" valueReference="6" description="True velocity of joint 1 (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot[2]" valueReference="7" description="True velocity of joint 2 (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="zeta[1]" valueReference="8" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1]" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta[2]" valueReference="9" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2]" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="kappa[1]" valueReference="10" description="Fault activation kappa of joint 1: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="kappa[2]" valueReference="11" description="Fault activation kappa of joint 2: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="m1" valueReference="12" description="Mass of link 1" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="m2" valueReference="13" description="Mass of link 2" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="l1" valueReference="14" description="Length of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="l2" valueReference="15" description="Length of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="r1" valueReference="16" description="Distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="r2" valueReference="17" description="Distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="I1" valueReference="18" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="I2" valueReference="19" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="g" valueReference="20" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Float64 name="q0[1]" valueReference="21" description="Initial position of joint 1" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="q0[2]" valueReference="22" description="Initial position of joint 2" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="qdot0[1]" valueReference="23" description="Initial velocity of joint 1" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="qdot0[2]" valueReference="24" description="Initial velocity of joint 2" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Boolean name="friction" valueReference="25" description="Joint friction Fr(qdot) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="disturbance" valueReference="26" description="External disturbance tau_d(q, t) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="fault" valueReference="27" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="incipient.Tf[1]" valueReference="28" description="Onset time of the incipient fault on joint 1" causality="parameter" variability="fixed" unit="s" min="0" start="15"/>
    <Float64 name="incipient.Tf[2]" valueReference="29" description="Onset time of the incipient fault on joint 2" causality="parameter" variability="fixed" unit="s" min="0" start="20"/>
    <Float64 name="incipient.rate[1]" valueReference="30" description="Growth rate of the incipient fault on joint 1" causality="parameter" variability="fixed" unit="1/s" min="0" start="8"/>
    <Float64 name="incipient.rate[2]" valueReference="31" description="Growth rate of the incipient fault on joint 2" causality="parameter" variability="fixed" unit="1/s" min="0" start="8"/>
    <Float64 name="abrupt.Tf[1]" valueReference="32" description="Onset time of the abrupt fault on joint 1" causality="parameter" variability="fixed" unit="s" min="0" start="10"/>
    <Float64 name="abrupt.Tf[2]" valueReference="33" description="Onset time of the abrupt fault on joint 2" causality="parameter" variability="fixed" unit="s" min="0" start="10"/>
    <Float64 name="abrupt.rate[1]" valueReference="34" description="Growth rate of the abrupt fault on joint 1" causality="parameter" variability="fixed" unit="1/s" min="0" start="12"/>
    <Float64 name="abrupt.rate[2]" valueReference="35" description="Growth rate of the abrupt fault on joint 2" causality="parameter" variability="fixed" unit="1/s" min="0" start="12"/>
    <Float64 name="abrupt.theta[1]" valueReference="36" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-8"/>
    <Float64 name="abrupt.theta[2]" valueReference="37" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-9"/>
    <Float64 name="fault_scale[1]" valueReference="38" description="Multiplier on the fault function Theta of joint 1; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="fault_scale[2]" valueReference="39" description="Multiplier on the fault function Theta of joint 2; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="q_true[1]" valueReference="40" description="True position of joint 1 (q[1] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_true[2]" valueReference="41" description="True position of joint 2 (q[2] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="sensor.noise_std[1]" valueReference="42" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.noise_std[2]" valueReference="43" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Int32 name="sensor.seed" valueReference="44" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="sensor.resolution[1]" valueReference="45" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.resolution[2]" valueReference="46" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Boolean name="actuator.saturate" valueReference="47" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="actuator.tau_max[1]" valueReference="48" description="Torque limit of the actuator of joint 1 (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150"/>
    <Float64 name="actuator.tau_max[2]" valueReference="49" description="Torque limit of the actuator of joint 2 (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="4" dependencies="42 44 45" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="5" dependencies="43 44 46" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies="1 12 13 14 15 16 17 18 19 20 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="1 12 13 14 15 16 17 18 19 20 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="1 27 28 30 32 34" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="11" dependencies="1 27 29 31 33 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies="21 42 44 45" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="22 43 44 46" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="7" dependencies="24" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="8" dependencies="1 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="1 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="1 27 28 30 32 34" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 27 29 31 33 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="21" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="41" dependencies="22" dependenciesKind="dependent"/>
  </ModelStructure>

</fmiModelDescription>
