#include "tlm/components/connectivity/ElectricInterfaceC.hpp"

namespace koppla::tlm {

void ElectricInterfaceC::configure(Configurator& c) {
    configurePort(c, "Electric interface (C type): the outside supplies c, Zc and reads U, I");
}

} // namespace koppla::tlm
