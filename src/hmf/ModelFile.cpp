#include "hmf/ModelFile.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "hmf/Expression.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <set>

namespace koppla::hmf {

namespace {

struct Source {
    std::filesystem::path path;
    std::string text;
    pugi::xml_document doc;

    std::size_t lineOf(const pugi::xml_node& node) const {
        const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(node.offset_debug(), 0));
        return 1 + std::size_t(std::count(text.begin(), text.begin() + long(std::min(offset, text.size())), '\n'));
    }
    std::string where(const pugi::xml_node& node) const {
        return fmt::format("{}:{}", path.string(), lineOf(node));
    }
};

void loadSource(Source& src, const std::filesystem::path& path) {
    src.path = path;
    src.text = readTextFile(path);
    const auto result = src.doc.load_buffer(src.text.data(), src.text.size(),
                                            pugi::parse_default, pugi::encoding_utf8);
    if (!result) {
        const std::size_t line =
            1 + std::size_t(std::count(src.text.begin(),
                                       src.text.begin() + long(std::min<std::size_t>(std::size_t(std::max<std::ptrdiff_t>(result.offset, 0)), src.text.size())),
                                       '\n'));
        throw Error(fmt::format("{}:{}: malformed XML: {}", path.string(), line, result.description()));
    }
}

bool readBool(const pugi::xml_node& node, const char* name, bool fallback) {
    const auto attr = node.attribute(name);
    if (!attr) return fallback;
    const std::string v = attr.value();
    return v == "true" || v == "1";
}

// Parameters of one system, evaluated lazily so that they may refer to each other in any order.
class Scope {
public:
    Scope(const Scope* parent, std::string context) : _parent(parent), _context(std::move(context)) {}

    void add(SystemParameter p) { _params.push_back(std::move(p)); }
    std::vector<SystemParameter>& parameters() { return _params; }

    std::optional<double> lookup(std::string_view name) const {
        for (std::size_t i = 0; i < _params.size(); ++i)
            if (_params[i].name == name) return evaluateAt(i);
        return _parent ? _parent->lookup(name) : std::nullopt;
    }
    const SystemParameter* find(std::string_view name) const {
        for (const auto& p : _params)
            if (p.name == name) return &p;
        return _parent ? _parent->find(name) : nullptr;
    }
    void evaluateAll() {
        for (std::size_t i = 0; i < _params.size(); ++i)
            if (_params[i].type != "string") _params[i].value = evaluateAt(i);
    }

private:
    double evaluateAt(std::size_t i) const {
        const SystemParameter& p = _params[i];
        if (p.type == "bool" && (p.expression == "true" || p.expression == "false"))
            return p.expression == "true" ? 1.0 : 0.0;
        KOPPLA_CHECK(!_evaluating.count(i), "{}: system parameter '{}' refers to itself", _context, p.name);
        _evaluating.insert(i);
        try {
            const double v = evaluate(
                p.expression, [this](std::string_view n) { return lookup(n); },
                fmt::format("{}: system parameter '{}'", _context, p.name));
            _evaluating.erase(i);
            return v;
        } catch (...) {
            _evaluating.erase(i);
            throw;
        }
    }

    const Scope* _parent;
    std::string _context;
    std::vector<SystemParameter> _params;
    mutable std::set<std::size_t> _evaluating;
};

struct Loader {
    const tlm::Registry& registry;
    const LoadOptions& options;
    ModelFile& model;
    std::vector<std::unique_ptr<Source>> sources; // keeps external files alive
    std::vector<std::unique_ptr<Scope>> scopes;
    // Subsystems nest by recursion: this deep at most, and no external model inside itself.
    static constexpr int kMaxDepth = 64;
    int depth = 0;
    std::vector<std::filesystem::path> externalChain; // the external models being read, outermost first

    Scope& readParameters(const Source& src, const pugi::xml_node& sysNode, const Scope* parent,
                          const std::string& context) {
        scopes.push_back(std::make_unique<Scope>(parent, context));
        Scope& scope = *scopes.back();
        for (auto p : sysNode.child("parameters").children("parameter")) {
            SystemParameter sp;
            sp.name = p.attribute("name").value();
            sp.expression = p.attribute("value").value();
            sp.type = p.attribute("type").as_string("double");
            sp.unit = p.attribute("unit").as_string(p.attribute("quantity").value());
            sp.description = p.attribute("description").value();
            KOPPLA_CHECK(!sp.name.empty(), "{}: a system parameter without a name", src.where(p));
            scope.add(std::move(sp));
        }
        return scope;
    }

