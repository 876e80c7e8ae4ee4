#pragma once
// Hopsan's auxiliary functions as its generated (Compgen) valves use them
// (docs/components/HydraulicPressureReliefValveG.md): the limit that accepts reversed bounds,
// the lower limit, and the signed square root with a laminar region below x0,
// signedSquareL(x, x0) = x (x0^2 + x^2)^(-1/4), which tends to sign(x) sqrt|x| for |x| >> x0.
// The derivatives dxLimit, dxLowLimit, onPositive are in tlm/numerics/Newton.hpp. In a namespace
// of their own: other components define their own versions of these helpers.

#include <cmath>

namespace koppla::tlm::compgen {

// Hopsan's limit(): the bounds are swapped when given in reverse order.
inline double limitEither(double x, double a, double b) {
    const double lo = a > b ? b : a, hi = a > b ? a : b;
    return x > hi ? hi : (x < lo ? lo : x);
}

inline double lowLimit(double x, double xmin) {
    return x < xmin ? xmin : x;
}

inline double signedSquareL(double x, double x0) {
    const double s = x >= 0.0 ? 1.0 : -1.0;
    return std::fabs(x) * std::pow(1.0 / (x0 * x0 + x * x), 0.25) * s;
}

// d/dx of signedSquareL (Hopsan's dxAbs(x) sign(x) factor is 1 everywhere).
inline double dxSignedSquareL(double x, double x0) {
    return std::pow(1.0 / (x0 * x0 + x * x), 1.25) * (2.0 * x0 * x0 + x * x) / 2.0;
}

// Hopsan's derivative of |x| (1 at 0).
inline double dxAbs(double x) {
    return x < 0.0 ? -1.0 : 1.0;
}

} // namespace koppla::tlm::compgen
