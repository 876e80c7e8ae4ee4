#include "tlm/components/connectivity/MechanicRotationalInterfaceC.hpp"

namespace koppla::tlm {

void MechanicRotationalInterfaceC::configure(Configurator& c) {
    configurePort(
        c, "Rotational interface (C type): the outside supplies c, Zc and reads w, T, a, Je");
}

} // namespace koppla::tlm
