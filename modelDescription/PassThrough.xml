<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PassThrough" guid="{edc933d6-e012-506c-28b8-dfb6369c7b38}" description="Benchmark helper: copies its two inputs to twelve outputs" author="ftc-fmu" version="0.1.0" generationTool="ftc-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PassThrough" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="u[1]" valueReference="1" causality="input" variability="continuous" description="First input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="u[2]" valueReference="2" causality="input" variability="continuous" description="Second input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <ScalarVariable name="y[9]" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[10]" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
    <ScalarVariable name="y[11]" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Copy of u[1]"><Real/></ScalarVariable>
    <ScalarVariable name="y[12]" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Copy of u[2]"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="4" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="7" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="9" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="13" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="14" dependencies="1 2" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="4" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="7" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="9" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="13" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="14" dependencies="1 2" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
