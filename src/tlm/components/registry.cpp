// The default component library: one line per component (and its include).
#include "tlm/Registry.hpp"

#include "tlm/components/connectivity/InterfaceComponent.hpp"
#include "tlm/components/connectivity/MechanicRotationalInterfaceC.hpp"
#include "tlm/components/connectivity/MechanicRotationalInterfaceQ.hpp"
#include "tlm/components/connectivity/ElectricInterfaceC.hpp"
#include "tlm/components/connectivity/ElectricInterfaceQ.hpp"
#include "tlm/components/connectivity/HydraulicInterfaceTLM.hpp"
#include "tlm/components/connectivity/MechanicInterfaceTLM.hpp"
#include "tlm/components/connectivity/MechanicRotationalInterfaceTLM.hpp"
#include "tlm/components/connectivity/ElectricInterfaceTLM.hpp"
#include "tlm/components/hydraulic/HydraulicLaminarOrifice.hpp"
#include "tlm/components/hydraulic/HydraulicPressureSensor.hpp"
#include "tlm/components/hydraulic/HydraulicTankC.hpp"
#include "tlm/components/hydraulic/HydraulicVolumeMultiPort.hpp"
#include "tlm/components/hydraulic/HydraulicCheckValve.hpp"
#include "tlm/components/hydraulic/HydraulicFixedDisplacementPump.hpp"
#include "tlm/components/hydraulic/HydraulicFlowSensor.hpp"
#include "tlm/components/hydraulic/HydraulicFlowSourceQ.hpp"
#include "tlm/components/hydraulic/HydraulicHose.hpp"
#include "tlm/components/hydraulic/HydraulicMultiPressureSourceC.hpp"
#include "tlm/components/hydraulic/HydraulicMultiTankC.hpp"
#include "tlm/components/hydraulic/HydraulicPressureSourceC.hpp"
#include "tlm/components/hydraulic/HydraulicPressureSourceQ.hpp"
#include "tlm/components/hydraulic/HydraulicTLMlossless.hpp"
#include "tlm/components/hydraulic/HydraulicTurbulentOrifice.hpp"
#include "tlm/components/hydraulic/HydraulicVariableDisplacementPump.hpp"
#include "tlm/components/hydraulic/HydraulicVolume.hpp"
#include "tlm/components/hydraulic/Hydraulic22Valve.hpp"
#include "tlm/components/hydraulic/Hydraulic33Valve.hpp"
#include "tlm/components/hydraulic/Hydraulic43Valve.hpp"
#include "tlm/components/hydraulic/HydraulicCylinderC.hpp"
#include "tlm/components/hydraulic/HydraulicCylinderQ.hpp"
#include "tlm/components/hydraulic/HydraulicPressureReliefValve.hpp"
#include "tlm/components/mechanic/MechanicFixedPosition.hpp"
#include "tlm/components/mechanic/MechanicForceSensor.hpp"
#include "tlm/components/mechanic/MechanicForceTransformer.hpp"
#include "tlm/components/mechanic/MechanicFreeLengthWall.hpp"
#include "tlm/components/mechanic/MechanicPositionSensor.hpp"
#include "tlm/components/mechanic/MechanicSpeedSensor.hpp"
#include "tlm/components/mechanic/MechanicTranslationalMass.hpp"
#include "tlm/components/mechanic/MechanicTranslationalSpring.hpp"
#include "tlm/components/mechanic/MechanicVelocityTransformer.hpp"
#include "tlm/components/mechanic/MechanicTranslationalMassWithCoulombFriction.hpp"
#include "tlm/components/mechanic/MechanicTranslationalMassWithCoulombFrictionAndMultiPorts.hpp"
#include "tlm/components/mechanic/MechanicMultiPortTranslationalMass.hpp"
#include "tlm/components/mechanic/MechanicTranslationalLosslessConnector.hpp"
#include "tlm/components/mechanic/MechanicTranslationalMassWithLever.hpp"
#include "tlm/components/mechanic/MechanicPulley.hpp"
#include "tlm/components/mechanic/MechanicRotationalInertiaWithSingleGear.hpp"
#include "tlm/components/mechanic/MechanicGearShaft.hpp"
#include "tlm/components/mechanic/MechanicGear.hpp"
#include "tlm/components/mechanic/MechanicGearClutch.hpp"
#include "tlm/components/mechanic/MechanicJLink.hpp"
#include "tlm/components/mechanic/MechanicJLink2.hpp"
#include "tlm/components/mechanic/MechanicVehicle1D.hpp"
#include "tlm/components/mechanic/MechanicMkcload1D.hpp"
#include "tlm/components/mechanic/MechanicM2load1D.hpp"
#include "tlm/components/mechanic/MechanicRotationalInertiaWithCoulombFriction.hpp"
#include "tlm/components/mechanic/MechanicFixedPositionMultiPort.hpp"
#include "tlm/components/mechanic/MechanicTranslationalCSource.hpp"
#include "tlm/components/mechanic/MechanicTranslationalQSource.hpp"
#include "tlm/components/mechanic/MechanicNodeSensor.hpp"
#include "tlm/components/mechanic/MechanicTranslationalSpringWithSlack.hpp"
#include "tlm/components/mechanic/MechanicRackAndPinion.hpp"
#include "tlm/components/mechanic/MechanicBallScrew.hpp"
#include "tlm/components/mechanic/MechanicWormDrive.hpp"
#include "tlm/components/mechanic/MechanicSpring.hpp"
#include "tlm/components/mechanic/MechanicSwashPlate.hpp"
#include "tlm/components/mechanic/MechanicM3load1D.hpp"
#include "tlm/components/signal/SignalSink.hpp"
#include "tlm/components/signal/SignalStep.hpp"
#include "tlm/components/signal/SignalConstant.hpp"
#include "tlm/components/signal/SignalRamp.hpp"
#include "tlm/components/signal/SignalSineWave.hpp"
#include "tlm/components/signal/SignalSquareWave.hpp"
#include "tlm/components/signal/SignalPulse.hpp"
#include "tlm/components/signal/SignalGain.hpp"
#include "tlm/components/signal/SignalAdd.hpp"
#include "tlm/components/signal/SignalSubtract.hpp"
#include "tlm/components/signal/SignalSum.hpp"
#include "tlm/components/signal/SignalMultiply.hpp"
#include "tlm/components/signal/SignalDivide.hpp"
#include "tlm/components/signal/SignalSaturation.hpp"
#include "tlm/components/signal/SignalIntegrator2.hpp"
#include "tlm/components/signal/SignalLP1Filter.hpp"
#include "tlm/components/signal/SignalHP1Filter.hpp"
#include "tlm/components/signal/SignalRateLimiter.hpp"
#include "tlm/components/signal/SignalTripleRoute.hpp"
#include "tlm/components/signal/SignalGreaterThan.hpp"
#include "tlm/components/signal/SignalSmallerThan.hpp"
#include "tlm/components/signal/SignalAnd.hpp"
#include "tlm/components/signal/SignalOr.hpp"
#include "tlm/components/signal/SignalNot.hpp"
#include "tlm/components/signal/SignalSRlatch.hpp"
#include "tlm/components/signal/SignalUnitDelay.hpp"
#include "tlm/components/hydraulic/Hydraulic22DirectionalValve.hpp"
#include "tlm/components/hydraulic/Hydraulic32DirectionalValve.hpp"
#include "tlm/components/hydraulic/Hydraulic42DirectionalValve.hpp"
#include "tlm/components/hydraulic/Hydraulic22DirectionalCheckValve.hpp"
#include "tlm/components/hydraulic/HydraulicAckumulator.hpp"
#include "tlm/components/hydraulic/HydraulicPilotControlledCheckValve.hpp"
#include "tlm/components/hydraulic/HydraulicShuttleValve.hpp"
#include "tlm/components/hydraulic/HydraulicOpenCenterValve.hpp"
#include "tlm/components/hydraulic/Hydraulic43LoadSensingValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlledPump.hpp"
#include "tlm/components/signal/SignalSoftStep.hpp"
#include "tlm/components/signal/SignalPulseWave.hpp"
#include "tlm/components/signal/SignalStepExponentialDelay.hpp"
#include "tlm/components/signal/SignalTan.hpp"
#include "tlm/components/hydraulic/HydraulicMachineC.hpp"
#include "tlm/components/mechanic/MechanicRotationalInertia.hpp"
#include "tlm/components/mechanic/MechanicTorqueTransformer.hpp"
#include "tlm/components/mechanic/MechanicAngularVelocitySensor.hpp"
#include "tlm/components/mechanic/MechanicTorqueSensor.hpp"
#include "tlm/components/hydraulic/HydraulicFixedDisplacementMotorQ.hpp"
#include "tlm/components/hydraulic/HydraulicVariableDisplacementMotorQ.hpp"
#include "tlm/components/mechanic/MechanicThetaSource.hpp"
#include "tlm/components/mechanic/MechanicAngularVelocityTransformer.hpp"
#include "tlm/components/mechanic/MechanicRotShaft.hpp"
#include "tlm/components/mechanic/MechanicRotShaftG.hpp"
#include "tlm/components/hydraulic/HydraulicPistonMload.hpp"
#include "tlm/components/hydraulic/HydraulicValvePlate.hpp"
#include "tlm/components/mechanic/MechanicCylinderBlockWithSwashPlate.hpp"
#include "tlm/components/hydraulic/HydraulicPumpPiston.hpp"
#include "tlm/components/mechanic/MechanicMotor.hpp"
#include "tlm/components/signal/SignalAnimationSlider.hpp"
#include "tlm/components/signal/SignalDisplayOnly.hpp"
#include "tlm/components/hydraulic/HydraulicFourChamberPiston.hpp"
#include "tlm/components/electric/ElectricResistor.hpp"
#include "tlm/components/electric/ElectricGround.hpp"
#include "tlm/components/electric/ElectricUsource.hpp"
#include "tlm/components/electric/ElectricVoltageSourceMultiPortC.hpp"
#include "tlm/components/electric/ElectricVoltageSourceQ.hpp"
#include "tlm/components/electric/ElectricUsensor.hpp"
#include "tlm/components/electric/ElectricIsensor.hpp"
#include "tlm/components/electric/ElectricCapacitance2.hpp"
#include "tlm/components/electric/ElectricInductanceC.hpp"
#include "tlm/components/signal/SignalTime.hpp"
#include "tlm/components/signal/SignalAbsoluteValue.hpp"
#include "tlm/components/signal/SignalTimeDelay.hpp"
#include "tlm/components/signal/SignalLP2Filter.hpp"
#include "tlm/components/mechanic/MechanicAngleSensor.hpp"
#include "tlm/components/mechanic/MechanicTorsionalSpring.hpp"
#include "tlm/components/signal/SignalPID.hpp"
#include "tlm/components/signal/SignalPIlead.hpp"
#include "tlm/components/signal/SignalSqrt.hpp"
#include "tlm/components/signal/SignalSquare.hpp"
#include "tlm/components/signal/SignalPower.hpp"
#include "tlm/components/signal/SignalExp.hpp"
#include "tlm/components/signal/SignalLog.hpp"
#include "tlm/components/signal/SignalLog10.hpp"
#include "tlm/components/signal/SignalCos.hpp"
#include "tlm/components/signal/SignalAcos.hpp"
#include "tlm/components/signal/SignalAsin.hpp"
#include "tlm/components/signal/SignalAtan.hpp"
#include "tlm/components/signal/SignalAtan2.hpp"
#include "tlm/components/signal/SignalCosh.hpp"
#include "tlm/components/signal/SignalSinh.hpp"
#include "tlm/components/signal/SignalTanh.hpp"
#include "tlm/components/signal/SignalDualRoute.hpp"
#include "tlm/components/signal/SignalQuadRoute.hpp"
#include "tlm/components/signal/SignalFirstOrderTransferFunction.hpp"
#include "tlm/components/signal/SignalSecondOrderTransferFunction.hpp"
#include "tlm/components/signal/SignalFirstOrderFilter.hpp"
#include "tlm/components/signal/SignalPID2.hpp"
#include "tlm/components/signal/SignalVariableTimeDelay.hpp"
#include "tlm/components/signal/SignalStaircase.hpp"
#include "tlm/components/signal/SignalNoiseGenerator.hpp"
#include "tlm/components/signal/SignalSegare.hpp"
#include "tlm/components/signal/SignalDxSegare.hpp"
#include "tlm/components/signal/SignalStopSimulation.hpp"
#include "tlm/components/signal/SignalSin.hpp"
#include "tlm/components/signal/SignalCeil.hpp"
#include "tlm/components/signal/SignalFloor.hpp"
#include "tlm/components/signal/SignalRound.hpp"
#include "tlm/components/signal/SignalMax.hpp"
#include "tlm/components/signal/SignalMin.hpp"
#include "tlm/components/signal/SignalSign.hpp"
#include "tlm/components/signal/SignalSub.hpp"
#include "tlm/components/signal/SignalHP2Filter.hpp"
#include "tlm/components/signal/SignalSecondOrderFilter.hpp"
#include "tlm/components/signal/SignalTimestep.hpp"
#include "tlm/components/signal/SignalFFB.hpp"
#include "tlm/components/signal/SignalFFBand.hpp"
#include "tlm/components/signal/SignalFFBandIn.hpp"
#include "tlm/components/signal/SignalFFBloop.hpp"
#include "tlm/components/signal/SignalFFBloopIn.hpp"
#include "tlm/components/signal/SignalFFBor.hpp"
#include "tlm/components/signal/SignalFFBorIn.hpp"
#include "tlm/components/signal/SignalSteadyStateIdentifier.hpp"
#include "tlm/components/signal/Signal1DLookupTable.hpp"
#include "tlm/components/signal/Signal2DLookupTable.hpp"
#include "tlm/components/signal/Signal3DLookupTable.hpp"
#include "tlm/components/signal/Signal1DPLOLookupTable.hpp"
#include "tlm/components/signal/SignalCounter.hpp"
#include "tlm/components/signal/SignalJKlatch.hpp"
#include "tlm/components/signal/SignalXor.hpp"
#include "tlm/components/signal/SignalAdditiveNoise.hpp"
#include "tlm/components/signal/SignalDeadZone.hpp"
#include "tlm/components/signal/SignalHysteresis.hpp"
#include "tlm/components/signal/SignalSampleAndHold.hpp"
#include "tlm/components/signal/SignalLogger.hpp"
#include "tlm/components/hydraulic/HydraulicCheckValvePreLoaded.hpp"
#include "tlm/components/hydraulic/Hydraulic42Valve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlledValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureReducingValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureDropValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureCompensatingValve.hpp"
#include "tlm/components/hydraulic/HydraulicOverCenterValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlled22Valve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlled22Valve2.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlled42Valve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlled42Valve2.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlled42Valve3.hpp"
#include "tlm/components/hydraulic/Hydraulic42Valve2.hpp"
#include "tlm/components/hydraulic/Hydraulic43ValveNeutralSupplyToTank.hpp"
#include "tlm/components/hydraulic/Hydraulic43ValveNeutralToTank.hpp"
#include "tlm/components/hydraulic/HydraulicPressureReliefValveG.hpp"
#include "tlm/components/hydraulic/HydraulicPressureReducingValveG.hpp"
#include "tlm/components/hydraulic/HydraulicCounterBalanceValveG.hpp"
#include "tlm/components/hydraulic/HydraulicPressureCompensatingValveG.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlValveG.hpp"
#include "tlm/components/hydraulic/HydraulicValve33.hpp"
#include "tlm/components/hydraulic/HydraulicValve43.hpp"
#include "tlm/components/hydraulic/HydraulicValve416.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlValve33.hpp"
#include "tlm/components/hydraulic/Hydraulic22PoppetValve.hpp"
#include "tlm/components/hydraulic/Hydraulic33ShuttleValve.hpp"
#include "tlm/components/hydraulic/HydraulicPressureRelief2ValveG.hpp"
#include "tlm/components/hydraulic/HydraulicOrificeCheckValveG.hpp"
#include "tlm/components/hydraulic/HydraulicValve43LS.hpp"
#include "tlm/components/hydraulic/HydraulicValve63OC.hpp"
#include "tlm/components/hydraulic/HydraulicDummyC.hpp"
#include "tlm/components/hydraulic/HydraulicDummyQ.hpp"
#include "tlm/components/hydraulic/HydraulicCSource.hpp"
#include "tlm/components/hydraulic/HydraulicQSource.hpp"
#include "tlm/components/hydraulic/HydraulicPlugQ.hpp"
#include "tlm/components/hydraulic/HydraulicLosslessConnector.hpp"
#include "tlm/components/hydraulic/HydraulicLosslessTConnector.hpp"
#include "tlm/components/hydraulic/HydraulicDifferentialPressureSensor.hpp"
#include "tlm/components/hydraulic/HydraulicNodeSensor.hpp"
#include "tlm/components/hydraulic/HydraulicPowerSensor.hpp"
#include "tlm/components/hydraulic/HydraulicSymmetricCylinderC.hpp"
#include "tlm/components/hydraulic/HydraulicSpringLoadedPistonC.hpp"
#include "tlm/components/hydraulic/HydraulicPistonAckumulator.hpp"
#include "tlm/components/hydraulic/HydraulicOrificeG.hpp"
#include "tlm/components/hydraulic/HydraulicCentrifugalPump.hpp"
#include "tlm/components/hydraulic/HydraulicPressureControlledPumpG.hpp"
#include "tlm/components/hydraulic/HydraulicPistonMkload.hpp"
#include "tlm/components/hydraulic/HydraulicCheckValveWithOrifice.hpp"
#include "tlm/components/hydraulic/HydraulicPilotClosableCheckValve.hpp"
#include "tlm/components/hydraulic/HydraulicSlitOrifice.hpp"
#include "tlm/components/hydraulic/HydraulicPiston.hpp"
#include "tlm/components/hydraulic/HydraulicFuelTankG.hpp"
#include "tlm/components/hydraulic/HydraulicMotorJload.hpp"
#include "tlm/components/hydraulic/HydraulicCentrifugalPumpJ.hpp"
#include "tlm/components/mechanic/MechanicRotationalInertiaWithGearRatio.hpp"
#include "tlm/components/electric/ElectricBattery.hpp"
#include "tlm/components/electric/ElectricVarResistor.hpp"
#include "tlm/components/electric/ElectricIsource.hpp"
#include "tlm/components/electric/ElectricSwitch.hpp"
#include "tlm/components/electric/ElectricCapacitanceMultiPort.hpp"
#include "tlm/components/electric/ElectricInductance.hpp"
#include "tlm/components/electric/ElectricIcontroller.hpp"
#include "tlm/components/electric/ElectricPWMdceq.hpp"
#include "tlm/components/electric/ElectricMotor.hpp"
#include "tlm/components/electric/ElectricMotorGear.hpp"
#include "tlm/components/electric/ElectricCSource.hpp"
#include "tlm/components/electric/ElectricQSource.hpp"
#include "tlm/components/electric/ElectricNodeSensor.hpp"
#include "tlm/components/electric/ElectricMotorGearScrewLink.hpp"

