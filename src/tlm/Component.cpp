#include "tlm/Component.hpp"

#include "tlm/System.hpp"

#include <cmath>

namespace koppla::tlm {

std::string_view toString(Kind kind) {
    switch (kind) {
    case Kind::C: return "C";
    case Kind::Q: return "Q";
    case Kind::S: return "S";
    }
    return "?";
}

std::string_view toString(PortRole role) {
    switch (role) {
    case PortRole::Power: return "power";
    case PortRole::PowerMulti: return "power multiport";
    case PortRole::Read: return "read";
    case PortRole::ReadMulti: return "read multiport";
    case PortRole::Input: return "input";
    case PortRole::Output: return "output";
    }
    return "?";
}

std::string_view toString(ParameterType type) {
    switch (type) {
    case ParameterType::Real: return "double";
    case ParameterType::Integer: return "integer";
    case ParameterType::Boolean: return "bool";
    case ParameterType::Text: return "string";
    }
    return "?";
}

const PortSpec* ComponentSpec::findPort(std::string_view name) const {
    for (const auto& p : ports)
        if (p.name == name) return &p;
    return nullptr;
}

PortSpec* ComponentSpec::findPort(std::string_view name) {
    for (auto& p : ports)
        if (p.name == name) return &p;
    return nullptr;
}

const ParameterSpec* ComponentSpec::findParameter(std::string_view name) const {
    for (const auto& p : parameters)
        if (p.name == name) return &p;
    return nullptr;
}

// --- Configurator -------------------------------------------------------------------------------

void Configurator::description(std::string_view text) { _spec.description = text; }

PortSpec& Configurator::addPort(std::string_view name, std::string_view description, NodeType type,
                                PortRole role, PortSlot slot) {
    KOPPLA_ASSERT(_spec.findPort(name) == nullptr);
    PortSpec port;
    port.name = name;
    port.description = description;
    port.nodeType = type;
    port.role = role;
    port.slot = slot;
    const auto& info = nodeTypeInfo(type);
    for (std::size_t i = 0; i < info.size(); ++i) port.startValues[i] = info.defaults[i];
    _spec.ports.push_back(std::move(port));
    return _spec.ports.back();
}

void Configurator::powerPort(std::string_view name, HydraulicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Hydraulic, PortRole::Power, &slot);
}
void Configurator::powerPort(std::string_view name, MechanicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Mechanic, PortRole::Power, &slot);
}
void Configurator::powerPort(std::string_view name, RotationalNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Rotational, PortRole::Power, &slot);
}
void Configurator::optionalPowerPort(std::string_view name, HydraulicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Hydraulic, PortRole::Power, &slot).required = false;
}
void Configurator::optionalPowerPort(std::string_view name, MechanicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Mechanic, PortRole::Power, &slot).required = false;
}
void Configurator::powerMultiPort(std::string_view name, HydraulicMultiNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Hydraulic, PortRole::PowerMulti, &slot);
}
void Configurator::powerMultiPort(std::string_view name, MechanicMultiNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Mechanic, PortRole::PowerMulti, &slot);
}
void Configurator::readPort(std::string_view name, HydraulicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Hydraulic, PortRole::Read, &slot);
}
void Configurator::readPort(std::string_view name, MechanicNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Mechanic, PortRole::Read, &slot);
}
void Configurator::readPort(std::string_view name, RotationalNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Rotational, PortRole::Read, &slot);
}
void Configurator::powerPort(std::string_view name, ElectricNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Electric, PortRole::Power, &slot);
}
void Configurator::powerMultiPort(std::string_view name, ElectricMultiNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Electric, PortRole::PowerMulti, &slot);
}
void Configurator::readPort(std::string_view name, ElectricNode& slot, std::string_view d) {
    addPort(name, d, NodeType::Electric, PortRole::Read, &slot);
}
void Configurator::readMultiPort(std::string_view name, SignalMultiIn& slot, std::string_view d) {
    addPort(name, d, NodeType::Signal, PortRole::ReadMulti, &slot);
}

