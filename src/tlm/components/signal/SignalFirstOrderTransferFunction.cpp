#include "tlm/components/signal/SignalFirstOrderTransferFunction.hpp"

namespace koppla::tlm {

void SignalFirstOrderTransferFunction::configure(Configurator& c) {
    c.description("First-order transfer function (a_1 s + a_0) / (b_1 s + b_0)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "Filtered value", "", _out, 0.0);
    c.constant("a_1", "S^1 numerator coefficient", "", 1.0, _num[1]);
    c.constant("a_0", "S^0 numerator coefficient", "", 1.0, _num[0]);
    c.constant("b_1", "S^1 denominator coefficient", "", 1.0, _den[1]);
    c.constant("b_0", "S^0 denominator coefficient", "", 1.0, _den[0]);
}

// Hopsan names the numerator a and the denominator b (the reverse of the usual b/a). No limits.
void SignalFirstOrderTransferFunction::initialize() {
    if (_den[0] * _timestep + 2.0 * _den[1] == 0.0)
        fail("b_0 dt + 2 b_1 is zero: the discretised transfer function has no solution");
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, _num, _den, _in(), _out.get());
}

void SignalFirstOrderTransferFunction::step(double) {
    _out.set(_filter.update(_in()));
}

} // namespace koppla::tlm