    void readComponent(const Source& src, const pugi::xml_node& node, tlm::System& system, const Scope& scope) {
        const std::string type = node.attribute("typename").value();
        const std::string name = node.attribute("name").as_string(type.c_str());
        std::unique_ptr<tlm::Component> component;
        try {
            component = registry.create(type, name);
        } catch (const Error& e) {
            throw Error(fmt::format("{}: {}", src.where(node), e.what()));
        }
        if (const tlm::ComponentEntry* entry = registry.find(type); entry && !entry->warning.empty())
            options.logger.warning(
                fmt::format("component '{}' ({}): {}", name, type, entry->warning));
        component->setDisabled(readBool(node, "disabled", false));
        tlm::Component& c = system.add(std::move(component));
        for (auto p : node.child("parameters").children("parameter")) {
            std::string key = p.attribute("name").value();
            const std::string value = p.attribute("value").value();
            const std::string ptype = p.attribute("type").as_string("double");
            // A parameter the component does not have (a model saved by another Hopsan version,
            // a component whose parameters changed): Hopsan warns ("Failed to set parameter")
            // and runs the model, so koppla does too. A --set of an unknown name is an error.
            if (!c.hasValue(key) && !c.hasValue(key + "#Value")) {
                options.logger.warning(fmt::format(
                    "{}: component '{}' ({}): no parameter '{}'; ignored, as Hopsan does",
                    src.where(p), c.fullName(), c.typeName(), key));
                continue;
            }
            try {
                applyValue(c, key, value, ptype, scope, src.path.parent_path());
            } catch (const Error& e) {
                throw Error(fmt::format("{}: {}", src.where(p), e.what()));
            }
            for (const std::string& w : c.takeWarnings())
                options.logger.warning(fmt::format("{}: component '{}' ({}): {}", src.where(p),
                                                   c.fullName(), c.typeName(), w));
        }
    }

    // Sets one component value from its model-file text.
    // `directory`: that of the model file the value is written in (file paths are relative to
    // it); empty for --set values (relative to the working directory).
    void applyValue(tlm::Component& c, std::string key, const std::string& value,
                    const std::string& type, const Scope& scope,
                    const std::filesystem::path& directory = {}) {
        // Older files name input constants without "#Value" (Hopsan updates them the same way).
        if (!c.hasValue(key) && key.find('#') == std::string::npos && c.hasValue(key + "#Value"))
            key += "#Value";
        if (!c.hasValue(key))
            throw Error(fmt::format("component '{}' ({}): no parameter '{}'", c.fullName(),
                                    c.typeName(), key));
        if (c.textValue(key)) {
            const tlm::ParameterSpec* spec = c.spec().findParameter(key);
            const bool relativeFile = spec && spec->unit == tlm::kFilePathUnit && !value.empty() &&
                                      !directory.empty() &&
                                      std::filesystem::path(value).is_relative();
            c.setText(key, relativeFile ? (directory / value).lexically_normal().string() : value);
            return;
        }
        double number = 0.0;
        if (type == "bool" && (value == "true" || value == "false")) number = value == "true";
        else
            number = evaluate(
                value,
                [&](std::string_view n) -> std::optional<double> {
                    if (n.substr(0, 5) == "self.") return c.numberValue(n.substr(5));
                    if (auto v = scope.lookup(n)) return v;
                    return c.numberValue(n);
                },
                fmt::format("component '{}' parameter '{}'", c.fullName(), key));
        if (!c.setValue(key, number))
            options.logger.warning(fmt::format("component '{}' ({}): start value '{}' is set by the "
                                               "component itself; the model's value is ignored",
                                               c.fullName(), c.typeName(), key));
    }

