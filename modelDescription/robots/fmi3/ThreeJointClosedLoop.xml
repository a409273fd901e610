<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ThreeJointClosedLoop"
  instantiationToken="{49acc251-9858-18ed-da78-f42ad469d9dd}"
  description="The ThreeJointController and the ThreeJointPlant of the 3-joint arm three_joint_arm (three_joint_arm.urdf, chain base to forearm) wired in one FMU (plant q to controller q, controller tau to plant tau), stepped together at the controller's sample period inside each communication step"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ThreeJointClosedLoop"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    fixedInternalStepSize="0.001"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>

  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s3"><BaseUnit s="-3"/></Unit>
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
    <Float64 name="controller.q_ref[1]" valueReference="2" description="External reference position of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="controller.q_ref[2]" valueReference="3" description="External reference position of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="controller.q_ref[3]" valueReference="4" description="External reference position of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="controller.qdot_ref[1]" valueReference="5" description="External reference velocity of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="controller.qdot_ref[2]" valueReference="6" description="External reference velocity of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="controller.qdot_ref[3]" valueReference="7" description="External reference velocity of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="controller.qddot_ref[1]" valueReference="8" description="External reference acceleration of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="controller.qddot_ref[2]" valueReference="9" description="External reference acceleration of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="controller.qddot_ref[3]" valueReference="10" description="External reference acceleration of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="controller.tau[1]" valueReference="11" description="Commanded torque of joint 1, from q at this communication point; hold it over the step (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="controller.tau[2]" valueReference="12" description="Commanded torque of joint 2, from q at this communication point; hold it over the step (shoulder)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="controller.tau[3]" valueReference="13" description="Commanded torque of joint 3, from q at this communication point; hold it over the step (extension)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="controller.q_hat[1]" valueReference="14" description="Observer estimate of the position of joint 1 at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_hat[2]" valueReference="15" description="Observer estimate of the position of joint 2 at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_hat[3]" valueReference="16" description="Observer estimate of the position of joint 3 at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="controller.qdot_hat[1]" valueReference="17" description="Observer estimate of the velocity of joint 1 at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="controller.qdot_hat[2]" valueReference="18" description="Observer estimate of the velocity of joint 2 at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="controller.qdot_hat[3]" valueReference="19" description="Observer estimate of the velocity of joint 3 at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="controller.zeta_hat[1]" valueReference="20" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1 (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="controller.zeta_hat[2]" valueReference="21" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2 (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="controller.zeta_hat[3]" valueReference="22" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 3 (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="controller.q_des[1]" valueReference="23" description="Reference position of joint 1 being tracked at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_des[2]" valueReference="24" description="Reference position of joint 2 being tracked at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_des[3]" valueReference="25" description="Reference position of joint 3 being tracked at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="controller.e[1]" valueReference="26" description="Tracking error q[1] - q_des[1] (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.e[2]" valueReference="27" description="Tracking error q[2] - q_des[2] (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.e[3]" valueReference="28" description="Tracking error q[3] - q_des[3] (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="controller.gamma1" valueReference="29" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="controller.gamma2" valueReference="30" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="controller.gamma3" valueReference="31" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="controller.epsilon" valueReference="32" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="controller.kp" valueReference="33" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="controller.kv" valueReference="34" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Int32 name="controller.law" valueReference="35" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="controller.reference" valueReference="36" description="Reference: 2 = external (the inputs q_ref, qdot_ref, qddot_ref); the paper's trajectory (1) exists for the paper's arm only" causality="parameter" variability="fixed" min="2" max="2" start="2"/>
    <Int32 name="controller.observer_form" valueReference="37" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_o" valueReference="38" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="controller.gain_form" valueReference="39" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_c" valueReference="40" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="controller.tau_f" valueReference="41" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="controller.saturate" valueReference="42" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="controller.tau_max[1]" valueReference="43" description="Torque limit of joint 1 (when saturate) (base_yaw)" causality="parameter" variability="tunable" unit="N.m" min="0" start="40"/>
    <Float64 name="controller.tau_max[2]" valueReference="44" description="Torque limit of joint 2 (when saturate) (shoulder)" causality="parameter" variability="tunable" unit="N.m" min="0" start="30"/>
    <Float64 name="controller.tau_max[3]" valueReference="45" description="Torque limit of joint 3 (when saturate) (extension)" causality="parameter" variability="tunable" unit="N" min="0" start="100"/>
    <Float64 name="controller.ramp_time" valueReference="46" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="controller.eso_gain[1]" valueReference="47" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.eso_gain[2]" valueReference="48" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.eso_gain[3]" valueReference="49" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="controller.kp_used" valueReference="50" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.kv_used" valueReference="51" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.sample_period" valueReference="52" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="controller.input_delay" valueReference="53" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="controller.payload.mass" valueReference="54" description="Payload mass the controller's nominal model carries at the tip link forearm" causality="parameter" variability="fixed" unit="kg" start="0"/>
    <Float64 name="controller.payload.com" valueReference="55" description="payload.com[1]: Payload centre of mass in the nominal model, x in the frame of the tip link forearm; payload.com[2]: Payload centre of mass in the nominal model, y in the frame of the tip link forearm; payload.com[3]: Payload centre of mass in the nominal model, z in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="controller.gravity" valueReference="56" description="gravity[1]: Acceleration of free fall in the nominal model, x in the base frame base (URDF convention); gravity[2]: Acceleration of free fall in the nominal model, y in the base frame base (URDF convention); gravity[3]: Acceleration of free fall in the nominal model, z in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="0 0 -9.81">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.q[1]" valueReference="57" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q[2]" valueReference="58" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q[3]" valueReference="59" description="Measured position of joint 3: the true position with the sensor's noise and quantisation (none by default) (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="plant.qdot[1]" valueReference="60" description="True velocity of joint 1 (not available to a velocity-free controller) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="plant.qdot[2]" valueReference="61" description="True velocity of joint 2 (not available to a velocity-free controller) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="plant.qdot[3]" valueReference="62" description="True velocity of joint 3 (not available to a velocity-free controller) (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="plant.zeta[1]" valueReference="63" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1] (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="plant.zeta[2]" valueReference="64" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2] (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="plant.zeta[3]" valueReference="65" description="True lumped unknown input D + Phi acting on the acceleration of joint 3, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[3] (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="plant.kappa" valueReference="66" description="Fault activation kappa of joint i: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3); i = 1 … 3: base_yaw, shoulder, extension" causality="output" variability="continuous" initial="calculated">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.q0[1]" valueReference="67" description="Initial position of joint 1 (base_yaw)" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="plant.q0[2]" valueReference="68" description="Initial position of joint 2 (shoulder)" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="plant.q0[3]" valueReference="69" description="Initial position of joint 3 (extension)" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="plant.qdot0[1]" valueReference="70" description="Initial velocity of joint 1 (base_yaw)" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="plant.qdot0[2]" valueReference="71" description="Initial velocity of joint 2 (shoulder)" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="plant.qdot0[3]" valueReference="72" description="Initial velocity of joint 3 (extension)" causality="parameter" variability="fixed" unit="m/s" start="0"/>
    <Int32 name="plant.fault" valueReference="73" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="plant.incipient.Tf" valueReference="74" description="Onset time of the incipient fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="s" min="0" start="15 20 20">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.incipient.rate" valueReference="75" description="Growth rate of the incipient fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="1/s" min="0" start="8 8 8">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.abrupt.Tf" valueReference="76" description="Onset time of the abrupt fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="s" min="0" start="10 10 10">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.abrupt.rate" valueReference="77" description="Growth rate of the abrupt fault on joint i; i = 1 … 3: base_yaw, shoulder, extension" causality="parameter" variability="fixed" unit="1/s" min="0" start="12 12 12">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.abrupt.theta[1]" valueReference="78" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2) (base_yaw)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="plant.abrupt.theta[2]" valueReference="79" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2) (shoulder)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="plant.abrupt.theta[3]" valueReference="80" description="Size Theta of the abrupt fault on joint 3 (sign fitted to Table 2) (extension)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="plant.q_true[1]" valueReference="81" description="True position of joint 1 (q[1] is what the sensor reports) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q_true[2]" valueReference="82" description="True position of joint 2 (q[2] is what the sensor reports) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q_true[3]" valueReference="83" description="True position of joint 3 (q[3] is what the sensor reports) (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="plant.sensor.noise_std[1]" valueReference="84" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point) (base_yaw)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.noise_std[2]" valueReference="85" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point) (shoulder)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.noise_std[3]" valueReference="86" description="Standard deviation of the white Gaussian noise on the measured position of joint 3 (one draw per communication point) (extension)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Int32 name="plant.sensor.seed" valueReference="87" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="plant.sensor.resolution[1]" valueReference="88" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal) (base_yaw)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.resolution[2]" valueReference="89" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal) (shoulder)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.resolution[3]" valueReference="90" description="Encoder resolution of joint 3: the measured position is rounded to a multiple of it after the noise (0 = ideal) (extension)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Boolean name="plant.actuator.saturate" valueReference="91" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="plant.actuator.tau_max[1]" valueReference="92" description="Torque limit of the actuator of joint 1 (when actuator.saturate) (base_yaw)" causality="parameter" variability="fixed" unit="N.m" min="0" start="40"/>
    <Float64 name="plant.actuator.tau_max[2]" valueReference="93" description="Torque limit of the actuator of joint 2 (when actuator.saturate) (shoulder)" causality="parameter" variability="fixed" unit="N.m" min="0" start="30"/>
    <Float64 name="plant.actuator.tau_max[3]" valueReference="94" description="Torque limit of the actuator of joint 3 (when actuator.saturate) (extension)" causality="parameter" variability="fixed" unit="N" min="0" start="100"/>
    <Float64 name="plant.payload.mass" valueReference="95" description="Payload mass the true arm carries at the tip link forearm" causality="parameter" variability="fixed" unit="kg" start="0"/>
    <Float64 name="plant.payload.com" valueReference="96" description="payload.com[1]: Payload centre of mass, x in the frame of the tip link forearm; payload.com[2]: Payload centre of mass, y in the frame of the tip link forearm; payload.com[3]: Payload centre of mass, z in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.gravity" valueReference="97" description="gravity[1]: Acceleration of free fall, x in the base frame base (URDF convention); gravity[2]: Acceleration of free fall, y in the base frame base (URDF convention); gravity[3]: Acceleration of free fall, z in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="0 0 -9.81">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="plant.friction.viscous[1]" valueReference="98" description="Viscous friction coefficient of joint 1 (URDF dynamics damping) (base_yaw)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.5"/>
    <Float64 name="plant.friction.viscous[2]" valueReference="99" description="Viscous friction coefficient of joint 2 (URDF dynamics damping) (shoulder)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0"/>
    <Float64 name="plant.friction.viscous[3]" valueReference="100" description="Viscous friction coefficient of joint 3 (URDF dynamics damping) (extension)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="2"/>
    <Float64 name="plant.friction.coulomb[1]" valueReference="101" description="Coulomb friction of joint 1 (URDF dynamics friction) (base_yaw)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0.1"/>
    <Float64 name="plant.friction.coulomb[2]" valueReference="102" description="Coulomb friction of joint 2 (URDF dynamics friction) (shoulder)" causality="parameter" variability="fixed" unit="N.m" min="0" start="0"/>
    <Float64 name="plant.friction.coulomb[3]" valueReference="103" description="Coulomb friction of joint 3 (URDF dynamics friction) (extension)" causality="parameter" variability="fixed" unit="N" min="0" start="0"/>
    <Float64 name="plant.incipient.theta[1]" valueReference="104" description="Constant size Theta of the incipient fault on joint 1: the paper's state-dependent Theta belongs to its 2-DOF arm (base_yaw)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="plant.incipient.theta[2]" valueReference="105" description="Constant size Theta of the incipient fault on joint 2: the paper's state-dependent Theta belongs to its 2-DOF arm (shoulder)" causality="parameter" variability="fixed" unit="rad/s2" start="0"/>
    <Float64 name="plant.incipient.theta[3]" valueReference="106" description="Constant size Theta of the incipient fault on joint 3: the paper's state-dependent Theta belongs to its 2-DOF arm (extension)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="monitor.start" valueReference="107" description="Start of the window over which the monitor's metrics are taken (the paper's Table 2 uses 3 s)" causality="parameter" variability="fixed" unit="s" min="0" start="3"/>
    <Float64 name="monitor.recovery_bound" valueReference="108" description="Tracking error below which a joint counts as recovered from the fault (monitor.recovery_time)" causality="parameter" variability="fixed" unit="rad" min="0" start="0.001"/>
    <Float64 name="monitor.divergence_bound" valueReference="109" description="Tracking error beyond which the run counts as diverged (monitor.diverged)" causality="parameter" variability="fixed" unit="rad" min="0" start="1"/>
    <Float64 name="monitor.rmse[1]" valueReference="110" description="RMS of plant.q_true[1] - controller.q_des[1] over the window, from every tick (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.rmse[2]" valueReference="111" description="RMS of plant.q_true[2] - controller.q_des[2] over the window, from every tick (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.rmse[3]" valueReference="112" description="RMS of plant.q_true[3] - controller.q_des[3] over the window, from every tick (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.max_error[1]" valueReference="113" description="Largest |plant.q_true[1] - controller.q_des[1]| over the window (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.max_error[2]" valueReference="114" description="Largest |plant.q_true[2] - controller.q_des[2]| over the window (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.max_error[3]" valueReference="115" description="Largest |plant.q_true[3] - controller.q_des[3]| over the window (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.peak_torque[1]" valueReference="116" description="Largest |controller.tau[1]| over the window (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.peak_torque[2]" valueReference="117" description="Largest |controller.tau[2]| over the window (shoulder)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.peak_torque[3]" valueReference="118" description="Largest |controller.tau[3]| over the window (extension)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="monitor.torque_noise[1]" valueReference="119" description="Standard deviation of controller.tau[1] minus its centred 51-tick moving average over the window (the last 25 ticks left out) (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.torque_noise[2]" valueReference="120" description="Standard deviation of controller.tau[2] minus its centred 51-tick moving average over the window (the last 25 ticks left out) (shoulder)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.torque_noise[3]" valueReference="121" description="Standard deviation of controller.tau[3] minus its centred 51-tick moving average over the window (the last 25 ticks left out) (extension)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="monitor.recovery_time" valueReference="122" description="monitor.recovery_time[1]: Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 1| above monitor.recovery_bound; 0 if none (base_yaw); monitor.recovery_time[2]: Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 2| above monitor.recovery_bound; 0 if none (shoulder); monitor.recovery_time[3]: Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 3| above monitor.recovery_bound; 0 if none (extension)" causality="output" variability="continuous" initial="calculated" unit="s">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="monitor.diverged" valueReference="123" description="Whether the tracking error of a joint exceeded monitor.divergence_bound at some tick" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="11" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="12" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="13" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="14" dependencies="84 87 88" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="15" dependencies="85 87 89" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="16" dependencies="86 87 90" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies="1 2 36 46 84 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="24" dependencies="1 3 36 46 85 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="25" dependencies="1 4 36 46 86 87 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="26" dependencies="1 2 36 46 84 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies="1 3 36 46 85 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="1 4 36 46 86 87 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="57" dependencies="84 87 88" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="58" dependencies="85 87 89" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="59" dependencies="86 87 90" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies="1 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="64" dependencies="1 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="65" dependencies="1 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="66" dependencies="1 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="110" dependencies="1 2 36 46 84 87 88 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="111" dependencies="1 3 36 46 85 87 89 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="112" dependencies="1 4 36 46 86 87 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="113" dependencies="1 2 36 46 84 87 88 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="114" dependencies="1 3 36 46 85 87 89 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="115" dependencies="1 4 36 46 86 87 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="122" dependencies="1 2 3 4 36 46 73 74 76 84 85 86 87 88 89 90 108" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="123" dependencies="1 2 3 4 36 46 84 85 86 87 88 89 90 109" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="67 84 87 88" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="68 85 87 89" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="69 86 87 90" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies=""/>
    <InitialUnknown valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies="1 2 36 46 67 84 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="1 3 36 46 68 85 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="1 4 36 46 69 86 87 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="1 2 36 46 67 84 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 3 36 46 68 85 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="1 4 36 46 69 86 87 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="29 30 31 32 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="29 30 31 32 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="29 30 31 32 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="33 39 40" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="34 39 40" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="67 84 87 88" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="68 85 87 89" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="69 86 87 90" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="70" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="61" dependencies="71" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="62" dependencies="72" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="63" dependencies="1 67 68 69 70 71 72 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="64" dependencies="1 67 68 69 70 71 72 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="65" dependencies="1 67 68 69 70 71 72 73 74 75 76 77 78 79 80 95 96 97 98 99 100 101 102 103 104 105 106" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="66" dependencies="1 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="81" dependencies="67" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="82" dependencies="68" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="83" dependencies="69" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="110" dependencies="1 2 36 46 67 84 87 88 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="111" dependencies="1 3 36 46 68 85 87 89 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="112" dependencies="1 4 36 46 69 86 87 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="113" dependencies="1 2 36 46 67 84 87 88 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="114" dependencies="1 3 36 46 68 85 87 89 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="115" dependencies="1 4 36 46 69 86 87 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53 54 55 56 67 68 69 84 85 86 87 88 89 90 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="122" dependencies="1 2 3 4 36 46 67 68 69 73 74 76 84 85 86 87 88 89 90 108" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="123" dependencies="1 2 3 4 36 46 67 68 69 84 85 86 87 88 89 90 109" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
