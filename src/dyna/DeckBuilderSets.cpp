// Sets, curves and output requests (docs/theory/dyna.md §2).

#include "dyna/DeckBuilder.hpp"
#include "dyna/FieldKinds.hpp"

#include <fmt/format.h>

#include <unordered_set>

namespace koppla::dyna {

namespace {

using namespace fields;

constexpr Field kSetHead[] = {{"SID", 10, I}, {"DA1", 10, R},     {"DA2", 10, R},
                              {"DA3", 10, R}, {"DA4", 10, R},     {"SOLVER", 10, T},
                              {"ITS", 10, S}, {"(unused)", 10, S}};

constexpr Field kNodeIds[] = {{"NID1", 10, I}, {"NID2", 10, I}, {"NID3", 10, I}, {"NID4", 10, I},
                              {"NID5", 10, I}, {"NID6", 10, I}, {"NID7", 10, I}, {"NID8", 10, I}};

constexpr Field kPartIds[] = {{"PID1", 10, I}, {"PID2", 10, I}, {"PID3", 10, I}, {"PID4", 10, I},
                              {"PID5", 10, I}, {"PID6", 10, I}, {"PID7", 10, I}, {"PID8", 10, I}};

constexpr Field kSegment[] = {{"N1", 10, I}, {"N2", 10, I}, {"N3", 10, I}, {"N4", 10, I},
                              {"A1", 10, R}, {"A2", 10, R}, {"A3", 10, R}, {"A4", 10, R}};

constexpr Field kHistoryIds[] = {{"ID1", 10, I}, {"ID2", 10, I}, {"ID3", 10, I}, {"ID4", 10, I},
                                 {"ID5", 10, I}, {"ID6", 10, I}, {"ID7", 10, I}, {"ID8", 10, I}};

constexpr Field kHistoryId[] = {{"ID", 10, I}, {"HEADING", 70, T}};

constexpr Field kCurveHead[] = {{"LCID", 10, I},   {"SIDR", 10, I}, {"SFA", 10, R},
                                {"SFO", 10, R},    {"OFFA", 10, R}, {"OFFO", 10, R},
                                {"DATTYP", 10, I}, {"LCINT", 10, S}};

constexpr Field kCurvePoint[] = {{"A1", 20, R}, {"O1", 20, R}};

constexpr Field kDatabase[] = {{"DT", 10, R},       {"BINARY", 10, S},   {"LCUR", 10, I},
                               {"IOOPT", 10, S},    {"(option)", 10, S}, {"(option)", 10, S},
                               {"(option)", 10, S}, {"(option)", 10, S}};

constexpr Field kD3plot[] = {{"DT", 10, R},       {"LCDT", 10, I},    {"BEAM", 10, S},
                             {"NPLTC", 10, I},    {"PSETID", 10, I},  {"(unused)", 10, S},
                             {"(unused)", 10, S}, {"(unused)", 10, S}};

constexpr Field kRanges[] = {{"B1BEG", 10, I}, {"B1END", 10, I}, {"B2BEG", 10, I},
                             {"B2END", 10, I}, {"B3BEG", 10, I}, {"B3END", 10, I},
                             {"B4BEG", 10, I}, {"B4END", 10, I}};
constexpr Field kSolidIds[] = {{"EID1", 10, I}, {"EID2", 10, I}, {"EID3", 10, I}, {"EID4", 10, I},
                               {"EID5", 10, I}, {"EID6", 10, I}, {"EID7", 10, I}, {"EID8", 10, I}};
constexpr Field kSetIds[] = {{"SID1", 10, I}, {"SID2", 10, I}, {"SID3", 10, I}, {"SID4", 10, I},
                             {"SID5", 10, I}, {"SID6", 10, I}, {"SID7", 10, I}, {"SID8", 10, I}};

void requireNonNegative(const Card& c, std::size_t field) {
    if (c.real(field) < 0.0)
        c.fail(field,
               fmt::format("{} must not be negative, found {}", c.fieldName(field), c.real(field)));
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Sets

void DeckBuilder::setNodeList(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID DA1 ...)"), kSetHead);
    fe::NodeSet set;
    set.id = positiveId(head, 0);
    set.title = title(b);
    define(_nodeSets, set.id, head, 0, "node set", _model.nodeSets.size());
    set.nodes = listedIds(b, kNodeIds, RefKind::Node);
    _model.nodeSets.push_back(std::move(set));
}

std::vector<int> DeckBuilder::listedIds(const Block& b, std::span<const Field> layout, RefKind kind) {
    std::vector<int> ids;
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    for (std::size_t j = k + 1; j < b.cards.size(); ++j) {
        if (isBlank(b.cards[j].text)) continue;
        const Card c(b.context, b.cards[j], layout);
        for (std::size_t f = 0; f < layout.size(); ++f) {
            if (c.blank(f) || c.integer(f) == 0) continue;
            ids.push_back(positiveId(c, f));
            reference(kind, ids.back(), c, f);
        }
    }
    return ids;
}

// *SET_NODE_LIST_GENERATE / *SET_PART_LIST_GENERATE: ranges B1BEG B1END ... (4 per line); every id
// of a range must exist (nodes: checked at the end), a range that runs backwards is an error.
std::vector<int> DeckBuilder::generatedIds(const Block& b, RefKind kind) {
    std::vector<int> ids;
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    for (std::size_t j = k + 1; j < b.cards.size(); ++j) {
        if (isBlank(b.cards[j].text)) continue;
        const Card c(b.context, b.cards[j], kRanges);
        for (std::size_t f = 0; f < 8; f += 2) {
            if (c.integer(f) == 0 && c.integer(f + 1) == 0) continue;
            const int first = positiveId(c, f);
            const int last = positiveId(c, f + 1);
            if (last < first) c.fail(f + 1, fmt::format("range {}-{} runs backwards", first, last));
            if (last - first > 100'000'000)
                c.fail(f + 1, fmt::format("range {}-{} is implausibly long", first, last));
            for (int id = first; id <= last; ++id) {
                ids.push_back(id);
                reference(kind, id, c, f);
            }
        }
    }
    return ids;
}

void DeckBuilder::setNodeListGenerate(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID DA1 ...)"), kSetHead);
    fe::NodeSet set;
    set.id = positiveId(head, 0);
    set.title = title(b);
    define(_nodeSets, set.id, head, 0, "node set", _model.nodeSets.size());
    set.nodes = generatedIds(b, RefKind::Node);
    _model.nodeSets.push_back(std::move(set));
}

void DeckBuilder::setPartListGenerate(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID DA1 ...)"), kSetHead);
    fe::PartSet set;
    set.id = positiveId(head, 0);
    define(_partSets, set.id, head, 0, "part set", _model.partSets.size());
    set.parts = generatedIds(b, RefKind::Part);
    _model.partSets.push_back(std::move(set));
}