void Configurator::input(std::string_view name, std::string_view description,
                         std::string_view unit, double defaultValue, SignalIn& slot) {
    auto& port = addPort(name, description, NodeType::Signal, PortRole::Input, &slot);
    port.unit = unit;
    port.startValues[0] = defaultValue;
}

void Configurator::output(std::string_view name, std::string_view description,
                          std::string_view unit, SignalOut& slot, double startValue) {
    auto& port = addPort(name, description, NodeType::Signal, PortRole::Output, &slot);
    port.unit = unit;
    port.startValues[0] = startValue;
}

void Configurator::constant(std::string_view name, std::string_view description,
                            std::string_view unit, double defaultValue, double& slot) {
    KOPPLA_ASSERT(_spec.findParameter(name) == nullptr);
    _spec.parameters.push_back({std::string(name), std::string(description), std::string(unit),
                                ParameterType::Real, defaultValue, {}, &slot});
}
void Configurator::constant(std::string_view name, std::string_view description,
                            std::string_view unit, int defaultValue, int& slot) {
    KOPPLA_ASSERT(_spec.findParameter(name) == nullptr);
    _spec.parameters.push_back({std::string(name), std::string(description), std::string(unit),
                                ParameterType::Integer, double(defaultValue), {}, &slot});
}
void Configurator::constant(std::string_view name, std::string_view description,
                            std::string_view unit, bool defaultValue, bool& slot) {
    KOPPLA_ASSERT(_spec.findParameter(name) == nullptr);
    _spec.parameters.push_back({std::string(name), std::string(description), std::string(unit),
                                ParameterType::Boolean, defaultValue ? 1.0 : 0.0, {}, &slot});
}
void Configurator::constant(std::string_view name, std::string_view description,
                            std::string_view defaultValue, std::string& slot) {
    KOPPLA_ASSERT(_spec.findParameter(name) == nullptr);
    _spec.parameters.push_back({std::string(name), std::string(description), "",
                                ParameterType::Text, 0.0, std::string(defaultValue), &slot});
}

void Configurator::filePath(std::string_view name, std::string_view description,
                            std::string& slot) {
    KOPPLA_ASSERT(_spec.findParameter(name) == nullptr);
    _spec.parameters.push_back({std::string(name), std::string(description),
                                std::string(kFilePathUnit), ParameterType::Text, 0.0, {}, &slot});
}

void Configurator::startValue(std::string_view port, int variable, double value) {
    PortSpec* p = _spec.findPort(port);
    KOPPLA_ASSERT(p != nullptr);
    KOPPLA_ASSERT(variable >= 0 && std::size_t(variable) < nodeTypeInfo(p->nodeType).size());
    p->startValues[std::size_t(variable)] = value;
}

void Configurator::disableStartValue(std::string_view port, int variable) {
    PortSpec* p = _spec.findPort(port);
    KOPPLA_ASSERT(p != nullptr);
    p->disabledStartValues |= 1u << unsigned(variable);
}

// --- Component ----------------------------------------------------------------------------------

void Component::stopSimulation(double time, std::string_view reason) {
    if (!_stopRequest || _stopRequest->requested) return;
    _stopRequest->requested = true;
    _stopRequest->time = time;
    _stopRequest->reason = std::string(reason);
}

std::string Component::fullName() const {
    std::string prefix;
    for (const System* s = _parent; s && s->parent(); s = s->parent()) prefix = s->name() + "$" + prefix;
    return prefix + _name;
}

bool Component::isConnected(std::string_view port) const {
    const PortSpec* p = _spec.findPort(port);
    KOPPLA_ASSERT(p != nullptr);
    return p->connections > 0;
}

void Component::configureComponent() {
    Configurator c(_spec);
    configure(c);
    for (auto& p : _spec.parameters) {
        std::visit(
            [&](auto* slot) {
                using T = std::remove_pointer_t<decltype(slot)>;
                if constexpr (std::is_same_v<T, std::string>) *slot = p.defaultText;
                else if constexpr (std::is_same_v<T, bool>) *slot = p.defaultNumber != 0.0;
                else *slot = static_cast<T>(p.defaultNumber);
            },
            p.slot);
    }
}

