// Gmsh's C++ API (gmsh.h of Gmsh 4.8, Debian's libgmsh-dev). The only file that includes it.
// Facts used (gmsh.h's comments and tests here): initialize() sets General.Terminal = 1 and
// General.AbortOnError = 2 (errors throw); API errors throw an object that is not always a
// std::exception, with the message in logger::getLastError; the ONELAB database outlives
// finalize(), so each read clears it; opening a missing file is not an error.

#include "gmsh/GmshReader.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>
#include <gmsh.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <mutex>

namespace koppla::gmsh {

namespace {

// One Gmsh model at a time in the process.
std::mutex& gmshMutex() {
    static std::mutex m;
    return m;
}

// Gmsh's lifetime for one read: silent, logging into a buffer, a clean ONELAB database.
class Session {
  public:
    explicit Session(const std::filesystem::path& path) : _path(path) {
        ::gmsh::initialize(0, nullptr, false);
        try {
            ::gmsh::option::setNumber("General.Terminal", 0);
            ::gmsh::option::setNumber("General.Verbosity", 2); // errors and warnings
            ::gmsh::logger::start();
            ::gmsh::onelab::clear();
        } catch (...) {
            ::gmsh::finalize();
            throw;
        }
    }
    ~Session() {
        try {
            ::gmsh::logger::stop();
            ::gmsh::finalize();
        } catch (...) { // nothing to do about it, and a destructor must not throw
        }
    }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Runs a Gmsh call; an exception or an "Error:" line in the log becomes a koppla::Error
    // "<file>: Gmsh could not <what>: <Gmsh's messages>".
    template <class F>
    void run(std::string_view what, F&& call) {
        bool thrown = false;
        std::string exceptionText;
        try {
            call();
        } catch (const Error&) {
            throw;
        } catch (const std::exception& e) {
            thrown = true;
            exceptionText = e.what();
        } catch (...) {
            thrown = true;
        }
        std::vector<std::string> errors = takeErrors();
        if (!thrown && errors.empty()) return;
        if (errors.empty()) {
            std::string last;
            try {
                ::gmsh::logger::getLastError(last);
            } catch (...) {
            }
            errors.push_back(!last.empty()            ? last
                             : !exceptionText.empty() ? exceptionText
                                                      : "unknown error");
        }
        throw Error(fmt::format("{}: Gmsh could not {}: {}", _path.string(), what,
                                fmt::join(errors, "; ")));
    }

    std::vector<std::string> warnings() const { return _warnings; }

  private:
    // The log since the last call, split into errors (returned) and warnings (kept).
    std::vector<std::string> takeErrors() {
        std::vector<std::string> log;
        try {
            ::gmsh::logger::get(log);
            ::gmsh::logger::stop(); // stop() clears the buffer; start again for the next step
            ::gmsh::logger::start();
        } catch (...) {
        }
        std::vector<std::string> errors;
        for (const auto& line : log) {
            if (line.rfind("Error: ", 0) == 0)
                errors.push_back(line.substr(7));
            else if (line.rfind("Warning: ", 0) == 0)
                _warnings.push_back(line.substr(9));
        }
        return errors;
    }

