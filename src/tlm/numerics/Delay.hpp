#pragma once
// A fixed delay of N >= 1 steps as a ring buffer (allocated once, in initialize()).

#include "tlm/HotMemory.hpp"

#include <cstddef>
#include <vector>

namespace koppla::tlm {

class Delay {
public:
    // N = max(1, round(delay/dt)).
    void initialize(double delay, double dt, double initialValue) {
        initializeSteps(static_cast<long>(delay / dt + 0.5), initialValue);
    }
    void initializeSteps(long steps, double initialValue) {
        _buffer.assign(static_cast<std::size_t>(steps < 1 ? 1 : steps), initialValue);
        _oldest = 0;
    }
    // Pushes `value` and returns the value pushed N steps ago.
    double update(double value) {
        const double out = _buffer[_oldest];
        _buffer[_oldest] = value;
        if (++_oldest == _buffer.size()) _oldest = 0;
        return out;
    }
    double oldest() const { return _buffer[_oldest]; }
    double newest() const { return _buffer[_oldest == 0 ? _buffer.size() - 1 : _oldest - 1]; }
    std::size_t size() const { return _buffer.size(); }

private:
    HotVector<double> _buffer{0.0};
    std::size_t _oldest = 0;
};

} // namespace koppla::tlm
