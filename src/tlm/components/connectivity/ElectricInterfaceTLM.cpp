#include "tlm/components/connectivity/ElectricInterfaceTLM.hpp"

namespace koppla::tlm {

void ElectricInterfaceTLM::configure(Configurator& c) {
    declare(c, {"Electric TLM co-simulation interface: c = i2 + Zc u2 at t - Td (i2 the voltage, "
                "u2 the current, as Hopsan names them), C-type with a hydraulic port (Hopsan)",
                "u2", "received (delayed) current", "A", "i2", "receive (delayed) voltage", "V",
                "V/A"});
}

} // namespace koppla::tlm
