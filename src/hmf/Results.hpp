#pragma once
// Simulation results as files: koppla's CSV (one header line, `time` first, SI units) and
// Hopsan's column layout (names with Time last, an alias row, a units row, then data).

#include "core/Table.hpp"
#include "hmf/ModelFile.hpp"
#include "tlm/Simulation.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace koppla::hmf {

// `time` then every non-hidden logged variable, in model order.
Table resultsTable(const tlm::Simulation& sim);
// The SI unit of each column of resultsTable (time: s), from the components' declarations: what
// run summaries record as "units", since the CSV itself has one header line.
std::map<std::string, std::string> resultsUnits(const tlm::Simulation& sim);

// Hopsan's "--resultsCSVSort cols" layout: every variable, components and ports by name.
void writeHopsanCsv(const std::filesystem::path& path, const tlm::Simulation& sim, const ModelFile& model);

} // namespace koppla::hmf