namespace koppla::tlm {

namespace {

Registry makeDefaultRegistry() {
    Registry r;
    r.add<HydraulicLaminarOrifice>("Hydraulic");
    r.add<HydraulicPressureSensor>("Hydraulic");
    r.add<HydraulicTankC>("Hydraulic");
    r.add<HydraulicVolumeMultiPort>("Hydraulic");
    r.add<HydraulicCheckValve>("Hydraulic");
    r.add<HydraulicFixedDisplacementPump>("Hydraulic");
    r.add<HydraulicFlowSensor>("Hydraulic");
    r.add<HydraulicFlowSourceQ>("Hydraulic");
    r.add<HydraulicHose>("Hydraulic");
    r.add<HydraulicMultiPressureSourceC>("Hydraulic");
    r.add<HydraulicMultiTankC>("Hydraulic");
    r.add<HydraulicPressureSourceC>("Hydraulic");
    r.add<HydraulicPressureSourceQ>("Hydraulic");
    r.add<HydraulicTLMlossless>("Hydraulic");
    r.add<HydraulicTurbulentOrifice>("Hydraulic");
    r.add<HydraulicVariableDisplacementPump>("Hydraulic");
    r.add<HydraulicVolume>("Hydraulic");
    r.add<Hydraulic22Valve>("Hydraulic");
    r.add<Hydraulic33Valve>("Hydraulic");
    r.add<Hydraulic43Valve>("Hydraulic");
    r.add<HydraulicCylinderC>("Hydraulic");
    r.add<HydraulicCylinderQ>("Hydraulic");
    r.add<HydraulicPressureReliefValve>("Hydraulic");
    r.add<MechanicFixedPosition>("Mechanic");
    r.add<MechanicForceSensor>("Mechanic");
    r.add<MechanicForceTransformer>("Mechanic");
    r.add<MechanicFreeLengthWall>("Mechanic");
    r.add<MechanicPositionSensor>("Mechanic");
    r.add<MechanicSpeedSensor>("Mechanic");
    r.add<MechanicTranslationalMass>("Mechanic");
    r.add<MechanicTranslationalSpring>("Mechanic");
    r.add<MechanicVelocityTransformer>("Mechanic");
    r.add<MechanicTranslationalMassWithCoulombFriction>("Mechanic");
    r.add<MechanicTranslationalMassWithCoulombFrictionAndMultiPorts>("Mechanic");
    r.add<MechanicMultiPortTranslationalMass>("Mechanic");
    r.add<MechanicTranslationalLosslessConnector>("Mechanic");
    r.add<MechanicTranslationalMassWithLever>("Mechanic");
    r.add<MechanicPulley>("Mechanic");
    r.add<MechanicRotationalInertiaWithSingleGear>("Mechanic");
    r.add<MechanicGearShaft>("Mechanic");
    r.add<MechanicGear>("Mechanic");
    r.add<MechanicGearClutch>("Mechanic");
    r.add<MechanicJLink>("Mechanic");
    r.add<MechanicJLink2>("Mechanic");
    r.add<MechanicVehicle1D>("Mechanic");
    r.add<MechanicMkcload1D>("Mechanic");
    r.add<MechanicM2load1D>("Mechanic");
    r.add<MechanicRotationalInertiaWithCoulombFriction>("Mechanic");
    r.add<MechanicFixedPositionMultiPort>("Mechanic");
    r.add<MechanicTranslationalCSource>("Mechanic");
    r.add<MechanicTranslationalQSource>("Mechanic");
    r.add<MechanicNodeSensor>("Mechanic");
    r.add<MechanicTranslationalSpringWithSlack>("Mechanic");
    r.add<MechanicRackAndPinion>("Mechanic");
    r.add<MechanicBallScrew>("Mechanic");
    r.add<MechanicWormDrive>("Mechanic");
    r.add<MechanicSpring>("Mechanic");
    r.add<MechanicSwashPlate>("Mechanic");
    r.add<MechanicM3load1D>("Mechanic");
    r.add<SignalSink>("Signal");
    r.add<SignalStep>("Signal");
    r.add<SignalConstant>("Signal");
    r.add<SignalRamp>("Signal");
    r.add<SignalSineWave>("Signal");
    r.add<SignalSquareWave>("Signal");
    r.add<SignalPulse>("Signal");
    r.add<SignalGain>("Signal");
    r.add<SignalAdd>("Signal");
    r.add<SignalSubtract>("Signal");
    r.add<SignalSum>("Signal");
    r.add<SignalMultiply>("Signal");
    r.add<SignalDivide>("Signal");
    r.add<SignalSaturation>("Signal");
    r.add<SignalIntegrator2>("Signal");
    r.add<SignalLP1Filter>("Signal");
    r.add<SignalHP1Filter>("Signal");
    r.add<SignalRateLimiter>("Signal");
    r.add<SignalTripleRoute>("Signal");
    r.add<SignalGreaterThan>("Signal");
    r.add<SignalSmallerThan>("Signal");
    r.add<SignalAnd>("Signal");
    r.add<SignalOr>("Signal");
    r.add<SignalNot>("Signal");
    r.add<SignalSRlatch>("Signal");
    r.add<SignalUnitDelay>("Signal");
    r.add<ElectricResistor>("Electric");
    r.add<ElectricGround>("Electric");
    r.add<ElectricUsource>("Electric");
    r.add<ElectricVoltageSourceMultiPortC>("Electric");
    r.add<ElectricVoltageSourceQ>("Electric");
    r.add<ElectricUsensor>("Electric");
    r.add<ElectricIsensor>("Electric");
    r.add<ElectricCapacitance2>("Electric");
    r.add<ElectricInductanceC>("Electric");
    r.add<HydraulicInterfaceC>("Connectivity");
    r.add<HydraulicInterfaceQ>("Connectivity");
    r.add<MechanicInterfaceC>("Connectivity");
    r.add<MechanicInterfaceQ>("Connectivity");
    r.add<SignalInputInterface>("Connectivity");
    r.add<SignalOutputInterface>("Connectivity");
    r.add<MechanicRotationalInterfaceC>("Connectivity");
    r.add<MechanicRotationalInterfaceQ>("Connectivity");
    r.add<ElectricInterfaceC>("Connectivity");
    r.add<ElectricInterfaceQ>("Connectivity");
    r.add<HydraulicInterfaceTLM>("Connectivity");
    r.add<MechanicInterfaceTLM>("Connectivity");
    r.add<MechanicRotationalInterfaceTLM>("Connectivity");
    r.add<ElectricInterfaceTLM>("Connectivity");
    r.add<Hydraulic22DirectionalValve>("Hydraulic");
    r.add<Hydraulic32DirectionalValve>("Hydraulic");
    r.add<Hydraulic42DirectionalValve>("Hydraulic");
    r.add<Hydraulic22DirectionalCheckValve>("Hydraulic");
    r.add<HydraulicAckumulator>("Hydraulic");
    r.add<HydraulicPilotControlledCheckValve>("Hydraulic");
    r.add<HydraulicShuttleValve>("Hydraulic");
    r.add<HydraulicOpenCenterValve>("Hydraulic");
    r.add<Hydraulic43LoadSensingValve>("Hydraulic");
    r.add<HydraulicPressureControlledPump>("Hydraulic");
    r.add<SignalSoftStep>("Signal");
    r.add<SignalPulseWave>("Signal");
    r.add<SignalStepExponentialDelay>("Signal");
    r.add<SignalTan>("Signal");
    r.add<HydraulicMachineC>("Hydraulic");
    r.add<MechanicRotationalInertia>("Mechanic");
    r.add<MechanicTorqueTransformer>("Mechanic");
    r.add<MechanicAngularVelocitySensor>("Mechanic");
    r.add<MechanicTorqueSensor>("Mechanic");
    r.add<HydraulicFixedDisplacementMotorQ>("Hydraulic");
    r.add<HydraulicVariableDisplacementMotorQ>("Hydraulic");
    r.add<MechanicThetaSource>("Mechanic");
    r.add<MechanicAngularVelocityTransformer>("Mechanic");
    r.add<MechanicRotShaft>("Mechanic");
    r.add<MechanicRotShaftG>("Mechanic");
    r.add<HydraulicPistonMload>("Hydraulic");
    r.add<HydraulicValvePlate>("Hydraulic");
    r.add<MechanicCylinderBlockWithSwashPlate>("Mechanic");
    r.add<HydraulicPumpPiston>("Hydraulic");
    r.add<MechanicMotor>("Mechanic");
    r.add<SignalAnimationSlider>("Signal");
    r.add<SignalAnimationGauge>("Signal", "draws only in Hopsan's GUI: read and simulated as a no-op");
    r.add<SignalDisplay>("Signal", "draws only in Hopsan's GUI: read and simulated as a no-op");
    r.add<SignalAnimationLamp>("Signal", "draws only in Hopsan's GUI: read and simulated as a no-op");
    r.add<SignalAnimationSwitch>("Signal", "set by a click in Hopsan's GUI: its output keeps the "
                                           "model's start value (out#Value)");
    r.add<SignalNumericalInput>("Signal", "set in Hopsan's GUI: its output keeps the model's start "
                                          "value (out#Value)");
    r.add<HydraulicFourChamberPiston>("Hydraulic");
    r.add<SignalTime>("Signal");
    r.add<SignalAbsoluteValue>("Signal");
    r.add<SignalTimeDelay>("Signal");
    r.add<SignalLP2Filter>("Signal");
    r.add<MechanicAngleSensor>("Mechanic");
    r.add<MechanicTorsionalSpring>("Mechanic");
    r.add<SignalPID>("Signal");
    r.add<SignalPIlead>("Signal");
    r.add<SignalSqrt>("Signal");
    r.add<SignalSquare>("Signal");
    r.add<SignalPower>("Signal");
    r.add<SignalExp>("Signal");
    r.add<SignalLog>("Signal");
    r.add<SignalLog10>("Signal");
    r.add<SignalCos>("Signal");
    r.add<SignalAcos>("Signal");
    r.add<SignalAsin>("Signal");
    r.add<SignalAtan>("Signal");
    r.add<SignalAtan2>("Signal");
    r.add<SignalCosh>("Signal");
    r.add<SignalSinh>("Signal");
    r.add<SignalTanh>("Signal");
    r.add<SignalDualRoute>("Signal");
    r.add<SignalQuadRoute>("Signal");
    r.add<SignalFirstOrderTransferFunction>("Signal");
    r.add<SignalSecondOrderTransferFunction>("Signal");
    r.add<SignalFirstOrderFilter>("Signal");
    r.add<SignalPID2>("Signal");
    r.add<SignalVariableTimeDelay>("Signal");
    r.add<SignalStaircase>("Signal");
    r.add<SignalNoiseGenerator>("Signal");
    r.add<SignalSegare>("Signal");
    r.add<SignalDxSegare>("Signal");
    r.add<SignalStopSimulation>("Signal");
    r.add<SignalSin>("Signal");
    r.add<SignalCeil>("Signal");
    r.add<SignalFloor>("Signal");
    r.add<SignalRound>("Signal");
    r.add<SignalMax>("Signal");
    r.add<SignalMin>("Signal");
    r.add<SignalSign>("Signal");
    r.add<SignalSub>("Signal");
    r.add<SignalHP2Filter>("Signal");
    r.add<SignalSecondOrderFilter>("Signal");
    r.add<SignalTimestep>("Signal");
    r.add<SignalFFB>("Signal");
    r.add<SignalFFBand>("Signal");
    r.add<SignalFFBandIn>("Signal");
    r.add<SignalFFBloop>("Signal");
    r.add<SignalFFBloopIn>("Signal");
    r.add<SignalFFBor>("Signal");
    r.add<SignalFFBorIn>("Signal");
    r.add<SignalSteadyStateIdentifier>("Signal");
    r.add<Signal1DLookupTable>("Signal");
    r.add<Signal2DLookupTable>("Signal");
    r.add<Signal3DLookupTable>("Signal");
    r.add<Signal1DPLOLookupTable>("Signal");
    r.add<SignalCounter>("Signal");
    r.add<SignalJKlatch>("Signal");
    r.add<SignalXor>("Signal");
    r.add<SignalAdditiveNoise>("Signal");
    r.add<SignalDeadZone>("Signal");
    r.add<SignalHysteresis>("Signal");
    r.add<SignalSampleAndHold>("Signal");
    r.add<SignalLogger>("Signal");
    r.add<HydraulicCheckValvePreLoaded>("Hydraulic");
    r.add<Hydraulic42Valve>("Hydraulic");
    r.add<HydraulicPressureControlledValve>("Hydraulic");
    r.add<HydraulicPressureReducingValve>("Hydraulic");
    r.add<HydraulicPressureDropValve>("Hydraulic");
    r.add<HydraulicPressureCompensatingValve>("Hydraulic");
    r.add<HydraulicOverCenterValve>("Hydraulic");
    r.add<HydraulicPressureControlled22Valve>("Hydraulic");
    r.add<HydraulicPressureControlled22Valve2>("Hydraulic");
    r.add<HydraulicPressureControlled42Valve>("Hydraulic");
    r.add<HydraulicPressureControlled42Valve2>("Hydraulic");
    r.add<HydraulicPressureControlled42Valve3>("Hydraulic");
    r.add<Hydraulic42Valve2>("Hydraulic");
    r.add<Hydraulic43ValveNeutralSupplyToTank>("Hydraulic");
    r.add<Hydraulic43ValveNeutralToTank>("Hydraulic");
    r.add<HydraulicPressureReliefValveG>("Hydraulic");
    r.add<HydraulicPressureReducingValveG>("Hydraulic");
    r.add<HydraulicCounterBalanceValveG>("Hydraulic");
    r.add<HydraulicPressureCompensatingValveG>("Hydraulic");
    r.add<HydraulicPressureControlValveG>("Hydraulic");
    r.add<HydraulicValve33>("Hydraulic");
    r.add<HydraulicValve43>("Hydraulic");
    r.add<HydraulicValve416>("Hydraulic");
    r.add<HydraulicPressureControlValve33>("Hydraulic");
    r.add<Hydraulic22PoppetValve>("Hydraulic");
    r.add<Hydraulic33ShuttleValve>("Hydraulic");
    r.add<HydraulicPressureRelief2ValveG>("Hydraulic");
    r.add<HydraulicOrificeCheckValveG>("Hydraulic");
    r.add<HydraulicValve43LS>("Hydraulic");
    r.add<HydraulicValve63OC>("Hydraulic");
    r.add<HydraulicDummyC>("Hydraulic");
    r.add<HydraulicDummyQ>("Hydraulic");
    r.add<HydraulicCSource>("Hydraulic");
    r.add<HydraulicQSource>("Hydraulic");
    r.add<HydraulicPlugQ>("Hydraulic");
    r.add<HydraulicLosslessConnector>("Hydraulic");
    r.add<HydraulicLosslessTConnector>("Hydraulic");
    r.add<HydraulicDifferentialPressureSensor>("Hydraulic");
    r.add<HydraulicNodeSensor>("Hydraulic");
    r.add<HydraulicPowerSensor>("Hydraulic");
    r.add<HydraulicSymmetricCylinderC>("Hydraulic");
    r.add<HydraulicSpringLoadedPistonC>("Hydraulic");
    r.add<HydraulicPistonAckumulator>("Hydraulic");
    r.add<HydraulicOrificeG>("Hydraulic");
    r.add<HydraulicCentrifugalPump>("Hydraulic");
    r.add<HydraulicPressureControlledPumpG>("Hydraulic");
    r.add<HydraulicPistonMkload>("Hydraulic");
    r.add<HydraulicCheckValveWithOrifice>("Hydraulic");
    r.add<HydraulicPilotClosableCheckValve>("Hydraulic");
    r.add<HydraulicSlitOrifice>("Hydraulic");
    r.add<HydraulicPiston>("Hydraulic");
    r.add<HydraulicFuelTankG>("Hydraulic");
    r.add<HydraulicMotorJload>("Hydraulic");
    r.add<HydraulicCentrifugalPumpJ>("Hydraulic");
    r.add<MechanicRotationalInertiaWithGearRatio>("Mechanic");
    r.add<ElectricBattery>("Electric");
    r.add<ElectricVarResistor>("Electric");
    r.add<ElectricIsource>("Electric");
    r.add<ElectricSwitch>("Electric");
    r.add<ElectricCapacitanceMultiPort>("Electric");
    r.add<ElectricInductance>("Electric");
    r.add<ElectricIcontroller>("Electric");
    r.add<ElectricPWMdceq>("Electric");
    r.add<ElectricMotor>("Electric");
    r.add<ElectricMotorGear>("Electric");
    r.add<ElectricCSource>("Electric");
    r.add<ElectricQSource>("Electric");
    r.add<ElectricNodeSensor>("Electric");
    r.add<ElectricMotorGearScrewLink>("Electric");
    return r;
}

} // namespace

const Registry& defaultRegistry() {
    static const Registry registry = makeDefaultRegistry();
    return registry;
}

} // namespace koppla::tlm