namespace {

struct SplitKey {
    std::string_view head, tail; // "P1#Pressure" -> ("P1", "Pressure"); "m" -> ("m", "")
};
SplitKey splitKey(std::string_view key) {
    const auto hash = key.find('#');
    if (hash == std::string_view::npos) return {key, {}};
    return {key.substr(0, hash), key.substr(hash + 1)};
}

} // namespace

bool Component::hasValue(std::string_view key) const {
    if (_spec.findParameter(key)) return true;
    const auto [head, tail] = splitKey(key);
    const PortSpec* port = _spec.findPort(head);
    if (!port) return false;
    if (port->nodeType == NodeType::Signal)
        return (tail.empty() || tail == "Value") &&
               (port->role == PortRole::Input || port->role == PortRole::Output);
    return !tail.empty() && nodeTypeInfo(port->nodeType).variableIndex(tail).has_value();
}

bool Component::setValue(std::string_view key, double value) {
    if (!std::isfinite(value)) fail("parameter '{}' is not a finite number ({})", key, value);
    for (auto& p : _spec.parameters) {
        if (p.name != key) continue;
        switch (p.type) {
        case ParameterType::Real: *std::get<double*>(p.slot) = value; return true;
        case ParameterType::Integer:
            if (value != std::floor(value)) fail("parameter '{}' must be an integer, got {}", key, value);
            *std::get<int*>(p.slot) = static_cast<int>(value);
            return true;
        case ParameterType::Boolean: *std::get<bool*>(p.slot) = value != 0.0; return true;
        case ParameterType::Text: *std::get<std::string*>(p.slot) = fmt::format("{}", value); return true;
        }
    }
    const auto [head, tail] = splitKey(key);
    PortSpec* port = _spec.findPort(head);
    if (!port) fail("no parameter or port '{}'", key);
    if (port->nodeType == NodeType::Signal) {
        if (!tail.empty() && tail != "Value") fail("signal port '{}' has no variable '{}'", head, tail);
        if (port->role != PortRole::Input && port->role != PortRole::Output)
            fail("port '{}' takes no value", head);
        if (port->disabledStartValues & 1u) return false; // an output without a start value
        port->startValues[0] = value;
        return true;
    }
    if (tail.empty()) fail("'{}' is a port, not a parameter", key);
    const auto index = nodeTypeInfo(port->nodeType).variableIndex(tail);
    if (!index) fail("port '{}' has no variable '{}'", head, tail);
    if (port->disabledStartValues & (1u << unsigned(*index))) return false;
    port->startValues[std::size_t(*index)] = value;
    return true;
}

std::optional<double> Component::numberValue(std::string_view key) const {
    for (const auto& p : _spec.parameters) {
        if (p.name != key) continue;
        switch (p.type) {
        case ParameterType::Real: return *std::get<double*>(p.slot);
        case ParameterType::Integer: return double(*std::get<int*>(p.slot));
        case ParameterType::Boolean: return *std::get<bool*>(p.slot) ? 1.0 : 0.0;
        case ParameterType::Text: return std::nullopt;
        }
    }
    const auto [head, tail] = splitKey(key);
    const PortSpec* port = _spec.findPort(head);
    if (!port) return std::nullopt;
    if (port->nodeType == NodeType::Signal) {
        if ((tail.empty() || tail == "Value") &&
            (port->role == PortRole::Input || port->role == PortRole::Output))
            return port->startValues[0];
        return std::nullopt;
    }
    const auto index = nodeTypeInfo(port->nodeType).variableIndex(tail);
    if (!index) return std::nullopt;
    return port->startValues[std::size_t(*index)];
}

std::optional<std::string> Component::textValue(std::string_view key) const {
    for (const auto& p : _spec.parameters)
        if (p.name == key && p.type == ParameterType::Text) return *std::get<std::string*>(p.slot);
    return std::nullopt;
}

void Component::setText(std::string_view key, std::string_view text) {
    for (auto& p : _spec.parameters) {
        if (p.name != key) continue;
        if (p.type != ParameterType::Text) fail("parameter '{}' expects a number, got '{}'", key, text);
        *std::get<std::string*>(p.slot) = std::string(text);
        textChanged(key);
        return;
    }
    fail("no text parameter '{}'", key);
}

} // namespace koppla::tlm
