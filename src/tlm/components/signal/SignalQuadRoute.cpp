#include "tlm/components/signal/SignalQuadRoute.hpp"

namespace koppla::tlm {

void SignalQuadRoute::configure(Configurator& c) {
    c.description("Routes one of four inputs to the output, chosen by the route signal");
    c.input("in1", "", "", 0.0, _in1);
    c.input("in2", "", "", 0.0, _in2);
    c.input("in3", "", "", 0.0, _in3);
    c.input("in4", "", "", 0.0, _in4);
    c.input("route", "Input selection", "", 0.0, _route);
    c.output("out", "Selected input", "", _out);
    c.disableStartValue("out", sig::value);
    c.constant("limit12", "Limit value between input 1 and 2", "", 0.5, _limit12);
    c.constant("limit23", "Limit value between input 2 and 3", "", 1.5, _limit23);
    c.constant("limit34", "Limit value between input 3 and 4", "", 2.5, _limit34);
}

void SignalQuadRoute::step(double) {
    const double route = _route();
    if (route < _limit12)
        _out.set(_in1());
    else if (route < _limit23)
        _out.set(_in2());
    else if (route < _limit34)
        _out.set(_in3());
    else
        _out.set(_in4());
}

} // namespace koppla::tlm
