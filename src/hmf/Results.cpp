#include "hmf/Results.hpp"

#include "core/TextFile.hpp"

#include <algorithm>

namespace koppla::hmf {

Table resultsTable(const tlm::Simulation& sim) {
    Table t;
    t.names.push_back("time");
    t.columns.emplace_back(sim.logTime().begin(), sim.logTime().begin() + long(sim.loggedSamples()));
    for (const auto& v : sim.variables()) {
        if (v.hidden) continue;
        t.names.push_back(v.name);
        t.columns.push_back(sim.series(v));
    }
    return t;
}

std::map<std::string, std::string> resultsUnits(const tlm::Simulation& sim) {
    std::map<std::string, std::string> units{{"time", "s"}};
    for (const auto& v : sim.variables())
        if (!v.hidden) units[v.name] = v.unit;
    return units;
}

void writeHopsanCsv(const std::filesystem::path& path, const tlm::Simulation& sim, const ModelFile& model) {
    std::vector<const tlm::LoggedVariable*> vars;
    for (const auto& v : sim.variables()) vars.push_back(&v);
    // Hopsan orders by component name, then port name (its maps), variables in node order.
    auto key = [](const tlm::LoggedVariable* v) {
        const auto a = v->name.find('#');
        const auto b = v->name.find('#', a + 1);
        return std::make_pair(v->name.substr(0, a), v->name.substr(a + 1, b - a - 1));
    };
    std::stable_sort(vars.begin(), vars.end(), [&](auto* x, auto* y) { return key(x) < key(y); });
    std::map<std::string, std::string> aliasOf;
    for (const auto& [alias, full] : model.aliases) aliasOf[full] = alias;

    auto out = openOutputFile(path);
    std::string names, aliases, units;
    for (auto* v : vars) {
        names += v->name + ",";
        aliases += (aliasOf.count(v->name) ? aliasOf[v->name] : "") + ",";
        units += v->unit + ",";
    }
    out.print("{}Time\n{}\n{}s\n", names, aliases, units);
    std::string line;
    for (std::size_t i = 0; i < sim.loggedSamples(); ++i) {
        line.clear();
        for (auto* v : vars) fmt::format_to(std::back_inserter(line), "{:e},", sim.loggedValue(i, v->offset));
        fmt::format_to(std::back_inserter(line), "{:e}\n", sim.logTime()[i]);
        out.print("{}", line);
    }
}

} // namespace koppla::hmf
