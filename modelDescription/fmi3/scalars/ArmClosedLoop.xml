<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmClosedLoop"
  instantiationToken="{58a3ebd1-45c0-474f-80d8-013df12a3f76}+scalars"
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
    <Float64 name="controller.q_ref[1]" valueReference="2" description="External reference position of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="controller.q_ref[2]" valueReference="3" description="External reference position of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="controller.qdot_ref[1]" valueReference="4" description="External reference velocity of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="controller.qdot_ref[2]" valueReference="5" description="External reference velocity of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="controller.qddot_ref[1]" valueReference="6" description="External reference acceleration of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="controller.qddot_ref[2]" valueReference="7" description="External reference acceleration of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="controller.tau[1]" valueReference="8" description="Commanded torque of joint 1, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="controller.tau[2]" valueReference="9" description="Commanded torque of joint 2, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="controller.q_hat[1]" valueReference="10" description="Observer estimate of the position of joint 1 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_hat[2]" valueReference="11" description="Observer estimate of the position of joint 2 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.qdot_hat[1]" valueReference="12" description="Observer estimate of the velocity of joint 1 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="controller.qdot_hat[2]" valueReference="13" description="Observer estimate of the velocity of joint 2 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="controller.zeta_hat[1]" valueReference="14" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="controller.zeta_hat[2]" valueReference="15" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="controller.q_des[1]" valueReference="16" description="Reference position of joint 1 being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.q_des[2]" valueReference="17" description="Reference position of joint 2 being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.e[1]" valueReference="18" description="Tracking error q[1] - q_des[1]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.e[2]" valueReference="19" description="Tracking error q[2] - q_des[2]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="controller.gamma1" valueReference="20" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="controller.gamma2" valueReference="21" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="controller.gamma3" valueReference="22" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="controller.epsilon" valueReference="23" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="controller.kp" valueReference="24" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="controller.kv" valueReference="25" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Float64 name="controller.m1" valueReference="26" description="Nominal mass of link 1 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="controller.m2" valueReference="27" description="Nominal mass of link 2 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="controller.l1" valueReference="28" description="Nominal length of link 1 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="controller.l2" valueReference="29" description="Nominal length of link 2 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="controller.r1" valueReference="30" description="Nominal distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="controller.r2" valueReference="31" description="Nominal distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="controller.I1" valueReference="32" description="Nominal moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="controller.I2" valueReference="33" description="Nominal moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="controller.g" valueReference="34" description="Nominal gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Int32 name="controller.law" valueReference="35" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="controller.reference" valueReference="36" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="controller.observer_form" valueReference="37" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_o" valueReference="38" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="controller.gain_form" valueReference="39" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="controller.omega_c" valueReference="40" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="controller.tau_f" valueReference="41" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="controller.saturate" valueReference="42" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="controller.tau_max[1]" valueReference="43" description="Torque limit of joint 1 (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150"/>
    <Float64 name="controller.tau_max[2]" valueReference="44" description="Torque limit of joint 2 (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150"/>
    <Float64 name="controller.ramp_time" valueReference="45" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="controller.eso_gain[1]" valueReference="46" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.eso_gain[2]" valueReference="47" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.eso_gain[3]" valueReference="48" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="controller.kp_used" valueReference="49" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="controller.kv_used" valueReference="50" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="controller.sample_period" valueReference="51" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="controller.input_delay" valueReference="52" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="plant.q[1]" valueReference="53" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q[2]" valueReference="54" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.qdot[1]" valueReference="55" description="True velocity of joint 1 (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="plant.qdot[2]" valueReference="56" description="True velocity of joint 2 (not available to a velocity-free controller)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="plant.zeta[1]" valueReference="57" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1]" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="plant.zeta[2]" valueReference="58" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2]" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="plant.kappa[1]" valueReference="59" description="Fault activation kappa of joint 1: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="plant.kappa[2]" valueReference="60" description="Fault activation kappa of joint 2: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="plant.m1" valueReference="61" description="Mass of link 1" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="plant.m2" valueReference="62" description="Mass of link 2" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="plant.l1" valueReference="63" description="Length of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="plant.l2" valueReference="64" description="Length of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="plant.r1" valueReference="65" description="Distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="plant.r2" valueReference="66" description="Distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="plant.I1" valueReference="67" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="plant.I2" valueReference="68" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="plant.g" valueReference="69" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Float64 name="plant.q0[1]" valueReference="70" description="Initial position of joint 1" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="plant.q0[2]" valueReference="71" description="Initial position of joint 2" causality="parameter" variability="fixed" unit="rad" start="0"/>
    <Float64 name="plant.qdot0[1]" valueReference="72" description="Initial velocity of joint 1" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="plant.qdot0[2]" valueReference="73" description="Initial velocity of joint 2" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Boolean name="plant.friction" valueReference="74" description="Joint friction Fr(qdot) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="plant.disturbance" valueReference="75" description="External disturbance tau_d(q, t) acts (eq. 2)" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="plant.fault" valueReference="76" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="plant.incipient.Tf[1]" valueReference="77" description="Onset time of the incipient fault on joint 1" causality="parameter" variability="fixed" unit="s" min="0" start="15"/>
    <Float64 name="plant.incipient.Tf[2]" valueReference="78" description="Onset time of the incipient fault on joint 2" causality="parameter" variability="fixed" unit="s" min="0" start="20"/>
    <Float64 name="plant.incipient.rate[1]" valueReference="79" description="Growth rate of the incipient fault on joint 1" causality="parameter" variability="fixed" unit="1/s" min="0" start="8"/>
    <Float64 name="plant.incipient.rate[2]" valueReference="80" description="Growth rate of the incipient fault on joint 2" causality="parameter" variability="fixed" unit="1/s" min="0" start="8"/>
    <Float64 name="plant.abrupt.Tf[1]" valueReference="81" description="Onset time of the abrupt fault on joint 1" causality="parameter" variability="fixed" unit="s" min="0" start="10"/>
    <Float64 name="plant.abrupt.Tf[2]" valueReference="82" description="Onset time of the abrupt fault on joint 2" causality="parameter" variability="fixed" unit="s" min="0" start="10"/>
    <Float64 name="plant.abrupt.rate[1]" valueReference="83" description="Growth rate of the abrupt fault on joint 1" causality="parameter" variability="fixed" unit="1/s" min="0" start="12"/>
    <Float64 name="plant.abrupt.rate[2]" valueReference="84" description="Growth rate of the abrupt fault on joint 2" causality="parameter" variability="fixed" unit="1/s" min="0" start="12"/>
    <Float64 name="plant.abrupt.theta[1]" valueReference="85" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-8"/>
    <Float64 name="plant.abrupt.theta[2]" valueReference="86" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2)" causality="parameter" variability="fixed" unit="rad/s2" start="-9"/>
    <Float64 name="plant.fault_scale[1]" valueReference="87" description="Multiplier on the fault function Theta of joint 1; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="plant.fault_scale[2]" valueReference="88" description="Multiplier on the fault function Theta of joint 2; -1 flips the fitted signs" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="plant.q_true[1]" valueReference="89" description="True position of joint 1 (q[1] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.q_true[2]" valueReference="90" description="True position of joint 2 (q[2] is what the sensor reports)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="plant.sensor.noise_std[1]" valueReference="91" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.noise_std[2]" valueReference="92" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Int32 name="plant.sensor.seed" valueReference="93" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="plant.sensor.resolution[1]" valueReference="94" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Float64 name="plant.sensor.resolution[2]" valueReference="95" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal)" causality="parameter" variability="fixed" unit="rad" min="0" start="0"/>
    <Boolean name="plant.actuator.saturate" valueReference="96" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="plant.actuator.tau_max[1]" valueReference="97" description="Torque limit of the actuator of joint 1 (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150"/>
    <Float64 name="plant.actuator.tau_max[2]" valueReference="98" description="Torque limit of the actuator of joint 2 (when actuator.saturate)" causality="parameter" variability="fixed" unit="N.m" min="0" start="150"/>
    <Float64 name="monitor.start" valueReference="99" description="Start of the window over which the monitor's metrics are taken (the paper's Table 2 uses 3 s)" causality="parameter" variability="fixed" unit="s" min="0" start="3"/>
    <Float64 name="monitor.recovery_bound" valueReference="100" description="Tracking error below which a joint counts as recovered from the fault (monitor.recovery_time)" causality="parameter" variability="fixed" unit="rad" min="0" start="0.001"/>
    <Float64 name="monitor.divergence_bound" valueReference="101" description="Tracking error beyond which the run counts as diverged (monitor.diverged)" causality="parameter" variability="fixed" unit="rad" min="0" start="1"/>
    <Float64 name="monitor.rmse[1]" valueReference="102" description="RMS of plant.q_true[1] - controller.q_des[1] over the window, from every tick" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.rmse[2]" valueReference="103" description="RMS of plant.q_true[2] - controller.q_des[2] over the window, from every tick" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.max_error[1]" valueReference="104" description="Largest |plant.q_true[1] - controller.q_des[1]| over the window" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.max_error[2]" valueReference="105" description="Largest |plant.q_true[2] - controller.q_des[2]| over the window" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="monitor.peak_torque[1]" valueReference="106" description="Largest |controller.tau[1]| over the window" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.peak_torque[2]" valueReference="107" description="Largest |controller.tau[2]| over the window" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.torque_noise[1]" valueReference="108" description="Standard deviation of controller.tau[1] minus its centred 51-tick moving average over the window (the last 25 ticks left out)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.torque_noise[2]" valueReference="109" description="Standard deviation of controller.tau[2] minus its centred 51-tick moving average over the window (the last 25 ticks left out)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="monitor.recovery_time[1]" valueReference="110" description="Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 1| above monitor.recovery_bound; 0 if none" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="monitor.recovery_time[2]" valueReference="111" description="Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 2| above monitor.recovery_bound; 0 if none" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Boolean name="monitor.diverged" valueReference="112" description="Whether the tracking error of a joint exceeded monitor.divergence_bound at some tick" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="8" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="91 93 94" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="11" dependencies="92 93 95" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies="1 2 36 45 91 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="17" dependencies="1 3 36 45 92 93 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="18" dependencies="1 2 36 45 91 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="19" dependencies="1 3 36 45 92 93 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="91 93 94" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="54" dependencies="92 93 95" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies="1 61 62 63 64 65 66 67 68 69 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="1 61 62 63 64 65 66 67 68 69 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="1 76 77 79 81 83" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="1 76 78 80 82 84" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="89" dependencies=""/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="102" dependencies="1 2 36 45 91 93 94 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="103" dependencies="1 3 36 45 92 93 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="104" dependencies="1 2 36 45 91 93 94 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="105" dependencies="1 3 36 45 92 93 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="106" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="107" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="108" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="109" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="110" dependencies="1 2 36 45 76 77 78 81 82 91 93 94 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="111" dependencies="1 3 36 45 76 77 78 81 82 92 93 95 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="112" dependencies="1 2 3 36 45 91 92 93 94 95 101" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="70 91 93 94" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="71 92 93 95" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies="1 2 36 45 70 91 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="1 3 36 45 71 92 93 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="18" dependencies="1 2 36 45 70 91 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="1 3 36 45 71 92 93 95" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="20 21 22 23 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="20 21 22 23 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="20 21 22 23 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="24 39 40" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="25 39 40" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="70 91 93 94" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="71 92 93 95" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="72" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="56" dependencies="73" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="57" dependencies="1 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="1 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="1 76 77 79 81 83" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="1 76 78 80 82 84" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="89" dependencies="70" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="90" dependencies="71" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="102" dependencies="1 2 36 45 70 91 93 94 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="103" dependencies="1 3 36 45 71 92 93 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="104" dependencies="1 2 36 45 70 91 93 94 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="105" dependencies="1 3 36 45 71 92 93 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="109" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 51 52 70 71 91 92 93 94 95 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="110" dependencies="1 2 36 45 70 76 77 78 81 82 91 93 94 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="111" dependencies="1 3 36 45 71 76 77 78 81 82 92 93 95 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="112" dependencies="1 2 3 36 45 70 71 91 92 93 94 95 101" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
