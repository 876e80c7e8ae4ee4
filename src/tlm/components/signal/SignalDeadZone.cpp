#include "tlm/components/signal/SignalDeadZone.hpp"

namespace koppla::tlm {

void SignalDeadZone::configure(Configurator& c) {
    c.description(
        "Dead zone: 0 between u_dstart and u_dend, in - u_dstart below, in - u_dend above");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    c.input("u_dstart", "Start of Dead Zone", "", -1.0, _start);
    c.input("u_dend", "End of Dead Zone", "", 1.0, _end);
}

// As Hopsan, the zone is open at both ends and in == u_dstart falls to the upper branch,
// in - u_dend (a jump of u_dstart - u_dend there).
void SignalDeadZone::step(double) {
    const double in = _in(), start = _start(), end = _end();
    if (in < start)
        _out.set(in - start);
    else if (in > start && in < end)
        _out.set(0.0);
    else
        _out.set(in - end);
}

} // namespace koppla::tlm
