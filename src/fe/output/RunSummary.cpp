#include "fe/output/RunSummary.hpp"

#include "core/TextFile.hpp"

#include <nlohmann/json.hpp>

namespace koppla::fe {

void writeSummaryJson(const std::filesystem::path& path, const RunSummary& s) {
    nlohmann::json j;
    j["status"] = s.status;
    if (!s.error.empty()) j["error"] = s.error;
    if (!s.failure.empty()) j["failure"] = s.failure;
    j["elements"] = s.elements;
    j["nodes"] = s.nodes;
    j["cycles"] = s.cycles;
    j["threads"] = s.threads;
    j["balance"] = s.balance;
    j["rebalances"] = s.rebalances;
    j["nodes_renumbered"] = s.nodesRenumbered;
    j["end_time"] = s.endTime;
    j["time"] = s.time;
    j["dt_first"] = s.dtFirst;
    j["dt_min"] = s.dtMin;
    j["wall_seconds"] = s.wallSeconds;
    j["solver_seconds"] = s.solverSeconds;
    j["element_cycles_per_second"] = s.elementCyclesPerSecond;
    j["energies"] = {
        {"kinetic", s.energies.kinetic},     {"internal", s.energies.internal},
        {"hourglass", s.energies.hourglass}, {"contact", s.energies.contact},
        {"damping", s.energies.damping},     {"external_work", s.energies.externalWork},
        {"total", s.energies.total()}};
    j["files"] = s.files;
    j["units"] = unitsJson(s.units);
    j["input_files"] = s.inputFiles;
    j["unknown_keywords"] = s.unknownKeywords;
    j["warnings"] = s.warnings;
    if (!s.peakStresses.empty()) j["von_mises_max"] = peakStressJson(s.peakStresses);
    writeTextFile(path, j.dump(2) + "\n");
}

nlohmann::json unitsJson(
    const std::map<std::string, std::vector<std::pair<std::string, std::string>>>& units) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [file, columns] : units) {
        nlohmann::json c = nlohmann::json::object();
        for (const auto& [name, unit] : columns) c[name] = unit;
        j[file] = c;
    }
    return j;
}

nlohmann::json peakStressJson(const std::vector<PeakStress>& peaks) {
    nlohmann::json a = nlohmann::json::array();
    for (const PeakStress& p : peaks)
        a.push_back({{"part", p.part}, {"element", p.element}, {"von_mises_Pa", p.value},
                     {"time_s", p.time}});
    return a;
}

} // namespace koppla::fe
