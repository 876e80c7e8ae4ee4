// The default component library: one line per component.
#include "tlm/Registry.hpp"

#include "tlm/components/hydraulic/HydraulicLaminarOrifice.hpp"
#include "tlm/components/hydraulic/HydraulicPressureSensor.hpp"
#include "tlm/components/hydraulic/HydraulicTankC.hpp"
#include "tlm/components/hydraulic/HydraulicVolumeMultiPort.hpp"
#include "tlm/components/signal/SignalSink.hpp"
#include "tlm/components/signal/SignalStep.hpp"

namespace koppla::tlm {

namespace {

Registry makeDefaultRegistry() {
    Registry r;
    // Hydraulic
    r.add<HydraulicLaminarOrifice>("Hydraulic");
    r.add<HydraulicPressureSensor>("Hydraulic");
    r.add<HydraulicTankC>("Hydraulic");
    r.add<HydraulicVolumeMultiPort>("Hydraulic");
    // Mechanic
    // Signal
    r.add<SignalSink>("Signal");
    r.add<SignalStep>("Signal");
    return r;
}

} // namespace

const Registry& defaultRegistry() {
    static const Registry registry = makeDefaultRegistry();
    return registry;
}

} // namespace koppla::tlm