    void readSystem(const Source& src, const pugi::xml_node& sysNode, tlm::System& system,
                    const Scope* parentScope, bool topLevel) {
        KOPPLA_CHECK(depth < kMaxDepth, "{}: system '{}': subsystems nested more than {} deep",
                     src.where(sysNode), system.fullName(), kMaxDepth);
        struct Deeper {
            int& d;
            ~Deeper() { --d; }
        } deeper{++depth};
        const std::string context = fmt::format("{}: system '{}'", src.path.string(), system.fullName());
        Scope& scope = readParameters(src, sysNode, parentScope, context);
        if (topLevel) applySystemOverrides(scope);
        scope.evaluateAll();
        if (topLevel) model.parameters = scope.parameters();

        const auto simTime = sysNode.child("simulationtime");
        if (!topLevel && simTime) {
            system.setInheritTimestep(readBool(simTime, "inherit_timestep", true));
            system.setDesiredTimestep(simTime.attribute("timestep").as_double(0.0));
        }

        for (auto obj : sysNode.child("objects").children()) {
            const std::string_view kind = obj.name();
            if (kind == "component") {
                readComponent(src, obj, system, scope);
            } else if (kind == "system") {
                const std::string name = obj.attribute("name").value();
                tlm::System* sub = nullptr;
                try {
                    sub = &system.addSubsystem(name);
                } catch (const Error& e) {
                    throw Error(fmt::format("{}: {}", src.where(obj), e.what()));
                }
                sub->setDisabled(readBool(obj, "disabled", false));
                if (obj.attribute("external_path")) {
                    auto ext = std::make_unique<Source>();
                    const auto extPath = src.path.parent_path() / obj.attribute("external_path").value();
                    std::error_code ec;
                    const auto canonical = std::filesystem::weakly_canonical(extPath, ec);
                    const auto& key = ec ? extPath : canonical;
                    const auto top = std::filesystem::weakly_canonical(model.path, ec);
                    KOPPLA_CHECK(std::find(externalChain.begin(), externalChain.end(), key) ==
                                         externalChain.end() && key != top,
                                 "{}: subsystem '{}': the external model {} contains itself (a cycle "
                                 "of external_path)",
                                 src.where(obj), name, extPath.string());
                    KOPPLA_CHECK(std::filesystem::is_regular_file(extPath, ec),
                                 "{}: subsystem '{}': the external model {} is not a file",
                                 src.where(obj), name, extPath.string());
                    loadSource(*ext, extPath);
                    const auto extSys = ext->doc.child("hopsanmodelfile").child("system");
                    KOPPLA_CHECK(extSys, "{}: no <system> in the external model", extPath.string());
                    sources.push_back(std::move(ext));
                    externalChain.push_back(key);
                    readSystem(*sources.back(), extSys, *sub, &scope, false);
                    externalChain.pop_back();
                } else {
                    readSystem(src, obj, *sub, &scope, false);
                }
            } else if (kind == "systemport") {
                try {
                    system.addSystemPort(obj.attribute("name").value());
                } catch (const Error& e) {
                    throw Error(fmt::format("{}: {}", src.where(obj), e.what()));
                }
            }
            // textboxwidget and other GUI objects carry no simulation meaning.
        }
        for (auto conn : sysNode.child("connections").children("connect")) {
            try {
                system.connect(conn.attribute("startcomponent").value(), conn.attribute("startport").value(),
                               conn.attribute("endcomponent").value(), conn.attribute("endport").value());
            } catch (const Error& e) {
                throw Error(fmt::format("{}: {}", src.where(conn), e.what()));
            }
        }
        for (auto alias : sysNode.child("aliases").children("alias")) {
            const std::string prefix = topLevel ? "" : system.fullName() + "$";
            model.aliases[alias.attribute("name").value()] =
                prefix + alias.child("fullname").text().as_string();
        }
    }

    void applySystemOverrides(Scope& scope) {
        for (const auto& override : options.overrides) {
            // Not a structured binding: the lambda captures the name (clang before 16 cannot).
            const std::string& name = override.first;
            const std::string& value = override.second;
            if (name.find('#') != std::string::npos) continue; // component values: after loading
            auto& params = scope.parameters();
            auto it = std::find_if(params.begin(), params.end(),
                                   [&](const SystemParameter& p) { return p.name == name; });
            KOPPLA_CHECK(it != params.end(), "--set {}: the model has no system parameter '{}'", name, name);
            it->expression = value;
        }
    }

