#include "tlm/components/mechanic/MechanicJLink2.hpp"

namespace koppla::tlm {

void MechanicJLink2::configure(Configurator& c) {
    c.description("Crank link between two translational ports (moving together) and a rotational "
                  "inertia, Q-type (Hopsan's generated equations)");
    c.powerPort("Pm0", _pm[0]);
    c.powerPort("Pm1", _pm[1]);
    c.powerPort("Pmr2", _pmr2);
    c.input("JL", "Equivalent inertia at node 2", "kgm2", 1.0, _JL);
    c.input("BL", "Visc friction coeff. at node 2", "Ns/rad", 1.0, _BL);
    c.input("link", "Link length x1/sin(thetarot2)", "", 0.1, _link);
    c.input("x0", "x position for zero angle", "", -0.1, _x0);
    c.input("thetamin", "Min angle", "rad", -1.05, _thetamin);
    c.input("thetamax", "Max angle", "rad", 1.05, _thetamax);
}

// As in Hopsan, one step is taken here, at the start time (the link is a step ahead).
void MechanicJLink2::initialize() {
    const auto in = inputs();
    if (!(in.JL > 0.0)) fail("JL must be positive, got {}", in.JL);
    if (in.link == 0.0) fail("link must not be zero");
    _crank.start(_pm, _pmr2, in, _timestep);
    step(_startTime);
}

void MechanicJLink2::step(double) {
    if (!_crank.step(_pm, _pmr2, inputs(), _timestep)) fail("singular Jacobian");
}

} // namespace koppla::tlm
