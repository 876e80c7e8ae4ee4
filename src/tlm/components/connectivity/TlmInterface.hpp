#pragma once
// The TLM co-simulation interfaces (Hopsan's HydraulicInterfaceTLM, MechanicInterfaceTLM,
// MechanicRotationalInterfaceTLM, ElectricInterfaceTLM): a C-type boundary that receives another
// simulation's sampled, delayed flow and effort (q2, p2; v2, f2; w2, t2; i2, u2) as signals and
// writes c = effort + Zc flow, interpolated to the time t - Td
// (docs/components/HydraulicInterfaceTLM.md).

#include "tlm/Component.hpp"

#include <array>
#include <string_view>

namespace koppla::tlm {

class TlmInterfaceState {
  public:
    void start(double time, double dt) {
        _e = {0.0, 0.0, 0.0};
        _f = {0.0, 0.0, 0.0};
        _t = {time - 2.0 * dt, time - dt, time};
    }
    // Returns c for the received flow f and effort e at the end time `time`.
    double wave(double f, double e, double time, double dt, double Td, double Zc,
                int interpolation) {
        double ei, fi;
        if (Td < 1.01 * dt && Td > 0.99 * dt) {
            ei = e; // one step's delay: the TLM exchange itself is the delay
            fi = f;
        } else {
            // A new sample (either value changed) enters the three-sample history with the time
            // it arrived; the wave is interpolated at t - Td (extrapolated before t1).
            if (_e[2] != e || _f[2] != f) {
                _e = {_e[1], _e[2], e};
                _f = {_f[1], _f[2], f};
                _t = {_t[1], _t[2], time};
            }
            const double t = time - Td;
            if (interpolation == 0) {
                ei = linear(_e, t);
                fi = linear(_f, t);
            } else {
                ei = quadratic(_e, t);
                fi = quadratic(_f, t);
            }
        }
        return ei + Zc * fi;
    }

  private:
    double linear(const std::array<double, 3>& x, double t) const {
        return x[1] + (x[2] - x[1]) / (_t[2] - _t[1]) * (t - _t[1]);
    }
    // Lagrange through three equally spaced samples (Hopsan assumes the spacing of t1, t2).
    double quadratic(const std::array<double, 3>& x, double t) const {
        const double th = (t - _t[1]) / (_t[2] - _t[1]);
        return x[0] * (th * (th - 1.0)) / 2.0 + x[1] * (1.0 - th * th) +
               x[2] * (th * (th + 1)) / 2.0;
    }
    std::array<double, 3> _e{}, _f{}, _t{};
};

// NodeT: the port's node view; the names and units of the received flow and effort.
template <class Derived, class NodeT>
class TlmInterface : public ComponentOf<Derived, Kind::C> {
  public:
    void initialize() override {
        if (_interpolation != 0 && _interpolation != 1)
            this->fail("interpolation must be 0 (linear) or 1 (quadratic), got {}", _interpolation);
        _state.start(this->_startTime, this->_timestep);
    }
    void step(double time) override {
        _p1.c() = _state.wave(_flow(), _effort(), time, this->_timestep, _Td, _Zc, _interpolation);
        _p1.Zc() = _Zc;
    }

  protected:
    struct Names {
        std::string_view description, flow, flowDescription, flowUnit, effort, effortDescription,
            effortUnit, impedanceUnit;
    };
    void declare(Configurator& c, const Names& n) {
        c.description(n.description);
        c.powerPort("P1", _p1);
        c.input(n.flow, n.flowDescription, n.flowUnit, 0.0, _flow);
        c.input(n.effort, n.effortDescription, n.effortUnit, 0.0, _effort);
        // Hopsan declares Zc and Td without defaults (their value is then whatever the member
        // held): 0 here, which a model is expected to set.
        c.constant("Zc", "Characteristic Impedance", n.impedanceUnit, 0.0, _Zc);
        c.constant("Td", "Time delay", "s", 0.0, _Td);
        c.constant("interpolation", "Interpolation Method (0 linear, 1 quadratic)", "", 0,
                   _interpolation);
    }
    NodeT _p1;

  private:
    SignalIn _flow, _effort;
    double _Zc = 0.0, _Td = 0.0;
    int _interpolation = 0;
    TlmInterfaceState _state;
};

} // namespace koppla::tlm
