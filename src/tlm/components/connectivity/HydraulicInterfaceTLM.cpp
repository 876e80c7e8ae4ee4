#include "tlm/components/connectivity/HydraulicInterfaceTLM.hpp"

namespace koppla::tlm {

void HydraulicInterfaceTLM::configure(Configurator& c) {
    declare(c, {"Hydraulic TLM co-simulation interface: c = p2 + Zc q2 at t - Td, C-type", "q2",
                "received (delayed) flow", "m^3/s", "p2", "receive (delayed) pressure", "Pa",
                "sPa/m^3"});
}

} // namespace koppla::tlm
