#pragma once
// Discrete transfer functions for component kernels (docs/theory/tlm.md §3): first and second
// order G(s) = N(s)/D(s), discretised with the bilinear (Tustin) substitution
// s = (2/T)(1 - z^-1)/(1 + z^-1). The output is clamped to [min, max] and the clamped value is
// the stored state, so a saturated filter does not wind up. The denominator may change every step
// (masses, cylinders), which keeps the old input/output history.

#include <algorithm>
#include <limits>

namespace koppla::tlm {

inline constexpr double kHuge = 1.5e300;

// G(s) = (n0 + n1 s) / (d0 + d1 s)
class FirstOrderTransferFunction {
public:
    void initialize(double dt, const double num[2], const double den[2], double u0, double y0,
                    double min = -kHuge, double max = kHuge) {
        _dt = dt;
        _min = min;
        _max = max;
        _u1 = u0;
        _y1 = std::clamp(y0, min, max);
        _y = y0;
        setNumDen(num, den);
    }
    void setNum(const double num[2]) {
        _bu0 = num[0] * _dt + 2.0 * num[1]; // coefficient of u[k]
        _bu1 = num[0] * _dt - 2.0 * num[1]; // of u[k-1]
    }
    void setDen(const double den[2]) {
        _ay0 = den[0] * _dt + 2.0 * den[1];
        _ay1 = den[0] * _dt - 2.0 * den[1];
        _invAy0 = 1.0 / _ay0;
    }
    void setNumDen(const double num[2], const double den[2]) {
        setNum(num);
        setDen(den);
    }
    void setMinMax(double min, double max) {
        _min = min;
        _max = max;
    }
    // Resets the history, e.g. after a limit is hit.
    void initializeValues(double u0, double y0) {
        _u1 = u0;
        _y1 = y0;
        _y = y0;
    }
    double update(double u) {
        double y = _invAy0 * (_bu0 * u + _bu1 * _u1 - _ay1 * _y1);
        _saturated = true;
        if (y >= _max) y = _max;
        else if (y <= _min) y = _min;
        else _saturated = false;
        _y = _y1 = y;
        _u1 = u;
        return y;
    }
    double value() const { return _y; }
    double delayedU() const { return _u1; }
    double delayedY() const { return _y1; }
    bool isSaturated() const { return _saturated; }

private:
    double _dt = 0.0, _min = -kHuge, _max = kHuge;
    double _bu0 = 0.0, _bu1 = 0.0, _ay0 = 1.0, _ay1 = 0.0, _invAy0 = 1.0;
    double _u1 = 0.0, _y1 = 0.0, _y = 0.0;
    bool _saturated = false;
};

// G(s) = (n0 + n1 s + n2 s^2) / (d0 + d1 s + d2 s^2). The operation order (n0*T*T, a multiply by
// the stored reciprocal of the leading coefficient) reproduces Hopsan bit for bit, which matters
// for long double-integrator runs (Bouncing Ball: 2e6 steps).
class SecondOrderTransferFunction {
public:
    // sy0 is the initial slope dy/dt, used to seed y[-2] = y0 - sy0*dt.
    void initialize(double dt, const double num[3], const double den[3], double u0, double y0,
                    double min = -kHuge, double max = kHuge, double sy0 = 0.0) {
        _dt = dt;
        _min = min;
        _max = max;
        _u1 = _u2 = u0;
        _y = y0;
        _y1 = std::clamp(y0, min, max);
        _y2 = _y1 - sy0 * dt;
        setNumDen(num, den);
    }
    void setNum(const double num[3]) {
        const double T = _dt;
        _b0 = num[0] * T * T + 2.0 * num[1] * T + 4.0 * num[2];
        _b1 = 2.0 * num[0] * T * T - 8.0 * num[2];
        _b2 = num[0] * T * T - 2.0 * num[1] * T + 4.0 * num[2];
    }
    void setDen(const double den[3]) {
        const double T = _dt;
        _a0 = den[0] * T * T + 2.0 * den[1] * T + 4.0 * den[2];
        _a1 = 2.0 * den[0] * T * T - 8.0 * den[2];
        _a2 = den[0] * T * T - 2.0 * den[1] * T + 4.0 * den[2];
        _invA0 = 1.0 / _a0;
    }
    void setNumDen(const double num[3], const double den[3]) {
        setNum(num);
        setDen(den);
    }
    void setMinMax(double min, double max) {
        _min = min;
        _max = max;
    }
    void initializeValues(double u0, double y0) {
        _u1 = _u2 = u0;
        _y1 = _y2 = _y = y0;
    }
    double update(double u) {
        double y = _invA0 * (_b0 * u + _b1 * _u1 + _b2 * _u2 - _a1 * _y1 - _a2 * _y2);
        _saturated = true;
        if (y >= _max) y = _max;
        else if (y <= _min) y = _min;
        else _saturated = false;
        _u2 = _u1;
        _u1 = u;
        _y2 = _y1;
        _y1 = y;
        _y = y;
        return y;
    }
    double value() const { return _y; }
    double delayedU() const { return _u1; }
    double delayedY() const { return _y1; }
    bool isSaturated() const { return _saturated; }

private:
    double _dt = 0.0, _min = -kHuge, _max = kHuge;
    double _b0 = 0.0, _b1 = 0.0, _b2 = 0.0, _a0 = 1.0, _a1 = 0.0, _a2 = 0.0, _invA0 = 1.0;
    double _u1 = 0.0, _u2 = 0.0, _y1 = 0.0, _y2 = 0.0, _y = 0.0;
    bool _saturated = false;
};

// Trapezoidal integrator y' = u.
class Integrator {
public:
    void initialize(double dt, double u0 = 0.0, double y0 = 0.0) {
        _dt = dt;
        _u1 = u0;
        _y = y0;
    }
    void initializeValues(double u0, double y0) {
        _u1 = u0;
        _y = y0;
    }
    double update(double u) {
        _y += 0.5 * _dt * (u + _u1);
        _u1 = u;
        return _y;
    }
    double value() const { return _y; }

private:
    double _dt = 0.0, _u1 = 0.0, _y = 0.0;
};

} // namespace koppla::tlm
