#pragma once
// The time-step convergence study of Andersson et al. (SICFP'17, Section 4.1, Eq. 8): run with
// T_i = 10^-i s, take the RMS u_rms(T_i) of one signal, and call the step T_i converged when
// eps_i = u_rms(T_i) / u_rms(T_{i+1}) is within `tolerance` of 1 (the paper: 0.1 %).

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace koppla::analysis {

struct ConvergenceRow {
    int exponent;    // i
    double timestep; // T_i = 10^-i [s]
    double rms;      // u_rms(T_i)
    // eps_i; empty for the finest run (no finer reference) and where u_rms(T_{i+1}) is zero.
    std::optional<double> ratio;
};

struct ConvergenceStudy {
    double tolerance = 1e-3;
    std::vector<ConvergenceRow> rows;     // coarse to fine
    std::optional<std::size_t> converged; // the first row with |eps_i - 1| < tolerance
};

// The exponents i of the decades from `from` down to `to` (both powers of ten, from > to):
// 1e-3, 1e-5 -> {3, 4, 5}. A koppla::Error naming `fromName` or `toName` otherwise.
std::vector<int> decadeExponents(double from, double to, std::string_view fromName = "from",
                                 std::string_view toName = "to");

// rms[k] is u_rms for exponents[k] (consecutive exponents, coarse to fine).
ConvergenceStudy assessConvergence(std::span<const int> exponents, std::span<const double> rms,
                                   double tolerance = 1e-3);

} // namespace koppla::analysis
