<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ThreeJointController" guid="{591e8d31-d09a-2254-b192-c2618b65fc76}" description="Extended state observer and computed-torque fault-tolerant controller (Tran et al., Actuators 2024, 13, 207) for the 3-joint arm three_joint_arm (three_joint_arm.urdf, chain base to forearm)" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ThreeJointController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="1" causality="input" variability="continuous" description="Measured position of joint 1 (base_yaw)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="2" causality="input" variability="continuous" description="Measured position of joint 2 (shoulder)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="3" causality="input" variability="continuous" description="Measured position of joint 3 (extension)"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="q_ref[1]" valueReference="4" causality="input" variability="continuous" description="External reference position of joint 1 (used when reference = external) (base_yaw)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q_ref[2]" valueReference="5" causality="input" variability="continuous" description="External reference position of joint 2 (used when reference = external) (shoulder)"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="q_ref[3]" valueReference="6" causality="input" variability="continuous" description="External reference position of joint 3 (used when reference = external) (extension)"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot_ref[1]" valueReference="7" causality="input" variability="continuous" description="External reference velocity of joint 1 (used when reference = external) (base_yaw)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot_ref[2]" valueReference="8" causality="input" variability="continuous" description="External reference velocity of joint 2 (used when reference = external) (shoulder)"><Real unit="rad/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qdot_ref[3]" valueReference="9" causality="input" variability="continuous" description="External reference velocity of joint 3 (used when reference = external) (extension)"><Real unit="m/s" start="0"/></ScalarVariable>
    <ScalarVariable name="qddot_ref[1]" valueReference="10" causality="input" variability="continuous" description="External reference acceleration of joint 1 (used when reference = external) (base_yaw)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="qddot_ref[2]" valueReference="11" causality="input" variability="continuous" description="External reference acceleration of joint 2 (used when reference = external) (shoulder)"><Real unit="rad/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="qddot_ref[3]" valueReference="12" causality="input" variability="continuous" description="External reference acceleration of joint 3 (used when reference = external) (extension)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 1, from q at this communication point; hold it over the step (base_yaw)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 2, from q at this communication point; hold it over the step (shoulder)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Commanded torque of joint 3, from q at this communication point; hold it over the step (extension)"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="q_hat[1]" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 1 at this communication point (base_yaw)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_hat[2]" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 2 at this communication point (shoulder)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_hat[3]" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the position of joint 3 at this communication point (extension)"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="qdot_hat[1]" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 1 at this communication point (base_yaw)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot_hat[2]" valueReference="20" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 2 at this communication point (shoulder)"><Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="qdot_hat[3]" valueReference="21" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the velocity of joint 3 at this communication point (extension)"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="zeta_hat[1]" valueReference="22" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 1 (base_yaw)"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta_hat[2]" valueReference="23" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 2 (shoulder)"><Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="zeta_hat[3]" valueReference="24" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped unknown input (disturbance + fault) acting on joint 3 (extension)"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="q_des[1]" valueReference="25" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 1 being tracked at this communication point (base_yaw)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_des[2]" valueReference="26" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 2 being tracked at this communication point (shoulder)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="q_des[3]" valueReference="27" causality="output" variability="continuous" initial="calculated" description="Reference position of joint 3 being tracked at this communication point (extension)"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="e[1]" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Tracking error q[1] - q_des[1] (base_yaw)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="e[2]" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Tracking error q[2] - q_des[2] (shoulder)"><Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="e[3]" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Tracking error q[3] - q_des[3] (extension)"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="gamma1" valueReference="31" causality="parameter" variability="tunable" description="Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz"><Real min="0" start="8"/></ScalarVariable>
    <ScalarVariable name="gamma2" valueReference="32" causality="parameter" variability="tunable" description="Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)"><Real min="0" start="28"/></ScalarVariable>
    <ScalarVariable name="gamma3" valueReference="33" causality="parameter" variability="tunable" description="Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)"><Real min="0" start="7"/></ScalarVariable>
    <ScalarVariable name="epsilon" valueReference="34" causality="parameter" variability="tunable" description="Observer bandwidth parameter epsilon, 0 &lt; epsilon &lt; 1 (smaller is faster)"><Real min="0" max="1" start="0.01"/></ScalarVariable>
    <ScalarVariable name="kp" valueReference="35" causality="parameter" variability="tunable" description="Proportional gain of the computed-torque law"><Real unit="1/s2" min="0" start="500"/></ScalarVariable>
    <ScalarVariable name="kv" valueReference="36" causality="parameter" variability="tunable" description="Velocity gain of the computed-torque law"><Real unit="1/s" min="0" start="200"/></ScalarVariable>
    <ScalarVariable name="law" valueReference="37" causality="parameter" variability="tunable" description="Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)"><Integer min="1" max="3" start="3"/></ScalarVariable>
    <ScalarVariable name="reference" valueReference="38" causality="parameter" variability="fixed" description="Reference: 2 = external (the inputs q_ref, qdot_ref, qddot_ref); the paper's trajectory (1) exists for the paper's arm only"><Integer min="2" max="2" start="2"/></ScalarVariable>
    <ScalarVariable name="observer_form" valueReference="39" causality="parameter" variability="tunable" description="Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="omega_o" valueReference="40" causality="parameter" variability="tunable" description="Observer bandwidth, used when observer_form = bandwidth"><Real unit="rad/s" min="0" start="150"/></ScalarVariable>
    <ScalarVariable name="gain_form" valueReference="41" causality="parameter" variability="tunable" description="Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)"><Integer min="1" max="2" start="1"/></ScalarVariable>
    <ScalarVariable name="omega_c" valueReference="42" causality="parameter" variability="tunable" description="Tracking bandwidth, used when gain_form = bandwidth"><Real unit="rad/s" min="0" start="70"/></ScalarVariable>
    <ScalarVariable name="tau_f" valueReference="43" causality="parameter" variability="tunable" description="Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="saturate" valueReference="44" causality="parameter" variability="tunable" description="Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="45" causality="parameter" variability="tunable" description="Torque limit of joint 1 (when saturate) (base_yaw)"><Real unit="N.m" min="0" start="40"/></ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="46" causality="parameter" variability="tunable" description="Torque limit of joint 2 (when saturate) (shoulder)"><Real unit="N.m" min="0" start="30"/></ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="47" causality="parameter" variability="tunable" description="Torque limit of joint 3 (when saturate) (extension)"><Real unit="N" min="0" start="100"/></ScalarVariable>
    <ScalarVariable name="ramp_time" valueReference="48" causality="parameter" variability="fixed" description="The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <ScalarVariable name="eso_gain[1]" valueReference="49" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a1 in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eso_gain[2]" valueReference="50" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a2 in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="eso_gain[3]" valueReference="51" causality="calculatedParameter" variability="tunable" initial="calculated" description="Observer gain a3 in effect"><Real unit="1/s3"/></ScalarVariable>
    <ScalarVariable name="kp_used" valueReference="52" causality="calculatedParameter" variability="tunable" initial="calculated" description="Proportional gain in effect"><Real unit="1/s2"/></ScalarVariable>
    <ScalarVariable name="kv_used" valueReference="53" causality="calculatedParameter" variability="tunable" initial="calculated" description="Velocity gain in effect"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="54" causality="parameter" variability="fixed" description="The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit"><Real unit="s" min="1e-6" max="1" start="0.001"/></ScalarVariable>
    <ScalarVariable name="input_delay" valueReference="55" causality="parameter" variability="fixed" description="Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates"><Integer min="0" max="1" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="56" causality="parameter" variability="fixed" description="Payload mass the controller's nominal model carries at the tip link forearm"><Real unit="kg" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[1]" valueReference="57" causality="parameter" variability="fixed" description="Payload centre of mass in the nominal model, x in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[2]" valueReference="58" causality="parameter" variability="fixed" description="Payload centre of mass in the nominal model, y in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="payload.com[3]" valueReference="59" causality="parameter" variability="fixed" description="Payload centre of mass in the nominal model, z in the frame of the tip link forearm"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="60" causality="parameter" variability="fixed" description="Acceleration of free fall in the nominal model, x in the base frame base (URDF convention)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="61" causality="parameter" variability="fixed" description="Acceleration of free fall in the nominal model, y in the base frame base (URDF convention)"><Real unit="m/s2" start="0"/></ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="62" causality="parameter" variability="fixed" description="Acceleration of free fall in the nominal model, z in the base frame base (URDF convention)"><Real unit="m/s2" start="-9.81"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies="1 4" dependenciesKind="dependent dependent"/>
      <Unknown index="26" dependencies="2 5" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="3 6" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="1 4" dependenciesKind="dependent dependent"/>
      <Unknown index="29" dependencies="2 5" dependenciesKind="dependent dependent"/>
      <Unknown index="30" dependencies="3 6" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies="1 4 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="2 5 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="3 6 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 4 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="2 5 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="3 6 38 48" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="31 32 33 34 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="31 32 33 34 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="31 32 33 34 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="35 41 42" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="53" dependencies="36 41 42" dependenciesKind="dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
