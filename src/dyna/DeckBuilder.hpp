#pragma once
// The reader's working state (internal to src/dyna): splits files into keyword blocks, follows
// *INCLUDE, defines *PARAMETERs, turns each known keyword into fe::Model entities and, at the end,
// checks every reference (docs/theory/dyna.md).

#include "dyna/Card.hpp"
#include "dyna/DeckReader.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <span>
#include <vector>

namespace koppla::dyna {

class DeckBuilder {
  public:
    explicit DeckBuilder(const ReadOptions& options);

    // Reads one file; `format` is the one in force where it is included (the deck: standard).
    void readFile(const std::filesystem::path& path, CardFormat format);
    // Checks the references and hands over the model.
    DeckResult finish();

    static constexpr unsigned kOptionId = 1, kOptionTitle = 2, kOptionMpp = 4;

  private:
    enum class Option : std::uint8_t { None, Id, Title };

    struct Block {
        std::string keyword; // "*SET_NODE_LIST_TITLE": upper case, without "+"/"-"
        std::string base;    // "SET_NODE_LIST": without the _ID/_TITLE option
        Option option = Option::None;
        bool mpp = false; // the _MPP option (contacts): MPP cards after the ID card
        CardContext context;
        SourceLine header;
        std::vector<SourceLine> cards; // data lines, comments removed, trailing blank lines too
    };

    using Handler = void (DeckBuilder::*)(const Block&);
    struct KeywordSpec {
        std::string_view base;
        Handler handler;
        unsigned options; // the kOption* bits the keyword takes
    };
    static const std::vector<KeywordSpec>& keywordSpecs();

    // Where an entity or a reference was written: the file index and line.
    struct Loc {
        int file = 0;
        int line = 0;
    };
    // Ids of one kind of entity, with where each was defined.
    struct Registry {
        struct Entry {
            std::size_t index; // into the fe::Model vector
            Loc loc;
        };
        std::unordered_map<int, Entry> entries;
        // Room for `extra` more ids without rehashing on the way, growing geometrically.
        void reserveMore(std::size_t extra) {
            const std::size_t needed = entries.size() + extra;
            if (needed > entries.bucket_count() * entries.max_load_factor())
                entries.reserve(std::max(needed, 2 * entries.size()));
        }
        const Entry* find(int id) const {
            const auto it = entries.find(id);
            return it == entries.end() ? nullptr : &it->second;
        }
    };
    enum class RefKind : std::uint8_t {
        Node,
        Solid,
        Part,
        RigidPart,
        NodeSet,
        PartSet,
        SegmentSet,
        Curve
    };
    // A reference to check once the whole deck is read (entities may come in any order).
    struct Ref {
        RefKind kind;
        int id;
        Loc loc;
        std::uint32_t keyword; // index into _keywordNames
        std::string_view field;
    };

    // Reading.
    void dispatch(Block& block);
    void include(const Block& block);
    void includePath(const Block& block, bool relative);
    void parameter(const Block& block);
    void keywordLine(const Block& block);

    // Keyword handlers (DeckBuilder.cpp: mesh, parts, materials; DeckBuilderConditions.cpp: sets,
    // curves, boundary conditions, loads, contacts, controls, output).
    void node(const Block& b);
    void elementSolid(const Block& b);
    void part(const Block& b);
    void sectionSolid(const Block& b);
    void matElastic(const Block& b);
    void matRigid(const Block& b);
    void hourglass(const Block& b);
    void setNodeList(const Block& b);
    void setPartList(const Block& b);
    void setSegment(const Block& b);
    void setSolid(const Block& b);
    void setNodeListGenerate(const Block& b);
    void setPartListGenerate(const Block& b);
    std::vector<int> generatedIds(const Block& b, RefKind kind);
    // The ids of a *SET_..._LIST's cards after its head, 8 per line, blanks and zeros skipped.
    std::vector<int> listedIds(const Block& b, std::span<const Field> layout, RefKind kind);
    void defineCurve(const Block& b);
    void boundarySpcSet(const Block& b);
    void boundarySpcNode(const Block& b);
    void prescribedMotionSet(const Block& b);
    void prescribedMotionNode(const Block& b);
    void prescribedMotionRigid(const Block& b);
    void initialVelocity(const Block& b);
    void initialVelocityNode(const Block& b);
    void initialVelocityGeneration(const Block& b);
    void loadSegmentSet(const Block& b);
    void contactAutomatic(const Block& b);
    void contactTied(const Block& b);
    void controlTermination(const Block& b);
    void controlTimestep(const Block& b);
    void controlContact(const Block& b);
    void controlHourglass(const Block& b);
    void dampingPartStiffness(const Block& b);
    void dampingPartStiffnessSet(const Block& b);
    void dampingFrequencyRange(const Block& b);
    void databaseNodout(const Block& b);
    void databaseElout(const Block& b);
    void databaseGlstat(const Block& b);
    void databaseD3plot(const Block& b);
    void databaseHistoryNode(const Block& b);
    void databaseHistorySolid(const Block& b);
    void databaseHistoryNodeSet(const Block& b);
    void databaseHistorySolidSet(const Block& b);

