#include "tlm/components/signal/SignalSteadyStateIdentifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace koppla::tlm {

void SignalSteadyStateIdentifier::configure(Configurator& c) {
    c.description("1 while the input is in steady state (range, variance-ratio or R-test)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "1 if steadystate, else 0", "", _out);
    c.disableStartValue("out", sig::value);
    // Hopsan's conditional constant: 0, 1, 2 for its choices 1, 2, 3.
    c.constant("method",
               "Estimation method (0: rectangular sliding window, 1: variance ratio "
               "test (F-test), 2: exponentially weighted moving average (R-test))",
               "", 0, _method);
    c.input("tol", "Tolerance", "", 1.0, _tol);
    c.input("wl", "Length of sliding window (for methods 1 and 2)", "", 0.1, _wl);
    c.input("sd", "Standard deviation of white noise (for methods 2 and 3)", "", 0.01, _sd);
    c.input("l1", "Filter factor 1 (for method 3)", "", 0.1, _l1);
    c.input("l2", "Filter factor 2 (for method 3)", "", 0.1, _l2);
    c.input("l3", "Filter factor 3 (for method 3)", "", 0.1, _l3);
    // Not in Hopsan; as SignalNoiseGenerator's (HopsanRandom.hpp).
    c.constant("seed", "Random seed (koppla; 0: derived from the component's name, 1: Hopsan's)",
               "", 0, _seed);
}

// The window holds wl/dt samples (truncated, as Hopsan), all 0 at first; the first step is taken
// here, as Hopsan does, so the start value enters the window.
void SignalSteadyStateIdentifier::initialize() {
    if (_method < 0 || _method > 2) fail("method must be 0, 1 or 2, got {}", _method);
    const double samples = _wl() / _timestep;
    if (!(samples > 2.0) || static_cast<std::size_t>(samples) <= 2)
        fail("Sliding window is too small compared to time step (wl = {} s, {} samples)", _wl(),
             samples);
    _window.assign(static_cast<std::size_t>(samples), 0.0);
    _noisy.assign(_window.size(), 0.0);
    _windowId = 0;
    _delayedX = _delayedXf = _in();
    _delayedDf = 0.0;
    _random.reseed(_seed == 0 ? HopsanRandom::seedFromName(fullName())
                              : static_cast<std::uint32_t>(_seed));
    step(_startTime);
}

void SignalSteadyStateIdentifier::push(double x) {
    _window[_windowId] = x;
    if (++_windowId == _window.size()) _windowId = 0;
}

// Method 0: steady while max - min over the window is below tol.
double SignalSteadyStateIdentifier::rangeTest() {
    const auto [lo, hi] = std::minmax_element(_window.begin(), _window.end());
    return *hi - *lo < _tol() ? 1.0 : 0.0;
}

// Method 1: with noise of deviation sd added to a copy of the window, the ratio of the variance
// s1 to the mean squared difference of successive samples s2 (both over n - 1), below tol.
double SignalSteadyStateIdentifier::varianceRatioTest() {
    const std::size_t n = _window.size();
    const double sd = _sd();
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        _noisy[i] = _window[i] + sd * _random.gaussian();
        mean += _noisy[i];
    }
    mean /= double(n);
    double s1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) s1 += (_noisy[i] - mean) * (_noisy[i] - mean);
    s1 /= (double(n) - 1.0);
    double s2 = 0.0; // successive samples, from the oldest on
    std::size_t i = _windowId;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const std::size_t j = i + 1 == n ? 0 : i + 1;
        s2 += (_noisy[j] - _noisy[i]) * (_noisy[j] - _noisy[i]);
        i = j;
    }
    s2 /= (double(n) - 1.0);
    constexpr double tiny = std::numeric_limits<double>::min();
    s1 = std::fmax(tiny, std::fabs(s1));
    s2 = std::fmax(tiny, std::fabs(s2));
    return s1 / s2 < _tol() ? 1.0 : 0.0;
}

// Method 2 (Cao and Rhinehart's R-test): x = in + sd N(0,1); v = l2 (x - xf)^2,
// s1 = (2 - l1)/2 v, d = l3 (x - x_old)^2 + (1 - l3) d_old, s2 = d/2, steady while s1/s2 < tol;
// then xf = l1 x + (1 - l1) xf. As Hopsan, x_old is the noisy x and v is not filtered.
double SignalSteadyStateIdentifier::rTest() {
    const double l1 = _l1(), l2 = _l2(), l3 = _l3();
    const double x = _in() + _sd() * _random.gaussian();
    const double xf = _delayedXf;
    const double vf = l2 * (x - xf) * (x - xf);
    double s1 = (2.0 - l1) / 2.0 * vf;
    const double df = l3 * (x - _delayedX) * (x - _delayedX) + (1.0 - l3) * _delayedDf;
    double s2 = df / 2.0;
    constexpr double tiny = std::numeric_limits<double>::min();
    s1 = std::fmax(tiny, std::fabs(s1));
    s2 = std::fmax(tiny, std::fabs(s2));
    _delayedX = x;
    _delayedXf = l1 * x + (1.0 - l1) * xf;
    _delayedDf = df;
    return s1 / s2 < _tol() ? 1.0 : 0.0;
}

void SignalSteadyStateIdentifier::step(double) {
    if (_method == 0) {
        push(_in());
        _out.set(rangeTest());
    } else if (_method == 1) {
        push(_in());
        _out.set(varianceRatioTest());
    } else {
        _out.set(rTest());
    }
}

} // namespace koppla::tlm
