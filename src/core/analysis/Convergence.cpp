#include "core/analysis/Convergence.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace koppla::analysis {

namespace {

int powerOfTenExponent(double value, std::string_view name) {
    KOPPLA_CHECK(std::isfinite(value) && value > 0.0, "{}: expected a positive time step, got {}",
                 name, value);
    const double e = -std::log10(value);
    const double rounded = std::round(e);
    // Written as 1e-6, a decade parses to within a few ulps of 10^-6.
    KOPPLA_CHECK(std::fabs(value / std::pow(10.0, -rounded) - 1.0) < 1e-9,
                 "{}: expected a power of ten such as 1e-6, got {}", name, value);
    return int(rounded);
}

} // namespace

std::vector<int> decadeExponents(double from, double to, std::string_view fromName,
                                 std::string_view toName) {
    const int first = powerOfTenExponent(from, fromName);
    const int last = powerOfTenExponent(to, toName);
    KOPPLA_CHECK(last > first, "{} {} must be at least one decade smaller than {} {}", toName, to,
                 fromName, from);
    std::vector<int> exponents;
    for (int i = first; i <= last; ++i) exponents.push_back(i);
    return exponents;
}

ConvergenceStudy assessConvergence(std::span<const int> exponents, std::span<const double> rms,
                                   double tolerance) {
    KOPPLA_ASSERT(exponents.size() == rms.size());
    ConvergenceStudy study;
    study.tolerance = tolerance;
    for (std::size_t k = 0; k < exponents.size(); ++k) {
        KOPPLA_ASSERT(k == 0 || exponents[k] == exponents[k - 1] + 1);
        ConvergenceRow row{exponents[k], std::pow(10.0, -exponents[k]), rms[k], std::nullopt};
        if (k + 1 < rms.size() && rms[k + 1] != 0.0) row.ratio = rms[k] / rms[k + 1]; // Eq. 8
        if (!study.converged && row.ratio && std::fabs(*row.ratio - 1.0) < tolerance)
            study.converged = k;
        study.rows.push_back(row);
    }
    return study;
}

} // namespace koppla::analysis
