<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ArmPlant" guid="{abd64ccb-1f30-e9de-b7b7-5f2b9d73fbdc}" description="2-DOF planar robot arm with friction, disturbance and injected actuator faults (Tran et al., Actuators 2024, 13, 207), integrated with RK4 substeps between communication points" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ArmPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau[1]" valueReference="1" causality="input" variability="continuous" description="Torque applied at joint 1, held over the step"><Real unit="N.m" start="0"/></ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="2" causality="input" variability="continuous" description="Torque applied at joint 2, held over the step"><Real unit="N.m" start="0"/></ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="qdot[1]" valueReference="5" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 1 (not available to a velocity-free controller)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot[2]" valueReference="6" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 2 (not available to a velocity-free controller)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="zeta[1]" valueReference="7" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1]"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta[2]" valueReference="8" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2]"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="kappa[1]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 1: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)"><Real/></ScalarVariable>
    <ScalarVariable name="kappa[2]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 2: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)"><Real/></ScalarVariable>
    <ScalarVariable name="m1" valueReference="11" causality="parameter" variability="fixed" description="Mass of link 1"><Real unit="kg" min="0" start="1.5"/></ScalarVariable>
    <ScalarVariable name="m2" valueReference="12" causality="parameter" variability="fixed" description="Mass of link 2"><Real unit="kg" min="0" start="1.3"/></ScalarVariable>
    <ScalarVariable name="l1" valueReference="13" causality="parameter" variability="fixed" description="Length of link 1"><Real unit="m" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="l2" valueReference="14" causality="parameter" variability="fixed" description="Length of link 2"><Real unit="m" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="r1" valueReference="15" causality="parameter" variability="fixed" description="Distance from joint 1 to the centre of mass of link 1"><Real unit="m" min="0" start="0.5"/></ScalarVariable>
    <ScalarVariable name="r2" valueReference="16" causality="parameter" variability="fixed" description="Distance from joint 2 to the centre of mass of link 2"><Real unit="m" min="0" start="0.4"/></ScalarVariable>
    <ScalarVariable name="I1" valueReference="17" causality="parameter" variability="fixed" description="Moment of inertia of link 1 about its centre of mass"><Real unit="kg.m2" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="I2" valueReference="18" causality="parameter" variability="fixed" description="Moment of inertia of link 2 about its centre of mass"><Real unit="kg.m2" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="19" causality="parameter" variability="fixed" description="Gravitational acceleration"><Real unit="m/s2" min="0" start="9.81"/></ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="20" causality="parameter" variability="fixed" description="Initial position of joint 1"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="21" causality="parameter" variability="fixed" description="Initial position of joint 2"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot0[1]" valueReference="22" causality="parameter" variability="fixed" description="Initial velocity of joint 1"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot0[2]" valueReference="23" causality="parameter" variability="fixed" description="Initial velocity of joint 2"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="friction" valueReference="24" causality="parameter" variability="fixed" description="Joint friction Fr(qdot) acts (eq. 2)"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="disturbance" valueReference="25" causality="parameter" variability="fixed" description="External disturbance tau_d(q, t) acts (eq. 2)"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="fault" valueReference="26" causality="parameter" variability="fixed" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)"><Integer min="0" max="2" start="0"/></ScalarVariable>
    <ScalarVariable name="incipient.Tf[1]" valueReference="27" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 1"><Real unit="s" min="0" start="15"/></ScalarVariable>
    <ScalarVariable name="incipient.Tf[2]" valueReference="28" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 2"><Real unit="s" min="0" start="20"/></ScalarVariable>
    <ScalarVariable name="incipient.rate[1]" valueReference="29" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 1"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="incipient.rate[2]" valueReference="30" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 2"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="abrupt.Tf[1]" valueReference="31" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 1"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="abrupt.Tf[2]" valueReference="32" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 2"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="abrupt.rate[1]" valueReference="33" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 1"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="abrupt.rate[2]" valueReference="34" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 2"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="abrupt.theta[1]" valueReference="35" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2)"><Real unit="rad/s2" start="-8"/></ScalarVariable>
    <ScalarVariable name="abrupt.theta[2]" valueReference="36" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2)"><Real unit="rad/s2" start="-9"/></ScalarVariable>
    <ScalarVariable name="fault_scale[1]" valueReference="37" causality="parameter" variability="fixed" description="Multiplier on the fault function Theta of joint 1; -1 flips the fitted signs"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="fault_scale[2]" valueReference="38" causality="parameter" variability="fixed" description="Multiplier on the fault function Theta of joint 2; -1 flips the fitted signs"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="q_true[1]" valueReference="39" causality="output" variability="continuous" initial="calculated" description="True position of joint 1 (q[1] is what the sensor reports)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_true[2]" valueReference="40" causality="output" variability="continuous" initial="calculated" description="True position of joint 2 (q[2] is what the sensor reports)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="sensor.noise_std[1]" valueReference="41" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.noise_std[2]" valueReference="42" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.seed" valueReference="43" causality="parameter" variability="fixed" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="sensor.resolution[1]" valueReference="44" causality="parameter" variability="fixed" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.resolution[2]" valueReference="45" causality="parameter" variability="fixed" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="actuator.saturate" valueReference="46" causality="parameter" variability="fixed" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="actuator.tau_max[1]" valueReference="47" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 1 (when actuator.saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="actuator.tau_max[2]" valueReference="48" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 2 (when actuator.saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="20 41 43 44" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="21 42 43 45" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="26 27 29 31 33" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="26 28 30 32 34" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="21" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
