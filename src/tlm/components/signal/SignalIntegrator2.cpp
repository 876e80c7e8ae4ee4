#include "tlm/components/signal/SignalIntegrator2.hpp"

namespace koppla::tlm {

void SignalIntegrator2::configure(Configurator& c) {
    c.description("Integrator (trapezoidal rule): out = integral of in");
    c.input("in", "Input", "", 0.0, _in);
    c.output("out", "Integral of in", "", _out, 0.0);
}

// The start value of out is y(t0); the input at the start seeds the first trapezoid.
void SignalIntegrator2::initialize() { _integrator.initialize(_timestep, _in(), _out.get()); }

void SignalIntegrator2::step(double) { _out.set(_integrator.update(_in())); }

} // namespace koppla::tlm
