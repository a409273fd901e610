<?xml version="1.0" encoding="UTF-8"?>
<!--
  A trivial FMU for benchmarking masters: y[i] = u[(i - 1) mod 2 + 1]. Its calls have the same
  shape as the arm loop (2 inputs, 8 or 12 outputs read per step), so a master driving two of them
  measures its own overhead. Built into the same library; packaged under target/fmu/bench/.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PassThrough"
  guid="@GUID@"
  description="Benchmark helper: copies its two inputs to twelve outputs"
  author="ftc-fmu"
  version="0.1.0"
  generationTool="ftc-fmu (Rust)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="PassThrough"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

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
    <!-- 1 --><ScalarVariable name="u[1]" valueReference="1" causality="input" variability="continuous" description="First input"><Real start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="u[2]" valueReference="2" causality="input" variability="continuous" description="Second input"><Real start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="y[1]" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="y[2]" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="y[3]" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="y[4]" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="y[5]" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="y[6]" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="y[7]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="y[8]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="y[9]" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="y[10]" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="y[11]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="y[12]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1"/>
      <Unknown index="4" dependencies="2"/>
      <Unknown index="5" dependencies="1"/>
      <Unknown index="6" dependencies="2"/>
      <Unknown index="7" dependencies="1"/>
      <Unknown index="8" dependencies="2"/>
      <Unknown index="9" dependencies="1"/>
      <Unknown index="10" dependencies="2"/>
      <Unknown index="11" dependencies="1"/>
      <Unknown index="12" dependencies="2"/>
      <Unknown index="13" dependencies="1"/>
      <Unknown index="14" dependencies="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
