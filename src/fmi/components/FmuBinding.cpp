#include "fmi/components/FmuBinding.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <set>

namespace koppla::fmi {

namespace {

[[noreturn]] void fail(const tlm::Component& owner, const std::string& message) {
    throw Error(
        fmt::format("component '{}' ({}): {}", owner.fullName(), owner.typeName(), message));
}

// Hopsan's toValidHopsanVarName: every character but [A-Za-z0-9_] becomes '_'.
std::string validName(std::string_view name) {
    std::string out(name);
    for (char& ch : out)
        if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
              ch == '_'))
            ch = '_';
    return out;
}

std::vector<std::string> split(std::string_view text, char separator) {
    std::vector<std::string> parts;
    std::string current;
    for (const char ch : text) {
        if (ch == separator) {
            parts.push_back(current);
            current.clear();
        } else if (ch != ' ' && ch != '\t' && ch != '\n' && ch != '\r') {
            current += ch;
        }
    }
    parts.push_back(current);
    return parts;
}

// c and Zc of a power node travel into the FMU; everything else comes out (Hopsan: TLMType).
bool isWaveOrImpedance(const tlm::NodeTypeInfo& info, std::size_t v) {
    return int(v) == info.wave || int(v) == info.wave + 1;
}

bool isNumeric(VariableType t) {
    return t == VariableType::Real || t == VariableType::Integer || t == VariableType::Boolean;
}

} // namespace

void FmuBinding::configure(tlm::Configurator& c, const tlm::ComponentSpec& spec, bool powerPorts) {
    _powerPorts = powerPorts;
    c.filePath("path", "Path to the functional mockup unit (FMU)", _path);
    if (powerPorts)
        c.constant("portspecs",
                   "TLM ports: NodeType[:Name],var,...;... (one variable per node "
                   "variable, in node order)",
                   "", _portSpecs);
    c.constant("tol", "Relative tolerance (fmi2SetupExperiment)", "", 1e-4, _tolerance);
    c.constant("loggingOn", "Enable FMU logging", "", false, _loggingOn);
    c.constant("reinstantiate", "Hopsan setting; koppla makes a new instance for every simulation",
               "", false, _reinstantiate);
    c.constant("visibleOutputs", "Hopsan GUI setting (ignored)", "", _visibleOutputs);
    _basePorts = spec.ports.size();
    _baseParameters = spec.parameters.size();
}

std::vector<FmuBinding::PowerPort> FmuBinding::parsePortSpecs(const tlm::Component& owner) const {
    std::vector<PowerPort> ports;
    if (!_powerPorts) return ports;
    std::set<std::string> used;
    for (const std::string& spec : split(_portSpecs, ';')) {
        if (spec.empty()) continue;
        const auto fields = split(spec, ',');
        std::string typeName = fields[0], portName = fmt::format("P{}", ports.size() + 1);
        if (const auto colon = typeName.find(':'); colon != std::string::npos) {
            portName = typeName.substr(colon + 1);
            typeName = typeName.substr(0, colon);
        }
        const auto type = tlm::nodeTypeFromHopsanName(typeName);
        if (!type || (*type != tlm::NodeType::Hydraulic && *type != tlm::NodeType::Mechanic))
            fail(owner, fmt::format("portspecs: unsupported node type '{}' (NodeHydraulic or "
                                    "NodeMechanic)",
                                    typeName));
        if (validName(portName) != portName || portName.empty())
            fail(owner, fmt::format("portspecs: illegal port name '{}'", portName));
        const auto& info = tlm::nodeTypeInfo(*type);
        if (fields.size() - 1 != info.size())
            fail(owner, fmt::format("portspecs: port '{}' ({}) needs {} variables, one per node "
                                    "variable (an empty one leaves it unmapped), got {}",
                                    portName, typeName, info.size(), fields.size() - 1));
        PowerPort port{portName, *type, {fields.begin() + 1, fields.end()}};
        for (const auto& v : port.variables) {
            if (v.empty()) continue;
            if (!_fmu->modelDescription().find(v))
                fail(owner, fmt::format("portspecs: port '{}': the FMU {} has no variable '{}'",
                                        portName, _path, v));
            if (!used.insert(v).second)
                fail(owner, fmt::format("portspecs: variable '{}' is used more than once", v));
        }
        ports.push_back(std::move(port));
    }
    return ports;
}

