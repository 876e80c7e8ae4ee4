#pragma once
// A system of components and connections, possibly nested (Hopsan's ComponentSystem). A
// subsystem is itself a component of its parent: its C/Q/S kind is that of the power ports behind
// its system ports, and it may run its own, smaller time step (docs/theory/tlm.md §2).

#include "tlm/Component.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::tlm {

class Simulation;

class System final : public Component {
public:
    static constexpr std::string_view kTypeName = "Subsystem";

    System() = default;

    Kind kind() const override { return _kind; }
    std::string_view typeName() const override { return kTypeName; }
    void step(double time) override;
    StepFunction stepFunction() const override { return &stepComponent<System>; }

    // --- building -----------------------------------------------------------------------------
    // Adds a component (already configured); its name must be unique in this system.
    Component& add(std::unique_ptr<Component> component);
    System& addSubsystem(std::string name);
    // A port of this system, connected from inside as (name, name) and from the parent as
    // (this system's name, name) — the convention of Hopsan's model files.
    void addSystemPort(std::string name);
    // Connects two ports of components of this system (or system ports, see above). Errors name
    // both ends.
    void connect(std::string_view component1, std::string_view port1,
                 std::string_view component2, std::string_view port2);

    Component* find(std::string_view name) const;
    const std::vector<std::unique_ptr<Component>>& components() const { return _components; }
    const std::vector<std::string>& systemPorts() const { return _systemPorts; }
    bool hasSystemPort(std::string_view name) const;

    // Subsystems: inherit the parent's step, or use their own (multirate).
    void setInheritTimestep(bool inherit) { _inheritTimestep = inherit; }
    void setDesiredTimestep(double dt) { _desiredTimestep = dt; }
    bool inheritsTimestep() const { return _inheritTimestep; }
    double desiredTimestep() const { return _desiredTimestep; }

    struct PortRef {
        Component* component; // nullptr: a system port of this system
        std::size_t port;     // index in component's spec, or in _systemPorts
    };
    struct Connection {
        PortRef a, b;
    };
    const std::vector<Connection>& connections() const { return _connections; }

protected:
    void configure(Configurator&) override {}

private:
    friend class Simulation;
    PortRef resolve(std::string_view component, std::string_view port) const;

    // One step of this system: S, then C, then Q components, in one flat list.
    void stepInner(double time) const {
        for (const StepCall& call : _steps) call.step(call.component, time);
    }

    std::vector<std::unique_ptr<Component>> _components;
    std::vector<std::string> _systemPorts;
    std::vector<Connection> _connections;
    bool _inheritTimestep = true;
    double _desiredTimestep = 0.0;

    // Compiled by Simulation.
    Kind _kind = Kind::S;
    HotVector<StepCall> _steps;
    std::vector<Component*> _initOrder; // S, then C, then Q, each sorted
    double _time = 0.0;
};

} // namespace koppla::tlm