void DeckBuilder::setPartList(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID DA1 ...)"), kSetHead);
    fe::PartSet set;
    set.id = positiveId(head, 0);
    define(_partSets, set.id, head, 0, "part set", _model.partSets.size());
    set.parts = listedIds(b, kPartIds, RefKind::Part);
    _model.partSets.push_back(std::move(set));
}

void DeckBuilder::setSegment(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID DA1 ...)"), kSetHead);
    fe::SegmentSet set;
    set.id = positiveId(head, 0);
    set.title = title(b);
    define(_segmentSets, set.id, head, 0, "segment set", _model.segmentSets.size());
    for (std::size_t j = k + 1; j < b.cards.size(); ++j) {
        if (isBlank(b.cards[j].text)) continue;
        const Card c(b.context, b.cards[j], kSegment);
        std::array<int, 4> segment{};
        for (std::size_t f = 0; f < 3; ++f) segment[f] = positiveId(c, f);
        // A triangle repeats N3 in N4; a blank N4 is taken to mean the same.
        segment[3] = c.blank(3) || c.integer(3) == 0 ? segment[2] : positiveId(c, 3);
        for (std::size_t f = 0; f < 4; ++f) reference(RefKind::Node, segment[f], c, f);
        set.segments.push_back(segment);
    }
    _model.segmentSets.push_back(std::move(set));
}

void DeckBuilder::setSolid(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (SID SOLVER)"), kSetHead);
    const int id = positiveId(head, 0);
    define(_solidSets, id, head, 0, "solid set", _solidSetMembers.size());
    _solidSetMembers.push_back(listedIds(b, kSolidIds, RefKind::Solid));
}

// ---------------------------------------------------------------------------------------------
// Curves

void DeckBuilder::defineCurve(const Block& b) {
    const std::size_t k = b.option == Option::Title ? 1 : 0;
    const Card head(b.context, required(b, k, "card 1 (LCID SIDR SFA ...)"), kCurveHead);
    fe::Curve curve;
    curve.id = positiveId(head, 0);
    ignored(head, 1); // SIDR: dynamic relaxation
    // SFA and SFO: "EQ.0.0: default set to 1.0" (the LS-DYNA field descriptions in pydyna).
    curve.sfa = head.realOrDefault(2, 1.0);
    curve.sfo = head.realOrDefault(3, 1.0);
    curve.offa = head.real(4);
    curve.offo = head.real(5);
    if (head.integer(6) != 0)
        head.fail(6, fmt::format("DATTYP {} is not supported (0: a curve of increasing "
                                 "abscissae)",
                                 head.integer(6)));
    define(_curves, curve.id, head, 0, "curve", _model.curves.size());
    for (std::size_t j = k + 1; j < b.cards.size(); ++j) {
        if (isBlank(b.cards[j].text)) continue;
        const Card c(b.context, b.cards[j], kCurvePoint);
        const double a = c.real(0);
        if (!curve.abscissa.empty() && !(a > curve.abscissa.back()))
            c.fail(0, fmt::format("curve {}: abscissa {} {} the previous one, {} (abscissae must "
                                  "increase strictly)",
                                  curve.id, a, a == curve.abscissa.back() ? "repeats" : "is below",
                                  curve.abscissa.back()));
        curve.abscissa.push_back(a);
        curve.ordinate.push_back(c.real(1));
    }
    if (curve.abscissa.empty()) head.fail(0, fmt::format("curve {} has no points", curve.id));
    _model.curves.push_back(std::move(curve));
}

