#include "fmi/export/ModelInterface.hpp"

#include "core/Error.hpp"
#include "tlm/System.hpp"

#include <fmt/format.h>

#include <set>

namespace koppla::fmi {

namespace {

void collect(const tlm::System& system, const std::string& prefix, ModelInterface& out,
             std::vector<std::string>& prefixes) {
    for (const auto& c : system.components()) {
        if (c->disabled()) continue;
        if (const auto* sub = dynamic_cast<const tlm::System*>(c.get())) {
            collect(*sub, prefix + sub->name() + ".", out, prefixes);
        } else if (auto* b = dynamic_cast<tlm::InterfaceComponent*>(c.get())) {
            out.boundaries.push_back(b);
            prefixes.push_back(prefix);
        }
    }
}

VariableType parameterType(const hmf::SystemParameter& p) {
    if (p.type == "integer") return VariableType::Integer;
    if (p.type == "bool") return VariableType::Boolean;
    if (p.type == "string") return VariableType::String;
    return VariableType::Real;
}

} // namespace

ModelInterface describeModelInterface(const hmf::ModelFile& model) {
    ModelInterface mi;
    const std::string where = model.path.string();

    FmuVariable step;
    step.name = std::string(kTimestepName);
    step.role = FmuVariableRole::Timestep;
    step.unit = "s";
    step.description = "Time step of the system model";
    step.start = model.settings.timestep;
    mi.variables.push_back(step);

    std::vector<std::string> prefixes;
    collect(*model.system, "", mi, prefixes);
    KOPPLA_CHECK(!mi.boundaries.empty(),
                 "{}: the model has no interface component (HydraulicInterfaceC/Q, "
                 "MechanicInterfaceC/Q, SignalInputInterface, SignalOutputInterface), so an FMU "
                 "of it would have no inputs or outputs",
                 where);
    for (std::size_t b = 0; b < mi.boundaries.size(); ++b) {
        const tlm::InterfaceComponent& boundary = *mi.boundaries[b];
        const tlm::Component& c = boundary.component();
        const auto& info = tlm::nodeTypeInfo(boundary.interfaceNodeType());
        const bool signal = boundary.interfaceNodeType() == tlm::NodeType::Signal;
        const tlm::PortSpec* port = c.spec().findPort(boundary.interfacePort());
        for (int v = 0; v < int(info.size()); ++v) {
            // Every node variable, the hidden ones (hydraulic T and Qdot) too: Hopsan's
            // FMIWrapperQ maps each of a port's node variables to a distinct FMU variable.
            const auto& vi = info.variables[std::size_t(v)];
            FmuVariable fv;
            // Hopsan: a top-level signal interface is named after its component only.
            fv.name = signal && prefixes[b].empty()
                          ? c.name()
                          : fmt::format("{}{}.{}.{}", prefixes[b], c.name(),
                                        boundary.interfacePort(), vi.symbol);
            const bool input = boundary.isInput(v);
            fv.role = input ? FmuVariableRole::Input : FmuVariableRole::Output;
            fv.unit = signal ? (port ? port->unit : "") : std::string(vi.unit);
            fv.description = fmt::format("{} of {} ({}){}", vi.name, c.fullName(), c.typeName(),
                                         vi.hidden ? "; not modelled, constant" : "");
            // Inputs: the value used until the importer sets one. Outputs: the port's start
            // value (initial="approx"; importers such as fmi4c read an output before the first
            // fmi2GetReal and need one).
            fv.start = input ? boundary.external(v)
                             : (port ? port->startValues[std::size_t(v)] : 0.0);
            fv.boundary = b;
            fv.nodeVariable = v;
            mi.variables.push_back(std::move(fv));
        }
    }

    for (std::size_t i = 0; i < model.parameters.size(); ++i) {
        const auto& p = model.parameters[i];
        KOPPLA_CHECK(p.name != kTimestepName,
                     "{}: system parameter 'timestep' clashes with the FMU's time step parameter "
                     "of that name; rename it",
                     where);
        FmuVariable fv;
        fv.name = p.name;
        fv.role = FmuVariableRole::Parameter;
        fv.type = parameterType(p);
        fv.unit = p.unit;
        fv.description = p.description;
        fv.start = p.value;
        fv.startText = p.expression;
        fv.parameter = i;
        mi.variables.push_back(std::move(fv));
    }

    std::set<std::string> names;
    for (std::size_t vr = 0; vr < mi.variables.size(); ++vr) {
        mi.variables[vr].valueReference = static_cast<std::uint32_t>(vr);
        KOPPLA_CHECK(names.insert(mi.variables[vr].name).second,
                     "{}: two FMU variables would be named '{}' (rename a component or parameter)",
                     where, mi.variables[vr].name);
    }
    return mi;
}

} // namespace koppla::fmi

namespace koppla::fmi {

std::string modelGuid(std::string_view modelText) {
    // Two 64-bit FNV-1a hashes with different offsets (not cryptographic; it only has to change
    // when the text changes).
    auto fnv = [&](std::uint64_t h) {
        for (const char ch : std::string_view("koppla_fmu_runtime 1"))
            h = (h ^ std::uint8_t(ch)) * 0x100000001b3ull;
        for (const char ch : modelText) h = (h ^ std::uint8_t(ch)) * 0x100000001b3ull;
        return h;
    };
    const std::uint64_t a = fnv(0xcbf29ce484222325ull), b = fnv(0x84222325cbf29ce4ull);
    return fmt::format("{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}", a >> 32, (a >> 16) & 0xffff,
                       a & 0xffff, b >> 48, b & 0xffffffffffffull);
}

} // namespace koppla::fmi
