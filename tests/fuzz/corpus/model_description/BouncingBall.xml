<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BouncingBall"
  guid="{5f1c2e0a-7d3b-4c59-9a8e-0b6f4d2c1a01}"
  description="A ball dropped from height h, bouncing with restitution e (koppla test FMU)"
  generationTool="koppla tests (hand-written)"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="BouncingBall"
    canHandleVariableCommunicationStepSize="true"
    canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation and other events"/>
    <Category name="logStatusError" description="Errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="h" valueReference="1" description="Height of the ball" causality="output" variability="continuous" initial="exact">
      <Real quantity="Length" unit="m" start="1"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated">
      <Real quantity="Velocity" unit="m/s" derivative="2"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="v" valueReference="3" description="Velocity of the ball (upwards)" causality="output" variability="continuous" initial="exact">
      <Real quantity="Velocity" unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="der(v)" valueReference="4" causality="local" variability="continuous" initial="calculated">
      <Real quantity="Acceleration" unit="m/s2" derivative="4"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="g" valueReference="5" description="Gravity acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real quantity="Acceleration" unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="e" valueReference="6" description="Coefficient of restitution" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.7" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies=""/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
