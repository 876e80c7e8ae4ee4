#include "tlm/components/connectivity/MechanicInterfaceTLM.hpp"

namespace koppla::tlm {

void MechanicInterfaceTLM::configure(Configurator& c) {
    declare(c,
            {"Mechanic TLM co-simulation interface: c = f2 + Zc v2 at t - Td, C-type", "v2",
             "received (delayed) velocity", "m/s", "f2", "receive (delayed) force", "N", "Ns/m"});
}

} // namespace koppla::tlm
