#include "tlm/Simulation.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>
#include <unistd.h>

namespace koppla::tlm {

namespace {

bool isMulti(PortRole role) { return role == PortRole::PowerMulti || role == PortRole::ReadMulti; }
bool isPower(PortRole role) { return role == PortRole::Power || role == PortRole::PowerMulti; }

// Hopsan's Component::calcNumSimSteps: round to nearest.
std::size_t numSteps(double start, double stop, double dt) {
    return static_cast<std::size_t>(std::max(stop - start, 0.0) / dt + 0.5);
}

} // namespace

// One port instance: a (sub)port of a component, or a system port.
struct PortInstance {
    Component* owner;      // the component, or the System for its system ports
    bool systemPort;       // a port of `owner` (a System) that joins inside and outside
    std::size_t index;     // spec port index, or system port index
    std::size_t subport;   // multiports: which connection
    std::size_t node = 0;  // node number after compilation
};

struct NodeInfo {
    NodeType type;
    std::size_t offset;
    std::vector<std::size_t> members; // port instance ids (component ports only)
};

struct Simulation::Impl {
    std::vector<PortInstance> ports;
    std::vector<std::size_t> parent; // union-find
    std::unordered_map<const Component*, std::size_t> base; // first port id of a component
    // Multiport subports per (component, port index).
    std::map<std::pair<const Component*, std::size_t>, std::vector<std::size_t>> subports;
    std::vector<NodeInfo> nodes;
    std::vector<System*> systems; // pre-order

