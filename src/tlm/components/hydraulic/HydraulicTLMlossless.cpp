#include "tlm/components/hydraulic/HydraulicTLMlossless.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicTLMlossless::configure(Configurator& c) {
    c.description("Lossless transmission line: pressure waves travel deltat between the ports");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("alpha", "Low pass coefficient", "-", 0.0, _alpha);
    c.input("Z_c", "Impedance", "Pa s/m^3", 1e9, _Zc);
    c.constant("deltat", "Time delay", "s", 0.1, _deltat);
    for (const char* port : {"P1", "P2"}) {
        c.disableStartValue(port, hyd::c);
        c.disableStartValue(port, hyd::Zc);
    }
}

void HydraulicTLMlossless::initialize() {
    const double Zc = _Zc(), alpha = _alpha();
    if (!(std::isfinite(_deltat) && _deltat > 0.0))
        fail("deltat must be positive, got {}", _deltat);
    if (!(Zc > 0.0)) fail("Z_c must be positive, got {}", Zc);
    if (!(alpha >= 0.0 && alpha < 1.0)) fail("alpha must be in [0, 1), got {}", alpha);
    // The nodes hold this component's start values; each port's wave comes from the other port.
    const double c1 = _p2.p() + Zc * _p2.q();
    const double c2 = _p1.p() + Zc * _p1.q();
    _p1.c() = c1;
    _p2.c() = c2;
    _p1.Zc() = Zc;
    _p2.Zc() = Zc;
    // deltat < 2.5 dt gives the shortest line Hopsan has: one buffered step, 2 dt in total.
    const long n = bufferSteps(_deltat, _timestep);
    _c1.initializeSteps(n, c1);
    _c2.initializeSteps(n, c2);
}

void HydraulicTLMlossless::step(double) {
    const double Zc = _Zc(), alpha = _alpha();
    // The waves leaving each end now; the filter acts on the wave currently arriving there.
    const double c1Star = _p2.p() + Zc * _p2.q();
    const double c2Star = _p1.p() + Zc * _p1.q();
    const double c1 = alpha * _p1.c() + (1.0 - alpha) * c1Star;
    const double c2 = alpha * _p2.c() + (1.0 - alpha) * c2Star;
    _p1.c() = _c1.update(c1);
    _p2.c() = _c2.update(c2);
    _p1.Zc() = Zc;
    _p2.Zc() = Zc;
}

} // namespace koppla::tlm
