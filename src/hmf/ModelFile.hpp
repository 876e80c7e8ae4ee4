#pragma once
// Hopsan model files (.hmf) -> tlm::System (docs/theory/tlm.md §5). The loader evaluates every
// parameter expression; the engine sees only numbers.

#include "core/Log.hpp"
#include "tlm/Registry.hpp"
#include "tlm/Simulation.hpp"
#include "tlm/System.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace koppla::hmf {

struct SystemParameter {
    std::string name;
    std::string expression; // as written (or as overridden)
    std::string type;       // "double", "integer", "bool", "string"
    std::string unit;
    std::string description;
    double value = 0.0;     // evaluated (numbers only)
};

struct ModelFile {
    std::filesystem::path path;
    std::unique_ptr<tlm::System> system;
    tlm::SimulationSettings settings;
    std::vector<SystemParameter> parameters;    // of the top-level system
    std::map<std::string, std::string> aliases; // alias -> Component#Port#Variable
};

struct LoadOptions {
    const tlm::Registry* registry = nullptr; // default: tlm::defaultRegistry()
    // NAME=VALUE: a top-level system parameter, or Component#parameter (subsystem components as
    // Sub$Component#parameter). VALUE may be an expression.
    std::vector<std::pair<std::string, std::string>> overrides;
    Logger logger; // warnings (disabled start values, ignored elements)
};

// Throws koppla::Error "<file>:<line>: ..." naming the component, port or parameter.
ModelFile loadModel(const std::filesystem::path& path, const LoadOptions& options = {});

// Parses "NAME=VALUE"; Error if there is no '='.
std::pair<std::string, std::string> parseOverride(std::string_view text);

} // namespace koppla::hmf