    std::size_t find(std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void unite(std::size_t a, std::size_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    std::size_t newPort(PortInstance p) {
        ports.push_back(p);
        parent.push_back(parent.size());
        return ports.size() - 1;
    }
    const PortSpec& spec(const PortInstance& p) const { return p.owner->spec().ports[p.index]; }
    std::string portName(const PortInstance& p) const {
        if (p.systemPort) {
            const auto* sys = static_cast<const System*>(p.owner);
            return fmt::format("{}#{}", sys->fullName(), sys->systemPorts()[p.index]);
        }
        return fmt::format("{}#{}", p.owner->fullName(), spec(p).name);
    }
};

namespace {

constexpr std::string_view kUnitDelay = "SignalUnitDelay";
bool isUnitDelay(const Component* c) { return c->typeName() == kUnitDelay; }

bool isInside(const Component* c, const System* s) {
    for (const Component* p = c; p; p = p->parent())
        if (p == s) return true;
    return false;
}

// The child of `s` whose subtree contains `c` (nullptr if `c` is not under `s`).
Component* childContaining(const System* s, Component* c) {
    for (Component* p = c; p; p = p->parent())
        if (p->parent() == s) return p;
    return nullptr;
}

void collectSystems(System& s, std::vector<System*>& out) {
    out.push_back(&s);
    for (const auto& c : s.components())
        if (auto* sub = dynamic_cast<System*>(c.get())) collectSystems(*sub, out);
}

} // namespace

Simulation::Simulation(System& model, const SimulationSettings& settings, Logger logger)
    : _model(model), _settings(settings), _logger(std::move(logger)), _impl(std::make_unique<Impl>()) {
    KOPPLA_CHECK(std::isfinite(settings.timestep) && settings.timestep > 0.0,
                 "model '{}': the time step must be positive, got {}", model.name(), settings.timestep);
    KOPPLA_CHECK(std::isfinite(settings.startTime) && std::isfinite(settings.stopTime) &&
                     settings.stopTime >= settings.startTime,
                 "model '{}': the stop time ({}) is before the start time ({})", model.name(),
                 settings.stopTime, settings.startTime);
    // A step count a 64-bit counter holds with room (and a double counts exactly).
    KOPPLA_CHECK((settings.stopTime - settings.startTime) / settings.timestep < 1e15,
                 "model '{}': {} s to {} s at steps of {} s is more than 1e15 steps", model.name(),
                 settings.startTime, settings.stopTime, settings.timestep);
    compile();
}

Simulation::~Simulation() = default;

void Simulation::compile() {
    Impl& m = *_impl;
    collectSystems(_model, m.systems);

    // 1. Port instances: every non-multi component port, every system port.
    for (System* s : m.systems) {
        m.base[s] = m.ports.size();
        for (std::size_t i = 0; i < s->systemPorts().size(); ++i) m.newPort({s, true, i, 0});
    }
    for (System* s : m.systems) {
        for (const auto& cp : s->components()) {
            Component* c = cp.get();
            if (dynamic_cast<System*>(c)) continue;
            m.base[c] = m.ports.size();
            const auto& ports = c->spec().ports;
            for (std::size_t i = 0; i < ports.size(); ++i) m.newPort({c, false, i, 0});
        }
    }

    // 2. Connections: union the two ends; each connection to a multiport makes a new subport.
    auto endpoint = [&](System* s, const System::PortRef& r) -> std::size_t {
        if (r.component == nullptr) return m.base.at(s) + r.port;
        if (auto* sub = dynamic_cast<System*>(r.component)) return m.base.at(sub) + r.port;
        const std::size_t id = m.base.at(r.component) + r.port;
        if (!isMulti(r.component->spec().ports[r.port].role)) return id;
        auto& subs = m.subports[{r.component, r.port}];
        const std::size_t sub = m.newPort({r.component, false, r.port, subs.size()});
        subs.push_back(sub);
        return sub;
    };
    for (System* s : m.systems)
        for (const auto& cp : s->components())
            for (auto& port : cp->spec().ports) port.connections = 0;
    for (System* s : m.systems) {
        for (const auto& conn : s->connections()) {
            m.unite(endpoint(s, conn.a), endpoint(s, conn.b));
            for (const auto& end : {conn.a, conn.b})
                if (end.component && !dynamic_cast<System*>(end.component))
                    ++end.component->spec().ports[end.port].connections;
        }
    }

    // 3. Nodes: one per class that holds a component port (multiport parents hold none).
    std::unordered_map<std::size_t, std::size_t> nodeOfRoot;
    for (std::size_t id = 0; id < m.ports.size(); ++id) {
        const PortInstance& p = m.ports[id];
        if (p.systemPort) continue;
        const bool multiParent = isMulti(m.spec(p).role) &&
                                 m.base.count(p.owner) && id == m.base.at(p.owner) + p.index;
        if (multiParent) continue;
        const std::size_t root = m.find(id);
        auto [it, inserted] = nodeOfRoot.try_emplace(root, m.nodes.size());
        if (inserted) m.nodes.push_back({m.spec(p).nodeType, 0, {}});
        NodeInfo& node = m.nodes[it->second];
        if (node.type != m.spec(p).nodeType) {
            const auto& first = m.ports[node.members.front()];
            throw Error(fmt::format("{} ({}) is connected to {} ({}): different node types",
                                    m.portName(p), nodeTypeInfo(m.spec(p).nodeType).hopsanName,
                                    m.portName(first), nodeTypeInfo(node.type).hopsanName));
        }
        node.members.push_back(id);
        m.ports[id].node = it->second;
    }

    // 4. Connection rules (tlm.md §1).
    std::vector<std::string> dangling;
    for (const NodeInfo& node : m.nodes) {
        std::vector<std::size_t> cPorts, qPorts, power, outputs;
        for (std::size_t id : node.members) {
            const PortInstance& p = m.ports[id];
            const PortRole role = m.spec(p).role;
            if (isPower(role)) {
                power.push_back(id);
                if (p.owner->kind() == Kind::C) cPorts.push_back(id);
                else if (p.owner->kind() == Kind::Q) qPorts.push_back(id);
            }
            if (role == PortRole::Output) outputs.push_back(id);
        }
        if (cPorts.size() > 1)
            throw Error(fmt::format("two C-type ports on one node: {} and {} (a node joins one C "
                                    "and one Q component; put a Q component between them)",
                                    m.portName(m.ports[cPorts[0]]), m.portName(m.ports[cPorts[1]])));
        if (qPorts.size() > 1)
            throw Error(fmt::format("two Q-type ports on one node: {} and {} (a node joins one C "
                                    "and one Q component; put a C component between them)",
                                    m.portName(m.ports[qPorts[0]]), m.portName(m.ports[qPorts[1]])));
        if (power.size() == 1 && m.spec(m.ports[power[0]]).required)
            dangling.push_back(m.portName(m.ports[power[0]]));
        if (outputs.size() > 1)
            throw Error(fmt::format("two signal outputs drive one node: {} and {}",
                                    m.portName(m.ports[outputs[0]]), m.portName(m.ports[outputs[1]])));
    }

    if (!dangling.empty())
        throw Error(fmt::format("{} {} a power port with nothing at its other end (a node needs two "
                                "power ports: one C and one Q)",
                                fmt::join(dangling, ", "), dangling.size() == 1 ? "is" : "are each"));

    // 5. Node data: one contiguous array, node defaults first.
    std::size_t size = 0;
    for (NodeInfo& node : m.nodes) {
        node.offset = size;
        size += nodeTypeInfo(node.type).size();
    }
    _nodeData.assign(size, 0.0);
    for (const NodeInfo& node : m.nodes) {
        const auto& info = nodeTypeInfo(node.type);
        std::copy(info.defaults.begin(), info.defaults.end(), _nodeData.begin() + long(node.offset));
    }
    _initialNodeData.assign(_nodeData.begin(), _nodeData.end());

    // 6. Subsystem kinds: those of the power ports behind their system ports (post-order).
    for (auto it = m.systems.rbegin(); it != m.systems.rend(); ++it) {
        System* s = *it;
        if (s == &_model) continue;
        std::optional<Kind> kind;
        for (std::size_t i = 0; i < s->systemPorts().size(); ++i) {
            const std::size_t root = m.find(m.base.at(s) + i);
            const auto nodeIt = nodeOfRoot.find(root);
            if (nodeIt == nodeOfRoot.end()) continue;
            for (std::size_t id : m.nodes[nodeIt->second].members) {
                const PortInstance& p = m.ports[id];
                if (!isPower(m.spec(p).role) || !isInside(p.owner, s)) continue;
                const Kind k = p.owner->kind();
                KOPPLA_CHECK(!kind || *kind == k,
                             "subsystem '{}': its system ports lead to both C- and Q-type ports "
                             "(one of them is {})",
                             s->fullName(), m.portName(p));
                kind = k;
            }
        }
        s->_kind = kind.value_or(Kind::S);
    }

    // 7. Time steps.
    _model._timestep = _settings.timestep;
    for (System* s : m.systems) {
        for (const auto& cp : s->components()) {
            Component* c = cp.get();
            c->_timestep = s->_timestep;
            if (auto* sub = dynamic_cast<System*>(c)) {
                if (!sub->inheritsTimestep() && sub->desiredTimestep() > 0.0)
                    sub->_timestep = sub->desiredTimestep();
                c->_timestep = sub->_timestep;
            }
            c->_startTime = _settings.startTime;
            c->_stopTime = _settings.stopTime;
            c->_stopRequest = &_stop;
        }
        s->_startTime = _settings.startTime;
        s->_stopTime = _settings.stopTime;
        s->_time = _settings.startTime;
    }

    // 8. Step order per system: S, C, Q, each sorted by signal dependencies into levels; within a
    //    level the components are ordered by type, so a step is one flat list of direct calls.
    for (System* s : m.systems) {
        s->_initOrder.clear();
        s->_steps.clear();
        std::vector<Component*> children;
        for (const auto& c : s->components())
            if (!c->disabled()) children.push_back(c.get());

        // Dependencies: X reads a signal node whose writer lies in sibling Y.
        std::unordered_map<Component*, std::vector<Component*>> deps;
        for (const NodeInfo& node : m.nodes) {
            if (node.type != NodeType::Signal) continue;
            Component* writer = nullptr;
            for (std::size_t id : node.members)
                if (m.spec(m.ports[id]).role == PortRole::Output) writer = m.ports[id].owner;
            if (!writer) continue;
            Component* y = childContaining(s, writer);
            if (!y) continue;
            for (std::size_t id : node.members) {
                const PortRole role = m.spec(m.ports[id]).role;
                if (role != PortRole::Input && role != PortRole::ReadMulti) continue;
                // A unit delay does not wait for its input: it runs first and passes on last
                // step's value, which is what breaks algebraic loops (Hopsan's sort hint).
                if (isUnitDelay(m.ports[id].owner)) continue;
                Component* x = childContaining(s, m.ports[id].owner);
                if (x && x != y && x->kind() == y->kind()) deps[x].push_back(y);
            }
        }

        for (Kind kind : {Kind::S, Kind::C, Kind::Q}) {
            std::vector<Component*> list;
            for (Component* c : children)
                if (c->kind() == kind) list.push_back(c);
            // Kahn levels.
            std::unordered_map<Component*, int> level;
            std::vector<Component*> order;
            bool progress = true;
            while (progress && order.size() < list.size()) {
                progress = false;
                for (Component* c : list) {
                    if (level.count(c)) continue;
                    int lv = 0;
                    bool ready = true;
                    for (Component* d : deps[c]) {
                        if (d->disabled() || d->kind() != kind) continue;
                        auto it = level.find(d);
                        if (it == level.end()) { ready = false; break; }
                        lv = std::max(lv, it->second + 1);
                    }
                    if (!ready) continue;
                    level[c] = lv;
                    order.push_back(c);
                    progress = true;
                }
            }
            if (order.size() < list.size()) {
                std::string stuck;
                for (Component* c : list)
                    if (!level.count(c)) stuck += (stuck.empty() ? "" : ", ") + c->fullName();
                if (kind == Kind::S)
                    throw Error(fmt::format("algebraic loop among signal components: {} (insert a "
                                            "SignalUnitDelay to break it)",
                                            stuck));
                _logger.warning(fmt::format("signal loop among {}-type components {}; they keep "
                                            "their model order",
                                            toString(kind), stuck));
                level.clear();
                for (std::size_t i = 0; i < list.size(); ++i) level[list[i]] = int(i);
                order = list;
            }
            std::stable_sort(order.begin(), order.end(),
                             [&](Component* a, Component* b) { return level[a] < level[b]; });
            // Within a level, components of one type run one after another (a tight sequence of
            // calls to the same function), types in first-appearance order, unit delays first.
            for (std::size_t i = 0; i < order.size();) {
                const int lv = level[order[i]];
                std::size_t j = i;
                while (j < order.size() && level[order[j]] == lv) ++j;
                std::vector<std::string_view> types;
                for (std::size_t k = i; k < j; ++k)
                    if (std::find(types.begin(), types.end(), order[k]->typeName()) == types.end())
                        types.push_back(order[k]->typeName());
                std::stable_partition(types.begin(), types.end(),
                                      [](std::string_view t) { return t == kUnitDelay; });
                for (auto type : types)
                    for (std::size_t k = i; k < j; ++k)
                        if (order[k]->typeName() == type) {
                            s->_steps.push_back({order[k]->stepFunction(), order[k]});
                            s->_initOrder.push_back(order[k]);
                        }
                i = j;
            }
        }
        for (Component* c : children)
            if (!dynamic_cast<System*>(c)) ++_componentCount;
    }

    // 9. Bind every component port to its node data.
    for (System* s : m.systems) {
        for (const auto& cp : s->components()) {
            Component* c = cp.get();
            if (dynamic_cast<System*>(c)) continue;
            auto& ports = c->spec().ports;
            for (std::size_t i = 0; i < ports.size(); ++i) {
                std::vector<double*> targets;
                if (isMulti(ports[i].role)) {
                    for (std::size_t id : m.subports[{c, i}])
                        targets.push_back(&_nodeData[m.nodes[m.ports[id].node].offset]);
                } else {
                    const std::size_t id = m.base.at(c) + i;
                    targets.push_back(&_nodeData[m.nodes[m.ports[id].node].offset]);
                }
                std::visit(
                    [&](auto slot) {
                        using T = std::remove_pointer_t<decltype(slot)>;
                        if constexpr (std::is_same_v<decltype(slot), std::monostate>) {
                        } else if constexpr (std::is_same_v<T, SignalIn>) {
                            slot->v = targets[0];
                        } else if constexpr (std::is_same_v<T, SignalOut>) {
                            slot->v = targets[0];
                        } else if constexpr (std::is_same_v<T, SignalMultiIn>) {
                            slot->clear();
                            for (double* t : targets) slot->push_back(SignalIn{t});
                        } else if constexpr (std::is_same_v<T, HydraulicNode> ||
                                             std::is_same_v<T, MechanicNode> ||
                                             std::is_same_v<T, RotationalNode> ||
                                             std::is_same_v<T, ElectricNode>) {
                            slot->d = targets[0];
                        } else {
                            slot->clear();
                            for (double* t : targets) slot->push_back({t});
                        }
                    },
                    ports[i].slot);
            }
        }
    }

    // 10. The catalogue of logged variables (model order).
    std::vector<Component*> all;
    auto collect = [&](auto&& self, System& s) -> void {
        for (const auto& cp : s.components()) {
            if (auto* sub = dynamic_cast<System*>(cp.get())) self(self, *sub);
            else all.push_back(cp.get());
        }
    };
    collect(collect, _model);
    for (Component* c : all) {
        const auto& ports = c->spec().ports;
        for (std::size_t i = 0; i < ports.size(); ++i) {
            if (isMulti(ports[i].role)) continue;
            const std::size_t id = m.base.at(c) + i;
            const NodeInfo& node = m.nodes[m.ports[id].node];
            if (ports[i].role == PortRole::Input && node.members.size() == 1) continue; // a constant
            const auto& info = nodeTypeInfo(ports[i].nodeType);
            for (std::size_t v = 0; v < info.size(); ++v) {
                const std::string unit = ports[i].nodeType == NodeType::Signal
                                             ? ports[i].unit
                                             : std::string(info.variables[v].unit);
                _variables.push_back({fmt::format("{}#{}#{}", c->fullName(), ports[i].name,
                                                  info.variables[v].name),
                                      unit, node.offset + v, info.variables[v].hidden});
            }
        }
    }

    // 11. Log steps (Hopsan's setupLogSlotsAndTs).
    const double dt = _settings.timestep;
    _stepCount = numSteps(_settings.startTime, _settings.stopTime, dt);
    const double logStart = std::min(std::max(_settings.startTime, _settings.logStartTime), _settings.stopTime);
    std::size_t slots = _settings.numSamples;
    if ((_settings.stopTime - logStart) / dt + 1.0 < double(slots))
        slots = static_cast<std::size_t>((_settings.stopTime - logStart) / dt + 1.0);
    checkLogSize(slots);
    _logSteps.clear();
    if (slots > 0) {
        const double logDt = slots > 1 ? (_settings.stopTime - logStart) / double(slots - 1) : 0.0;
        double logT = logStart;
        double simT = _settings.startTime;
        std::size_t n = static_cast<std::size_t>((logT - simT) / dt + 0.5);
        _logSteps.push_back(n);
        simT += double(n) * dt;
        while (_logSteps.size() < slots) {
            logT += logDt;
            n = static_cast<std::size_t>((logT - simT) / dt + 0.5);
            simT += double(n) * dt;
            _logSteps.push_back(_logSteps.back() + n);
        }
    }
    _logTime.assign(_logSteps.size(), 0.0);
    _logData.assign(_logSteps.size() * _nodeData.size(), 0.0);
}

void Simulation::checkLogSize(std::size_t samples) const {
    const double bytes = double(samples) * double(_nodeData.size() + 1) * sizeof(double);
    const double memory = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
    KOPPLA_CHECK(bytes <= 0.5 * memory,
                 "model '{}': a log of {} samples of {} values needs {:.3g} GB, more than half of "
                 "this machine's memory ({:.3g} GB): log fewer samples (numsamples, --samples)",
                 _model.name(), samples, _nodeData.size(), bytes / 1e9, memory / 1e9);
}

void Simulation::initialize() {
    Impl& m = *_impl;
    std::copy(_initialNodeData.begin(), _initialNodeData.end(), _nodeData.begin());
    _time = _settings.startTime;
    _stepsTaken = 0;
    _logCount = 0;
    _stop = StopRequest{};
    for (System* s : m.systems) s->_time = _settings.startTime;

    // Start values (Hopsan's loadStartValues): a node takes the start values of its C-type power
    // port, with c = p (f, T); else those of its signal output; else of its first reading port.
    for (const NodeInfo& node : m.nodes) {
        const PortSpec* source = nullptr;
        int rank = 99;
        for (std::size_t id : node.members) {
            const PortInstance& p = m.ports[id];
            const PortSpec& spec = m.spec(p);
            int r = 3;
            if (isPower(spec.role) && p.owner->kind() == Kind::C) r = 0;
            else if (spec.role == PortRole::Output) r = 1;
            else if (spec.role == PortRole::Input || spec.role == PortRole::Read ||
                     spec.role == PortRole::ReadMulti)
                r = 2;
            if (r < rank) { rank = r; source = &spec; }
        }
        if (!source || rank == 3) continue;
        const auto& info = nodeTypeInfo(node.type);
        double* d = &_nodeData[node.offset];
        for (std::size_t v = 0; v < info.size(); ++v) d[v] = source->startValues[v];
        if (rank == 0 && info.wave >= 0) d[info.wave] = d[info.intensity];
    }

    auto init = [&](auto&& self, System& s) -> void {
        for (Component* c : s._initOrder) {
            if (auto* sub = dynamic_cast<System*>(c)) self(self, *sub);
            else c->initialize();
        }
    };
    init(init, _model);
    _initialized = true;
    logSample();
}

void Simulation::logSample() {
    if (_logCount >= _logSteps.size() || _logSteps[_logCount] != _stepsTaken) return;
    _logTime[_logCount] = _time;
    std::copy(_nodeData.begin(), _nodeData.end(),
              _logData.begin() + long(_logCount * _nodeData.size()));
    ++_logCount;
}

void Simulation::checkFinite() const {
    if (_logCount == 0) return;
    const double* row = _logData.data() + (_logCount - 1) * _nodeData.size();
    for (const auto& v : _variables) {
        if (std::isfinite(row[v.offset])) continue;
        throw NonFiniteState(fmt::format(
            "the simulation became unstable: {} is {} at t = {} s (the first logged sample with a "
            "non-finite value: an unstable model, or a time step too long for it)",
            v.name, row[v.offset], _logTime[_logCount - 1]));
    }
}

void Simulation::run(const ProgressCallback& progress) {
    KOPPLA_ASSERT(_initialized);
    constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();
    const double dt = _settings.timestep;
    const std::size_t chunk = progress ? std::max<std::size_t>(1, _stepCount / 200) : kNever;
    std::size_t nextLog = _logCount < _logSteps.size() ? _logSteps[_logCount] : kNever;
    std::size_t nextProgress = _stepsTaken + chunk;
    double time = _time;
    _interrupted = false;
    for (std::size_t i = _stepsTaken + 1; i <= _stepCount; ++i) {
        time += dt; // accumulated like Hopsan's mTime
        _model.stepInner(time);
        if (i == nextLog || i == nextProgress) {
            _stepsTaken = i;
            _time = time;
            if (i == nextLog) {
                logSample();
                checkFinite();
                nextLog = _logCount < _logSteps.size() ? _logSteps[_logCount] : kNever;
            }
            if (i == nextProgress) {
                progress(double(i) / double(_stepCount));
                nextProgress += chunk;
            }
        }
        if (_stop.requested) { // after the step, as Hopsan
            _stepsTaken = i;
            _time = time;
            return;
        }
        if (_stopFlag && _stopFlag->load(std::memory_order_relaxed) != 0) {
            _stepsTaken = i;
            _time = time;
            _interrupted = true;
            return;
        }
    }
    _stepsTaken = std::max(_stepsTaken, _stepCount);
    _time = time;
}

void Simulation::advance(std::size_t steps) {
    KOPPLA_ASSERT(_initialized);
    const double dt = _settings.timestep;
    for (std::size_t k = 0; k < steps; ++k) {
        _time += dt;
        _model.stepInner(_time);
        ++_stepsTaken;
        logSample();
        if (_stop.requested) break;
    }
}

void Simulation::finalize() {
    auto fin = [&](auto&& self, System& s) -> void {
        for (Component* c : s._initOrder) {
            if (auto* sub = dynamic_cast<System*>(c)) self(self, *sub);
            else c->finalize();
        }
    };
    fin(fin, _model);
}

void Simulation::simulate(const ProgressCallback& progress) {
    initialize();
    run(progress);
    finalize();
}

std::vector<double> Simulation::series(const LoggedVariable& variable) const {
    std::vector<double> out(_logCount);
    for (std::size_t i = 0; i < _logCount; ++i) out[i] = loggedValue(i, variable.offset);
    return out;
}

const LoggedVariable* Simulation::findVariable(std::string_view fullName) const {
    for (const auto& v : _variables)
        if (v.name == fullName) return &v;
    return nullptr;
}

} // namespace koppla::tlm
