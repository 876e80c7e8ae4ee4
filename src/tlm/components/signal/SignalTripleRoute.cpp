#include "tlm/components/signal/SignalTripleRoute.hpp"

namespace koppla::tlm {

void SignalTripleRoute::configure(Configurator& c) {
    c.description("Routes one of three inputs to the output, chosen by the route signal");
    c.input("in1", "Input 1", "", 0.0, _in1);
    c.input("in2", "Input 2", "", 0.0, _in2);
    c.input("in3", "Input 3", "", 0.0, _in3);
    c.input("route", "Input selection", "", 0.0, _route);
    c.output("out", "Selected input", "", _out);
    c.disableStartValue("out", sig::value);
    c.constant("limit12", "Limit value between input 1 and 2", "", 0.5, _limit12);
    c.constant("limit23", "Limit value between input 2 and 3", "", 1.5, _limit23);
}

void SignalTripleRoute::step(double) {
    const double route = _route();
    if (route < _limit12) _out.set(_in1());
    else if (route < _limit23) _out.set(_in2());
    else _out.set(_in3());
}

} // namespace koppla::tlm