// ---------------------------------------------------------------------------------------------
// Output requests

double DeckBuilder::databaseInterval(const Block& b) {
    noMoreCards(b, 1);
    const Card c(b.context, optional(b, 0), kDatabase);
    requireNonNegative(c, 0);
    ignored(c, 2);
    return c.real(0);
}

void DeckBuilder::databaseNodout(const Block& b) {
    _model.database.nodoutDt = databaseInterval(b);
}
void DeckBuilder::databaseElout(const Block& b) {
    _model.database.eloutDt = databaseInterval(b);
}
void DeckBuilder::databaseGlstat(const Block& b) {
    _model.database.glstatDt = databaseInterval(b);
}

void DeckBuilder::databaseD3plot(const Block& b) {
    // Card 2 (IOOPT RATE CUTOFF ...) is about filtering; not used.
    const Card c(b.context, optional(b, 0), kD3plot);
    _model.database.d3plotDt = c.real(0);
    requireNonNegative(c, 0);
    _model.database.d3plotCurve = c.integer(1);
    if (_model.database.d3plotCurve < 0) c.fail(1, "LCDT must not be negative (a curve id, or 0)");
    if (_model.database.d3plotCurve > 0) reference(RefKind::Curve, _model.database.d3plotCurve, c, 1);
    ignored(c, 2);
    ignored(c, 4);
    // NPLTC > 0: DT = ENDTIM / NPLTC, overriding DT (resolved when the deck is read).
    _d3plotCount = c.integer(3);
    if (_d3plotCount < 0) c.fail(3, "NPLTC must not be negative");
}

void DeckBuilder::history(const Block& b, std::vector<int>& ids, RefKind kind) {
    for (const SourceLine& line : b.cards) {
        if (isBlank(line.text)) continue;
        if (b.option == Option::Id) { // _ID: one "ID HEADING" per line
            const Card c(b.context, line, kHistoryId);
            ids.push_back(positiveId(c, 0));
            reference(kind, ids.back(), c, 0);
            continue;
        }
        const Card c(b.context, line, kHistoryIds);
        for (std::size_t f = 0; f < 8; ++f) {
            if (c.blank(f) || c.integer(f) == 0) continue;
            ids.push_back(positiveId(c, f));
            reference(kind, ids.back(), c, f);
        }
    }
}

void DeckBuilder::historySets(const Block& b, std::vector<std::pair<int, Loc>>& sets) {
    for (const SourceLine& line : b.cards) {
        if (isBlank(line.text)) continue;
        const Card c(b.context, line, kSetIds);
        for (std::size_t f = 0; f < 8; ++f) {
            if (c.blank(f) || c.integer(f) == 0) continue;
            sets.emplace_back(positiveId(c, f), locOf(line));
            // Checked when the sets are expanded at the end (expandHistorySets).
        }
    }
}

void DeckBuilder::expandHistorySets(const std::vector<std::pair<int, Loc>>& sets, bool solids,
                                    std::vector<int>& ids) const {
    std::unordered_set<int> seen(ids.begin(), ids.end());
    for (const auto& [id, loc] : sets) {
        const Registry::Entry* entry = solids ? _solidSets.find(id) : _nodeSets.find(id);
        if (!entry)
            failAt(loc, fmt::format("{} set {} is not defined", solids ? "solid" : "node", id),
                   solids ? "*DATABASE_HISTORY_SOLID_SET" : "*DATABASE_HISTORY_NODE_SET", "ID");
        const auto& members =
            solids ? _solidSetMembers[entry->index] : _model.nodeSets[entry->index].nodes;
        for (const int member : members)
            if (seen.insert(member).second) ids.push_back(member);
    }
}

void DeckBuilder::databaseHistoryNodeSet(const Block& b) {
    historySets(b, _historyNodeSets);
}
void DeckBuilder::databaseHistorySolidSet(const Block& b) {
    historySets(b, _historySolidSets);
}

void DeckBuilder::databaseHistoryNode(const Block& b) {
    history(b, _model.database.historyNodes, RefKind::Node);
}
void DeckBuilder::databaseHistorySolid(const Block& b) {
    history(b, _model.database.historySolids, RefKind::Solid);
}

} // namespace koppla::dyna
