#pragma once
// The component model (docs/theory/tlm.md §1-2). A component declares its ports and parameters
// once, in configure(); that declaration drives binding, model files, `koppla system components`
// and the docs. Lifecycle: configure -> (parameters set) -> initialize -> step... -> finalize.

#include "core/Error.hpp"
#include "tlm/HotMemory.hpp"
#include "tlm/Node.hpp"

#include <fmt/format.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace koppla::tlm {

enum class Kind { C, Q, S };
std::string_view toString(Kind kind);

enum class PortRole {
    Power,      // a TLM power port (C or Q side of a node)
    PowerMulti, // a power port that accepts any number of connections, one node each
    Read,       // reads a power node without taking part in the TLM exchange (sensors)
    ReadMulti,  // reads any number of nodes (signal sinks)
    Input,      // signal input; unconnected it holds a constant
    Output,     // signal output
};
std::string_view toString(PortRole role);

using HydraulicMultiNode = std::vector<HydraulicNode, hot::Allocator<HydraulicNode>>;
using MechanicMultiNode = std::vector<MechanicNode, hot::Allocator<MechanicNode>>;
using RotationalMultiNode = std::vector<RotationalNode, hot::Allocator<RotationalNode>>;
using ElectricMultiNode = std::vector<ElectricNode, hot::Allocator<ElectricNode>>;
using SignalMultiIn = std::vector<SignalIn, hot::Allocator<SignalIn>>;

// Where a port's node pointer(s) are written when the model is bound.
using PortSlot = std::variant<std::monostate, HydraulicNode*, MechanicNode*, RotationalNode*,
                              ElectricNode*, HydraulicMultiNode*, MechanicMultiNode*,
                              RotationalMultiNode*, ElectricMultiNode*,
                              SignalIn*, SignalOut*, SignalMultiIn*>;

struct PortSpec {
    std::string name;
    std::string description;
    std::string unit; // signal ports only
    NodeType nodeType;
    PortRole role;
    bool required = true; // power ports: unconnected is an error unless false
    PortSlot slot;
    // Start values of the port's node (Hopsan: the port's start node). For inputs, [0] is the
    // constant used when unconnected; for outputs, the value before the first step.
    std::array<double, kMaxNodeVariables> startValues{};
    // Bit v set: start value v is not settable (the component writes it itself).
    unsigned disabledStartValues = 0;
    // Set when the model is compiled: how many connections end at this port.
    std::size_t connections = 0;
};

enum class ParameterType { Real, Integer, Boolean, Text };
// The unit that marks a Text parameter as a file path (Configurator::filePath).
inline constexpr std::string_view kFilePathUnit = "filepath";
std::string_view toString(ParameterType type);

struct ParameterSpec {
    std::string name;
    std::string description;
    std::string unit;
    ParameterType type;
    double defaultNumber = 0.0;
    std::string defaultText;
    std::variant<double*, int*, bool*, std::string*> slot;
};

struct ComponentSpec {
    std::string description;
    std::vector<PortSpec> ports;
    std::vector<ParameterSpec> parameters;
    const PortSpec* findPort(std::string_view name) const;
    PortSpec* findPort(std::string_view name);
    const ParameterSpec* findParameter(std::string_view name) const;
};

class Component;

// The declaration API used inside Component::configure().
class Configurator {
public:
    explicit Configurator(ComponentSpec& spec) : _spec(spec) {}

    void description(std::string_view text);

    void powerPort(std::string_view name, HydraulicNode& slot, std::string_view description = {});
    void powerPort(std::string_view name, MechanicNode& slot, std::string_view description = {});
    void powerPort(std::string_view name, RotationalNode& slot, std::string_view description = {});
    void powerPort(std::string_view name, ElectricNode& slot, std::string_view description = {});
    // A power port that may stay unconnected (it then gets a private node with its start values).
    void optionalPowerPort(std::string_view name, HydraulicNode& slot, std::string_view description = {});
    void optionalPowerPort(std::string_view name, MechanicNode& slot, std::string_view description = {});
    void powerMultiPort(std::string_view name, HydraulicMultiNode& slot, std::string_view description = {});
    void powerMultiPort(std::string_view name, MechanicMultiNode& slot, std::string_view description = {});
    void powerMultiPort(std::string_view name, ElectricMultiNode& slot, std::string_view description = {});
    void readPort(std::string_view name, HydraulicNode& slot, std::string_view description = {});
    void readPort(std::string_view name, MechanicNode& slot, std::string_view description = {});
    void readPort(std::string_view name, RotationalNode& slot, std::string_view description = {});
    void readPort(std::string_view name, ElectricNode& slot, std::string_view description = {});
    void readMultiPort(std::string_view name, SignalMultiIn& slot, std::string_view description = {});

    void input(std::string_view name, std::string_view description, std::string_view unit,
               double defaultValue, SignalIn& slot);
    void output(std::string_view name, std::string_view description, std::string_view unit,
                SignalOut& slot, double startValue = 0.0);

    void constant(std::string_view name, std::string_view description, std::string_view unit,
                  double defaultValue, double& slot);
    void constant(std::string_view name, std::string_view description, std::string_view unit,
                  int defaultValue, int& slot);
    void constant(std::string_view name, std::string_view description, std::string_view unit,
                  bool defaultValue, bool& slot);
    void constant(std::string_view name, std::string_view description,
                  std::string_view defaultValue, std::string& slot);
    // A text parameter that names a file (Hopsan's "filepath" parameters): a model file's
    // relative path is taken relative to that model file (its unit is kFilePathUnit).
    void filePath(std::string_view name, std::string_view description, std::string& slot);

