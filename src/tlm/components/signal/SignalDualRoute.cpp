#include "tlm/components/signal/SignalDualRoute.hpp"

namespace koppla::tlm {

void SignalDualRoute::configure(Configurator& c) {
    c.description("Routes one of two inputs to the output, chosen by the route signal");
    c.input("in1", "", "", 0.0, _in1);
    c.input("in2", "", "", 0.0, _in2);
    c.input("route", "Input selection", "", 0.0, _route);
    c.output("out", "Selected input", "", _out);
    c.disableStartValue("out", sig::value);
    c.constant("limit", "Limit value", "", 0.5, _limit);
}

void SignalDualRoute::step(double) {
    _out.set(_route() < _limit ? _in1() : _in2());
}

} // namespace koppla::tlm
