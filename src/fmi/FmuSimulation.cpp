#include "fmi/FmuSimulation.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iterator>

namespace koppla::fmi {

Experiment experimentFor(const ModelDescription& md, std::optional<double> startTime,
                         std::optional<double> stopTime, std::optional<double> stepSize) {
    Experiment e;
    const DefaultExperiment d = md.defaultExperiment.value_or(DefaultExperiment{});
    e.startTime = startTime.value_or(d.startTime.value_or(0.0));
    e.stopTime = stopTime.value_or(d.stopTime.value_or(e.startTime + 1.0));
    e.stepSize = stepSize.value_or(d.stepSize.value_or((e.stopTime - e.startTime) / 500.0));
    return e;
}

std::vector<double> communicationPoints(const Experiment& e) {
    KOPPLA_CHECK(std::isfinite(e.startTime) && std::isfinite(e.stopTime) &&
                     e.stopTime > e.startTime,
                 "the stop time {} s is not after the start time {} s", e.stopTime, e.startTime);
    KOPPLA_CHECK(std::isfinite(e.stepSize) && e.stepSize > 0.0,
                 "the communication step {} s is not positive", e.stepSize);
    const double span = e.stopTime - e.startTime;
    const double ratio = span / e.stepSize;
    KOPPLA_CHECK(ratio < 1e9, "{} s / {} s is more than 1e9 communication steps", span,
                 e.stepSize);
    // A whole number of steps within rounding: the last point is stopTime itself.
    auto n = static_cast<std::size_t>(std::llround(ratio));
    if (n == 0 || std::fabs(double(n) - ratio) > 1e-9 * std::max(1.0, ratio))
        n = static_cast<std::size_t>(std::ceil(ratio));
    std::vector<double> t(n + 1);
    for (std::size_t k = 0; k < n; ++k) t[k] = e.startTime + double(k) * e.stepSize;
    t[n] = e.stopTime;
    return t;
}

Assignment parseAssignment(std::string_view text, std::string_view option) {
    const auto eq = text.find('=');
    KOPPLA_CHECK(eq != std::string_view::npos && eq > 0 && eq + 1 < text.size(),
                 "{}: expected NAME=VALUE, got '{}'", option, text);
    return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

void applyAssignment(const Fmu& fmu, FmuInstance& instance, const Assignment& a) {
    const ScalarVariable& v = fmu.variable(a.name);
    const Causality c = v.effectiveCausality();
    const bool settable = (c == Causality::Parameter &&
                           v.effectiveVariability() != Variability::Constant) ||
                          c == Causality::Input;
    KOPPLA_CHECK(settable,
                 "{}: --set {}: the variable is a {} (causality {}); only parameters and inputs "
                 "can be set",
                 fmu.file().string(), a.name, toString(v.effectiveVariability()), toString(c));
    if (v.type == VariableType::Real || v.type == VariableType::Integer ||
        v.type == VariableType::Enumeration) {
        double x = 0.0;
        const auto [p, ec] = std::from_chars(a.value.data(), a.value.data() + a.value.size(), x);
        if (ec == std::errc() && p == a.value.data() + a.value.size())
            KOPPLA_CHECK((!v.min || x >= *v.min) && (!v.max || x <= *v.max),
                         "{}: --set {}={}: outside the variable's range [{}, {}]",
                         fmu.file().string(), a.name, a.value,
                         v.min ? fmt::format("{}", *v.min) : "-inf",
                         v.max ? fmt::format("{}", *v.max) : "inf");
    }
    instance.setFromText(v, a.value);
}

SimulationResult simulateFmu(const Fmu& fmu, const Experiment& experiment,
                             const std::vector<Assignment>& sets, bool loggingOn,
                             const ProgressCallback& progress) {
    const std::vector<double> t = communicationPoints(experiment);
    const ModelDescription& md = fmu.modelDescription();

    SimulationResult result;
    result.table.names.push_back("time");
    result.units.push_back("s");
    // Outputs by type, so that each communication point reads each type in one call.
    std::vector<fmi2ValueReference> realVrs, integerVrs;
    std::vector<std::size_t> realColumns, integerColumns;
    std::vector<const ScalarVariable*> booleans;
    std::vector<std::size_t> booleanColumns;
    for (const auto& v : md.modelVariables) {
        if (v.effectiveCausality() != Causality::Output) continue;
        if (v.type == VariableType::String) {
            result.skipped.push_back(v.name);
            continue;
        }
        const std::size_t column = result.table.names.size();
        result.table.names.push_back(v.name);
        result.units.push_back(md.unitOf(v));
        if (v.type == VariableType::Real) {
            realVrs.push_back(v.valueReference);
            realColumns.push_back(column);
        } else if (v.type == VariableType::Boolean) {
            booleans.push_back(&v);
            booleanColumns.push_back(column);
        } else {
            integerVrs.push_back(v.valueReference);
            integerColumns.push_back(column);
        }
    }
    result.table.columns.assign(result.table.names.size(), {});
    for (auto& c : result.table.columns) c.reserve(t.size());

    FmuInstance instance = fmu.instantiate(md.coSimulation->modelIdentifier, {.loggingOn = loggingOn});
    for (const auto& a : sets) applyAssignment(fmu, instance, a);
    instance.setupExperiment(experiment.startTime, experiment.stopTime);
    instance.enterInitializationMode();
    instance.exitInitializationMode();

    std::vector<double> reals(realVrs.size());
    std::vector<int> integers(integerVrs.size());
    auto record = [&](double time) {
        result.table.columns[0].push_back(time);
        if (!realVrs.empty()) instance.getReal(realVrs, reals);
        for (std::size_t i = 0; i < reals.size(); ++i)
            result.table.columns[realColumns[i]].push_back(reals[i]);
        if (!integerVrs.empty()) instance.getInteger(integerVrs, integers);
        for (std::size_t i = 0; i < integers.size(); ++i)
            result.table.columns[integerColumns[i]].push_back(double(integers[i]));
        for (std::size_t i = 0; i < booleans.size(); ++i)
            result.table.columns[booleanColumns[i]].push_back(
                instance.getBoolean(booleans[i]->valueReference) ? 1.0 : 0.0);
    };
    record(t[0]);
    const std::size_t steps = t.size() - 1;
    const std::size_t every = std::max<std::size_t>(1, steps / 200);
    for (std::size_t k = 0; k < steps; ++k) {
        if (!instance.doStep(t[k], t[k + 1] - t[k])) {
            const double reached = instance.lastSuccessfulTime();
            KOPPLA_CHECK(instance.terminateRequested(),
                         "{}: fmi2DoStep from t = {} s returned fmi2Discard (the FMU ended the "
                         "step early, at {} s); koppla fmu run does not retry steps",
                         fmu.file().string(), t[k], reached);
            // The FMU ends the simulation: its outputs at the time it reached are the last row.
            if (reached > t[k]) {
                record(reached);
                ++result.steps;
            }
            result.endedByFmuAt = result.table.columns[0].back();
            break;
        }
        record(t[k + 1]);
        ++result.steps;
        if (progress && (k % every == 0 || k + 1 == steps)) progress(double(k + 1) / double(steps));
    }
    instance.terminate();
    return result;
}

namespace {

// RFC 4180 quoting for the rare name with a comma or quote (e.g. structured "a[1,2]").
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

} // namespace

void writeSimulationCsv(const std::filesystem::path& path, const SimulationResult& result) {
    auto out = openOutputFile(path);
    std::string line;
    for (std::size_t j = 0; j < result.table.names.size(); ++j)
        line += fmt::format("{}{}", j ? "," : "", csvField(result.table.names[j]));
    out.print("{}\n", line);
    const std::size_t rows = result.table.rowCount();
    for (std::size_t i = 0; i < rows; ++i) {
        line.clear();
        for (std::size_t j = 0; j < result.table.columns.size(); ++j) {
            if (j) line += ',';
            fmt::format_to(std::back_inserter(line), "{}", result.table.columns[j][i]);
        }
        line += '\n';
        out.print("{}", line);
    }
}

} // namespace koppla::fmi
