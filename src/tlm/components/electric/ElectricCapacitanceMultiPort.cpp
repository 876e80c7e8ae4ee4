#include "tlm/components/electric/ElectricCapacitanceMultiPort.hpp"

namespace koppla::tlm {

void ElectricCapacitanceMultiPort::configure(Configurator& c) {
    c.description("Capacitor to ground with a multiport (TLM junction), C-type");
    c.powerMultiPort("Pel1", _p1);
    c.constant("Capacitance", "Capacitance", "Fa", 0.0001, _C);
    c.input("alpha", "Low pass coeficient to dampen standing delayline waves", "-", 0.3, _alpha);
    c.startValue("Pel1", elec::I, 0.0);
    c.startValue("Pel1", elec::U, 12.0);
}

// Zc = N dt/(2 C (1 - alpha)) with the alpha of the start (Hopsan computes it once). Every
// connection starts at the port's start voltage (as its wave) and an equal share of its current.
void ElectricCapacitanceMultiPort::initialize() {
    if (_p1.empty()) fail("port Pel1 is not connected");
    if (!(_C > 0.0)) fail("Capacitance must be positive, got {}", _C);
    const double alpha = _alpha();
    if (!(alpha < 1.0)) fail("alpha must be below 1, got {}", alpha);
    const double n = double(_p1.size());
    _Zc = n * _timestep / (2.0 * _C) / (1.0 - alpha);
    const auto& s = spec().findPort("Pel1")->startValues;
    for (const auto& node : _p1) {
        node.U() = s[elec::U];
        node.I() = s[elec::I] / n;
        node.c() = s[elec::U];
        node.Zc() = _Zc;
    }
}

// u_mean = (1/N) sum(c_k + 2 Zc I_k),  c_k <- alpha c_k + (1 - alpha)(2 u_mean - c_k - 2 Zc I_k).
void ElectricCapacitanceMultiPort::step(double) {
    const double alpha = _alpha(), Zc = _Zc;
    double sum = 0.0;
    for (const auto& node : _p1) sum += node.c() + 2.0 * Zc * node.I();
    const double uMean = sum / double(_p1.size());
    for (const auto& node : _p1) {
        const double c0 = 2.0 * uMean - node.c() - 2.0 * Zc * node.I();
        node.c() = alpha * node.c() + (1.0 - alpha) * c0;
        node.Zc() = Zc;
    }
}

} // namespace koppla::tlm
