#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// 2/2 poppet valve: the poppet's force balance sets the pressure of a damping chamber, whose
// orifice flow moves the poppet (docs/components/Hydraulic22PoppetValve.md).
class Hydraulic22PoppetValve final : public ComponentOf<Hydraulic22PoppetValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic22PoppetValve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    // Hopsan's IntegratorLimited: trapezoidal, and at a limit the state is held there and the
    // input history cleared.
    struct LimitedIntegrator {
        double dt = 0.0, min = 0.0, max = 0.0, u1 = 0.0, y1 = 0.0;
        double update(double u) {
            const double y = y1 + 0.5 * dt * (u + u1);
            if (y > max) {
                y1 = max;
                u1 = 0.0;
            } else if (y < min) {
                y1 = min;
                u1 = 0.0;
            } else {
                y1 = y;
                u1 = u;
            }
            return y1;
        }
    };

    HydraulicNode _pn, _ps, _pc;
    SignalIn _Cq, _rho, _d1, _d2, _k, _F0, _f;
    SignalOut _xvOut;
    double _xvMax = 0.01, _dd = 0.1e-3;
    double _AN = 0.0, _AC = 0.0, _AS = 0.0, _K3 = 0.0; // from the start values
    LimitedIntegrator _x;
};

} // namespace koppla::tlm
