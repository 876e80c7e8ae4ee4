#include "tlm/components/signal/SignalSecondOrderTransferFunction.hpp"

namespace koppla::tlm {

void SignalSecondOrderTransferFunction::configure(Configurator& c) {
    c.description(
        "Second-order transfer function (a_2 s^2 + a_1 s + a_0) / (b_2 s^2 + b_1 s + b_0)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out, 0.0);
    c.constant("a_2", "S^2 numerator coefficient", "-", 1.0, _num[2]);
    c.constant("a_1", "S^1 numerator coefficient", "-", 1.0, _num[1]);
    c.constant("a_0", "S^0 numerator coefficient", "-", 1.0, _num[0]);
    c.constant("b_2", "S^2 denominator coefficient", "-", 1.0, _den[2]);
    c.constant("b_1", "S^1 denominator coefficient", "-", 1.0, _den[1]);
    c.constant("b_0", "S^0 denominator coefficient", "-", 1.0, _den[0]);
}

// Hopsan names the numerator a and the denominator b (the reverse of the usual b/a). No limits.
void SignalSecondOrderTransferFunction::initialize() {
    const double T = _timestep;
    if (_den[0] * T * T + 2.0 * _den[1] * T + 4.0 * _den[2] == 0.0)
        fail("b_0 dt^2 + 2 b_1 dt + 4 b_2 is zero: the discretised transfer function has no "
             "solution");
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, _num, _den, _in(), _out.get());
}

void SignalSecondOrderTransferFunction::step(double) {
    _out.set(_filter.update(_in()));
}

} // namespace koppla::tlm