void FmuBinding::reconfigure(tlm::Component& owner) {
    auto& spec = owner.spec();
    spec.ports.erase(spec.ports.begin() + long(_basePorts), spec.ports.end());
    spec.parameters.erase(spec.parameters.begin() + long(_baseParameters), spec.parameters.end());
    _instance.reset();
    _fmu.reset();
    _signalIns.clear();
    _signalOuts.clear();
    _hydraulic.clear();
    _mechanic.clear();
    _portTypes.clear();
    _portSlot.clear();
    _reals.clear();
    _integers.clear();
    _booleans.clear();
    _texts.clear();
    _parameters.clear();
    _inputs.clear();
    _outputs.clear();
    _realInVr.clear();
    _realOutVr.clear();
    if (_path.empty()) return;
    try {
        _fmu.emplace(_path);
    } catch (const Error& e) {
        fail(owner, e.what());
    }
    auto ports = parsePortSpecs(owner);
    for (const PowerPort& port : ports) {
        const auto& info = tlm::nodeTypeInfo(port.type);
        std::vector<std::string> unmapped;
        for (std::size_t v = 0; v < port.variables.size(); ++v)
            if (port.variables[v].empty()) unmapped.emplace_back(info.variables[v].symbol);
        if (!unmapped.empty())
            owner.warn(fmt::format(
                "portspecs: port '{}' leaves {} unmapped; Hopsan's FMIWrapperQ refuses this model "
                "(it needs a distinct FMU variable for every node variable; koppla's exported "
                "FMUs offer them all)",
                port.name, fmt::join(unmapped, ", ")));
    }
    declareVariables(owner, std::move(ports));
}

void FmuBinding::declareVariables(tlm::Component& owner, const std::vector<PowerPort>& ports) {
    tlm::ComponentSpec& spec = owner.spec();
    tlm::Configurator c(spec);
    const ModelDescription& md = _fmu->modelDescription();
    std::set<std::string> used;
    auto claim = [&](const std::string& name, const ScalarVariable& sv) {
        if (spec.findPort(name) || spec.findParameter(name))
            fail(owner, fmt::format("FMU variable '{}' would be the port or parameter '{}', which "
                                    "already exists",
                                    sv.name, name));
    };

    for (std::size_t k = 0; k < ports.size(); ++k) {
        const PowerPort& port = ports[k];
        if (spec.findPort(port.name) || spec.findParameter(port.name))
            fail(owner, fmt::format("portspecs: port name '{}' is already taken", port.name));
        _portTypes.push_back(port.type);
        if (port.type == tlm::NodeType::Hydraulic) {
            _portSlot.push_back(_hydraulic.size());
            c.powerPort(port.name, _hydraulic.emplace_back(), "TLM port of the FMU");
        } else {
            _portSlot.push_back(_mechanic.size());
            c.powerPort(port.name, _mechanic.emplace_back(), "TLM port of the FMU");
        }
        const auto& info = tlm::nodeTypeInfo(port.type);
        for (std::size_t v = 0; v < port.variables.size(); ++v) {
            if (port.variables[v].empty()) continue;
            const ScalarVariable& sv = *md.find(port.variables[v]);
            used.insert(sv.name);
            const bool in = isWaveOrImpedance(info, v);
            const Causality causality = sv.effectiveCausality();
            const bool ok = sv.type == VariableType::Real &&
                            (in ? causality == Causality::Input
                                : causality == Causality::Output || causality == Causality::Local);
            if (!ok)
                fail(owner,
                     fmt::format("portspecs: port '{}': {} must be a Real FMU {} ('{}' is "
                                 "a {} {})",
                                 port.name, info.variables[v].symbol, in ? "input" : "output",
                                 sv.name, toString(sv.type), toString(causality)));
            Exchange e{sv.valueReference, sv.type, nullptr, k, v, nullptr, nullptr};
            (in ? _inputs : _outputs).push_back(e);
        }
    }

    for (const ScalarVariable& sv : md.modelVariables) {
        if (used.count(sv.name)) continue;
        const std::string name = validName(sv.name);
        const Causality causality = sv.effectiveCausality();
        const double start = sv.start && sv.type != VariableType::String ? sv.startReal() : 0.0;
        if ((causality == Causality::Input && isNumeric(sv.type)) ||
            ((causality == Causality::Output || causality == Causality::Local) &&
             isNumeric(sv.type))) {
            claim(name, sv);
            Exchange e{sv.valueReference, sv.type, nullptr, 0, 0, nullptr, nullptr};
            if (causality == Causality::Input) {
                e.in = &_signalIns.emplace_back();
                c.input(name, sv.description, sv.unit, start, *e.in);
                _inputs.push_back(e);
            } else {
                e.out = &_signalOuts.emplace_back();
                c.output(name, sv.description, sv.unit, *e.out, start);
                _outputs.push_back(e);
            }
        } else if (causality == Causality::Parameter) {
            claim(name, sv);
            switch (sv.type) {
            case VariableType::Real:
                _parameters.push_back({&sv, _reals.size()});
                c.constant(name, sv.description, sv.unit, start, _reals.emplace_back(start));
                break;
            case VariableType::Integer:
            case VariableType::Enumeration:
                _parameters.push_back({&sv, _integers.size()});
                c.constant(name, sv.description, sv.unit, int(start),
                           _integers.emplace_back(int(start)));
                break;
            case VariableType::Boolean:
                _parameters.push_back({&sv, _booleans.size()});
                c.constant(name, sv.description, sv.unit, start != 0.0,
                           _booleans.emplace_back(start != 0.0));
                break;
            case VariableType::String:
                _parameters.push_back({&sv, _texts.size()});
                c.constant(name, sv.description, sv.start.value_or(""),
                           _texts.emplace_back(sv.start.value_or("")));
                break;
            }
        }
        // Independent and calculated parameters have no place in a system model.
    }

    for (const Exchange& e : _inputs)
        if (e.type == VariableType::Real) _realInVr.push_back(e.vr);
    for (const Exchange& e : _outputs)
        if (e.type == VariableType::Real) _realOutVr.push_back(e.vr);
    _realIn.assign(_realInVr.size(), 0.0);
    _realOut.assign(_realOutVr.size(), 0.0);
}