    std::filesystem::path _path;
    std::vector<std::string> _warnings;
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// The ONELAB name of a --set NAME: "Parameters/NAME", or NAME itself if it has a path.
std::string onelabName(const std::string& name) {
    return name.find('/') == std::string::npos ? "Parameters/" + name : name;
}

// Whether the parsed .geo declared the ONELAB number `name` (DefineConstant makes Gmsh a client
// of the parameter; one that was only set from here has no client).
bool definedByGeo(const std::string& name) {
    std::string json;
    ::gmsh::onelab::get(json, name);
    if (json.empty()) return false;
    // One parameter comes as its object; a list as {"onelab": {"parameters": [...]}}.
    const auto j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return false;
    const auto declared = [&](const nlohmann::json& p) {
        return p.is_object() && p.value("name", "") == name && p.contains("clients") &&
               !p["clients"].empty();
    };
    if (declared(j)) return true;
    if (j.contains("onelab") && j["onelab"].is_object())
        for (const auto& p : j["onelab"].value("parameters", nlohmann::json::array()))
            if (declared(p)) return true;
    return false;
}

// The numbers the .geo declared under Parameters/ (for the message about an unknown --set).
std::vector<std::string> declaredParameters() {
    std::vector<std::string> names, out;
    ::gmsh::onelab::getNames(names, "Parameters/.*");
    for (const auto& n : names)
        if (definedByGeo(n)) out.push_back(n.substr(std::string_view("Parameters/").size()));
    return out;
}

void copyGroups(GmshMesh& mesh) {
    ::gmsh::vectorpair dimTags;
    ::gmsh::model::getPhysicalGroups(dimTags);
    std::sort(dimTags.begin(), dimTags.end());
    for (const auto& [dim, tag] : dimTags) {
        PhysicalGroup g;
        g.dim = dim;
        g.tag = tag;
        ::gmsh::model::getPhysicalName(dim, tag, g.name);
        ::gmsh::model::getEntitiesForPhysicalGroup(dim, tag, g.entities);
        for (const int entity : g.entities) {
            std::vector<int> types;
            std::vector<std::vector<std::size_t>> tags, nodes;
            ::gmsh::model::mesh::getElements(types, tags, nodes, dim, entity);
            for (std::size_t k = 0; k < types.size(); ++k) {
                ElementBlock b;
                b.entity = entity;
                b.type = types[k];
                int elementDim = 0, order = 0, primary = 0;
                std::vector<double> local;
                ::gmsh::model::mesh::getElementProperties(types[k], b.typeName, elementDim, order,
                                                          b.nodesPerElement, local, primary);
                b.tags = std::move(tags[k]);
                b.nodes = std::move(nodes[k]);
                g.blocks.push_back(std::move(b));
            }
        }
        mesh.groups.push_back(std::move(g));
    }
    std::vector<std::size_t> tags;
    std::vector<double> x, uvw;
    ::gmsh::model::mesh::getNodes(tags, x, uvw, -1, -1, false, false);
    mesh.nodes.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i)
        mesh.nodes.emplace(tags[i], std::array<double, 3>{x[3 * i], x[3 * i + 1], x[3 * i + 2]});
}

} // namespace

std::pair<std::string, double> parseParameter(const std::string& text) {
    const auto eq = text.find('=');
    KOPPLA_CHECK(eq != std::string::npos && eq > 0 && eq + 1 < text.size(),
                 "--set '{}': expected NAME=VALUE", text);
    const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    KOPPLA_CHECK(ec == std::errc() && end == value.data() + value.size() && std::isfinite(v),
                 "--set '{}': '{}' is not a number", text, value);
    return {name, v};
}

GmshMesh readGmsh(const std::filesystem::path& path, const ReadOptions& options) {
    std::error_code ec;
    KOPPLA_CHECK(std::filesystem::is_regular_file(path, ec), "{}: no such file", path.string());
    const std::string ext = lower(path.extension().string());
    KOPPLA_CHECK(ext == ".geo" || ext == ".msh",
                 "{}: expected a Gmsh .geo or .msh file (by its extension)", path.string());
    const bool geo = ext == ".geo";
    KOPPLA_CHECK(geo || options.parameters.empty(),
                 "{}: --set applies to .geo files (a .msh is already meshed)", path.string());
    KOPPLA_CHECK(geo || !options.sizeFactor,
                 "{}: --size-factor applies to .geo files (a .msh is already meshed)",
                 path.string());
    KOPPLA_CHECK(!options.sizeFactor ||
                     (std::isfinite(*options.sizeFactor) && *options.sizeFactor > 0.0),
                 "--size-factor: expected a positive number");

    const std::lock_guard lock(gmshMutex());
    GmshMesh mesh;
    mesh.source = path;
    std::optional<Session> session;
    try {
        session.emplace(path);
    } catch (...) {
        throw Error(fmt::format("{}: Gmsh could not be initialized", path.string()));
    }
    Session& s = *session;
    s.run("set the parameters", [&] {
        for (const auto& [name, value] : options.parameters)
            ::gmsh::onelab::setNumber(onelabName(name), {value});
    });
    s.run(geo ? "read the .geo file" : "read the .msh file", [&] { ::gmsh::open(path.string()); });
    if (geo) {
        for (const auto& parameter : options.parameters) {
            const std::string& name = parameter.first;
            bool defined = false;
            s.run("check the parameters", [&] { defined = definedByGeo(onelabName(name)); });
            if (!defined) {
                std::vector<std::string> known;
                s.run("list the parameters", [&] { known = declaredParameters(); });
                throw Error(fmt::format(
                    "{}: --set {}: the .geo defines no parameter {} (DefineConstant[ {} = {{value, "
                    "Name \"{}\"}} ]); it defines {}",
                    path.string(), name, name, name, onelabName(name),
                    known.empty() ? "none" : fmt::format("{}", fmt::join(known, ", "))));
            }
        }
        s.run("set Mesh.MeshSizeFactor", [&] {
            if (options.sizeFactor)
                ::gmsh::option::setNumber("Mesh.MeshSizeFactor", *options.sizeFactor);
        });
        s.run("mesh the model in 3D", [] { ::gmsh::model::mesh::generate(3); });
    }
    s.run("return the mesh", [&] { copyGroups(mesh); });
    mesh.warnings = s.warnings();
    return mesh;
}

} // namespace koppla::gmsh