    void applyComponentOverrides() {
        for (const auto& [name, value] : options.overrides) {
            const auto hash = name.find('#');
            if (hash == std::string::npos) continue;
            std::string path = name.substr(0, hash);
            const std::string key = name.substr(hash + 1);
            tlm::System* sys = model.system.get();
            for (auto dollar = path.find('$'); dollar != std::string::npos; dollar = path.find('$')) {
                auto* sub = dynamic_cast<tlm::System*>(sys->find(path.substr(0, dollar)));
                KOPPLA_CHECK(sub, "--set {}: no subsystem '{}'", name, path.substr(0, dollar));
                sys = sub;
                path = path.substr(dollar + 1);
            }
            tlm::Component* c = sys->find(path);
            KOPPLA_CHECK(c, "--set {}: no component '{}'", name, path);
            try {
                applyValue(*c, key, value, "double", *scopes.front());
            } catch (const Error& e) {
                throw Error(fmt::format("--set {}: {}", name, e.what()));
            }
        }
    }
};

// Every component type of the model must be in the library: one error that names all missing
// types (each with its first use), not only the first, so that a user sees at once what a model
// needs.
void checkComponentTypes(const Source& src, const pugi::xml_node& sysNode,
                         const tlm::Registry& registry) {
    std::vector<std::string> missing;
    std::set<std::string> seen;
    std::string first;
    for (const pugi::xpath_node& xp : sysNode.select_nodes(".//component")) {
        const pugi::xml_node node = xp.node();
        const std::string type = node.attribute("typename").value();
        if (type.empty() || registry.find(type) || !seen.insert(type).second) continue;
        const std::string name = node.attribute("name").as_string(type.c_str());
        if (first.empty())
            first = fmt::format("{}: component '{}': unknown component type '{}'", src.where(node),
                                name, type);
        else missing.push_back(fmt::format("'{}' ({}, component '{}')", type, src.where(node), name));
    }
    if (first.empty()) return;
    if (missing.empty()) throw Error(first);
    throw Error(fmt::format("{}; {} more unknown type{}: {}", first, missing.size(),
                            missing.size() == 1 ? "" : "s", fmt::join(missing, ", ")));
}

} // namespace

std::pair<std::string, std::string> parseOverride(std::string_view text) {
    const auto eq = text.find('=');
    KOPPLA_CHECK(eq != std::string_view::npos && eq > 0, "--set '{}': expected NAME=VALUE", text);
    return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

ModelFile loadModel(const std::filesystem::path& path, const LoadOptions& options) {
    ModelFile model;
    model.path = path;
    Loader loader{options.registry ? *options.registry : tlm::defaultRegistry(), options, model, {}, {}, 0, {}};
    loader.sources.push_back(std::make_unique<Source>());
    Source& src = *loader.sources.back();
    loadSource(src, path);

    const auto root = src.doc.child("hopsanmodelfile");
    KOPPLA_CHECK(root, "{}: not a Hopsan model file (no <hopsanmodelfile> root element)", path.string());
    const auto sysNode = root.child("system");
    KOPPLA_CHECK(sysNode, "{}: no <system> element", src.where(root));
    checkComponentTypes(src, sysNode, loader.registry);

    model.system = std::make_unique<tlm::System>();
    model.system->setName(sysNode.attribute("name").as_string("Model"));
    model.system->configureComponent();

    const auto simTime = sysNode.child("simulationtime");
    auto& s = model.settings;
    s.startTime = simTime.attribute("start").as_double(0.0);
    s.stopTime = simTime.attribute("stop").as_double(10.0);
    s.timestep = simTime.attribute("timestep").as_double(1e-3);
    const auto logSettings = sysNode.child("simulationlogsettings");
    s.numSamples = logSettings.attribute("numsamples").as_ullong(2048);
    s.logStartTime = logSettings.attribute("starttime").as_double(s.startTime);
    KOPPLA_CHECK(std::isfinite(s.timestep) && s.timestep > 0.0, "{}: time step must be positive, got '{}'",
                 src.where(simTime), simTime.attribute("timestep").value());
    KOPPLA_CHECK(s.stopTime >= s.startTime, "{}: stop time {} is before start time {}",
                 src.where(simTime), s.stopTime, s.startTime);

    loader.readSystem(src, sysNode, *model.system, nullptr, true);
    loader.applyComponentOverrides();
    return model;
}

} // namespace koppla::hmf
