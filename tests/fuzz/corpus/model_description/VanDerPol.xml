<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Van der Pol oscillator"
  guid="{0c9d4b7e-2a61-4e1f-8b3c-5d7a9e1f2b02}"
  description="x'' - mu (1 - x^2) x' + x = 0, fixed-step RK4 inside (koppla test FMU)"
  generationTool="koppla tests (hand-written)"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="VanDerPol"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="1" causality="output" variability="continuous" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x0)" valueReference="2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="3" causality="output" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x1)" valueReference="4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="2 4"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="2 4 6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
