<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ThreeJointPlant"
  instantiationToken="{6b544863-be49-fc01-b990-193aa7b334bc}"
  description="Rigid-body model with friction and injected actuator faults for the 3-joint arm three_joint_arm (three_joint_arm.urdf, chain base to forearm)"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ThreeJointPlant"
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
    <Float64 name="tau[1]" valueReference="2" description="Torque applied at joint 1, held over the step (base_yaw)" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="tau[2]" valueReference="3" description="Torque applied at joint 2, held over the step (shoulder)" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="tau[3]" valueReference="4" description="Torque applied at joint 3, held over the step (extension)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="q[1]" valueReference="5" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q[2]" valueReference="6" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q[3]" valueReference="7" description="Measured position of joint 3: the true position with the sensor's noise and quantisation (none by default) (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="qdot[1]" valueReference="8" description="True velocity of joint 1 (not available to a velocity-free controller) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot[2]" valueReference="9" description="True velocity of joint 2 (not available to a velocity-free controller) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot[3]" valueReference="10" description="True velocity of joint 3 (not available to a velocity-free controller) (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zeta[1]" valueReference="11" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1] (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta[2]" valueReference="12" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2] (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta[3]" valueReference="13" description="True lumped unknown input D + Phi acting on the acceleration of joint 3, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[3] (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="kappa" valueReference="14" description="Fault activation kappa of joint i: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3); i = 1 … 3: base_yaw, shoulder, extension" causality="output" variability="continuous" initial="calculated">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q0[1]" valueReference="15" description="Initial position of joint 1 (base_yaw)" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="q0[2]" valueReference="16" description="Initial position of joint 2 (shoulder)" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="q0[3]" valueReference="17" description="Initial position of joint 3 (extension)" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="qdot0[1]" valueReference="18" description="Initial velocity of joint 1 (base_yaw)" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="qdot0[2]" valueReference="19" description="Initial velocity of joint 2 (shoulder)" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="qdot0[3]" valueReference="20" description="Initial velocity of joint 3 (extension)" causality="parameter" variability="fixed" unit="m/s" start="0"/>
    <Int32 name="fault" valueReference="21" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="incipient.Tf" valueReference="22" description="Onset time of the incipient fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="s" min="0" start="15 20 20">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="incipient.rate" valueReference="23" description="Growth rate of the incipient fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="1/s" min="0" start="8 8 8">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="abrupt.Tf" valueReference="24" description="Onset time of the abrupt fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="s" min="0" start="10 10 10">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="abrupt.rate" valueReference="25" description="Growth rate of the abrupt fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="1/s" min="0" start="12 12 12">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="abrupt.theta[1]" valueReference="26" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2) (base_yaw)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="abrupt.theta[2]" valueReference="27" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2) (shoulder)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="abrupt.theta[3]" valueReference="28" description="Size Theta of the abrupt fault on joint 3 (sign fitted to Table 2) (extension)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="q_true[1]" valueReference="29" description="True position of joint 1 (q[1] is what the sensor reports) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_true[2]" valueReference="30" description="True position of joint 2 (q[2] is what the sensor reports) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_true[3]" valueReference="31" description="True position of joint 3 (q[3] is what the sensor reports) (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="sensor.noise_std[1]" valueReference="32" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point) (base_yaw)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.noise_std[2]" valueReference="33" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point) (shoulder)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.noise_std[3]" valueReference="34" description="Standard deviation of the white Gaussian noise on the measured position of joint 3 (one draw per communication point) (extension)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Int32 name="sensor.seed" valueReference="35" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="sensor.resolution[1]" valueReference="36" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal) (base_yaw)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.resolution[2]" valueReference="37" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal) (shoulder)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="sensor.resolution[3]" valueReference="38" description="Encoder resolution of joint 3: the measured position is rounded to a multiple of it after the noise (0 = ideal) (extension)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Boolean name="actuator.saturate" valueReference="39" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="actuator.tau_max[1]" valueReference="40" description="Torque limit of the actuator of joint 1 (when actuator.saturate) (base_yaw)" causality="parameter" variability="fixed" unit="N.m" min="0" start="40"/>
    <Float64 name="actuator.tau_max[2]" valueReference="41" description="Torque limit of the actuator of joint 2 (when actuator.saturate) (shoulder)" causality="parameter" variability="fixed" unit="N.m" min="0" start="30"/>
    <Float64 name="actuator.tau_max[3]" valueReference="42" description="Torque limit of the actuator of joint 3 (when actuator.saturate) (extension)" causality="parameter" variability="fixed" unit="N" min="0" start="100"/>
    <Float64 name="payload.mass" valueReference="43" description="Payload mass the true arm carries at the tip link forearm" causality="parameter" variability="fixed" unit="kg" start="0"/>
    <Float64 name="payload.com" valueReference="44" description="payload.com[1]: Payload centre of mass, x in the frame of the tip link forearm; payload.com[2]: Payload centre of mass, y in the frame of the tip link forearm; payload.com[3]: Payload centre of mass, z in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="gravity" valueReference="45" description="gravity[1]: Acceleration of free fall, x in the base frame base (URDF convention); gravity[2]: Acceleration of free fall, y in the base frame base (URDF convention); gravity[3]: Acceleration of free fall, z in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="0 0 -9.81">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="friction.viscous[1]" valueReference="46" description="Viscous friction coefficient of joint 1 (URDF dynamics damping) (base_yaw)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.5"/>
    <Float64 name="friction.viscous[2]" valueReference="47" description="Viscous friction coefficient of joint 2 (URDF dynamics damping) (shoulder)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0"/>
    <Float64 name="friction.viscous[3]" valueReference="48" description="Viscous friction coefficient of joint 3 (URDF dynamics damping) (extension)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="2"/>
    <Float64 name="friction.coulomb[1]" valueReference="49" description="Coulomb friction of joint 1 (URDF dynamics friction) (base_yaw)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="friction.coulomb[2]" valueReference="50" description="Coulomb friction of joint 2 (URDF dynamics friction) (shoulder)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0"/>
    <Float64 name="friction.coulomb[3]" valueReference="51" description="Coulomb friction of joint 3 (URDF dynamics friction) (extension)" causality="parameter" variability="fixed" unit="N" min="0" start="0"/>
    <Float64 name="incipient.theta[1]" valueReference="52" description="Constant size Theta of the incipient fault on joint 1: the paper's state-dependent Theta belongs to its 2-DOF arm (base_yaw)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="incipient.theta[2]" valueReference="53" description="Constant size Theta of the incipient fault on joint 2: the paper's state-dependent Theta belongs to its 2-DOF arm (shoulder)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="incipient.theta[3]" valueReference="54" description="Constant size Theta of the incipient fault on joint 3: the paper's state-dependent Theta belongs to its 2-DOF arm (extension)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="5" dependencies="32 35 36" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="6" dependencies="33 35 37" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="7" dependencies="34 35 38" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies="1 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="12" dependencies="1 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="13" dependencies="1 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="14" dependencies="1 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies="15 32 35 36" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="16 33 35 37" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="17 34 35 38" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="18" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="9" dependencies="19" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="10" dependencies="20" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 15 16 17 18 19 20 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="1 15 16 17 18 19 20 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="1 15 16 17 18 19 20 21 22 23 24 25 26 27 28 43 44 45 46 47 48 49 50 51 52 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="1 21 22 23 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="15" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="30" dependencies="16" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="31" dependencies="17" dependenciesKind="dependent"/>
  </ModelStructure>

</fmiModelDescription>
