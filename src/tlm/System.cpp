#include "tlm/System.hpp"

#include <algorithm>
#include <optional>

namespace koppla::tlm {

void System::step(double time) {
    // Hopsan's Component::simulate(stopT): as many own steps as fit, rounded to nearest.
    const double span = std::max(time - _time, 0.0);
    const auto n = static_cast<std::size_t>(span / _timestep + 0.5);
    for (std::size_t i = 0; i < n; ++i) {
        _time += _timestep;
        stepInner(_time);
    }
}

Component& System::add(std::unique_ptr<Component> component) {
    KOPPLA_ASSERT(component != nullptr);
    KOPPLA_CHECK(!component->name().empty(), "system '{}': a component without a name", name());
    KOPPLA_CHECK(find(component->name()) == nullptr && !hasSystemPort(component->name()),
                 "system '{}': the name '{}' is used twice", fullName(), component->name());
    component->_parent = this;
    _components.push_back(std::move(component));
    return *_components.back();
}

System& System::addSubsystem(std::string name) {
    auto sub = std::make_unique<System>();
    sub->setName(std::move(name));
    sub->configureComponent();
    return static_cast<System&>(add(std::move(sub)));
}

void System::addSystemPort(std::string portName) {
    KOPPLA_CHECK(!hasSystemPort(portName) && find(portName) == nullptr,
                 "system '{}': the name '{}' is used twice", fullName(), portName);
    _systemPorts.push_back(std::move(portName));
}

bool System::hasSystemPort(std::string_view portName) const {
    return std::find(_systemPorts.begin(), _systemPorts.end(), portName) != _systemPorts.end();
}

Component* System::find(std::string_view componentName) const {
    for (const auto& c : _components)
        if (c->name() == componentName) return c.get();
    return nullptr;
}

System::PortRef System::resolve(std::string_view component, std::string_view port) const {
    if (component == port && hasSystemPort(port)) {
        const auto it = std::find(_systemPorts.begin(), _systemPorts.end(), port);
        return {nullptr, static_cast<std::size_t>(it - _systemPorts.begin())};
    }
    Component* c = find(component);
    KOPPLA_CHECK(c != nullptr, "system '{}': no component '{}'", fullName(), component);
    if (auto* sub = dynamic_cast<System*>(c)) {
        const auto& ports = sub->_systemPorts;
        const auto it = std::find(ports.begin(), ports.end(), port);
        KOPPLA_CHECK(it != ports.end(), "subsystem '{}': no system port '{}'", sub->fullName(), port);
        return {c, static_cast<std::size_t>(it - ports.begin())};
    }
    const auto& ports = c->spec().ports;
    for (std::size_t i = 0; i < ports.size(); ++i)
        if (ports[i].name == port) return {c, i};
    std::string known;
    for (const auto& p : ports) known += (known.empty() ? "" : ", ") + p.name;
    throw Error(fmt::format("component '{}' ({}): no port '{}' (ports: {})", c->fullName(),
                            c->typeName(), port, known));
}

void System::connect(std::string_view component1, std::string_view port1,
                     std::string_view component2, std::string_view port2) {
    const PortRef a = resolve(component1, port1);
    const PortRef b = resolve(component2, port2);
    KOPPLA_CHECK(a.component != b.component || a.port != b.port,
                 "system '{}': port {}.{} connected to itself", fullName(), component1, port1);
    // A read port on a multiport would read a node of its own that nothing writes (Hopsan refuses
    // it too): sensors connect to the other component's port.
    auto role = [](const PortRef& r) -> std::optional<PortRole> {
        if (!r.component || dynamic_cast<const System*>(r.component)) return std::nullopt;
        return r.component->spec().ports[r.port].role;
    };
    const auto ra = role(a), rb = role(b);
    const bool readA = ra == PortRole::Read || ra == PortRole::ReadMulti;
    const bool readB = rb == PortRole::Read || rb == PortRole::ReadMulti;
    KOPPLA_CHECK(!((readA && rb == PortRole::PowerMulti) || (readB && ra == PortRole::PowerMulti)),
                 "system '{}': read port {}#{} connected to the multiport {}#{}: connect it to the "
                 "port of the component at the other end instead",
                 fullName(), readA ? component1 : component2, readA ? port1 : port2,
                 readA ? component2 : component1, readA ? port2 : port1);
    _connections.push_back({a, b});
}

} // namespace koppla::tlm
