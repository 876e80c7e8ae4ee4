#pragma once
// Hopsan validation files (.hvc) with their reference data (.hvd/.csv), and the comparison
// Hopsan's validation performs: the reference is interpolated linearly at the simulation's log
// times and every sample must satisfy |1 - sim/ref| <= tolerance, skipping samples where
// |ref| < 1e-10 (or |sim| < 1e-100). The model is simulated twice; both runs must agree.

#include "core/Log.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace koppla::hmf {

struct ValidationVariable {
    std::string name; // as written: [Root$]Component#Port#Variable
    std::filesystem::path dataFile;
    int timeColumn = 0;
    int column = 1;
    double tolerance = 0.01;
};

struct ValidationCase {
    std::filesystem::path hvcPath;
    std::filesystem::path modelPath;
    std::vector<ValidationVariable> variables;
};

ValidationCase readValidation(const std::filesystem::path& hvcPath);

struct VariableResult {
    std::string name;
    double tolerance = 0.0;
    double worstRelativeError = 0.0; // max |1 - sim/ref| over compared samples
    double worstTime = 0.0;
    std::size_t compared = 0;
    std::size_t skipped = 0;
    bool consistent = true; // the second run gave the same values
    bool passed = false;
};

struct ValidationReport {
    std::vector<VariableResult> variables;
    std::size_t steps = 0;
    bool passed() const;
};

// Runs the case; throws Error for unreadable files, unknown variables or model errors.
ValidationReport runValidation(const ValidationCase& validation, const Logger& logger = {});

// Linear interpolation in a sorted table, clamped to the end values.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

} // namespace koppla::hmf