void FmuBinding::initialize(const tlm::Component& owner, double startTime, double stopTime) {
    if (!_fmu) fail(owner, "parameter 'path' names no FMU");
    try {
        InstanceOptions io;
        io.loggingOn = _loggingOn;
        _instance.emplace(_fmu->instantiate(owner.fullName(), io));
        _instance->setupExperiment(startTime, stopTime, _tolerance);
        // Parameters are set before initialization mode (initial="exact", any variability).
        for (const Parameter& p : _parameters) {
            const fmi2ValueReference vr = p.variable->valueReference;
            switch (p.variable->type) {
            case VariableType::Real:
                _instance->setReal(vr, _reals[p.slot]);
                break;
            case VariableType::Integer:
            case VariableType::Enumeration:
                _instance->setInteger(vr, _integers[p.slot]);
                break;
            case VariableType::Boolean:
                _instance->setBoolean(vr, _booleans[p.slot]);
                break;
            case VariableType::String:
                _instance->setString(vr, _texts[p.slot]);
                break;
            }
        }
        _instance->enterInitializationMode();
        // The node of every mapped power-port variable, now that the model is bound.
        for (auto* list : {&_inputs, &_outputs})
            for (Exchange& e : *list) {
                if (e.in || e.out) continue;
                double* base = _portTypes[e.port] == tlm::NodeType::Hydraulic
                                   ? _hydraulic[_portSlot[e.port]].d
                                   : _mechanic[_portSlot[e.port]].d;
                e.node = base + e.variable;
            }
        exchangeInputs();
        _instance->exitInitializationMode();
        exchangeOutputs();
    } catch (const Error& e) {
        _instance.reset();
        fail(owner, e.what());
    }
}

void FmuBinding::exchangeInputs() {
    std::size_t r = 0;
    for (const Exchange& e : _inputs) {
        const double value = e.in ? e.in->get() : *e.node;
        switch (e.type) {
        case VariableType::Real:
            _realIn[r++] = value;
            break;
        case VariableType::Boolean:
            _instance->setBoolean(e.vr, value > 0.5);
            break;
        default:
            _instance->setInteger(e.vr, int(std::lround(value)));
            break;
        }
    }
    if (!_realInVr.empty()) _instance->setReal(_realInVr, _realIn);
}

void FmuBinding::exchangeOutputs() {
    if (!_realOutVr.empty()) _instance->getReal(_realOutVr, _realOut);
    std::size_t r = 0;
    for (const Exchange& e : _outputs) {
        double value = 0.0;
        switch (e.type) {
        case VariableType::Real:
            value = _realOut[r++];
            break;
        case VariableType::Boolean:
            value = _instance->getBoolean(e.vr) ? 1.0 : 0.0;
            break;
        default:
            value = double(_instance->getInteger(e.vr));
            break;
        }
        if (e.out)
            e.out->set(value);
        else
            *e.node = value;
    }
}

void FmuBinding::step(const tlm::Component& owner, double time, double dt) {
    try {
        exchangeInputs();
        if (!_instance->doStep(time, dt))
            fail(owner, fmt::format("fmi2DoStep({}, {}) returned fmi2Discard", time, dt));
        exchangeOutputs();
    } catch (const Error& e) {
        if (std::string_view(e.what()).rfind("component '", 0) == 0) throw;
        fail(owner, e.what());
    }
}

void FmuBinding::finalize() {
    if (_instance && _instance->state() == InstanceState::StepComplete) {
        try {
            _instance->terminate();
        } catch (const Error&) {
        }
    }
    _instance.reset();
}

} // namespace koppla::fmi
