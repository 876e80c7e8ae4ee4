#include "cosim/config/CosimConfig.hpp"

#include "core/Error.hpp"
#include "dyna/Card.hpp"
#include "dyna/DeckReader.hpp"
#include "link/Frame.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <set>

namespace koppla::cosim {

namespace {

using dyna::Card;
using dyna::Field;
using dyna::FieldKind;
constexpr auto I = FieldKind::Int;
constexpr auto R = FieldKind::Real;
constexpr auto T = FieldKind::Text;

// Card layouts (docs/theory/cosim.md §2). Names are 20 columns, numbers 10.
constexpr Field kConnection[] = {{"HOST", 40, T}, {"PORT", 10, I}, {"TIMEOUT", 10, R}};
constexpr Field kToken[] = {{"TOKEN", 80, T}};
constexpr Field kHydraulic[] = {
    {"NAME", 20, T}, {"SSID", 10, I}, {"SYM", 10, R}, {"P0", 10, R}, {"CAV", 10, I}};
constexpr Field kRegion[] = {
    {"AX", 10, R}, {"AY", 10, R}, {"AZ", 10, R}, {"MIN", 10, R}, {"MAX", 10, R}};
constexpr Field kFollow[] = {{"MINP", 20, T}, {"MAXP", 20, T}};
constexpr Field kMechanical[] = {{"NAME", 20, T}, {"PID", 10, I}, {"NSID", 10, I},
                                 {"SYM", 10, R},  {"X0", 10, R},  {"F0", 10, R}};
constexpr Field kAxis[] = {{"AX", 10, R}, {"AY", 10, R}, {"AZ", 10, R}, {"B", 10, R}};
constexpr Field kControl[] = {
    {"DT", 10, R}, {"START", 10, R}, {"STOP", 10, R}, {"SCHEME", 10, T}, {"HISTDT", 10, R}};

bool validName(std::string_view name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    for (const char ch : name)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
    return true;
}

class Reader {
  public:
    explicit Reader(CosimConfig& config) : _config(config) {}

    bool block(const dyna::KeywordBlock& b) {
        const std::string_view k = b.keyword;
        if (k == "*COSIM_CONNECTION")
            connection(b);
        else if (k == "*COSIM_HYDRAULIC_PORT")
            hydraulic(b);
        else if (k == "*COSIM_MECHANICAL_PORT")
            mechanical(b);
        else if (k == "*COSIM_CONTROL")
            control(b);
        else if (k.substr(0, 7) == "*COSIM_")
            dyna::fail(dyna::whereOf(*b.context, *b.header),
                       "unknown co-simulation keyword (*COSIM_CONNECTION, *COSIM_HYDRAULIC_PORT, "
                       "*COSIM_MECHANICAL_PORT, *COSIM_CONTROL)",
                       k);
        else
            dyna::fail(dyna::whereOf(*b.context, *b.header),
                       "not a co-simulation keyword (a configuration holds *COSIM_ cards only)", k);
        return true;
    }

    void finish(const std::filesystem::path& path) {
        KOPPLA_CHECK(!_config.control.where.empty(),
                     "{}: no *COSIM_CONTROL card (the system step DT is needed)", path.string());
        KOPPLA_CHECK(!_config.ports.empty(),
                     "{}: no port (*COSIM_HYDRAULIC_PORT or *COSIM_MECHANICAL_PORT)",
                     path.string());
        for (const PortConfig& p : _config.ports)
            for (const std::string* name : {&p.regionMinPort, &p.regionMaxPort}) {
                if (name->empty()) continue;
                const PortConfig* other = _config.find(*name);
                KOPPLA_CHECK(other && other->kind == PortKind::Mechanical,
                             "{}: *COSIM_HYDRAULIC_PORT {}: the region follows '{}', which is not "
                             "a *COSIM_MECHANICAL_PORT of this configuration",
                             p.regionFollowWhere, p.name, *name);
            }
    }

  private:
    static Card card(const dyna::KeywordBlock& b, std::size_t i, std::span<const Field> layout) {
        return Card(*b.context, b.cards[i], layout);
    }
    static void atMost(const dyna::KeywordBlock& b, std::size_t n) {
        if (b.cards.size() > n)
            dyna::fail(dyna::whereOf(*b.context, b.cards[n]),
                       fmt::format("{} card(s) at most (one keyword per port)", n), b.keyword);
    }
    static void atLeastOne(const dyna::KeywordBlock& b) {
        if (b.cards.empty())
            dyna::fail(dyna::whereOf(*b.context, *b.header), "the keyword has no card", b.keyword);
    }
    static double positive(const Card& c, std::size_t i, double fallback) {
        const double v = c.realOrDefault(i, fallback);
        if (!(v > 0.0) || !std::isfinite(v)) c.fail(i, fmt::format("must be positive, got {}", v));
        return v;
    }

