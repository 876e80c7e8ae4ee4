#pragma once

#include <CLI/CLI.hpp>

namespace koppla::app {

// `koppla report RESULTS.csv [SECOND.csv]`: one self-contained HTML page of interactive plots.
void addReportCommand(CLI::App& app);

} // namespace koppla::app
