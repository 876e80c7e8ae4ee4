#include "FeCommands.hpp"

#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "dyna/DeckReader.hpp"
#include "dyna/DeckWriter.hpp"
#include "fe/Solver.hpp"
#include "fe/output/ModelCheck.hpp"
#include "fe/output/RunDriver.hpp"
#include "gmsh/GmshReader.hpp"
#include "gmsh/MeshConverter.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <regex>
#include <string>

namespace koppla::app {

namespace {

struct FeOptions {
    std::string deck;
    std::string output = "fe_results";
    std::string json;
    int threads = 1;
    bool reproducible = false;
    bool strict = false;
    bool quiet = false;
    bool verbose = false;
    std::optional<double> endTime;
};

// `fe run` has the reader stop at the first inverted element, with its file and line; `fe check`
// reads it and reports every one.
dyna::DeckResult read(const FeOptions& o, bool checkGeometry) {
    dyna::ReadOptions ro;
    ro.strict = o.strict;
    ro.checkGeometry = checkGeometry;
    ro.logger = stderrLogger(o.verbose);
    return dyna::readDeck(o.deck, ro);
}

std::vector<std::string> unknownKeywords(const dyna::DeckResult& d) {
    std::vector<std::string> out;
    for (const auto& [name, count] : d.unknownKeywords)
        out.push_back(count > 1 ? fmt::format("{} (x{})", name, count) : name);
    return out;
}

// "file:line" of the card of the element with this deck id, if the reader knows it.
std::optional<std::string> elementCard(const dyna::DeckResult& deck, int id) {
    const auto& solids = deck.model.solids;
    for (std::size_t i = 0; i < solids.size() && i < deck.solidLocations.size(); ++i)
        if (solids[i].id == id) return deck.where(deck.solidLocations[i]);
    return std::nullopt;
}

// Errors from the model (solver set-up, instabilities) name the deck: the solver knows ids only.
// A message about an element ("element 20 ...", "*ELEMENT_SOLID 3: ...") gets that element's
// file:line instead.
std::string inDeck(const dyna::DeckResult& deck, const std::string& path, const char* what) {
    static const std::regex kElement(R"((?:element|\*ELEMENT_SOLID) ([0-9]+))");
    std::cmatch m;
    if (std::regex_search(what, m, kElement))
        if (const auto where = elementCard(deck, std::stoi(m[1].str())))
            return fmt::format("{}: {}", *where, what);
    return fmt::format("{}: {}", path, what);
}

int runCommand(const FeOptions& o) {
    catchStopSignals();
    KOPPLA_CHECK(o.threads >= 1, "--threads: expected a positive number, got {}", o.threads);
    KOPPLA_CHECK(!o.endTime || (std::isfinite(*o.endTime) && *o.endTime > 0.0),
                 "--end-time: expected a positive time in s");
    dyna::DeckResult deck = read(o, true);
    if (o.endTime) deck.model.control.endTime = *o.endTime;

    fe::RunOptions ro;
    ro.outputDir = o.output;
    ro.threads = o.threads;
    ro.balance = !o.reproducible;
    ro.logger = stderrLogger(o.verbose);
    for (const auto& f : deck.files) ro.inputFiles.push_back(f.string());
    ro.unknownKeywords = unknownKeywords(deck);
    ro.warnings = deck.warnings;
    ProgressBar bar("fe run");
    ro.progress = [&](double f) { bar.update(f); };
    ro.stopRequested = [] { return stopRequested(); };
    fe::RunSummary s;
    try {
        s = fe::runModel(deck.model, ro);
    } catch (const Error& e) {
        bar.finish();
        throw Error(inDeck(deck, o.deck, e.what()));
    }
    bar.finish();
    const int exit = s.status == "interrupted" ? stopExitCode() : 0;
    if (o.quiet) return exit;
    fmt::print("deck        {}\n", o.deck);
    if (s.status == "interrupted") fmt::print("status      {} (a signal)\n", s.error);
    fmt::print("model       {} nodes, {} elements\n", s.nodes, s.elements);
    fmt::print(
        "run         {:g} s in {} cycles, dt {:.4g} s first, {:.4g} s smallest, {} thread(s)\n",
        s.time, s.cycles, s.dtFirst, s.dtMin, s.threads);
    fmt::print("speed       {:.4g} element-cycles/s ({:.4g} per thread), solver {:.3f} s, {:.3f} s "
               "in all\n",
               s.elementCyclesPerSecond, s.elementCyclesPerSecond / s.threads, s.solverSeconds,
               s.wallSeconds);
    const auto& e = s.energies;
    fmt::print(
        "energies    kinetic {:.6g}, internal {:.6g}, hourglass {:.6g}, contact {:.6g}, damping "
        "{:.6g}, external work {:.6g}, total {:.6g} J\n",
        e.kinetic, e.internal, e.hourglass, e.contact, e.damping, e.externalWork, e.total());
    fmt::print("output      {}: {} files\n", o.output, s.files.size());
    if (!s.unknownKeywords.empty())
        fmt::print("skipped     {}\n", fmt::join(s.unknownKeywords, ", "));
    return exit;
}

const char* kindName(bool rigid) {
    return rigid ? "rigid" : "elastic";
}

int checkCommand(const FeOptions& o) {
    const dyna::DeckResult deck = read(o, false);
    const fe::Model& m = deck.model;
    fe::ModelReport r;
    try {
        r = fe::checkModel(m);
    } catch (const Error& e) {
        throw Error(inDeck(deck, o.deck, e.what()));
    }
    fmt::print("deck        {} ({} file(s))\n", o.deck, deck.files.size());
    if (!m.title.empty()) fmt::print("title       {}\n", m.title);
    fmt::print("model       {} nodes, {} elements ({} hexahedra, {} tetrahedra), {} parts\n",
               r.nodes, r.hexes + r.tets, r.hexes, r.tets, r.parts.size());
    fmt::print("parts\n  {:>6} {:<16} {:>7} {:>7} {:>6} {:>5} {:<8} {:>10} {:>10} {:>6} {:>12}\n",
               "id", "title", "hexes", "tets", "ELFORM", "MID", "material", "rho kg/m3", "E Pa",
               "nu", "mass kg");
    for (const auto& p : r.parts)
        fmt::print(
            "  {:>6} {:<16} {:>7} {:>7} {:>6} {:>5} {:<8} {:>10.5g} {:>10.4g} {:>6.3g} {:>12.6g}\n",
            p.id, p.title.substr(0, 16), p.hexes, p.tets, p.elform, p.material, kindName(p.rigid),
            p.rho, p.E, p.nu, p.mass);
    // A model without deformable elements: its contact springs set the step, or nothing does.
    std::string limit = "element";
    if (r.critical.empty()) {
        double step = 0.0;
        try {
            const fe::Solver solver(m);
            limit = std::string(fe::toString(solver.stepLimit()));
            step = solver.timeStep();
        } catch (const Error& e) {
            throw Error(inDeck(deck, o.deck, e.what()));
        }
        if (limit == "contact")
            fmt::print("time step   {:.6g} s = TSSFAC {:g} x the contact springs' stable step (no "
                       "deformable elements: sqrt(beta m* / k) of the stiffest pair)\n",
                       step, r.tssfac);
        else if (limit == "dtinit")
            fmt::print("time step   {:.6g} s = DTINIT (no deformable elements, no contact)\n",
                       step);
        else
            fmt::print("time step   nothing limits it (no deformable elements, no contact): "
                       "set DTINIT, or couple the model to a system step (koppla cosim)\n");
        if (limit == "target") limit = "none";
        r.timeStep = std::isfinite(step) ? step : 0.0;
    } else {
        fmt::print("time step   {:.6g} s = TSSFAC {:g} x min L/c {:.6g} s\n", r.timeStep, r.tssfac,
                   r.criticalStep);
        fmt::print("  the elements that set it (L: volume / largest face, tetrahedra: smallest "
                   "altitude; c: dilatational wave speed)\n");
        fmt::print("  {:>10} {:>6} {:>12} {:>10} {:>12}\n", "element", "part", "L m", "c m/s",
                   "L/c s");
        for (const auto& c : r.critical)
            fmt::print("  {:>10} {:>6} {:>12.6g} {:>10.6g} {:>12.6g}  {}\n", c.element, c.part,
                       c.length, c.waveSpeed, c.step, elementCard(deck, c.element).value_or(""));
    }
    const auto& q = r.quality;
    fmt::print("quality     aspect ratio (longest / shortest edge): max {:.4g} (element {}), mean "
               "{:.4g}, {} above {:g}\n",
               q.aspectRatioMax, q.aspectRatioWorst, q.aspectRatioMean, q.highAspect,
               fe::kHighAspectRatio);
    fmt::print("            scaled Jacobian (corners): min {:.4g} (element {}), {} below {:g}, {} "
               "inverted{}\n",
               q.scaledJacobianMin, q.scaledJacobianWorst, q.poorJacobian, fe::kPoorScaledJacobian,
               q.inverted,
               q.invertedElements.empty()
                   ? ""
                   : fmt::format(" (elements {})", fmt::join(q.invertedElements, ", ")));
    for (int id : q.invertedElements)
        if (const auto where = elementCard(deck, id))
            fmt::print("            element {} at {}\n", id, *where);
    fmt::print("mass        {:.6g} kg, centre ({:.6g}, {:.6g}, {:.6g}) m\n", r.totalMass,
               r.centre[0], r.centre[1], r.centre[2]);
    if (!r.segmentSets.empty()) {
        fmt::print(
            "segment sets (area, and sum n dA: the areas projected on the yz, zx, xy planes, "
            "signed by the segments' normals)\n  {:>8} {:<20} {:>9} {:>12} {:>12} {:>12} "
            "{:>12}\n",
            "id", "title", "segments", "area m2", "x m2", "y m2", "z m2");
        for (const auto& g : r.segmentSets)
            fmt::print("  {:>8} {:<20} {:>9} {:>12.6g} {:>12.6g} {:>12.6g} {:>12.6g}\n", g.id,
                       g.title.substr(0, 20), g.segments, g.area, g.areaVector[0], g.areaVector[1],
                       g.areaVector[2]);
    }
    const auto unknown = unknownKeywords(deck);
    if (!unknown.empty()) fmt::print("skipped     {}\n", fmt::join(unknown, ", "));
    if (q.inverted > 0) fmt::print("check FAILED: {} inverted element(s)\n", q.inverted);

    if (!o.json.empty()) {
        nlohmann::json j;
        j["deck"] = o.deck;
        j["title"] = m.title;
        j["nodes"] = r.nodes;
        j["elements"] = {
            {"hexahedra", r.hexes}, {"tetrahedra", r.tets}, {"total", r.hexes + r.tets}};
        j["parts"] = nlohmann::json::array();
        for (const auto& p : r.parts)
            j["parts"].push_back({{"id", p.id},
                                  {"title", p.title},
                                  {"hexahedra", p.hexes},
                                  {"tetrahedra", p.tets},
                                  {"section", p.section},
                                  {"elform", p.elform},
                                  {"material", p.material},
                                  {"kind", kindName(p.rigid)},
                                  {"rho", p.rho},
                                  {"E", p.E},
                                  {"nu", p.nu},
                                  {"volume_m3", p.volume},
                                  {"mass_kg", p.mass},
                                  {"centre_m", p.centre}});
        j["tssfac"] = r.tssfac;
        j["critical_step_s"] = r.criticalStep;
        j["time_step_s"] = r.timeStep;
        j["time_step_limit"] = limit; // element, contact, dtinit or none
        j["critical_elements"] = nlohmann::json::array();
        for (const auto& c : r.critical)
            j["critical_elements"].push_back({{"element", c.element},
                                              {"part", c.part},
                                              {"length_m", c.length},
                                              {"wave_speed_m_per_s", c.waveSpeed},
                                              {"step_s", c.step},
                                              {"card", elementCard(deck, c.element).value_or("")}});
        j["quality"] = {{"aspect_ratio_max", q.aspectRatioMax},
                        {"aspect_ratio_worst_element", q.aspectRatioWorst},
                        {"aspect_ratio_mean", q.aspectRatioMean},
                        {"high_aspect_ratio_count", q.highAspect},
                        {"scaled_jacobian_min", q.scaledJacobianMin},
                        {"scaled_jacobian_worst_element", q.scaledJacobianWorst},
                        {"poor_scaled_jacobian_count", q.poorJacobian},
                        {"inverted_count", q.inverted},
                        {"inverted_elements", q.invertedElements}};
        j["segment_sets"] = nlohmann::json::array();
        for (const auto& g : r.segmentSets)
            j["segment_sets"].push_back({{"id", g.id},
                                         {"title", g.title},
                                         {"segments", g.segments},
                                         {"area_m2", g.area},
                                         {"area_vector_m2", g.areaVector}});
        j["total_mass_kg"] = r.totalMass;
        j["centre_m"] = r.centre;
        j["unknown_keywords"] = unknown;
        writeTextFile(o.json, j.dump(2) + "\n");
    }
    return q.inverted > 0 ? 1 : 0;
}

struct MeshOptions {
    std::string input;
    std::string output;
    std::vector<std::string> sets;
    std::optional<double> sizeFactor;
    std::string json;
    bool quiet = false;
};

void meshCommand(const MeshOptions& o) {
    gmsh::ReadOptions ro;
    for (const auto& s : o.sets) ro.parameters.push_back(gmsh::parseParameter(s));
    ro.sizeFactor = o.sizeFactor;
    const gmsh::GmshMesh mesh = gmsh::readGmsh(o.input, ro);
    const Logger log = stderrLogger(false);
    for (const auto& w : mesh.warnings) log.warning(fmt::format("{}: Gmsh: {}", o.input, w));
    const gmsh::Conversion c = gmsh::convertMesh(mesh);
    dyna::WriteOptions wo;
    wo.comments = c.comments;
    dyna::writeDeck(c.model, o.output, wo);
    const gmsh::MeshSummary& s = c.summary;
    if (!o.quiet) {
        fmt::print("input       {}\n", o.input);
        fmt::print("deck        {}: {} nodes, {} elements ({} hexahedra, {} tetrahedra)\n",
                   o.output, s.nodes, s.hexes + s.tets, s.hexes, s.tets);
        fmt::print("parts (SECID = MID = PID: the including deck defines them)\n  {:>8} {:<24} "
                   "{:>9} {:>9}\n",
                   "id", "title", "hexes", "tets");
        for (const auto& p : s.parts)
            fmt::print("  {:>8} {:<24} {:>9} {:>9}\n", p.id, p.name, p.hexes, p.tets);
        if (!s.segmentSets.empty()) {
            fmt::print("segment sets (normals out of the volume; a node set of the same id)\n"
                       "  {:>8} {:<24} {:>9} {:>9}\n",
                       "id", "title", "segments", "nodes");
            for (const auto& g : s.segmentSets)
                fmt::print("  {:>8} {:<24} {:>9} {:>9}\n", g.id, g.name, g.segments, g.nodes);
        }
        bool header = false;
        for (const auto& g : s.nodeSets) {
            if (g.dim == 2) continue;
            if (!header)
                fmt::print("node sets\n  {:>8} {:<24} {:>9} {:>9}\n", "id", "title", "dim",
                           "nodes");
            header = true;
            fmt::print("  {:>8} {:<24} {:>9} {:>9}\n", g.id, g.name, g.dim, g.nodes);
        }
    }
    if (!o.json.empty()) {
        nlohmann::json j;
        j["input"] = o.input;
        j["deck"] = o.output;
        j["nodes"] = s.nodes;
        j["elements"] = {
            {"hexahedra", s.hexes}, {"tetrahedra", s.tets}, {"total", s.hexes + s.tets}};
        j["parts"] = nlohmann::json::array();
        for (const auto& p : s.parts)
            j["parts"].push_back(
                {{"id", p.id}, {"title", p.name}, {"hexahedra", p.hexes}, {"tetrahedra", p.tets}});
        j["segment_sets"] = nlohmann::json::array();
        for (const auto& g : s.segmentSets)
            j["segment_sets"].push_back(
                {{"id", g.id}, {"title", g.name}, {"segments", g.segments}, {"nodes", g.nodes}});
        j["node_sets"] = nlohmann::json::array();
        for (const auto& g : s.nodeSets)
            j["node_sets"].push_back(
                {{"id", g.id}, {"title", g.name}, {"dim", g.dim}, {"nodes", g.nodes}});
        j["gmsh_warnings"] = mesh.warnings;
        writeTextFile(o.json, j.dump(2) + "\n");
    }
}

} // namespace

void addFeCommands(CLI::App& app, int& exitCode) {
    auto* fe = app.add_subcommand(
        "fe", "Explicit finite-element runs of LS-DYNA keyword decks, and Gmsh meshes as decks");
    fe->require_subcommand(1);
    auto o = std::make_shared<FeOptions>();

    auto* run =
        fe->add_subcommand("run", "Run a deck to *CONTROL_TERMINATION and write the results");
    run->add_option("deck", o->deck, "LS-DYNA keyword deck (.k)")->required();
    run->add_option("-o,--output", o->output, "Output folder (created if missing)")
        ->capture_default_str();
    run->add_option("--threads", o->threads, "OpenMP threads")->capture_default_str();
    run->add_flag("--reproducible", o->reproducible,
                  "Keep the threads' element partitions fixed (no balancing from measured times): "
                  "runs with the same thread count give identical results");
    run->add_flag("--strict", o->strict, "Unknown keywords are errors");
    run->add_option("--end-time", o->endTime, "End time in s (overrides ENDTIM)");
    run->add_flag("-q,--quiet", o->quiet, "Print nothing but errors");
    run->add_flag("-v,--verbose", o->verbose, "Also print informational messages");
    run->callback([o, &exitCode] { exitCode = runCommand(*o); });

    auto* check = fe->add_subcommand("check", "Model statistics, critical time step, element "
                                              "quality, mass and segment set areas of a deck");
    check->add_option("deck", o->deck, "LS-DYNA keyword deck (.k)")->required();
    check->add_option("--json", o->json, "Also write the report as JSON to this file");
    check->add_flag("--strict", o->strict, "Unknown keywords are errors");
    check->add_flag("-v,--verbose", o->verbose, "Also print informational messages");
    check->callback([o, &exitCode] { exitCode = checkCommand(*o); });

    auto m = std::make_shared<MeshOptions>();
    auto* mesh = fe->add_subcommand(
        "mesh", "Convert a Gmsh model (.geo, meshed in 3D, or .msh) to an LS-DYNA mesh deck: "
                "physical volumes -> parts, surfaces -> segment and node sets, curves and points "
                "-> node sets (docs/gmsh.md)");
    mesh->add_option("input", m->input, "Gmsh model (.geo or .msh)")->required();
    mesh->add_option("-o,--output", m->output, "The mesh deck to write (.k)")->required();
    mesh->add_option("--set", m->sets,
                     "NAME=VALUE: a number the .geo defines with DefineConstant[ NAME = {value, "
                     "Name \"Parameters/NAME\"} ] (repeatable)")
        ->allow_extra_args(false);
    mesh->add_option("--size-factor", m->sizeFactor, "Mesh.MeshSizeFactor for a .geo (> 0)");
    mesh->add_option("--json", m->json, "Also write the summary as JSON to this file");
    mesh->add_flag("-q,--quiet", m->quiet, "Print nothing but errors");
    mesh->callback([m] { meshCommand(*m); });
}

} // namespace koppla::app
