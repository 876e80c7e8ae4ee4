// The mesh, parts, sections, materials and hourglass keywords, the helpers every keyword handler
// uses, and the check of references once the whole deck is read (docs/theory/dyna.md §2).

#include "dyna/DeckBuilder.hpp"
#include "dyna/FieldKinds.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace koppla::dyna {

namespace {

using namespace fields;

constexpr Field kIdCard[] = {{"ID", 10, I}, {"HEADING", 70, T}};

constexpr Field kNode[] = {{"NID", 8, I}, {"X", 16, R}, {"Y", 16, R},
                           {"Z", 16, R},  {"TC", 8, I}, {"RC", 8, I}};

// *ELEMENT_SOLID: the legacy one-line layout and the two-line layout (docs/theory/dyna.md §3).
constexpr Field kSolidOneLine[] = {{"EID", 8, I}, {"PID", 8, I}, {"N1", 8, I}, {"N2", 8, I},
                                   {"N3", 8, I},  {"N4", 8, I},  {"N5", 8, I}, {"N6", 8, I},
                                   {"N7", 8, I},  {"N8", 8, I}};
constexpr Field kSolidHead[] = {{"EID", 8, I}, {"PID", 8, I}};
constexpr Field kSolidNodes[] = {{"N1", 8, I}, {"N2", 8, I}, {"N3", 8, I}, {"N4", 8, I},
                                 {"N5", 8, I}, {"N6", 8, I}, {"N7", 8, I}, {"N8", 8, I},
                                 {"N9", 8, I}, {"N10", 8, I}};
constexpr std::string_view kNodeFields[] = {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"};

constexpr Field kPart[] = {{"PID", 10, I},  {"SECID", 10, I}, {"MID", 10, I},    {"EOSID", 10, I},
                           {"HGID", 10, I}, {"GRAV", 10, I},  {"ADPOPT", 10, I}, {"TMID", 10, I}};

constexpr Field kSectionSolid[] = {{"SECID", 10, I},    {"ELFORM", 10, I},   {"AET", 10, I},
                                   {"(unused)", 10, S}, {"(unused)", 10, S}, {"(unused)", 10, S},
                                   {"COHOFF", 10, S},   {"GASKETT", 10, S}};

constexpr Field kMatElastic[] = {{"MID", 10, I}, {"RO", 10, R}, {"E", 10, R}, {"PR", 10, R},
                                 {"DA", 10, R},  {"DB", 10, R}, {"K", 10, R}};

constexpr Field kMatRigid1[] = {{"MID", 10, I}, {"RO", 10, R},     {"E", 10, R}, {"PR", 10, R},
                                {"N", 10, R},   {"COUPLE", 10, R}, {"M", 10, R}, {"ALIAS", 10, T}};
constexpr Field kMatRigid2[] = {{"CMO", 10, I},      {"CON1", 10, I},     {"CON2", 10, I},
                                {"(card 2)", 10, S}, {"(card 2)", 10, S}, {"(card 2)", 10, S},
                                {"(card 2)", 10, S}, {"(card 2)", 10, S}};
constexpr Field kMatRigid3[] = {{"LCO or A1", 10, S}, {"A2", 10, S},      {"A3", 10, S},
                                {"V1", 10, S},        {"V2", 10, S},      {"V3", 10, S},
                                {"BNDLCO", 10, S},    {"(card 3)", 10, S}};

constexpr Field kHourglass[] = {{"HGID", 10, I}, {"IHQ", 10, I}, {"QM", 10, R}, {"IBQ", 10, S},
                                {"Q1", 10, S},   {"Q2", 10, S},  {"QB", 10, S}, {"QW", 10, S}};

// Room for `extra` more elements, growing geometrically (decks may have many small blocks).
template <typename T>
void reserveMore(std::vector<T>& v, std::size_t extra) {
    if (v.size() + extra > v.capacity()) v.reserve(std::max(v.size() + extra, 2 * v.capacity()));
}

std::string blockWhere(const CardContext& context, const SourceLine& line) {
    return whereOf(context, line);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Helpers

int DeckBuilder::positiveId(const Card& card, std::size_t i) {
    if (card.blank(i)) {
        if (card.freeFormat() || isBlank(card.line().text))
            card.fail(i, "missing id (blank field)");
        // Text elsewhere on the line but none here: most often fields of the wrong width.
        const auto [first, last] = card.columns(i);
        card.fail(i, fmt::format("missing id: columns {}-{} are blank (this card's fields are {} "
                                 "characters wide here; wrong field width?)",
                                 first, last, last - first + 1));
    }
    const int id = card.integer(i);
    if (id <= 0) card.fail(i, fmt::format("an id must be a positive integer, found {}", id));
    return id;
}

int DeckBuilder::constraintCode(const Card& card, std::size_t i) {
    const int code = card.integer(i);
    if (code < 0 || code > 7)
        card.fail(i, fmt::format("constraint code {} is not 0-7 (1 x, 2 y, 3 z, 4 xy, 5 yz, 6 zx, "
                                 "7 all)",
                                 code));
    return code;
}

void DeckBuilder::define(Registry& registry, int id, const Card& card, std::size_t field,
                         std::string_view what, std::size_t index) const {
    const auto [it, inserted] =
        registry.entries.emplace(id, Registry::Entry{index, locOf(card.line())});
    if (!inserted)
        card.fail(field, fmt::format("duplicate {} id {} (first defined at {})", what, id,
                                     whereOf(it->second.loc)));
}

std::uint32_t DeckBuilder::internKeyword(const std::string& keyword) {
    const auto [it, inserted] =
        _keywordIndex.emplace(keyword, static_cast<std::uint32_t>(_keywordNames.size()));
    if (inserted) _keywordNames.push_back(keyword);
    return it->second;
}

void DeckBuilder::reference(RefKind kind, int id, const Card& card, std::size_t field) {
    _refs.push_back({kind, id, locOf(card.line()), _currentKeyword, card.fieldName(field)});
}

void DeckBuilder::warn(const std::string& key, const std::string& message, const SourceLine& line,
                       const CardContext& context) {
    const auto [it, inserted] = _warningIndex.emplace(key, _warnings.size());
    if (inserted) _warnings.push_back({message, dyna::whereOf(context, line), 0});
    ++_warnings[it->second].count;
}

void DeckBuilder::ignored(const Card& card, std::size_t field, double fallback) {
    if (card.blank(field)) return;
    // Numbers other than 0 and the default, and any other text, are worth a warning. Skip
    // fields keep their text: a number written there (writers fill every column) counts too.
    const bool numeric = card.kind(field) == FieldKind::Int || card.kind(field) == FieldKind::Real;
    const std::optional<double> value =
        numeric ? std::optional<double>(card.real(field)) : parseReal(card.text(field));
    if (value && (*value == 0.0 || *value == fallback)) return;
    const std::string keyword(card.context().keyword);
    const std::string name(card.fieldName(field));
    warn(keyword + "#" + name,
         fmt::format("{} field {} is not supported and was ignored", keyword, name), card.line(),
         card.context());
}

std::vector<std::size_t> DeckBuilder::dataCards(const Block& b) const {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < b.cards.size(); ++k) {
        if (b.option == Option::Id) {
            const Card id(b.context, b.cards[k], kIdCard);
            if (!id.blank(0) && id.integer(0) < 0) id.fail(0, "an id must be a positive integer");
            required(b, k + 1, "the data card after the ID card");
            out.push_back(++k);
        } else if (!isBlank(b.cards[k].text)) {
            out.push_back(k);
        }
    }
    return out;
}

const SourceLine& DeckBuilder::required(const Block& b, std::size_t index,
                                        std::string_view what) const {
    if (index >= b.cards.size()) {
        const SourceLine& last = b.cards.empty() ? b.header : b.cards.back();
        dyna::fail(blockWhere(b.context, last),
                   fmt::format("missing {} (the keyword's cards end here)", what), b.keyword);
    }
    return b.cards[index];
}

SourceLine DeckBuilder::optional(const Block& b, std::size_t index) {
    if (index < b.cards.size()) return b.cards[index];
    const SourceLine& last = b.cards.empty() ? b.header : b.cards.back();
    return {std::string_view{}, last.file, last.line};
}

std::string DeckBuilder::title(const Block& b) {
    if (b.option != Option::Title || b.cards.empty()) return {};
    return std::string(trim(b.cards.front().text));
}

void DeckBuilder::noMoreCards(const Block& b, std::size_t count) const {
    if (b.cards.size() > count)
        dyna::fail(blockWhere(b.context, b.cards[count]),
                   fmt::format("unexpected card: {} takes {} card{} here", b.keyword, count,
                               count == 1 ? "" : "s"),
                   b.keyword);
}

// ---------------------------------------------------------------------------------------------
// Mesh, parts, sections, materials, hourglass

void DeckBuilder::node(const Block& b) {
    reserveMore(_model.nodes, b.cards.size());
    _nodes.reserveMore(b.cards.size());
    for (const SourceLine& line : b.cards) {
        if (isBlank(line.text)) continue;
        const Card c(b.context, line, kNode);
        fe::Node n;
        n.id = positiveId(c, 0);
        n.x = {c.real(1), c.real(2), c.real(3)};
        n.tc = constraintCode(c, 4);
        n.rc = constraintCode(c, 5);
        define(_nodes, n.id, c, 0, "node", _model.nodes.size());
        _model.nodes.push_back(n);
    }
}

namespace {

// Hexahedra need 8 distinct nodes, tetrahedra N1 N2 N3 N4 N4 N4 N4 N4 with 4 distinct ones.
void checkSolidNodes(const Card& c, std::size_t first, const fe::SolidElement& e) {
    for (std::size_t j = 0; j < 8; ++j) {
        if (e.nodes[j] == 0)
            c.fail(first + j, fmt::format("element {}: node N{} is blank or 0{}", e.id, j + 1,
                                          j >= 4 ? " (a tetrahedron repeats N4 in N5 to N8)" : ""));
        if (e.nodes[j] < 0)
            c.fail(first + j, fmt::format("element {}: node id {} is negative", e.id, e.nodes[j]));
    }
    const std::size_t distinct = e.isTetrahedron() ? 4 : 8;
    for (std::size_t j = 1; j < distinct; ++j)
        for (std::size_t i = 0; i < j; ++i)
            if (e.nodes[i] == e.nodes[j])
                c.fail(first + j,
                       fmt::format("element {} repeats node {}: only hexahedra (8 distinct nodes) "
                                   "and tetrahedra (N1 N2 N3 N4 N4 N4 N4 N4) are supported",
                                   e.id, e.nodes[j]));
}

} // namespace

void DeckBuilder::elementSolid(const Block& b) {
    reserveMore(_model.solids, b.cards.size());
    _solids.reserveMore(b.cards.size());
    for (std::size_t k = 0; k < b.cards.size(); ++k) {
        const SourceLine& line = b.cards[k];
        if (isBlank(line.text)) continue;
        fe::SolidElement e;
        Loc nodeLoc = locOf(line);
        // The one-line layout has a node in the third field; the two-line layout has nothing
        // there (OpenRadioss' solid.cfg pre-reads that field the same way).
        const auto third = Card::peek(b.context, line, kSolidOneLine, 2);
        if (!third.empty() && third != "0") {
            const Card c(b.context, line, kSolidOneLine);
            e.id = positiveId(c, 0);
            e.part = positiveId(c, 1);
            for (std::size_t j = 0; j < 8; ++j) e.nodes[j] = c.integer(2 + j);
            checkSolidNodes(c, 2, e);
            define(_solids, e.id, c, 0, "element", _model.solids.size());
        } else {
            const Card head(b.context, line, kSolidHead);
            e.id = positiveId(head, 0);
            e.part = positiveId(head, 1);
            define(_solids, e.id, head, 0, "element", _model.solids.size());
            if (k + 1 >= b.cards.size())
                required(b, k + 1, fmt::format("the node card N1..N10 of element {}", e.id));
            const SourceLine& second = b.cards[++k];
            const Card c(b.context, second, kSolidNodes);
            for (std::size_t j = 0; j < 8; ++j) e.nodes[j] = c.integer(j);
            for (std::size_t j = 8; j < 10; ++j)
                if (c.integer(j) != 0)
                    c.fail(j,
                           fmt::format("element {}: 10-node tetrahedra are not supported", e.id));
            checkSolidNodes(c, 0, e);
            nodeLoc = locOf(second);
        }
        _solidLoc.push_back(locOf(line));
        _solidNodeLoc.push_back(nodeLoc);
        _model.solids.push_back(e);
    }
}

void DeckBuilder::part(const Block& b) {
    for (std::size_t k = 0; k < b.cards.size(); k += 2) {
        const SourceLine& heading = b.cards[k];
        const SourceLine& line = required(b, k + 1, "card 2 (PID SECID MID ...) after the heading");
        const Card c(b.context, line, kPart);
        fe::Part p;
        p.id = positiveId(c, 0);
        p.title = std::string(trim(heading.text));
        if (c.integer(1) <= 0) c.fail(1, fmt::format("part {} needs a section id", p.id));
        if (c.integer(2) <= 0) c.fail(2, fmt::format("part {} needs a material id", p.id));
        if (c.integer(4) < 0) c.fail(4, "an id must not be negative");
        p.section = c.integer(1);
        p.material = c.integer(2);
        p.hourglass = c.integer(4);
        for (std::size_t f : {3, 5, 6, 7}) ignored(c, f);
        define(_parts, p.id, c, 0, "part", _model.parts.size());
        _partCardLoc.push_back(locOf(line));
        _model.parts.push_back(std::move(p));
    }
}

void DeckBuilder::sectionSolid(const Block& b) {
    const std::size_t step = b.option == Option::Title ? 2 : 1;
    for (std::size_t k = step - 1; k < b.cards.size() + step - 1; k += step) {
        const Card c(b.context, required(b, k, "the section card (SECID ELFORM ...)"),
                     kSectionSolid);
        fe::Section s;
        s.id = positiveId(c, 0);
        s.elform = c.integer(1, 1);
        if (s.elform != 1 && s.elform != 2 && s.elform != 10)
            c.fail(1, fmt::format("ELFORM {} is not supported (1: one-point hexahedron, 2: "
                                  "selectively reduced hexahedron, 10: one-point tetrahedron)",
                                  s.elform));
        ignored(c, 2);
        ignored(c, 6);
        ignored(c, 7);
        define(_sections, s.id, c, 0, "section", _model.sections.size());
        _model.sections.push_back(s);
    }
}

namespace {

void checkElasticConstants(const Card& c, std::size_t ro, std::size_t e, std::size_t pr) {
    if (!(c.real(ro) > 0.0)) c.fail(ro, fmt::format("density {} must be positive", c.real(ro)));
    if (!(c.real(e) > 0.0))
        c.fail(e, fmt::format("Young's modulus {} must be positive", c.real(e)));
    if (!(c.real(pr) > -1.0 && c.real(pr) < 0.5))
        c.fail(pr, fmt::format("Poisson's ratio {} is outside (-1, 0.5)", c.real(pr)));
}

} // namespace

void DeckBuilder::matElastic(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card c(b.context, required(b, k, "card 1 (MID RO E PR ...)"), kMatElastic);
    noMoreCards(b, k + 1);
    fe::Material m;
    m.kind = fe::Material::Kind::Elastic;
    m.id = positiveId(c, 0);
    m.rho = c.real(1);
    m.E = c.real(2);
    m.nu = c.real(3);
    checkElasticConstants(c, 1, 2, 3);
    for (std::size_t f : {4, 5, 6}) ignored(c, f);
    define(_materials, m.id, c, 0, "material", _model.materials.size());
    _model.materials.push_back(m);
}

void DeckBuilder::matRigid(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card c1(b.context, required(b, k, "card 1 (MID RO E PR ...)"), kMatRigid1);
    const Card c2(b.context, optional(b, k + 1), kMatRigid2);
    const Card c3(b.context, optional(b, k + 2), kMatRigid3);
    noMoreCards(b, k + 3);
    (void)c3; // card 3 (output coordinate system, local axes) does not change the motion
    fe::Material m;
    m.kind = fe::Material::Kind::Rigid;
    m.id = positiveId(c1, 0);
    m.rho = c1.real(1);
    m.E = c1.real(2); // contact stiffness
    m.nu = c1.real(3);
    checkElasticConstants(c1, 1, 2, 3);
    for (std::size_t f : {4, 5, 6, 7}) ignored(c1, f);
    m.cmo = c2.integer(0);
    if (m.cmo != 0 && m.cmo != 1)
        c2.fail(0, fmt::format("CMO {} is not supported (0: no constraints, 1: global "
                               "constraints; local and point constraints are not)",
                               m.cmo));
    if (m.cmo == 1) {
        m.con1 = constraintCode(c2, 1);
        m.con2 = constraintCode(c2, 2);
    }
    define(_materials, m.id, c1, 0, "material", _model.materials.size());
    _model.materials.push_back(m);
}

void DeckBuilder::hourglass(const Block& b) {
    const std::size_t step = b.option == Option::Title ? 2 : 1;
    for (std::size_t k = step - 1; k < b.cards.size() + step - 1; k += step) {
        const Card c(b.context, required(b, k, "the hourglass card (HGID IHQ QM ...)"), kHourglass);
        fe::Hourglass h;
        h.id = positiveId(c, 0);
        h.ihq = c.integer(1, 0);
        if (h.ihq < 0 || h.ihq > 5)
            c.fail(1, fmt::format("IHQ {} is not supported (0: the *CONTROL_HOURGLASS value, "
                                  "1-3 viscous, 4-5 stiffness)",
                                  h.ihq));
        h.qm = c.realOrDefault(2, 0.1);
        if (h.qm < 0.0) c.fail(2, fmt::format("QM {} must not be negative", h.qm));
        define(_hourglasses, h.id, c, 0, "hourglass", _model.hourglasses.size());
        _model.hourglasses.push_back(h);
    }
}

// ---------------------------------------------------------------------------------------------
// The end: references, derived values, warnings

std::string DeckBuilder::skippedHint(std::string_view prefix, std::string_view read) const {
    // A reference to something a skipped keyword would have defined: say so, it is the likely
    // cause (e.g. a part of shells whose *SECTION_SHELL was skipped).
    std::string names;
    for (const auto& [name, count] : _unknown)
        if (std::string_view(name).substr(0, prefix.size()) == prefix)
            names += (names.empty() ? "" : ", ") + name;
    if (names.empty()) return {};
    return fmt::format(" (skipped, not supported: {}; only {} {} read)", names, read,
                       read.find(" and ") == std::string_view::npos ? "is" : "are");
}

void DeckBuilder::checkReferences() {
    for (std::size_t i = 0; i < _model.parts.size(); ++i) {
        const fe::Part& p = _model.parts[i];
        const Loc loc = _partCardLoc[i];
        if (!_sections.find(p.section))
            failAt(loc,
                   fmt::format("part {} references section {}, which is not defined{}", p.id,
                               p.section, skippedHint("*SECTION_", "*SECTION_SOLID")),
                   "*PART", "SECID");
        if (!_materials.find(p.material))
            failAt(loc,
                   fmt::format("part {} references material {}, which is not defined{}", p.id,
                               p.material, skippedHint("*MAT_", "*MAT_ELASTIC and *MAT_RIGID")),
                   "*PART", "MID");
        if (p.hourglass != 0 && !_hourglasses.find(p.hourglass))
            failAt(loc,
                   fmt::format("part {} references hourglass {}, which is not defined", p.id,
                               p.hourglass),
                   "*PART", "HGID");
    }

    for (std::size_t i = 0; i < _model.solids.size(); ++i) {
        const fe::SolidElement& e = _model.solids[i];
        const auto* part = _parts.find(e.part);
        if (!part)
            failAt(_solidLoc[i],
                   fmt::format("element {} references part {}, which is not defined{}", e.id,
                               e.part, skippedHint("*PART_", "*PART")),
                   "*ELEMENT_SOLID", "PID");
        for (std::size_t j = 0; j < 8; ++j)
            if (!_nodes.find(e.nodes[j]))
                failAt(_solidNodeLoc[i],
                       fmt::format("element {} references node {}, which is not defined", e.id,
                                   e.nodes[j]),
                       "*ELEMENT_SOLID", kNodeFields[j]);
        const fe::Part& p = _model.parts[part->index];
        const fe::Section& s = _model.sections[_sections.find(p.section)->index];
        if (s.elform == 10 && !e.isTetrahedron())
            failAt(_solidLoc[i],
                   fmt::format("element {} is a hexahedron, but its part {} has section {} with "
                               "ELFORM 10 (tetrahedra)",
                               e.id, p.id, s.id),
                   "*ELEMENT_SOLID", "PID");
    }

    for (const Ref& ref : _refs) {
        const std::string& keyword = _keywordNames[ref.keyword];
        // `prefix`: the kind of keyword that would have defined it, for the skipped-keyword hint.
        const auto missing = [&](std::string_view what, std::string_view prefix,
                                 std::string_view read) {
            failAt(ref.loc,
                   fmt::format("{} {} is not defined{}", what, ref.id, skippedHint(prefix, read)),
                   keyword, ref.field);
        };
        switch (ref.kind) {
        case RefKind::Node:
            if (!_nodes.find(ref.id)) missing("node", "*NODE_", "*NODE");
            break;
        case RefKind::Solid:
            if (!_solids.find(ref.id))
                missing("solid element", "*ELEMENT_SOLID_", "*ELEMENT_SOLID");
            break;
        case RefKind::Part:
            if (!_parts.find(ref.id)) missing("part", "*PART_", "*PART");
            break;
        case RefKind::RigidPart: {
            const auto* part = _parts.find(ref.id);
            if (!part) missing("part", "*PART_", "*PART");
            const fe::Part& p = _model.parts[part->index];
            const auto* material = _materials.find(p.material);
            if (material && _model.materials[material->index].kind != fe::Material::Kind::Rigid)
                failAt(ref.loc,
                       fmt::format("part {} is not rigid (its material {} is not *MAT_RIGID)", p.id,
                                   p.material),
                       keyword, ref.field);
            break;
        }
        case RefKind::NodeSet:
            if (!_nodeSets.find(ref.id))
                missing("node set", "*SET_NODE", "*SET_NODE(_LIST)(_GENERATE)");
            break;
        case RefKind::PartSet:
            if (!_partSets.find(ref.id))
                missing("part set", "*SET_PART", "*SET_PART(_LIST)(_GENERATE)");
            break;
        case RefKind::SegmentSet:
            if (!_segmentSets.find(ref.id)) missing("segment set", "*SET_SEGMENT", "*SET_SEGMENT");
            break;
        case RefKind::Curve:
            if (!_curves.find(ref.id)) missing("curve", "*DEFINE_CURVE", "*DEFINE_CURVE");
            break;
        }
    }
}

} // namespace koppla::dyna
