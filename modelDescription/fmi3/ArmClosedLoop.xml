<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmClosedLoop"
  instantiationToken="{58a3ebd1-45c0-474f-80d8-013df12a3f76}"
  description="The ArmController and the ArmPlant wired in one FMU (plant q to controller q, controller tau to plant tau), stepped together at the controller's sample period inside each communication step"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ArmClosedLoop"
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
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s3"><BaseUnit s="-3"/></Unit>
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
    <Float64 name="controller.q_ref" valueReference="2" description="External reference position of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.qdot_ref" valueReference="3" description="External reference velocity of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.qddot_ref" valueReference="4" description="External reference acceleration of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.tau" valueReference="5" description="Commanded torque of joint i, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.q_hat" valueReference="6" description="Observer estimate of the position of joint i at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.qdot_hat" valueReference="7" description="Observer estimate of the velocity of joint i at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.zeta_hat" valueReference="8" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint i" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.q_des" valueReference="9" description="Reference position of joint i being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.e" valueReference="10" description="Tracking error q[i] - q_des[i]" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.gamma1" valueReference="11" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="controller.gamma2" valueReference="12" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="controller.gamma3" valueReference="13" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="controller.epsilon" valueReference="14" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="controller.kp" valueReference="15" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="controller.kv" valueReference="16" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Float64 name="controller.m1" valueReference="17" description="Nominal mass of link 1 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="controller.m2" valueReference="18" description="Nominal mass of link 2 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="controller.l1" valueReference="19" description="Nominal length of link 1 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="controller.l2" valueReference="20" description="Nominal length of link 2 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="controller.r1" valueReference="21" description="Nominal distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="controller.r2" valueReference="22" description="Nominal distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="controller.I1" valueReference="23" description="Nominal moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="controller.I2" valueReference="24" description="Nominal moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="controller.g" valueReference="25" description="Nominal gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Int32 name="controller.law" valueReference="26" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="controller.reference" valueReference="27" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="controller.observer_form" valueReference="28" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_o" valueReference="29" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="controller.gain_form" valueReference="30" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_c" valueReference="31" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="controller.tau_f" valueReference="32" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="controller.saturate" valueReference="33" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="controller.tau_max" valueReference="34" description="Torque limit of joint i (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150 150">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="controller.ramp_time" valueReference="35" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="controller.eso_gain[1]" valueReference="36" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.eso_gain[2]" valueReference="37" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.eso_gain[3]" valueReference="38" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="controller.kp_used" valueReference="39" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.kv_used" valueReference="40" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.sample_period" valueReference="41" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="controller.input_delay" valueReference="42" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="plant.q" valueReference="43" description="Measured position of joint i: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.qdot" valueReference="44" description="True velocity of joint i (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.zeta" valueReference="45" description="True lumped unknown input D + Phi acting on the acceleration of joint i, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[i]" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.kappa" valueReference="46" description="Fault activation kappa of joint i: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.m1" valueReference="47" description="Mass of link 1" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="plant.m2" valueReference="48" description="Mass of link 2" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="plant.l1" valueReference="49" description="Length of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="plant.l2" valueReference="50" description="Length of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="plant.r1" valueReference="51" description="Distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="plant.r2" valueReference="52" description="Distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="plant.I1" valueReference="53" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="plant.I2" valueReference="54" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="plant.g" valueReference="55" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Float64 name="plant.q0" valueReference="56" description="Initial position of joint i" causality="parameter" variability="fixed" unit="rad" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.qdot0" valueReference="57" description="Initial velocity of joint i" causality="parameter" variability="fixed" unit="rad/s" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Boolean name="plant.friction" valueReference="58" description="Joint friction Fr(qdot) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="plant.disturbance" valueReference="59" description="External disturbance tau_d(q, t) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="plant.fault" valueReference="60" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="plant.incipient.Tf" valueReference="61" description="Onset time of the incipient fault on joint i" causality="parameter" variability="fixed" unit="s" min="0" start="15 20">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.incipient.rate" valueReference="62" description="Growth rate of the incipient fault on joint i" causality="parameter" variability="fixed" unit="1/s" min="0" start="8 8">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.abrupt.Tf" valueReference="63" description="Onset time of the abrupt fault on joint i" causality="parameter" variability="fixed" unit="s" min="0" start="10 10">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.abrupt.rate" valueReference="64" description="Growth rate of the abrupt fault on joint i" causality="parameter" variability="fixed" unit="1/s" min="0" start="12 12">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.abrupt.theta" valueReference="65" description="Size Theta of the abrupt fault on joint i (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-8 -9">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.fault_scale" valueReference="66" description="Multiplier on the fault function Theta of joint i; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1 1">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.q_true" valueReference="67" description="True position of joint i (q[i] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="plant.sensor.noise_std" valueReference="68" description="Standard deviation of the white Gaussian noise on the measured position of joint i (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Int32 name="plant.sensor.seed" valueReference="69" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="plant.sensor.resolution" valueReference="70" description="Encoder resolution of joint i: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Boolean name="plant.actuator.saturate" valueReference="71" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="plant.actuator.tau_max" valueReference="72" description="Torque limit of the actuator of joint i (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150 150">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="monitor.start" valueReference="73" description="Start of the window over which the monitor's metrics are taken (the paper's Table 2 uses 3 s)" causality="parameter" variability="fixed" unit="s" min="0" start="3"/>
    <Float64 name="monitor.recovery_bound" valueReference="74" description="Tracking error below which a joint counts as recovered from the fault (monitor.recovery_time)" causality="parameter" variability="fixed" unit="rad" min="0" start="0.001"/>
    <Float64 name="monitor.divergence_bound" valueReference="75" description="Tracking error beyond which the run counts as diverged (monitor.diverged)" causality="parameter" variability="fixed" unit="rad" min="0" start="1"/>
    <Float64 name="monitor.rmse" valueReference="76" description="RMS of plant.q_true[i] - controller.q_des[i] over the window, from every tick" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="monitor.max_error" valueReference="77" description="monitor.max_error[1]: Largest |plant.q_true[1] - controller.q_des[1]| over the window; monitor.max_error[2]: Largest |plant.q_true[2] - controller.q_des[2]| over the window" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="monitor.peak_torque" valueReference="78" description="monitor.peak_torque[1]: Largest |controller.tau[1]| over the window; monitor.peak_torque[2]: Largest |controller.tau[2]| over the window" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="monitor.torque_noise" valueReference="79" description="Standard deviation of controller.tau[i] minus its centred 51-tick moving average over the window (the last 25 ticks left out)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="monitor.recovery_time" valueReference="80" description="monitor.recovery_time[1]: Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 1| above monitor.recovery_bound; 0 if none; monitor.recovery_time[2]: Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 2| above monitor.recovery_bound; 0 if none" causality="output" variability="continuous" initial="calculated" unit="s">
      <Dimension start="2"/>
    </Float64>
    <Boolean name="monitor.diverged" valueReference="81" description="Whether the tracking error of a joint exceeded monitor.divergence_bound at some tick" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="5" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="68 69 70" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies="1 2 27 35 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="1 2 27 35 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="43" dependencies="68 69 70" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies="1 47 48 49 50 51 52 53 54 55 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="1 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="76" dependencies="1 2 27 35 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="77" dependencies="1 2 27 35 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="78" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="79" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="80" dependencies="1 2 27 35 60 61 63 68 69 70 74" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="81" dependencies="1 2 27 35 68 69 70 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 56 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="56 68 69 70" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies="1 2 27 35 56 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="1 2 27 35 56 68 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="11 12 13 14 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="11 12 13 14 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="11 12 13 14 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="15 30 31" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="16 30 31" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="56 68 69 70" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="57" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="45" dependencies="1 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="1 60 61 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="67" dependencies="56" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="76" dependencies="1 2 27 35 56 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="77" dependencies="1 2 27 35 56 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="78" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 56 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="79" dependencies="1 2 3 4 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41 42 56 68 69 70 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="80" dependencies="1 2 27 35 56 60 61 63 68 69 70 74" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="81" dependencies="1 2 27 35 56 68 69 70 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
