#pragma once
// Small helper for component tests: build a system from the default registry, connect, run.

#include "tlm/Registry.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

namespace koppla::testing {

class TlmHarness {
public:
    TlmHarness() : _system(std::make_unique<tlm::System>()) { _system->setName("test"); }

    // Adds a component of a registered type with values set by model-file name ("m", "V#Value",
    // "P1#Pressure").
    tlm::Component& add(std::string_view type, std::string_view name,
                        std::initializer_list<std::pair<const char*, double>> values = {}) {
        auto& c = _system->add(tlm::defaultRegistry().create(type, name));
        for (const auto& [key, value] : values) c.setValue(key, value);
        return c;
    }
    void connect(std::string_view a, std::string_view pa, std::string_view b, std::string_view pb) {
        _system->connect(a, pa, b, pb);
    }
    tlm::System& system() { return *_system; }

    // Compiles and runs to `stop` with step `dt`; `samples` log points (default: every step).
    tlm::Simulation& run(double stop, double dt, std::size_t samples = 0) {
        tlm::SimulationSettings s;
        s.stopTime = stop;
        s.timestep = dt;
        s.numSamples = samples ? samples : static_cast<std::size_t>(stop / dt + 1.5);
        _sim = std::make_unique<tlm::Simulation>(*_system, s);
        _sim->simulate();
        return *_sim;
    }
    tlm::Simulation& simulation() { return *_sim; }

    // The logged series of Component#Port#Variable (fails the test if missing).
    std::vector<double> series(const std::string& name) const {
        const auto* v = _sim->findVariable(name);
        EXPECT_NE(v, nullptr) << "no variable " << name;
        return v ? _sim->series(*v) : std::vector<double>{};
    }
    // The final value of Component#Port#Variable.
    double last(const std::string& name) const {
        const auto* v = _sim->findVariable(name);
        EXPECT_NE(v, nullptr) << "no variable " << name;
        return v ? _sim->value(*v) : 0.0;
    }
    const std::vector<double>& time() const { return _sim->logTime(); }

private:
    std::unique_ptr<tlm::System> _system;
    std::unique_ptr<tlm::Simulation> _sim;
};

} // namespace koppla::testing
