// The mesh writer (docs/theory/dyna.md §6). Fields are right-aligned in their columns, as
// LS-PrePost writes them, so that dyna::readDeck's field-boundary check reads them as written.

#include "dyna/DeckWriter.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>

namespace koppla::dyna {

namespace {

constexpr std::size_t kTitleWidth = 80;
constexpr long long kMaxI8 = 99'999'999; // the largest id of an 8-character field
constexpr std::size_t kLongWidth = 20;   // *NODE + (long format): every field 20 wide
constexpr int kPerLine = 8;              // ids per *SET_NODE_LIST card

// What the writer leaves out: a model with any of it would lose it silently.
void checkMeshOnly(const fe::Model& m) {
    std::string extra;
    const auto note = [&](std::size_t count, std::string_view what) {
        if (count) extra += fmt::format("{}{} {}", extra.empty() ? "" : ", ", count, what);
    };
    note(m.sections.size(), "section(s)");
    note(m.materials.size(), "material(s)");
    note(m.hourglasses.size(), "hourglass definition(s)");
    note(m.partSets.size(), "part set(s)");
    note(m.curves.size(), "curve(s)");
    note(m.spcs.size(), "SPC(s)");
    note(m.motions.size(), "prescribed motion(s)");
    note(m.initialVelocities.size(), "initial velocit(ies)");
    note(m.segmentLoads.size(), "segment load(s)");
    note(m.contacts.size(), "contact(s)");
    note(m.stiffnessDamping.size() + m.frequencyDamping.size(), "damping card(s)");
    KOPPLA_CHECK(extra.empty(),
                 "the deck writer writes meshes only (nodes, solids, parts, node and segment "
                 "sets); the model also has {}",
                 extra);
}

// A title is one line of up to 80 characters that a reader cannot take for a comment or a
// keyword.
void checkTitle(const std::string& title, const std::string& what) {
    KOPPLA_CHECK(title.size() <= kTitleWidth && title.find_first_of("\r\n") == std::string::npos,
                 "{}: the title '{}' does not fit the 80-character title line", what, title);
    const auto first = title.find_first_not_of(' ');
    KOPPLA_CHECK(first == std::string::npos || (title[first] != '$' && title[first] != '*'),
                 "{}: the title '{}' would be read as a {}", what, title,
                 title[first] == '$' ? "comment" : "keyword");
}

void checkI8(long long id, std::string_view what) {
    KOPPLA_CHECK(id > 0 && id <= kMaxI8,
                 "{} id {} does not fit the 8-character fields of *ELEMENT_SOLID (1 to {})", what,
                 id, kMaxI8);
}

// The value `text` reads back as (dyna::readDeck reads reals with std::from_chars too).
std::optional<double> readBack(const std::string& text) {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return x;
}

// `value` with `digits` significant digits in exponent form, the exponent as short as it goes
// ("1.5e-5", not "1.5e-05"); `exponent` gets the decimal exponent.
std::string exponentForm(double value, int digits, int& exponent) {
    const std::string s = fmt::format("{:.{}e}", value, digits - 1);
    const auto e = s.find('e');
    exponent = std::stoi(s.substr(e + 1));
    return exponent == 0 ? s.substr(0, e) : fmt::format("{}e{}", s.substr(0, e), exponent);
}

// `value` with `digits` significant digits in fixed form, "0." shortened to "." ("" when the
// value has more integer digits than that).
std::string fixedForm(double value, int digits, int exponent) {
    const int decimals = digits - 1 - exponent;
    if (decimals < 0) return {};
    std::string f = fmt::format("{:.{}f}", value, decimals);
    if (f.rfind("0.", 0) == 0) f.erase(0, 1);
    if (f.rfind("-0.", 0) == 0) f.erase(1, 1);
    return f;
}

} // namespace

std::string formatReal(double value, std::size_t width) {
    KOPPLA_ASSERT(std::isfinite(value) && width >= 8);
    std::string shortest = fmt::format("{}", value); // the shortest text that reads back exactly
    if (shortest.size() <= width) return shortest;
    for (int digits = 17; digits >= 1; --digits) {
        std::string best;
        double bestError = std::numeric_limits<double>::infinity();
        const auto consider = [&](std::string text) {
            if (text.empty() || text.size() > width) return;
            const auto back = readBack(text);
            if (!back) return;
            const double error = std::fabs(*back - value);
            if (error < bestError || (error == bestError && text.size() < best.size())) {
                best = std::move(text);
                bestError = error;
            }
        };
        int exponent = 0;
        consider(exponentForm(value, digits, exponent));
        consider(fixedForm(value, digits, exponent));
        if (!best.empty()) return best;
    }
    KOPPLA_ASSERT(false); // one significant digit always fits 8 characters
    return shortest;
}

std::string formatDeck(const fe::Model& m, const WriteOptions& options) {
    checkMeshOnly(m);
    std::string s;
    s.reserve(64 + 90 * m.nodes.size() + 90 * m.solids.size());
    const auto o = std::back_inserter(s);

    s += "*KEYWORD\n";
    for (const auto& c : options.comments) fmt::format_to(o, "$ {}\n", c);
    if (!m.title.empty()) {
        checkTitle(m.title, "*TITLE");
        fmt::format_to(o, "*TITLE\n{}\n", m.title);
    }

    for (const auto& p : m.parts) {
        checkTitle(p.title, fmt::format("part {}", p.id));
        checkI8(p.id, "part");
        fmt::format_to(o, "*PART\n$# title\n{}\n", p.title);
        fmt::format_to(o, "$#     pid     secid       mid     eosid      hgid\n");
        fmt::format_to(o, "{:>10}{:>10}{:>10}{:>10}{:>10}\n", p.id, p.section, p.material, 0,
                       p.hourglass);
    }

    // Long format (the "+" after the name): 20-character coordinates hold 15-17 significant digits,
    // where the standard 16 hold at most 11 with an exponent.
    s += "*NODE+\n$#                 nid                   x                   y                   "
         "z\n";
    for (const auto& n : m.nodes) {
        checkI8(n.id, "node");
        fmt::format_to(o, "{:>20}{:>20}{:>20}{:>20}", n.id, formatReal(n.x[0], kLongWidth),
                       formatReal(n.x[1], kLongWidth), formatReal(n.x[2], kLongWidth));
        if (n.tc != 0 || n.rc != 0) fmt::format_to(o, "{:>20}{:>20}", n.tc, n.rc);
        s += '\n';
    }

    if (!m.solids.empty()) {
        s += "*ELEMENT_SOLID\n$#   eid     pid\n$#    n1      n2      n3      n4      n5      n6  "
             "    n7      n8\n";
        for (const auto& e : m.solids) {
            checkI8(e.id, "element");
            fmt::format_to(o, "{:>8}{:>8}\n", e.id, e.part);
            for (const int n : e.nodes) fmt::format_to(o, "{:>8}", n);
            s += '\n';
        }
    }

    for (const auto& set : m.nodeSets) {
        const bool titled = !set.title.empty();
        checkTitle(set.title, fmt::format("node set {}", set.id));
        fmt::format_to(o, "*SET_NODE_LIST{}\n", titled ? "_TITLE" : "");
        if (titled) fmt::format_to(o, "{}\n", set.title);
        fmt::format_to(o, "$#     sid\n{:>10}\n", set.id);
        for (std::size_t i = 0; i < set.nodes.size(); ++i)
            fmt::format_to(o, "{:>10}{}", set.nodes[i],
                           (i + 1) % kPerLine == 0 || i + 1 == set.nodes.size() ? "\n" : "");
    }

    for (const auto& set : m.segmentSets) {
        const bool titled = !set.title.empty();
        checkTitle(set.title, fmt::format("segment set {}", set.id));
        fmt::format_to(o, "*SET_SEGMENT{}\n", titled ? "_TITLE" : "");
        if (titled) fmt::format_to(o, "{}\n", set.title);
        fmt::format_to(o, "$#     sid\n{:>10}\n$#      n1        n2        n3        n4\n", set.id);
        // A triangle repeats N3 in N4, as LS-DYNA writes it.
        for (const auto& g : set.segments)
            fmt::format_to(o, "{:>10}{:>10}{:>10}{:>10}\n", g[0], g[1], g[2], g[3]);
    }
    s += "*END\n";
    return s;
}

void writeDeck(const fe::Model& model, const std::filesystem::path& path,
               const WriteOptions& options) {
    writeTextFile(path, formatDeck(model, options));
}

} // namespace koppla::dyna
