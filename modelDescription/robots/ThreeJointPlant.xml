<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ThreeJointPlant" guid="{6b544863-be49-fc01-b990-193aa7b334bc}" description="Rigid-body model with friction and injected actuator faults for the 3-joint arm three_joint_arm (three_joint_arm.urdf, chain base to forearm)" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ThreeJointPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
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
    <ScalarVariable name="tau[1]" valueReference="1" causality="input" variability="continuous" description="Torque applied at joint 1, held over the step (base_yaw)"><Real unit="N.m" start="0"/></ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="2" causality="input" variability="continuous" description="Torque applied at joint 2, held over the step (shoulder)"><Real unit="N.m" start="0"/></ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="3" causality="input" variability="continuous" description="Torque applied at joint 3, held over the step (extension)"><Real unit="N" start="0"/></ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default) (base_yaw)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default) (shoulder)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 3: the true position with the sensor's noise and quantisation (none by default) (extension)"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="qdot[1]" valueReference="7" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 1 (not available to a velocity-free controller) (base_yaw)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot[2]" valueReference="8" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 2 (not available to a velocity-free controller) (shoulder)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot[3]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 3 (not available to a velocity-free controller) (extension)"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="zeta[1]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1] (base_yaw)"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta[2]" valueReference="11" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2] (shoulder)"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta[3]" valueReference="12" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 3, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[3] (extension)"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="kappa[1]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 1: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3) (base_yaw)"><Real/></ScalarVariable>
    <ScalarVariable name="kappa[2]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 2: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3) (shoulder)"><Real/></ScalarVariable>
    <ScalarVariable name="kappa[3]" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 3: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3) (extension)"><Real/></ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="16" causality="parameter" variability="fixed" description="Initial position of joint 1 (base_yaw)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="17" causality="parameter" variability="fixed" description="Initial position of joint 2 (shoulder)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="18" causality="parameter" variability="fixed" description="Initial position of joint 3 (extension)"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot0[1]" valueReference="19" causality="parameter" variability="fixed" description="Initial velocity of joint 1 (base_yaw)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot0[2]" valueReference="20" causality="parameter" variability="fixed" description="Initial velocity of joint 2 (shoulder)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot0[3]" valueReference="21" causality="parameter" variability="fixed" description="Initial velocity of joint 3 (extension)"><Real unit="m/s" start="0"/></ScalarVariable>
    <ScalarVariable name="fault" valueReference="22" causality="parameter" variability="fixed" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)"><Integer min="0" max="2" start="0"/></ScalarVariable>
    <ScalarVariable name="incipient.Tf[1]" valueReference="23" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 1 (base_yaw)"><Real unit="s" min="0" start="15"/></ScalarVariable>
    <ScalarVariable name="incipient.Tf[2]" valueReference="24" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 2 (shoulder)"><Real unit="s" min="0" start="20"/></ScalarVariable>
    <ScalarVariable name="incipient.Tf[3]" valueReference="25" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 3 (extension)"><Real unit="s" min="0" start="20"/></ScalarVariable>
    <ScalarVariable name="incipient.rate[1]" valueReference="26" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 1 (base_yaw)"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="incipient.rate[2]" valueReference="27" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 2 (shoulder)"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="incipient.rate[3]" valueReference="28" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 3 (extension)"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="abrupt.Tf[1]" valueReference="29" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 1 (base_yaw)"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="abrupt.Tf[2]" valueReference="30" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 2 (shoulder)"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="abrupt.Tf[3]" valueReference="31" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 3 (extension)"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="abrupt.rate[1]" valueReference="32" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 1 (base_yaw)"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="abrupt.rate[2]" valueReference="33" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 2 (shoulder)"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="abrupt.rate[3]" valueReference="34" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 3 (extension)"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="abrupt.theta[1]" valueReference="35" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2) (base_yaw)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="abrupt.theta[2]" valueReference="36" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2) (shoulder)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="abrupt.theta[3]" valueReference="37" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 3 (sign fitted to Table 2) (extension)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="q_true[1]" valueReference="38" causality="output" variability="continuous" initial="calculated" description="True position of joint 1 (q[1] is what the sensor reports) (base_yaw)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_true[2]" valueReference="39" causality="output" variability="continuous" initial="calculated" description="True position of joint 2 (q[2] is what the sensor reports) (shoulder)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_true[3]" valueReference="40" causality="output" variability="continuous" initial="calculated" description="True position of joint 3 (q[3] is what the sensor reports) (extension)"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="sensor.noise_std[1]" valueReference="41" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point) (base_yaw)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.noise_std[2]" valueReference="42" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point) (shoulder)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.noise_std[3]" valueReference="43" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 3 (one draw per communication point) (extension)"><Real unit="m" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.seed" valueReference="44" causality="parameter" variability="fixed" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="sensor.resolution[1]" valueReference="45" causality="parameter" variability="fixed" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal) (base_yaw)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.resolution[2]" valueReference="46" causality="parameter" variability="fixed" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal) (shoulder)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="sensor.resolution[3]" valueReference="47" causality="parameter" variability="fixed" description="Encoder resolution of joint 3: the measured position is rounded to a multiple of it after the noise (0 = ideal) (extension)"><Real unit="m" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="actuator.saturate" valueReference="48" causality="parameter" variability="fixed" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="actuator.tau_max[1]" valueReference="49" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 1 (when actuator.saturate) (base_yaw)"><Real unit="N.m" min="0" start="40"/></ScalarVariable>
    <ScalarVariable name="actuator.tau_max[2]" valueReference="50" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 2 (when actuator.saturate) (shoulder)"><Real unit="N.m" min="0" start="30"/></ScalarVariable>
    <ScalarVariable name="actuator.tau_max[3]" valueReference="51" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 3 (when actuator.saturate) (extension)"><Real unit="N" min="0" start="100"/></ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="52" causality="parameter" variability="fixed" description="Payload mass the true arm carries at the tip link forearm"><Real unit="kg" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[1]" valueReference="53" causality="parameter" variability="fixed" description="Payload centre of mass, x in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[2]" valueReference="54" causality="parameter" variability="fixed" description="Payload centre of mass, y in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[3]" valueReference="55" causality="parameter" variability="fixed" description="Payload centre of mass, z in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="56" causality="parameter" variability="fixed" description="Acceleration of free fall, x in the base frame base (URDF convention)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="57" causality="parameter" variability="fixed" description="Acceleration of free fall, y in the base frame base (URDF convention)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="58" causality="parameter" variability="fixed" description="Acceleration of free fall, z in the base frame base (URDF convention)"><Real unit="m/s2" start="-9.81"/></ScalarVariable>
    <ScalarVariable name="friction.viscous[1]" valueReference="59" causality="parameter" variability="fixed" description="Viscous friction coefficient of joint 1 (URDF dynamics damping) (base_yaw)"><Real unit="N.m.s/rad" min="0" start="0.5"/></ScalarVariable>
    <ScalarVariable name="friction.viscous[2]" valueReference="60" causality="parameter" variability="fixed" description="Viscous friction coefficient of joint 2 (URDF dynamics damping) (shoulder)"><Real unit="N.m.s/rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="friction.viscous[3]" valueReference="61" causality="parameter" variability="fixed" description="Viscous friction coefficient of joint 3 (URDF dynamics damping) (extension)"><Real unit="N.s/m" min="0" start="2"/></ScalarVariable>
    <ScalarVariable name="friction.coulomb[1]" valueReference="62" causality="parameter" variability="fixed" description="Coulomb friction of joint 1 (URDF dynamics friction) (base_yaw)"><Real unit="N.m" min="0" start="0.1"/></ScalarVariable>
    <ScalarVariable name="friction.coulomb[2]" valueReference="63" causality="parameter" variability="fixed" description="Coulomb friction of joint 2 (URDF dynamics friction) (shoulder)"><Real unit="N.m" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="friction.coulomb[3]" valueReference="64" causality="parameter" variability="fixed" description="Coulomb friction of joint 3 (URDF dynamics friction) (extension)"><Real unit="N" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="incipient.theta[1]" valueReference="65" causality="parameter" variability="fixed" description="Constant size Theta of the incipient fault on joint 1: the paper's state-dependent Theta belongs to its 2-DOF arm (base_yaw)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="incipient.theta[2]" valueReference="66" causality="parameter" variability="fixed" description="Constant size Theta of the incipient fault on joint 2: the paper's state-dependent Theta belongs to its 2-DOF arm (shoulder)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="incipient.theta[3]" valueReference="67" causality="parameter" variability="fixed" description="Constant size Theta of the incipient fault on joint 3: the paper's state-dependent Theta belongs to its 2-DOF arm (extension)"><Real unit="m/s2" start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="16 41 44 45" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="5" dependencies="17 42 44 46" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="18 43 44 47" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="9" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="22 23 26 29 32" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="22 24 27 30 33" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="22 25 28 31 34" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="18" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
