<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="ArmController"
  instantiationToken="{e3324b2e-1dca-a201-a367-c7008c6f551b}"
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
    <Float64 name="q" valueReference="2" description="Measured position of joint i" causality="input" variability="continuous" unit="rad" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="q_ref" valueReference="3" description="External reference position of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="qdot_ref" valueReference="4" description="External reference velocity of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad/s" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="qddot_ref" valueReference="5" description="External reference acceleration of joint i (used when reference = external)" causality="input" variability="continuous" unit="rad/s2" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="tau" valueReference="6" description="Commanded torque of joint i, from q at this communication point; hold it over the step" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="q_hat" valueReference="7" description="Observer estimate of the position of joint i at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="qdot_hat" valueReference="8" description="Observer estimate of the velocity of joint i at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="zeta_hat" valueReference="9" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint i" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="q_des" valueReference="10" description="Reference position of joint i being tracked at this communication point" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="e" valueReference="11" description="Tracking error q[i] - q_des[i]" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="gamma1" valueReference="12" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz" causality="parameter" variability="tunable" min="0" start="8"/>
    <Float64 name="gamma2" valueReference="13" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)" causality="parameter" variability="tunable" min="0" start="28"/>
    <Float64 name="gamma3" valueReference="14" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)" causality="parameter" variability="tunable" min="0" start="7"/>
    <Float64 name="epsilon" valueReference="15" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)" causality="parameter" variability="tunable" min="0" max="1" start="0.01"/>
    <Float64 name="kp" valueReference="16" description="Proportional gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s2" min="0" start="500"/>
    <Float64 name="kv" valueReference="17" description="Velocity gain of the computed-torque law" causality="parameter" variability="tunable" unit="1/s" min="0" start="200"/>
    <Float64 name="m1" valueReference="18" description="Nominal mass of link 1 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.5"/>
    <Float64 name="m2" valueReference="19" description="Nominal mass of link 2 used by the controller" causality="parameter" variability="fixed" unit="kg" min="0" start="1.3"/>
    <Float64 name="l1" valueReference="20" description="Nominal length of link 1 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="l2" valueReference="21" description="Nominal length of link 2 used by the controller" causality="parameter" variability="fixed" unit="m" min="0" start="0.8"/>
    <Float64 name="r1" valueReference="22" description="Nominal distance from joint 1 to the centre of mass of link 1" causality="parameter" variability="fixed" unit="m" min="0" start="0.5"/>
    <Float64 name="r2" valueReference="23" description="Nominal distance from joint 2 to the centre of mass of link 2" causality="parameter" variability="fixed" unit="m" min="0" start="0.4"/>
    <Float64 name="I1" valueReference="24" description="Nominal moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="1"/>
    <Float64 name="I2" valueReference="25" description="Nominal moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.8"/>
    <Float64 name="g" valueReference="26" description="Nominal gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.81"/>
    <Int32 name="law" valueReference="27" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)" causality="parameter" variability="tunable" min="1" max="3" start="3"/>
    <Int32 name="reference" valueReference="28" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="observer_form" valueReference="29" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_o" valueReference="30" description="Observer bandwidth, used when observer_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="150"/>
    <Int32 name="gain_form" valueReference="31" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Float64 name="omega_c" valueReference="32" description="Tracking bandwidth, used when gain_form = bandwidth" causality="parameter" variability="tunable" unit="rad/s" min="0" start="70"/>
    <Float64 name="tau_f" valueReference="33" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)" causality="parameter" variability="tunable" unit="s" min="0" start="0"/>
    <Boolean name="saturate" valueReference="34" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque" causality="parameter" variability="tunable" start="false"/>
    <Float64 name="tau_max" valueReference="35" description="Torque limit of joint i (when saturate)" causality="parameter" variability="tunable" unit="N.m" min="0" start="150 150">
      <Dimension start="2"/>
    </Float64>
    <Float64 name="ramp_time" valueReference="36" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="eso_gain[1]" valueReference="37" description="Observer gain a1 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="eso_gain[2]" valueReference="38" description="Observer gain a2 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="eso_gain[3]" valueReference="39" description="Observer gain a3 in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s3"/>
    <Float64 name="kp_used" valueReference="40" description="Proportional gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s2"/>
    <Float64 name="kv_used" valueReference="41" description="Velocity gain in effect" causality="calculatedParameter" variability="tunable" initial="calculated" unit="1/s"/>
    <Float64 name="sample_period" valueReference="42" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1" start="0.001"/>
    <Int32 name="input_delay" valueReference="43" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="6" dependencies="1 2 3 4 5 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="2" dependenciesKind="dependent"/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies="1 2 3 28 36" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="11" dependencies="1 2 3 28 36" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="1 2 3 4 5 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="2" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 28 36" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 28 36" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="12 13 14 15 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="12 13 14 15 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="12 13 14 15 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="16 31 32" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="17 31 32" dependenciesKind="dependent dependent dependent"/>
  </ModelStructure>

</fmiModelDescription>