    // Overrides the node default of one start value of a port (Hopsan: setDefaultStartValue).
    void startValue(std::string_view port, int variable, double value);
    // Marks a start value as set by the component itself (Hopsan: disableStartValue); a model
    // file that sets it gets a warning, as in Hopsan.
    void disableStartValue(std::string_view port, int variable);

private:
    PortSpec& addPort(std::string_view name, std::string_view description, NodeType type,
                      PortRole role, PortSlot slot);
    ComponentSpec& _spec;
};

class System;

// A component's request to end the run after the current step (Hopsan's stopSimulation(), e.g.
// SignalStopSimulation). Owned by the Simulation; the first request is kept.
struct StopRequest {
    bool requested = false;
    double time = 0.0;
    std::string reason;
};

using StepFunction = void (*)(Component*, double);

class Component {
public:
    virtual ~Component() = default;
    // Component objects live in hot memory, next to each other (see HotMemory.hpp).
    static void* operator new(std::size_t bytes) { return hot::allocate(bytes); }
    static void operator delete(void* p) noexcept { hot::deallocate(p); }
    Component(const Component&) = delete;
    Component& operator=(const Component&) = delete;

    virtual Kind kind() const = 0;
    virtual std::string_view typeName() const = 0;

    // Called after start values are in the nodes and before the first step; may throw Error.
    virtual void initialize() {}
    // One time step; `time` is the time at the end of the step (Hopsan's mTime).
    virtual void step(double time) = 0;
    virtual void finalize() {}


    // The non-virtual step function of this concrete type (for the engine's step lists).
    virtual StepFunction stepFunction() const = 0;

    const std::string& name() const { return _name; }
    void setName(std::string name) { _name = std::move(name); }
    // "System$Sub$Name" for components inside subsystems (Hopsan's full-name prefix).
    std::string fullName() const;
    const ComponentSpec& spec() const { return _spec; }
    ComponentSpec& spec() { return _spec; }
    System* parent() const { return _parent; }
    bool disabled() const { return _disabled; }
    void setDisabled(bool disabled) { _disabled = disabled; }

    // Sets a value by its model-file name: a constant ("m"), an input's constant ("V#Value",
    // or the bare "V" of older files), an output's start value ("xv#Value") or a port start
    // value ("P1#Pressure"). Throws Error naming the component on an unknown name, a type
    // mismatch or a non-finite number.
    // Returns false (and changes nothing) for a start value the component disables.
    bool setValue(std::string_view key, double value);
    void setText(std::string_view key, std::string_view text);
    // True if `key` names something setValue/setText accepts.
    bool hasValue(std::string_view key) const;
    // The current numeric value of `key` (as setValue names it); nullopt if unknown or text.
    std::optional<double> numberValue(std::string_view key) const;
    // The current text of a text parameter; nullopt if there is none of that name.
    std::optional<std::string> textValue(std::string_view key) const;

    // Warnings about how the model uses this component (a koppla leniency that Hopsan refuses,
    // ...), collected while the model is read; the model loader reports them with file and line.
    void warn(std::string message) { _warnings.push_back(std::move(message)); }
    std::vector<std::string> takeWarnings() { return std::exchange(_warnings, {}); }

    double timestep() const { return _timestep; }
    // True if the compiled model connects something to this port (valid from initialize() on).
    bool isConnected(std::string_view port) const;

    // Runs configure() on a fresh instance and applies parameter defaults. Called by factories.
    void configureComponent();

protected:
    Component() = default;
    virtual void configure(Configurator& c) = 0;
    // Called by setText after text parameter `name` changed. A component whose ports and
    // parameters follow from a parameter (FMIWrapper: the FMU's variables, once `path` names
    // it) declares them here with a Configurator on spec() (Hopsan's reconfigure(), triggered by
    // a reconfiguration parameter). Model files list such a parameter before the ones it adds.
    virtual void textChanged(std::string_view name) { (void)name; }

    // A user error that names this component.
    template <class... Args>
    [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) const {
        throw Error(fmt::format("component '{}' ({}): {}", fullName(), typeName(),
                                fmt::format(format, std::forward<Args>(args)...)));
    }

    // Ends the run after the current step, as Hopsan's stopSimulation(): the step is completed
    // (all components, then the log) and the simulation reports `reason`. Not for errors (fail()).
    void stopSimulation(double time, std::string_view reason);

    double _timestep = 0.0;  // this component's step, set before initialize()
    double _startTime = 0.0; // simulation start time
    double _stopTime = 0.0;

private:
    friend class System;
    friend class Simulation;
    std::string _name;
    ComponentSpec _spec;
    System* _parent = nullptr;
    StopRequest* _stopRequest = nullptr; // set by the Simulation
    bool _disabled = false;
    std::vector<std::string> _warnings;
};

// One entry of a system's step list: a plain function that steps one component of a known
// concrete type (the call is direct, and inlined where the optimiser sees fit).
struct StepCall {
    StepFunction step;
    Component* component;
};

template <class T>
void stepComponent(Component* component, double time) {
    static_cast<T*>(component)->T::step(time); // qualified: no virtual dispatch
}

// Base for library components: `class HydraulicVolume final : public ComponentOf<HydraulicVolume,
// Kind::C>` with `static constexpr std::string_view kTypeName = "HydraulicVolume";`.
template <class Derived, Kind K>
class ComponentOf : public Component {
public:
    Kind kind() const final { return K; }
    std::string_view typeName() const final { return Derived::kTypeName; }
    StepFunction stepFunction() const final { return &stepComponent<Derived>; }
};

// Creates and configures a component of type T (tests and factories).
template <class T>
std::unique_ptr<T> makeComponent(std::string name = std::string(T::kTypeName)) {
    auto c = std::make_unique<T>();
    c->setName(std::move(name));
    c->configureComponent();
    return c;
}

} // namespace koppla::tlm