    void connection(const dyna::KeywordBlock& b) {
        atLeastOne(b);
        atMost(b, 2);
        const Card c = card(b, 0, kConnection);
        if (!_config.connection.where.empty())
            c.fail(fmt::format("a second *COSIM_CONNECTION (the first is at {})",
                               _config.connection.where));
        ConnectionConfig& cc = _config.connection;
        cc.where = c.where();
        if (!c.blank(0)) cc.host = std::string(c.text(0));
        if (cc.host.find_first_of(" ,\t") != std::string::npos)
            c.fail(0, "a host name has no blanks or commas");
        cc.port = c.integer(1, 0);
        if (cc.port < 0 || cc.port > 65535)
            c.fail(1, fmt::format("a TCP port is 0 to 65535, got {}", cc.port));
        cc.timeout = positive(c, 2, 30.0);
        if (b.cards.size() > 1) {
            const Card t = card(b, 1, kToken);
            cc.token = std::string(t.text(0));
            if (cc.token.find_first_of(" \t") != std::string::npos)
                t.fail(0, "a token has no blanks");
        }
    }

    void checkName(const Card& c, const std::string& name) {
        if (!validName(name))
            c.fail(0,
                   fmt::format("port name '{}': letters, digits and '_', not starting with a digit "
                               "(it names the FMU variables NAME.c, NAME.q, ...)",
                               name));
        if (const PortConfig* other = _config.find(name))
            c.fail(0, fmt::format("port name '{}' is already used at {}", name, other->where));
    }

    void hydraulic(const dyna::KeywordBlock& b) {
        atLeastOne(b);
        atMost(b, 3);
        const Card c = card(b, 0, kHydraulic);
        PortConfig p;
        p.kind = PortKind::Hydraulic;
        p.where = c.where();
        p.name = std::string(c.text(0));
        checkName(c, p.name);
        p.segmentSet = c.integer(1, 0);
        if (p.segmentSet <= 0)
            c.fail(1, "the segment set of the wetted surfaces is needed (a positive id)");
        p.symmetry = positive(c, 2, 1.0);
        p.start = c.real(3, 1e5); // blank: 1e5 (0 is a pressure too: no EQ.0 default here)
        const int cav = c.integer(4, 1);
        if (cav != 0 && cav != 1)
            c.fail(4, fmt::format("CAV is 1 (the cavity cannot pull: p >= 0) or 0, got {}", cav));
        p.cavitation = cav == 1;
        if (b.cards.size() > 1 && !dyna::isBlank(b.cards[1].text)) {
            const Card r = card(b, 1, kRegion);
            p.region = true;
            p.regionAxis = {r.real(0), r.real(1), r.real(2)};
            if (p.regionAxis == std::array<double, 3>{0.0, 0.0, 0.0})
                r.fail(0, "the region's axis AX, AY, AZ is zero");
            p.regionMin = r.real(3);
            p.regionMax = r.real(4);
            if (!(p.regionMin < p.regionMax))
                r.fail(4, fmt::format("the cavity region needs MIN < MAX, got [{}, {}]",
                                      p.regionMin, p.regionMax));
        }
        if (b.cards.size() > 2 && !dyna::isBlank(b.cards[2].text)) {
            const Card f = card(b, 2, kFollow);
            if (!p.region) f.fail(0, "the region's bounds follow ports, but card 2 (the region) is blank");
            p.regionMinPort = std::string(f.text(0));
            p.regionMaxPort = std::string(f.text(1));
            p.regionFollowWhere = f.where();
        }
        _config.ports.push_back(std::move(p));
    }

    void mechanical(const dyna::KeywordBlock& b) {
        atLeastOne(b);
        atMost(b, 2);
        const Card c = card(b, 0, kMechanical);
        PortConfig p;
        p.kind = PortKind::Mechanical;
        p.where = c.where();
        p.name = std::string(c.text(0));
        checkName(c, p.name);
        p.part = c.integer(1, 0);
        p.nodeSet = c.integer(2, 0);
        if (p.part < 0 || p.nodeSet < 0 || (p.part > 0) == (p.nodeSet > 0))
            c.fail(1,
                   fmt::format("one of PID (a part) and NSID (a node set) is needed, got {} and {}",
                               p.part, p.nodeSet));
        p.symmetry = positive(c, 3, 1.0);
        p.x0 = c.real(4, 0.0);
        p.start = c.real(5, 0.0);
        if (b.cards.size() > 1 && !dyna::isBlank(b.cards[1].text)) {
            const Card a = card(b, 1, kAxis);
            p.axis = {a.real(0), a.real(1), a.real(2)};
            if (p.axis == std::array<double, 3>{0.0, 0.0, 0.0})
                a.fail(0, "the axis AX, AY, AZ is zero");
            p.friction = a.real(3, 0.0);
            if (!(p.friction >= 0.0))
                a.fail(3, fmt::format("the viscous friction B must not be negative, got {}",
                                      p.friction));
        }
        _config.ports.push_back(std::move(p));
    }