    void contact(const Block& b, fe::Contact::Kind kind);
    void prescribedMotion(const Block& b, fe::PrescribedMotion::Target target);
    double databaseInterval(const Block& b);
    void history(const Block& b, std::vector<int>& ids, RefKind kind);
    void historySets(const Block& b, std::vector<std::pair<int, Loc>>& sets);

    // Helpers.
    static Loc locOf(const SourceLine& line) { return {line.file, line.line}; }
    std::string whereOf(Loc loc) const;
    // A positive id in field i (an error when blank, zero or negative).
    static int positiveId(const Card& card, std::size_t i);
    // A constraint code 0-7 in field i.
    static int constraintCode(const Card& card, std::size_t i);
    // Registers an id; an error naming both places if it is already there.
    void define(Registry& registry, int id, const Card& card, std::size_t field,
                std::string_view what, std::size_t index) const;
    void reference(RefKind kind, int id, const Card& card, std::size_t field);
    // A field that is read but not supported: a warning (collected, with counts) unless it is blank
    // or equal to `fallback`.
    void ignored(const Card& card, std::size_t field, double fallback = 0.0);
    void warn(const std::string& key, const std::string& message, const SourceLine& line,
              const CardContext& context);
    // The data cards of a keyword whose cards repeat: the non-blank lines, or, with the _ID
    // option, the card after each ID card (ID, HEADING), which is checked.
    std::vector<std::size_t> dataCards(const Block& b) const;
    // A card that must be there; an error naming the keyword when the block ends before it.
    const SourceLine& required(const Block& b, std::size_t index, std::string_view what) const;
    // An optional card: the block's line, or a blank line when the block ends before it.
    static SourceLine optional(const Block& b, std::size_t index);
    // The title line of a block with the _TITLE option (trimmed), "" without it.
    static std::string title(const Block& b);
    void noMoreCards(const Block& b, std::size_t count) const;
    std::uint32_t internKeyword(const std::string& keyword);

    void checkReferences();
    // " (skipped, not supported: *SECTION_SHELL; ...)" when keywords starting with `prefix` were
    // skipped, else "".
    std::string skippedHint(std::string_view prefix, std::string_view read) const;
    // Inverted or zero-volume solids (an error at the element's node card), folded corners (a
    // warning); after checkReferences (every node exists).
    void checkGeometry();
    // The members of the sets named by history requests, appended to `ids` (no repeats).
    void expandHistorySets(const std::vector<std::pair<int, Loc>>& sets, bool solids,
                           std::vector<int>& ids) const;
    [[noreturn]] void failAt(Loc loc, std::string_view what, std::string_view keyword,
                             std::string_view field) const;

    ReadOptions _options;
    fe::Model _model;
    std::vector<std::string> _fileNames;
    std::vector<std::filesystem::path> _filePaths;
    std::vector<std::unique_ptr<std::string>> _contents; // kept: SourceLines view into them
    std::vector<std::filesystem::path> _includeStack;    // for include cycles
    std::vector<std::filesystem::path> _searchPaths;     // *INCLUDE_PATH(_RELATIVE) folders
    std::vector<CardFormat*> _fileFormats;               // the format of each open file
    Parameters _parameters;
    bool _haveTitle = false;

    Registry _nodes, _solids, _parts, _sections, _materials, _hourglasses, _nodeSets, _segmentSets,
        _partSets, _curves, _contacts;
    // Per part: where its SECID, MID and HGID were written (card 2).
    std::vector<Loc> _partCardLoc;
    // Per element: where its EID/PID and its node ids were written (one line or two).
    std::vector<Loc> _solidLoc, _solidNodeLoc;
    std::vector<Ref> _refs;
    std::deque<std::string> _keywordNames;
    std::unordered_map<std::string, std::uint32_t> _keywordIndex;
    std::uint32_t _currentKeyword = 0; // the keyword being read, for references
    // *SET_SOLID (not part of fe::Model: only history requests use it here).
    Registry _solidSets;
    std::vector<std::vector<int>> _solidSetMembers;
    // *DATABASE_HISTORY_NODE_SET / _SOLID_SET: the set ids and where they were written.
    std::vector<std::pair<int, Loc>> _historyNodeSets, _historySolidSets;
    int _d3plotCount = 0; // NPLTC: DT = ENDTIM / NPLTC, resolved at the end

    std::vector<std::pair<std::string, int>> _unknown;
    std::unordered_map<std::string, std::size_t> _unknownIndex;
    std::vector<std::string> _unknownFirst; // file:line of each unknown keyword's first use
    struct Warning {
        std::string message;
        std::string firstWhere;
        int count = 0;
    };
    std::vector<Warning> _warnings;
    std::unordered_map<std::string, std::size_t> _warningIndex;
};

} // namespace koppla::dyna
