#include "hmf/Validation.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "hmf/ModelFile.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace koppla::hmf {

ValidationCase readValidation(const std::filesystem::path& hvcPath) {
    const std::string text = readTextFile(hvcPath);
    pugi::xml_document doc;
    const auto result = doc.load_buffer(text.data(), text.size());
    KOPPLA_CHECK(result, "{}: malformed XML: {}", hvcPath.string(), result.description());
    const auto root = doc.child("hopsanvalidationconfiguration");
    KOPPLA_CHECK(root, "{}: not a Hopsan validation file (no <hopsanvalidationconfiguration>)",
                 hvcPath.string());
    const auto validation = root.child("validation");
    KOPPLA_CHECK(validation, "{}: no <validation> element", hvcPath.string());

    ValidationCase out;
    out.hvcPath = hvcPath;
    const auto base = hvcPath.parent_path();
    const std::string model = validation.child("modelfile").text().as_string();
    KOPPLA_CHECK(!model.empty(), "{}: no <modelfile>", hvcPath.string());
    out.modelPath = base / model;

    const std::string version = root.attribute("hvcversion").as_string("0.2");
    if (version == "0.1") {
        // <component name><port name><variable name><csvfile/><column/><tolerance/>
        for (auto comp : validation.children("component"))
            for (auto port : comp.children("port"))
                for (auto var : port.children("variable")) {
                    ValidationVariable v;
                    v.name = fmt::format("{}#{}#{}", comp.attribute("name").value(),
                                         port.attribute("name").value(), var.attribute("name").value());
                    std::string csv = var.child("csvfile").text().as_string();
                    if (csv.empty()) csv = hvcPath.stem().string() + ".csv";
                    v.dataFile = base / csv;
                    v.timeColumn = 0;
                    v.column = var.child("column").text().as_int(1);
                    v.tolerance = var.child("tolerance").text().as_double(0.01);
                    out.variables.push_back(v);
                }
    } else {
        std::string hvd = validation.child("hvdfile").text().as_string();
        if (hvd.empty()) hvd = hvcPath.stem().string() + ".hvd";
        for (auto var : validation.children("variable")) {
            ValidationVariable v;
            v.name = var.attribute("name").value();
            v.dataFile = base / hvd;
            v.timeColumn = var.child("timecolumn").text().as_int(0);
            v.column = var.child("column").text().as_int(1);
            v.tolerance = var.child("tolerance").text().as_double(0.01);
            out.variables.push_back(v);
        }
    }
    KOPPLA_CHECK(!out.variables.empty(), "{}: no variables to validate", hvcPath.string());
    return out;
}

bool ValidationReport::passed() const {
    return std::all_of(variables.begin(), variables.end(), [](const auto& v) { return v.passed; });
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    KOPPLA_ASSERT(!x.empty() && x.size() == y.size());
    if (at <= x.front()) return y.front();
    if (at >= x.back()) return y.back();
    const auto it = std::upper_bound(x.begin(), x.end(), at);
    const std::size_t i = std::size_t(it - x.begin());
    const double x0 = x[i - 1], x1 = x[i];
    if (x1 == x0) return y[i];
    return y[i - 1] + (y[i] - y[i - 1]) * (at - x0) / (x1 - x0);
}

namespace {

const tlm::LoggedVariable& resolve(const tlm::Simulation& sim, const ModelFile& model,
                                   std::string name, const std::filesystem::path& hvc) {
    if (const auto* v = sim.findVariable(name)) return *v;
    const std::string root = model.system->name() + "$";
    if (name.rfind(root, 0) == 0) {
        name = name.substr(root.size());
        if (const auto* v = sim.findVariable(name)) return *v;
    }
    if (auto it = model.aliases.find(name); it != model.aliases.end())
        if (const auto* v = sim.findVariable(it->second)) return *v;
    throw Error(fmt::format("{}: the model has no variable '{}'", hvc.string(), name));
}

} // namespace

ValidationReport runValidation(const ValidationCase& validation, const Logger& logger) {
    LoadOptions options;
    options.logger = logger;
    ModelFile model = loadModel(validation.modelPath, options);

    // Reference data, read once per file.
    std::map<std::filesystem::path, Table> data;
    for (const auto& v : validation.variables)
        if (!data.count(v.dataFile)) data.emplace(v.dataFile, readCsv(v.dataFile));

    std::vector<std::vector<double>> first(validation.variables.size());
    ValidationReport report;
    std::vector<double> time;
    for (int run = 0; run < 2; ++run) {
        std::unique_ptr<tlm::Simulation> simPtr;
        try {
            simPtr = std::make_unique<tlm::Simulation>(*model.system, model.settings, logger);
            simPtr->simulate();
        } catch (const Error& e) {
            throw Error(fmt::format("{}: {}", validation.modelPath.string(), e.what()));
        }
        tlm::Simulation& sim = *simPtr;
        report.steps = sim.stepsTaken();
        time = sim.logTime();
        time.resize(sim.loggedSamples());
        for (std::size_t k = 0; k < validation.variables.size(); ++k) {
            const auto& var = resolve(sim, model, validation.variables[k].name, validation.hvcPath);
            auto values = sim.series(var);
            if (run == 0) first[k] = std::move(values);
            else {
                VariableResult r;
                r.consistent = values == first[k];
                report.variables.push_back(r);
            }
        }
    }

    for (std::size_t k = 0; k < validation.variables.size(); ++k) {
        const auto& var = validation.variables[k];
        const Table& table = data.at(var.dataFile);
        KOPPLA_CHECK(var.timeColumn >= 0 && std::size_t(var.timeColumn) < table.columnCount() &&
                         var.column >= 0 && std::size_t(var.column) < table.columnCount(),
                     "{}: variable '{}' refers to column {} (time column {}), but {} has {} columns",
                     validation.hvcPath.string(), var.name, var.column, var.timeColumn,
                     var.dataFile.string(), table.columnCount());
        // Sort the reference by time (Hopsan's LookupTable1D::sortIncreasing).
        const auto& tx = table.columns[std::size_t(var.timeColumn)];
        const auto& ty = table.columns[std::size_t(var.column)];
        std::vector<std::size_t> idx(tx.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return tx[a] < tx[b]; });
        std::vector<double> rx, ry;
        for (auto i : idx) {
            rx.push_back(tx[i]);
            ry.push_back(ty[i]);
        }

        VariableResult& r = report.variables[k];
        r.name = var.name;
        r.tolerance = var.tolerance;
        const auto& sim = first[k];
        for (std::size_t i = 0; i < sim.size(); ++i) {
            const double ref = interpolate(rx, ry, time[i]);
            if (std::fabs(ref) < 1e-10 || std::fabs(sim[i]) < 1e-100) {
                ++r.skipped;
                continue;
            }
            ++r.compared;
            const double err = std::fabs(1.0 - sim[i] / ref);
            if (err > r.worstRelativeError || !std::isfinite(err)) {
                r.worstRelativeError = std::isfinite(err) ? err : HUGE_VAL;
                r.worstTime = time[i];
            }
        }
        r.passed = r.consistent && r.worstRelativeError <= var.tolerance;
    }
    return report;
}

} // namespace koppla::hmf
