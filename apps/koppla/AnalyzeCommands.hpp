#pragma once

#include <CLI/CLI.hpp>

namespace koppla::app {

// `koppla analyze cycles|peaks|compare`: measurements on results CSV files (src/core/analysis).
void addAnalyzeCommands(CLI::App& app);

} // namespace koppla::app
