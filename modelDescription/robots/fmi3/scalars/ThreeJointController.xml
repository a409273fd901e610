<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ThreeJointController"
  instantiationToken="{591e8d31-d09a-2254-b192-c2618b65fc76}+scalars"
  description="Extended state observer and computed-torque fault-tolerant controller (Tran et al., Actuators 2024, 13, 207) for the 3-joint arm three_joint_arm (three_joint_arm.urdf, chain base to forearm)"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ThreeJointController"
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
    <Float64 name="q[1]" valueReference="2" description="Measured position of joint 1 (base_yaw)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q[2]" valueReference="3" description="Measured position of joint 2 (shoulder)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q[3]" valueReference="4" description="Measured position of joint 3 (extension)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="q_ref[1]" valueReference="5" description="External reference position of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q_ref[2]" valueReference="6" description="External reference position of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q_ref[3]" valueReference="7" description="External reference position of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="qdot_ref[1]" valueReference="8" description="External reference velocity of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="qdot_ref[2]" valueReference="9" description="External reference velocity of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="qdot_ref[3]" valueReference="10" description="External reference velocity of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="qddot_ref[1]" valueReference="11" description="External reference acceleration of joint 1 (used when reference = external) (base_yaw)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="qddot_ref[2]" valueReference="12" description="External reference acceleration of joint 2 (used when reference = external) (shoulder)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="qddot_ref[3]" valueReference="13" description="External reference acceleration of joint 3 (used when reference = external) (extension)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="tau[1]" valueReference="14" description="Commanded torque of joint 1, from q at this communication point; hold it over the step (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="tau[2]" valueReference="15" description="Commanded torque of joint 2, from q at this communication point; hold it over the step (shoulder)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="tau[3]" valueReference="16" description="Commanded torque of joint 3, from q at this communication point; hold it over the step (extension)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="q_hat[1]" valueReference="17" description="Observer estimate of the position of joint 1 at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_hat[2]" valueReference="18" description="Observer estimate of the position of joint 2 at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_hat[3]" valueReference="19" description="Observer estimate of the position of joint 3 at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="qdot_hat[1]" valueReference="20" description="Observer estimate of the velocity of joint 1 at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot_hat[2]" valueReference="21" description="Observer estimate of the velocity of joint 2 at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot_hat[3]" valueReference="22" description="Observer estimate of the velocity of joint 3 at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zeta_hat[1]" valueReference="23" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1 (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta_hat[2]" valueReference="24" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2 (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta_hat[3]" valueReference="25" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 3 (extension)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="q_des[1]" valueReference="26" description="Reference position of joint 1 being tracked at this communication point (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_des[2]" valueReference="27" description="Reference position of joint 2 being tracked at this communication point (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_des[3]" valueReference="28" description="Reference position of joint 3 being tracked at this communication point (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="e[1]" valueReference="29" description="Tracking error q[1] - q_des[1] (base_yaw)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e[2]" valueReference="30" description="Tracking error q[2] - q_des[2] (shoulder)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e[3]" valueReference="31" description="Tracking error q[3] - q_des[3] (extension)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="gamma1" valueReference="32" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="gamma2" valueReference="33" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="gamma3" valueReference="34" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="epsilon" valueReference="35" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="kp" valueReference="36" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="kv" valueReference="37" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Int32 name="law" valueReference="38" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="reference" valueReference="39" description="Reference: 2 = external (the inputs q_ref, qdot_ref, qddot_ref); the paper's trajectory (1) exists for the paper's arm only" causality="parameter" variability="fixed" min="2" max="2" start="2"/>
    <Int32 name="observer_form" valueReference="40" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_o" valueReference="41" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="gain_form" valueReference="42" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_c" valueReference="43" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="tau_f" valueReference="44" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="saturate" valueReference="45" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="tau_max[1]" valueReference="46" description="Torque limit of joint 1 (when saturate) (base_yaw)" causality="parameter" variability="tunable" unit="N.m" min="0" start="40"/>
    <Float64 name="tau_max[2]" valueReference="47" description="Torque limit of joint 2 (when saturate) (shoulder)" causality="parameter" variability="tunable" unit="N.m" min="0" start="30"/>
    <Float64 name="tau_max[3]" valueReference="48" description="Torque limit of joint 3 (when saturate) (extension)" causality="parameter" variability="tunable" unit="N" min="0" start="100"/>
    <Float64 name="ramp_time" valueReference="49" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="eso_gain[1]" valueReference="50" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="eso_gain[2]" valueReference="51" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="eso_gain[3]" valueReference="52" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="kp_used" valueReference="53" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="kv_used" valueReference="54" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="sample_period" valueReference="55" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="input_delay" valueReference="56" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="payload.mass" valueReference="57" description="Payload mass the controller's nominal model carries at the tip link forearm" causality="parameter" variability="fixed" unit="kg" start="0"/>
    <Float64 name="payload.com[1]" valueReference="58" description="Payload centre of mass in the nominal model, x in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="payload.com[2]" valueReference="59" description="Payload centre of mass in the nominal model, y in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="payload.com[3]" valueReference="60" description="Payload centre of mass in the nominal model, z in the frame of the tip link forearm" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="gravity[1]" valueReference="61" description="Acceleration of free fall in the nominal model, x in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="gravity[2]" valueReference="62" description="Acceleration of free fall in the nominal model, y in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="gravity[3]" valueReference="63" description="Acceleration of free fall in the nominal model, z in the base frame base (URDF convention)" causality="parameter" variability="fixed" unit="m/s2" start="-9.81"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="17" dependencies="2" dependenciesKind="dependent"/>
    <Output valueReference="18" dependencies="3" dependenciesKind="dependent"/>
    <Output valueReference="19" dependencies="4" dependenciesKind="dependent"/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies="1 2 5 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies="1 3 6 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="1 4 7 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies="1 2 5 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="30" dependencies="1 3 6 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="31" dependencies="1 4 7 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 55 56 57 58 59 60 61 62 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="2" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="18" dependencies="3" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="19" dependencies="4" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies="1 2 5 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 3 6 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="1 4 7 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="1 2 5 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="1 3 6 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="1 4 7 39 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="32 33 34 35 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="32 33 34 35 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="32 33 34 35 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="36 42 43" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="37 42 43" dependenciesKind="dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
