#include "tlm/components/signal/SignalPID2.hpp"

namespace koppla::tlm {

void SignalPID2::configure(Configurator& c) {
    c.description("PID controller with anti-windup (back-calculation) and output limits");
    c.input("e", "Control error", "", 0.0, _e);
    c.input("de", "Derivative signal input", "", 0.0, _de);
    c.output("u", "Control signal", "", _u);
    c.disableStartValue("u", sig::value);
    c.constant("K", "Gain", "", 1.0, _K);
    c.constant("Ti", "Integral time", "s", 1.0, _Ti);
    c.constant("Tt", "Anti-windup tracking constant", "s", 1.0, _Tt);
    c.constant("Td", "Derivative time", "s", 0.0, _Td);
    c.constant("Umin", "Lower output for anti-windup", "", -1e100, _Umin);
    c.constant("Umax", "Upper output for anti-windup", "", 1e100, _Umax);
    c.constant("Uoutmin", "Minimum output limit", "", -1e100, _Uoutmin);
    c.constant("Uoutmax", "Maximum output limit", "", 1e100, _Uoutmax);
}

// u is 0 until the first step (Hopsan computes nothing here and gives u no start value). Hopsan warns
// for Tt < Ti and reports Umin > Umax as an error without stopping; koppla stops on the errors.
void SignalPID2::initialize() {
    if (_Umin > _Umax) fail("Umin ({}) must be <= Umax ({})", _Umin, _Umax);
    if (_Uoutmin > _Uoutmax) fail("Uoutmin ({}) must be <= Uoutmax ({})", _Uoutmin, _Uoutmax);
    if (_Ti == 0.0) fail("Ti must not be zero");
    if (_Tt == 0.0) fail("Tt must not be zero");
    _integral = 0.0;
    _lastError = 0.0;
    _useDeInput = isConnected("de");
}

// Forward Euler, as Hopsan: I += K dt/Ti e; v = K e + I + K Td de; when v passes [Umin, Umax]
// the integral is pulled back by dt/Tt (limit - v); u = v limited to [Uoutmin, Uoutmax].
// Without a connected de, de = (e - e_previous)/dt with e_previous = 0 before the first step.
void SignalPID2::step(double) {
    const double e = _e(), dt = _timestep;
    double de;
    if (_useDeInput) {
        de = _de();
    } else {
        de = (e - _lastError) / dt;
        _lastError = e;
    }
    _integral += _K * dt / _Ti * e;
    double v = _K * e + _integral + _K * _Td * de;
    if (v > _Umax)
        _integral += dt / _Tt * (_Umax - v);
    else if (v < _Umin)
        _integral += dt / _Tt * (_Umin - v);
    if (v > _Uoutmax)
        v = _Uoutmax;
    else if (v < _Uoutmin)
        v = _Uoutmin;
    _u.set(v);
}

} // namespace koppla::tlm
