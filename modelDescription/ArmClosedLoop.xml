<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ArmClosedLoop" guid="{58a3ebd1-45c0-474f-80d8-013df12a3f76}" description="The ArmController and the ArmPlant wired in one FMU (plant q to controller q, controller tau to plant tau), stepped together at the controller's sample period inside each communication step" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ArmClosedLoop" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="controller.q_ref[1]" valueReference="1" causality="input" variability="continuous" description="External reference position of joint 1 (used when reference = external)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.q_ref[2]" valueReference="2" causality="input" variability="continuous" description="External reference position of joint 2 (used when reference = external)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.qdot_ref[1]" valueReference="3" causality="input" variability="continuous" description="External reference velocity of joint 1 (used when reference = external)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.qdot_ref[2]" valueReference="4" causality="input" variability="continuous" description="External reference velocity of joint 2 (used when reference = external)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.qddot_ref[1]" valueReference="5" causality="input" variability="continuous" description="External reference acceleration of joint 1 (used when reference = external)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.qddot_ref[2]" valueReference="6" causality="input" variability="continuous" description="External reference acceleration of joint 2 (used when reference = external)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.tau[1]" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 1, from q at this communication point; hold it over the step"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="controller.tau[2]" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 2, from q at this communication point; hold it over the step"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="controller.q_hat[1]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 1 at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.q_hat[2]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 2 at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.qdot_hat[1]" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 1 at this communication point"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="controller.qdot_hat[2]" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 2 at this communication point"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="controller.zeta_hat[1]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="controller.zeta_hat[2]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="controller.q_des[1]" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 1 being tracked at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.q_des[2]" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 2 being tracked at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.e[1]" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Tracking error q[1] - q_des[1]"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.e[2]" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Tracking error q[2] - q_des[2]"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="controller.gamma1" valueReference="19" causality="parameter" variability="tunable" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz"><Real min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="controller.gamma2" valueReference="20" causality="parameter" variability="tunable" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)"><Real min="0" start="28"/></ScalarVariable>
    <ScalarVariable name="controller.gamma3" valueReference="21" causality="parameter" variability="tunable" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)"><Real min="0" start="7"/></ScalarVariable>
    <ScalarVariable name="controller.epsilon" valueReference="22" causality="parameter" variability="tunable" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)"><Real min="0" max="1" start="0.01"/></ScalarVariable>
    <ScalarVariable name="controller.kp" valueReference="23" causality="parameter" variability="tunable" description="Proportional gain of the computed-torque law"><Real unit="1/s2" min="0" start="500"/></ScalarVariable>
    <ScalarVariable name="controller.kv" valueReference="24" causality="parameter" variability="tunable" description="Velocity gain of the computed-torque law"><Real unit="1/s" min="0" start="200"/></ScalarVariable>
    <ScalarVariable name="controller.m1" valueReference="25" causality="parameter" variability="fixed" description="Nominal mass of link 1 used by the controller"><Real unit="kg" min="0" start="1.5"/></ScalarVariable>
    <ScalarVariable name="controller.m2" valueReference="26" causality="parameter" variability="fixed" description="Nominal mass of link 2 used by the controller"><Real unit="kg" min="0" start="1.3"/></ScalarVariable>
    <ScalarVariable name="controller.l1" valueReference="27" causality="parameter" variability="fixed" description="Nominal length of link 1 used by the controller"><Real unit="m" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="controller.l2" valueReference="28" causality="parameter" variability="fixed" description="Nominal length of link 2 used by the controller"><Real unit="m" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="controller.r1" valueReference="29" causality="parameter" variability="fixed" description="Nominal distance from joint 1 to the centre of mass of link 1"><Real unit="m" min="0" start="0.5"/></ScalarVariable>
    <ScalarVariable name="controller.r2" valueReference="30" causality="parameter" variability="fixed" description="Nominal distance from joint 2 to the centre of mass of link 2"><Real unit="m" min="0" start="0.4"/></ScalarVariable>
    <ScalarVariable name="controller.I1" valueReference="31" causality="parameter" variability="fixed" description="Nominal moment of inertia of link 1 about its centre of mass"><Real unit="kg.m2" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="controller.I2" valueReference="32" causality="parameter" variability="fixed" description="Nominal moment of inertia of link 2 about its centre of mass"><Real unit="kg.m2" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="controller.g" valueReference="33" causality="parameter" variability="fixed" description="Nominal gravitational acceleration"><Real unit="m/s2" min="0" start="9.81"/></ScalarVariable>
    <ScalarVariable name="controller.law" valueReference="34" causality="parameter" variability="tunable" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)"><Integer min="1" max="3" start="3"/></ScalarVariable>
    <ScalarVariable name="controller.reference" valueReference="35" causality="parameter" variability="fixed" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="controller.observer_form" valueReference="36" causality="parameter" variability="tunable" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="controller.omega_o" valueReference="37" causality="parameter" variability="tunable" description="Observer bandwidth, used when observer_form = bandwidth"><Real unit="rad/s" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="controller.gain_form" valueReference="38" causality="parameter" variability="tunable" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="controller.omega_c" valueReference="39" causality="parameter" variability="tunable" description="Tracking bandwidth, used when gain_form = bandwidth"><Real unit="rad/s" min="0" start="70"/></ScalarVariable>
    <ScalarVariable name="controller.tau_f" valueReference="40" causality="parameter" variability="tunable" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.saturate" valueReference="41" causality="parameter" variability="tunable" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="controller.tau_max[1]" valueReference="42" causality="parameter" variability="tunable" description="Torque limit of joint 1 (when saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="controller.tau_max[2]" valueReference="43" causality="parameter" variability="tunable" description="Torque limit of joint 2 (when saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="controller.ramp_time" valueReference="44" causality="parameter" variability="fixed" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="controller.eso_gain[1]" valueReference="45" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a1 in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="controller.eso_gain[2]" valueReference="46" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a2 in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="controller.eso_gain[3]" valueReference="47" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a3 in effect"><Real unit="1/s3"/></ScalarVariable>
    <ScalarVariable name="controller.kp_used" valueReference="48" causality="calculatedParameter" variability="tunable" initial="calculated" description="Proportional gain in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="controller.kv_used" valueReference="49" causality="calculatedParameter" variability="tunable" initial="calculated" description="Velocity gain in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="controller.sample_period" valueReference="50" causality="parameter" variability="fixed" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit"><Real unit="s" min="1e-6" max="1" start="0.001"/></ScalarVariable>
    <ScalarVariable name="controller.input_delay" valueReference="51" causality="parameter" variability="fixed" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates"><Integer min="0" max="1" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.q[1]" valueReference="52" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 1: the true position with the sensor's noise and quantisation (none by default)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="plant.q[2]" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Measured position of joint 2: the true position with the sensor's noise and quantisation (none by default)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="plant.qdot[1]" valueReference="54" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 1 (not available to a velocity-free controller)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="plant.qdot[2]" valueReference="55" causality="output" variability="continuous" initial="calculated" description="True velocity of joint 2 (not available to a velocity-free controller)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="plant.zeta[1]" valueReference="56" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 1, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[1]"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="plant.zeta[2]" valueReference="57" causality="output" variability="continuous" initial="calculated" description="True lumped unknown input D + Phi acting on the acceleration of joint 2, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[2]"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="plant.kappa[1]" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 1: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)"><Real/></ScalarVariable>
    <ScalarVariable name="plant.kappa[2]" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Fault activation kappa of joint 2: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)"><Real/></ScalarVariable>
    <ScalarVariable name="plant.m1" valueReference="60" causality="parameter" variability="fixed" description="Mass of link 1"><Real unit="kg" min="0" start="1.5"/></ScalarVariable>
    <ScalarVariable name="plant.m2" valueReference="61" causality="parameter" variability="fixed" description="Mass of link 2"><Real unit="kg" min="0" start="1.3"/></ScalarVariable>
    <ScalarVariable name="plant.l1" valueReference="62" causality="parameter" variability="fixed" description="Length of link 1"><Real unit="m" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="plant.l2" valueReference="63" causality="parameter" variability="fixed" description="Length of link 2"><Real unit="m" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="plant.r1" valueReference="64" causality="parameter" variability="fixed" description="Distance from joint 1 to the centre of mass of link 1"><Real unit="m" min="0" start="0.5"/></ScalarVariable>
    <ScalarVariable name="plant.r2" valueReference="65" causality="parameter" variability="fixed" description="Distance from joint 2 to the centre of mass of link 2"><Real unit="m" min="0" start="0.4"/></ScalarVariable>
    <ScalarVariable name="plant.I1" valueReference="66" causality="parameter" variability="fixed" description="Moment of inertia of link 1 about its centre of mass"><Real unit="kg.m2" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="plant.I2" valueReference="67" causality="parameter" variability="fixed" description="Moment of inertia of link 2 about its centre of mass"><Real unit="kg.m2" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="plant.g" valueReference="68" causality="parameter" variability="fixed" description="Gravitational acceleration"><Real unit="m/s2" min="0" start="9.81"/></ScalarVariable>
    <ScalarVariable name="plant.q0[1]" valueReference="69" causality="parameter" variability="fixed" description="Initial position of joint 1"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.q0[2]" valueReference="70" causality="parameter" variability="fixed" description="Initial position of joint 2"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.qdot0[1]" valueReference="71" causality="parameter" variability="fixed" description="Initial velocity of joint 1"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.qdot0[2]" valueReference="72" causality="parameter" variability="fixed" description="Initial velocity of joint 2"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.friction" valueReference="73" causality="parameter" variability="fixed" description="Joint friction Fr(qdot) acts (eq. 2)"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="plant.disturbance" valueReference="74" causality="parameter" variability="fixed" description="External disturbance tau_d(q, t) acts (eq. 2)"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="plant.fault" valueReference="75" causality="parameter" variability="fixed" description="Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)"><Integer min="0" max="2" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.incipient.Tf[1]" valueReference="76" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 1"><Real unit="s" min="0" start="15"/></ScalarVariable>
    <ScalarVariable name="plant.incipient.Tf[2]" valueReference="77" causality="parameter" variability="fixed" description="Onset time of the incipient fault on joint 2"><Real unit="s" min="0" start="20"/></ScalarVariable>
    <ScalarVariable name="plant.incipient.rate[1]" valueReference="78" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 1"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="plant.incipient.rate[2]" valueReference="79" causality="parameter" variability="fixed" description="Growth rate of the incipient fault on joint 2"><Real unit="1/s" min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.Tf[1]" valueReference="80" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 1"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.Tf[2]" valueReference="81" causality="parameter" variability="fixed" description="Onset time of the abrupt fault on joint 2"><Real unit="s" min="0" start="10"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.rate[1]" valueReference="82" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 1"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.rate[2]" valueReference="83" causality="parameter" variability="fixed" description="Growth rate of the abrupt fault on joint 2"><Real unit="1/s" min="0" start="12"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.theta[1]" valueReference="84" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 1 (sign fitted to Table 2)"><Real unit="rad/s2" start="-8"/></ScalarVariable>
    <ScalarVariable name="plant.abrupt.theta[2]" valueReference="85" causality="parameter" variability="fixed" description="Size Theta of the abrupt fault on joint 2 (sign fitted to Table 2)"><Real unit="rad/s2" start="-9"/></ScalarVariable>
    <ScalarVariable name="plant.fault_scale[1]" valueReference="86" causality="parameter" variability="fixed" description="Multiplier on the fault function Theta of joint 1; -1 flips the fitted signs"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="plant.fault_scale[2]" valueReference="87" causality="parameter" variability="fixed" description="Multiplier on the fault function Theta of joint 2; -1 flips the fitted signs"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="plant.q_true[1]" valueReference="88" causality="output" variability="continuous" initial="calculated" description="True position of joint 1 (q[1] is what the sensor reports)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="plant.q_true[2]" valueReference="89" causality="output" variability="continuous" initial="calculated" description="True position of joint 2 (q[2] is what the sensor reports)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="plant.sensor.noise_std[1]" valueReference="90" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 1 (one draw per communication point)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.sensor.noise_std[2]" valueReference="91" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on the measured position of joint 2 (one draw per communication point)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.sensor.seed" valueReference="92" causality="parameter" variability="fixed" description="Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="plant.sensor.resolution[1]" valueReference="93" causality="parameter" variability="fixed" description="Encoder resolution of joint 1: the measured position is rounded to a multiple of it after the noise (0 = ideal)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.sensor.resolution[2]" valueReference="94" causality="parameter" variability="fixed" description="Encoder resolution of joint 2: the measured position is rounded to a multiple of it after the noise (0 = ideal)"><Real unit="rad" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="plant.actuator.saturate" valueReference="95" causality="parameter" variability="fixed" description="The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="plant.actuator.tau_max[1]" valueReference="96" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 1 (when actuator.saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="plant.actuator.tau_max[2]" valueReference="97" causality="parameter" variability="fixed" description="Torque limit of the actuator of joint 2 (when actuator.saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="monitor.start" valueReference="98" causality="parameter" variability="fixed" description="Start of the window over which the monitor's metrics are taken (the paper's Table 2 uses 3 s)"><Real unit="s" min="0" start="3"/></ScalarVariable>
    <ScalarVariable name="monitor.recovery_bound" valueReference="99" causality="parameter" variability="fixed" description="Tracking error below which a joint counts as recovered from the fault (monitor.recovery_time)"><Real unit="rad" min="0" start="0.001"/></ScalarVariable>
    <ScalarVariable name="monitor.divergence_bound" valueReference="100" causality="parameter" variability="fixed" description="Tracking error beyond which the run counts as diverged (monitor.diverged)"><Real unit="rad" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="monitor.rmse[1]" valueReference="101" causality="output" variability="continuous" initial="calculated" description="RMS of plant.q_true[1] - controller.q_des[1] over the window, from every tick"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="monitor.rmse[2]" valueReference="102" causality="output" variability="continuous" initial="calculated" description="RMS of plant.q_true[2] - controller.q_des[2] over the window, from every tick"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="monitor.max_error[1]" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Largest |plant.q_true[1] - controller.q_des[1]| over the window"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="monitor.max_error[2]" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Largest |plant.q_true[2] - controller.q_des[2]| over the window"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="monitor.peak_torque[1]" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Largest |controller.tau[1]| over the window"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="monitor.peak_torque[2]" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Largest |controller.tau[2]| over the window"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="monitor.torque_noise[1]" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Standard deviation of controller.tau[1] minus its centred 51-tick moving average over the window (the last 25 ticks left out)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="monitor.torque_noise[2]" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Standard deviation of controller.tau[2] minus its centred 51-tick moving average over the window (the last 25 ticks left out)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="monitor.recovery_time[1]" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 1| above monitor.recovery_bound; 0 if none"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="monitor.recovery_time[2]" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint 2| above monitor.recovery_bound; 0 if none"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="monitor.diverged" valueReference="111" causality="output" variability="discrete" initial="calculated" description="Whether the tracking error of a joint exceeded monitor.divergence_bound at some tick"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="16" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="101" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="111" dependencies="1 2" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="69 90 92 93" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="70 91 92 94" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies="1 35 44 69 90 92 93" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="2 35 44 70 91 92 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 35 44 69 90 92 93" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="2 35 44 70 91 92 94" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="19 20 21 22 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="19 20 21 22 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="19 20 21 22 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="23 38 39" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="24 38 39" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="69 90 92 93" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="70 91 92 94" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="72" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="75 76 78 80 82" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="75 77 79 81 83" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="69" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="70" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="1 35 44 69 90 92 93 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="2 35 44 70 91 92 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 35 44 69 90 92 93 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="2 35 44 70 91 92 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 50 51 69 70 90 91 92 93 94 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 35 44 69 75 76 77 80 81 90 92 93 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="2 35 44 70 75 76 77 80 81 91 92 94 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 35 44 69 70 90 91 92 93 94 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
