#include "tlm/components/signal/SignalVariableTimeDelay.hpp"

#include <algorithm>

namespace koppla::tlm {

void SignalVariableTimeDelay::configure(Configurator& c) {
    c.description("Time delay by the input dT (rounded to whole steps)");
    c.input("dT", "Time delay", "s", 1.0, _dT);
    c.constant("maxMem", "Maximum allowed memory consumption", "MB", 50.0, _maxMem);
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
}

// Hopsan only warns for dT < 0 and then uses 0.
void SignalVariableTimeDelay::initialize() {
    _head = 0;
    _size = 0;
    step(_startTime); // sizes the buffer for the initial dT
}

// The ring only grows (doubling), so memory is allocated in a step only when dT exceeds every
// earlier value by more than the reserve.
void SignalVariableTimeDelay::reserve(std::size_t capacity) {
    if (capacity <= _buffer.size()) return;
    HotVector<double> grown(std::max(capacity, 2 * _buffer.size()), 0.0);
    for (std::size_t i = 0; i < _size; ++i) grown[i] = at(i);
    _buffer.swap(grown);
    _head = 0;
}

// Hopsan's rebuild of the buffer when the step count changes: a shorter delay keeps the oldest
// values (the output continues, the newest values are dropped); a longer one repeats the newest
// value (or, from empty, the current input) at the new end.
void SignalVariableTimeDelay::resize(std::size_t samples, double time) {
    const double maxSamples = _maxMem * 1e6 / double(sizeof(double));
    if (double(samples) > maxSamples)
        fail("a time delay of {} s at t = {} s needs {} samples, more than maxMem = {} MB allows",
             _dT(), time, samples, _maxMem);
    if (samples <= _size) {
        _size = samples;
        return;
    }
    reserve(samples);
    const double fill = _size > 0 ? at(_size - 1) : _in();
    while (_size < samples) at(_size++) = fill;
}

void SignalVariableTimeDelay::step(double time) {
    const auto samples = static_cast<std::size_t>(std::max(_dT(), 0.0) / _timestep + 0.5);
    if (samples != _size) resize(samples, time);
    if (_size == 0) {
        _out.set(_in());
        return;
    }
    const double out = at(0);
    if (++_head == _buffer.size()) _head = 0;
    at(_size - 1) = _in();
    _out.set(out);
}

} // namespace koppla::tlm
