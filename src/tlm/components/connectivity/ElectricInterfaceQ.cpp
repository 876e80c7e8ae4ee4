#include "tlm/components/connectivity/ElectricInterfaceQ.hpp"

namespace koppla::tlm {

void ElectricInterfaceQ::configure(Configurator& c) {
    configurePort(c, "Electric interface (Q type): the outside supplies U, I and reads c, Zc");
}

} // namespace koppla::tlm
