#include "tlm/components/connectivity/MechanicRotationalInterfaceTLM.hpp"

namespace koppla::tlm {

void MechanicRotationalInterfaceTLM::configure(Configurator& c) {
    declare(c, {"Rotational TLM co-simulation interface: c = t2 + Zc w2 at t - Td, C-type", "w2",
                "received (delayed) angular velocity", "rad/s", "t2", "receive (delayed) torque",
                "Nm", "Ns/m"});
}

} // namespace koppla::tlm
