#pragma once

#include <CLI/CLI.hpp>

namespace koppla::app {

// `koppla system run|validate|info|components`
void addSystemCommands(CLI::App& app, int& exitCode);

} // namespace koppla::app
