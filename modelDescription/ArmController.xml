<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ArmController" guid="{e3324b2e-1dca-a201-a367-c7008c6f551b}" description="Extended state observer and computed-torque fault-tolerant controller for a 2-DOF robot arm (Tran et al., Actuators 2024, 13, 207)" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ArmController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q[1]" valueReference="1" causality="input" variability="continuous" description="Measured position of joint 1"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="2" causality="input" variability="continuous" description="Measured position of joint 2"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="3" causality="input" variability="continuous" description="External reference position of joint 1 (used when reference = external)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="4" causality="input" variability="continuous" description="External reference position of joint 2 (used when reference = external)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot_ref[1]" valueReference="5" causality="input" variability="continuous" description="External reference velocity of joint 1 (used when reference = external)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot_ref[2]" valueReference="6" causality="input" variability="continuous" description="External reference velocity of joint 2 (used when reference = external)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qddot_ref[1]" valueReference="7" causality="input" variability="continuous" description="External reference acceleration of joint 1 (used when reference = external)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="qddot_ref[2]" valueReference="8" causality="input" variability="continuous" description="External reference acceleration of joint 2 (used when reference = external)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 1, from q at this communication point; hold it over the step"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 2, from q at this communication point; hold it over the step"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="q_hat[1]" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 1 at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_hat[2]" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 2 at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="qdot_hat[1]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 1 at this communication point"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot_hat[2]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 2 at this communication point"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="zeta_hat[1]" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta_hat[2]" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="q_des[1]" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 1 being tracked at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_des[2]" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 2 being tracked at this communication point"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Tracking error q[1] - q_des[1]"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="20" causality="output" variability="continuous" initial="calculated" description="Tracking error q[2] - q_des[2]"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="gamma1" valueReference="21" causality="parameter" variability="tunable" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz"><Real min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="gamma2" valueReference="22" causality="parameter" variability="tunable" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)"><Real min="0" start="28"/></ScalarVariable>
    <ScalarVariable name="gamma3" valueReference="23" causality="parameter" variability="tunable" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)"><Real min="0" start="7"/></ScalarVariable>
    <ScalarVariable name="epsilon" valueReference="24" causality="parameter" variability="tunable" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)"><Real min="0" max="1" start="0.01"/></ScalarVariable>
    <ScalarVariable name="kp" valueReference="25" causality="parameter" variability="tunable" description="Proportional gain of the computed-torque law"><Real unit="1/s2" min="0" start="500"/></ScalarVariable>
    <ScalarVariable name="kv" valueReference="26" causality="parameter" variability="tunable" description="Velocity gain of the computed-torque law"><Real unit="1/s" min="0" start="200"/></ScalarVariable>
    <ScalarVariable name="m1" valueReference="27" causality="parameter" variability="fixed" description="Nominal mass of link 1 used by the controller"><Real unit="kg" min="0" start="1.5"/></ScalarVariable>
    <ScalarVariable name="m2" valueReference="28" causality="parameter" variability="fixed" description="Nominal mass of link 2 used by the controller"><Real unit="kg" min="0" start="1.3"/></ScalarVariable>
    <ScalarVariable name="l1" valueReference="29" causality="parameter" variability="fixed" description="Nominal length of link 1 used by the controller"><Real unit="m" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="l2" valueReference="30" causality="parameter" variability="fixed" description="Nominal length of link 2 used by the controller"><Real unit="m" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="r1" valueReference="31" causality="parameter" variability="fixed" description="Nominal distance from joint 1 to the centre of mass of link 1"><Real unit="m" min="0" start="0.5"/></ScalarVariable>
    <ScalarVariable name="r2" valueReference="32" causality="parameter" variability="fixed" description="Nominal distance from joint 2 to the centre of mass of link 2"><Real unit="m" min="0" start="0.4"/></ScalarVariable>
    <ScalarVariable name="I1" valueReference="33" causality="parameter" variability="fixed" description="Nominal moment of inertia of link 1 about its centre of mass"><Real unit="kg.m2" min="0" start="1"/></ScalarVariable>
    <ScalarVariable name="I2" valueReference="34" causality="parameter" variability="fixed" description="Nominal moment of inertia of link 2 about its centre of mass"><Real unit="kg.m2" min="0" start="0.8"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="35" causality="parameter" variability="fixed" description="Nominal gravitational acceleration"><Real unit="m/s2" min="0" start="9.81"/></ScalarVariable>
    <ScalarVariable name="law" valueReference="36" causality="parameter" variability="tunable" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)"><Integer min="1" max="3" start="3"/></ScalarVariable>
    <ScalarVariable name="reference" valueReference="37" causality="parameter" variability="fixed" description="Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="observer_form" valueReference="38" causality="parameter" variability="tunable" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="omega_o" valueReference="39" causality="parameter" variability="tunable" description="Observer bandwidth, used when observer_form = bandwidth"><Real unit="rad/s" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="gain_form" valueReference="40" causality="parameter" variability="tunable" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="omega_c" valueReference="41" causality="parameter" variability="tunable" description="Tracking bandwidth, used when gain_form = bandwidth"><Real unit="rad/s" min="0" start="70"/></ScalarVariable>
    <ScalarVariable name="tau_f" valueReference="42" causality="parameter" variability="tunable" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="saturate" valueReference="43" causality="parameter" variability="tunable" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="44" causality="parameter" variability="tunable" description="Torque limit of joint 1 (when saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="45" causality="parameter" variability="tunable" description="Torque limit of joint 2 (when saturate)"><Real unit="N.m" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="ramp_time" valueReference="46" causality="parameter" variability="fixed" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="eso_gain[1]" valueReference="47" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a1 in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eso_gain[2]" valueReference="48" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a2 in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="eso_gain[3]" valueReference="49" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a3 in effect"><Real unit="1/s3"/></ScalarVariable>
    <ScalarVariable name="kp_used" valueReference="50" causality="calculatedParameter" variability="tunable" initial="calculated" description="Proportional gain in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="kv_used" valueReference="51" causality="calculatedParameter" variability="tunable" initial="calculated" description="Velocity gain in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="52" causality="parameter" variability="fixed" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit"><Real unit="s" min="1e-6" max="1" start="0.001"/></ScalarVariable>
    <ScalarVariable name="input_delay" valueReference="53" causality="parameter" variability="fixed" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates"><Integer min="0" max="1" start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="2 4" dependenciesKind="dependent dependent"/>
      <Unknown index="19" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="20" dependencies="2 4" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 52 53" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="1 3 37 46" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="2 4 37 46" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 3 37 46" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="2 4 37 46" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="21 22 23 24 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="21 22 23 24 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="21 22 23 24 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="25 40 41" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51" dependencies="26 40 41" dependenciesKind="dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