    void control(const dyna::KeywordBlock& b) {
        atLeastOne(b);
        atMost(b, 1);
        const Card c = card(b, 0, kControl);
        if (!_config.control.where.empty())
            c.fail(
                fmt::format("a second *COSIM_CONTROL (the first is at {})", _config.control.where));
        ControlConfig& cc = _config.control;
        cc.where = c.where();
        if (c.blank(0)) c.fail(0, "the system step DT is needed");
        cc.dt = positive(c, 0, 0.0);
        cc.start = c.real(1, 0.0);
        cc.stop = c.real(2, 0.0);
        if (!(cc.stop > cc.start))
            c.fail(2, fmt::format("STOP {} must be after START {}", cc.stop, cc.start));
        const std::string scheme = dyna::toUpper(c.text(3));
        if (scheme.empty() || scheme == "EXACT")
            cc.scheme = Scheme::Exact;
        else if (scheme == "LAGGED")
            cc.scheme = Scheme::Lagged;
        else
            c.fail(3, fmt::format("'{}' is not a coupling scheme (EXACT or LAGGED)", c.text(3)));
        cc.historyInterval = c.real(4, 0.0);
        if (cc.historyInterval < 0.0) c.fail(4, "the history interval must not be negative");
    }

    CosimConfig& _config;
};

} // namespace

std::string_view toString(PortKind kind) {
    return kind == PortKind::Hydraulic ? "hydraulic" : "mechanical";
}
std::string_view toString(Scheme scheme) {
    return scheme == Scheme::Exact ? "EXACT" : "LAGGED";
}

std::size_t CosimConfig::count(PortKind kind) const {
    std::size_t n = 0;
    for (const auto& p : ports) n += p.kind == kind;
    return n;
}

const PortConfig* CosimConfig::find(std::string_view name) const {
    for (const auto& p : ports)
        if (p.name == name) return &p;
    return nullptr;
}

CosimConfig readCosimConfig(const std::filesystem::path& path) {
    CosimConfig config;
    config.file = path;
    Reader reader(config);
    dyna::ReadOptions options;
    options.strict = true; // nothing but *COSIM_ cards (and *KEYWORD, *INCLUDE, *PARAMETER)
    options.keywordHandler = [&](const dyna::KeywordBlock& b) { return reader.block(b); };
    const dyna::DeckResult deck = dyna::readDeck(path, options);
    const fe::Model& m = deck.model;
    KOPPLA_CHECK(m.nodes.empty() && m.solids.empty() && m.parts.empty(),
                 "{}: a co-simulation configuration holds *COSIM_ cards, not the FE model (give "
                 "the deck separately)",
                 path.string());
    config.files = deck.files;
    reader.finish(path);
    return config;
}

std::string toKeywordText(const CosimConfig& c, bool withConnection) {
    std::string out = "*KEYWORD\n$ koppla co-simulation configuration (docs/theory/cosim.md)\n";
    if (withConnection) {
        out += fmt::format("*COSIM_CONNECTION\n{},{},{}\n", c.connection.host, c.connection.port,
                           c.connection.timeout);
        if (!c.connection.token.empty()) out += c.connection.token + "\n";
    }
    for (const PortConfig& p : c.ports) {
        if (p.kind == PortKind::Hydraulic) {
            out += fmt::format("*COSIM_HYDRAULIC_PORT\n{},{},{},{},{}\n", p.name, p.segmentSet,
                               p.symmetry, p.start, p.cavitation ? 1 : 0);
            if (p.region)
                out += fmt::format("{},{},{},{},{}\n", p.regionAxis[0], p.regionAxis[1],
                                   p.regionAxis[2], p.regionMin, p.regionMax);
            if (!p.regionMinPort.empty() || !p.regionMaxPort.empty())
                out += fmt::format("{},{}\n", p.regionMinPort, p.regionMaxPort);
        } else {
            out +=
                fmt::format("*COSIM_MECHANICAL_PORT\n{},{},{},{},{},{}\n{},{},{},{}\n", p.name, p.part,
                            p.nodeSet, p.symmetry, p.x0, p.start, p.axis[0], p.axis[1], p.axis[2],
                            p.friction);
        }
    }
    const ControlConfig& k = c.control;
    out += fmt::format("*COSIM_CONTROL\n{},{},{},{},{}\n*END\n", k.dt, k.start, k.stop,
                       toString(k.scheme), k.historyInterval);
    return out;
}

std::uint64_t configHash(const CosimConfig& config) {
    return link::configHash(toKeywordText(config, false));
}

} // namespace koppla::cosim
