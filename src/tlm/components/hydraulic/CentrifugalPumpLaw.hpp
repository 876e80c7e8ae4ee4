#pragma once
// Helpers of Hopsan's generated centrifugal pumps (HydraulicCentrifugalPump, ...J): the smoothed
// signed square root of HopsanCore (AuxiliarySimulationFunctions, the version koppla is compared
// with): signedSquareL(x, x0) = |x| (x0^2 + x^2)^(-1/4) sign(x), which is sqrt|x| sign(x) for
// |x| >> x0 and x/sqrt(x0) near zero, and its derivative.

#include <cmath>

namespace koppla::tlm {

inline double signedSquareL(double x, double x0) {
    const double s = x >= 0.0 ? 1.0 : -1.0;
    return std::fabs(x) * std::pow(1.0 / (x0 * x0 + x * x), 0.25) * s;
}

// d/dx signedSquareL = (x0^2 + x^2)^(-5/4) (2 x0^2 + x^2)/2 (Hopsan multiplies by
// dxAbs(x) sign(x), which is 1 for every x).
inline double dxSignedSquareL(double x, double x0) {
    return std::pow(1.0 / (x0 * x0 + x * x), 1.25) * (2.0 * x0 * x0 + x * x) / 2.0;
}

inline double cot(double x) {
    return 1.0 / std::tan(x);
}

} // namespace koppla::tlm
