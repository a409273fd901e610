<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmController"
  instantiationToken="{e3324b2e-1dca-a201-a367-c7008c6f551b}+scalars"
  description="Extended state observer and computed-torque fault-tolerant controller for a 2-DOF robot arm (Tran et al., Actuators 2024, 13, 207)"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="ArmController"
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
    <Float64 name="q[1]" valueReference="2" description="Measured position of joint 1" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q[2]" valueReference="3" description="Measured position of joint 2" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q_ref[1]" valueReference="4" description="External reference position of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="q_ref[2]" valueReference="5" description="External reference position of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="qdot_ref[1]" valueReference="6" description="External reference velocity of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="qdot_ref[2]" valueReference="7" description="External reference velocity of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="qddot_ref[1]" valueReference="8" description="External reference acceleration of joint 1 (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="qddot_ref[2]" valueReference="9" description="External reference acceleration of joint 2 (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0"/>
    <Float64 name="tau[1]" valueReference="10" description="Commanded torque of joint 1, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="tau[2]" valueReference="11" description="Commanded torque of joint 2, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="q_hat[1]" valueReference="12" description="Observer estimate of the position of joint 1 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_hat[2]" valueReference="13" description="Observer estimate of the position of joint 2 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="qdot_hat[1]" valueReference="14" description="Observer estimate of the velocity of joint 1 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="qdot_hat[2]" valueReference="15" description="Observer estimate of the velocity of joint 2 at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="zeta_hat[1]" valueReference="16" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zeta_hat[2]" valueReference="17" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="q_des[1]" valueReference="18" description="Reference position of joint 1 being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="q_des[2]" valueReference="19" description="Reference position of joint 2 being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e[1]" valueReference="20" description="Tracking error q[1] - q_des[1]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e[2]" valueReference="21" description="Tracking error q[2] - q_des[2]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="gamma1" valueReference="22" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="gamma2" valueReference="23" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="gamma3" valueReference="24" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="epsilon" valueReference="25" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="kp" valueReference="26" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="kv" valueReference="27" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Float64 name="m1" valueReference="28" description="Nominal mass of link 1 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="m2" valueReference="29" description="Nominal mass of link 2 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="l1" valueReference="30" description="Nominal length of link 1 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="l2" valueReference="31" description="Nominal length of link 2 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="r1" valueReference="32" description="Nominal distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="r2" valueReference="33" description="Nominal distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="I1" valueReference="34" description="Nominal moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="I2" valueReference="35" description="Nominal moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="g" valueReference="36" description="Nominal gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Int32 name="law" valueReference="37" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="reference" valueReference="38" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="observer_form" valueReference="39" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_o" valueReference="40" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="gain_form" valueReference="41" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_c" valueReference="42" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="tau_f" valueReference="43" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="saturate" valueReference="44" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="tau_max[1]" valueReference="45" description="Torque limit of joint 1 (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150"/>
    <Float64 name="tau_max[2]" valueReference="46" description="Torque limit of joint 2 (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150"/>
    <Float64 name="ramp_time" valueReference="47" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="eso_gain[1]" valueReference="48" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="eso_gain[2]" valueReference="49" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="eso_gain[3]" valueReference="50" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="kp_used" valueReference="51" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="kv_used" valueReference="52" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="sample_period" valueReference="53" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="input_delay" valueReference="54" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="10" dependencies="1 2 3 4 5 6 7 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="11" dependencies="1 2 3 4 5 6 7 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="12" dependencies="2" dependenciesKind="dependent"/>
    <Output valueReference="13" dependencies="3" dependenciesKind="dependent"/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies="1 2 4 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="19" dependencies="1 3 5 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="20" dependencies="1 2 4 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="21" dependencies="1 3 5 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 4 5 6 7 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 4 5 6 7 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 53 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="2" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="13" dependencies="3" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies="1 2 4 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="1 3 5 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="1 2 4 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="1 3 5 38 47" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="22 23 24 25 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="22 23 24 25 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="22 23 24 25 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="26 41 42" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="27 41 42" dependenciesKind="dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
