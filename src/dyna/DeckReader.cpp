// The reading side of the deck builder: files split into keyword blocks, *KEYWORD LONG=/I10=,
// *TITLE, *INCLUDE, *PARAMETER, the dispatch of a block to its keyword handler, and the end of
// reading (docs/theory/dyna.md §1).

#include "dyna/DeckBuilder.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>

namespace koppla::dyna {

namespace fs = std::filesystem;

namespace {

constexpr auto T = FieldKind::Text;

// The whole file in one read (decks reach hundreds of MB: no stream-to-string copies).
std::string readWholeFile(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(fmt::format("{}: no such file (or not a regular file)", path.string()));
    std::ifstream in(path, std::ios::binary);
    const auto size = fs::file_size(path, ec);
    if (!in || ec) throw Error(fmt::format("{}: cannot open the file", path.string()));
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size)
        throw Error(fmt::format("{}: cannot read the file", path.string()));
    return text;
}

constexpr Field kParameter[] = {{"PRMR1", 10, T}, {"VAL1", 10, T},  {"PRMR2", 10, T},
                                {"VAL2", 10, T},  {"PRMR3", 10, T}, {"VAL3", 10, T},
                                {"PRMR4", 10, T}, {"VAL4", 10, T}};

std::string blockWhere(const CardContext& context, const SourceLine& line) {
    return whereOf(context, line);
}

} // namespace

DeckBuilder::DeckBuilder(const ReadOptions& options) : _options(options) {}

std::string DeckBuilder::whereOf(Loc loc) const {
    return fmt::format("{}:{}", _fileNames.at(static_cast<std::size_t>(loc.file)), loc.line);
}

void DeckBuilder::failAt(Loc loc, std::string_view what, std::string_view keyword,
                         std::string_view field) const {
    dyna::fail(whereOf(loc), what, keyword, field);
}

// ---------------------------------------------------------------------------------------------
// Files and blocks

void DeckBuilder::readFile(const fs::path& path, CardFormat format) {
    const int fileIndex = static_cast<int>(_fileNames.size());
    _contents.push_back(std::make_unique<std::string>(readWholeFile(path)));
    _fileNames.push_back(path.string());
    _filePaths.push_back(path);
    std::error_code ec;
    _includeStack.push_back(fs::weakly_canonical(path, ec));
    CardFormat fileFormat = format;
    _fileFormats.push_back(&fileFormat);

    const std::string& text = *_contents.back();
    std::optional<Block> block;
    const auto flush = [&] {
        if (!block) return;
        while (!block->cards.empty() && isBlank(block->cards.back().text)) block->cards.pop_back();
        Block current = std::move(*block);
        block.reset();
        dispatch(current);
    };

    std::size_t pos = 0;
    int lineNo = 0;
    while (pos < text.size()) {
        const auto newline = text.find('\n', pos);
        const std::size_t end = newline == std::string::npos ? text.size() : newline;
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (!line.empty() && line.front() == '$') continue; // comment ($, $#), column 1
        std::size_t first = 0;
        while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
        if (first == line.size()) first = std::string_view::npos;
        if (first != std::string_view::npos && line[first] == '$')
            // LS-DYNA's comments start in column 1 (OpenRadioss syntax_info); read as a comment,
            // an indented "$" could hide a card that was meant as data, read as data it fails.
            throw Error(fmt::format("{}:{}: '$' in column {}: a comment line starts with '$' in "
                                    "column 1",
                                    _fileNames[fileIndex], lineNo, first + 1));
        const SourceLine source{line, fileIndex, lineNo};
        if (first != std::string_view::npos && line[first] == '*') {
            flush();
            auto rest = line.substr(first + 1);
            std::string name = toUpper(rest.substr(0, rest.find_first_of(" \t")));
            CardFormat blockFormat = fileFormat;
            if (!name.empty() && name.back() == '+') {
                blockFormat.longFormat = true;
                name.pop_back();
            } else if (!name.empty() && name.back() == '-') {
                blockFormat.longFormat = false;
                name.pop_back();
            }
            if (name.empty())
                throw Error(fmt::format("{}:{}: a keyword line without a keyword name",
                                        _fileNames[fileIndex], lineNo));
            if (name == "END") break; // the rest of this file is not read
            block.emplace();
            block->keyword = "*" + name;
            block->header = source;
            block->context.format = blockFormat;
            continue;
        }
        if (!block) {
            if (first == std::string_view::npos) continue;
            throw Error(fmt::format("{}:{}: data line before the first keyword",
                                    _fileNames[fileIndex], lineNo));
        }
        block->cards.push_back(source);
    }
    flush();
    _fileFormats.pop_back();
    _includeStack.pop_back();
}

const std::vector<DeckBuilder::KeywordSpec>& DeckBuilder::keywordSpecs() {
    using D = DeckBuilder;
    // Options: which of the suffixes _ID (an ID/HEADING card), _TITLE (a title line) and _MPP
    // (MPP decomposition cards) the keyword takes; OpenRadioss' syntax_info strips the same ones.
    constexpr unsigned Id = kOptionId, Ti = kOptionTitle, Mpp = kOptionMpp;
    static const std::vector<KeywordSpec> specs = {
        {"NODE", &D::node, 0},
        {"ELEMENT_SOLID", &D::elementSolid, 0},
        {"PART", &D::part, 0},
        {"SECTION_SOLID", &D::sectionSolid, Ti},
        {"MAT_ELASTIC", &D::matElastic, Ti},
        {"MAT_001", &D::matElastic, Ti},
        {"MAT_RIGID", &D::matRigid, Ti},
        {"MAT_020", &D::matRigid, Ti},
        {"HOURGLASS", &D::hourglass, Ti},
        {"SET_NODE_LIST_GENERATE", &D::setNodeListGenerate, Ti},
        {"SET_NODE_LIST", &D::setNodeList, Ti},
        {"SET_NODE", &D::setNodeList, Ti},
        {"SET_PART_LIST_GENERATE", &D::setPartListGenerate, Ti},
        {"SET_PART_LIST", &D::setPartList, Ti},
        {"SET_PART", &D::setPartList, Ti},
        {"SET_SOLID", &D::setSolid, Ti},
        {"SET_SEGMENT", &D::setSegment, Ti},
        {"DEFINE_CURVE", &D::defineCurve, Ti},
        {"BOUNDARY_SPC_SET", &D::boundarySpcSet, Id},
        {"BOUNDARY_SPC_NODE", &D::boundarySpcNode, Id},
        {"BOUNDARY_PRESCRIBED_MOTION_SET", &D::prescribedMotionSet, Id},
        {"BOUNDARY_PRESCRIBED_MOTION_NODE", &D::prescribedMotionNode, Id},
        {"BOUNDARY_PRESCRIBED_MOTION_RIGID", &D::prescribedMotionRigid, Id},
        {"INITIAL_VELOCITY", &D::initialVelocity, 0},
        {"INITIAL_VELOCITY_NODE", &D::initialVelocityNode, 0},
        {"INITIAL_VELOCITY_GENERATION", &D::initialVelocityGeneration, 0},
        {"LOAD_SEGMENT_SET", &D::loadSegmentSet, Id},
        {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", &D::contactAutomatic, Id | Ti | Mpp},
        {"CONTACT_TIED_SURFACE_TO_SURFACE", &D::contactTied, Id | Ti | Mpp},
        {"CONTROL_TERMINATION", &D::controlTermination, 0},
        {"CONTROL_TIMESTEP", &D::controlTimestep, 0},
        {"CONTROL_CONTACT", &D::controlContact, 0},
        {"CONTROL_HOURGLASS", &D::controlHourglass, 0},
        {"DAMPING_PART_STIFFNESS", &D::dampingPartStiffness, 0},
        {"DAMPING_PART_STIFFNESS_SET", &D::dampingPartStiffnessSet, 0},
        {"DAMPING_FREQUENCY_RANGE", &D::dampingFrequencyRange, 0},
        {"DATABASE_NODOUT", &D::databaseNodout, 0},
        {"DATABASE_ELOUT", &D::databaseElout, 0},
        {"DATABASE_GLSTAT", &D::databaseGlstat, 0},
        {"DATABASE_BINARY_D3PLOT", &D::databaseD3plot, 0},
        {"DATABASE_HISTORY_NODE", &D::databaseHistoryNode, Id},
        {"DATABASE_HISTORY_NODE_SET", &D::databaseHistoryNodeSet, 0},
        {"DATABASE_HISTORY_SOLID", &D::databaseHistorySolid, Id},
        {"DATABASE_HISTORY_SOLID_SET", &D::databaseHistorySolidSet, 0},
    };
    return specs;
}

namespace {

// The options written after `base` in `name` ("_ID", "_TITLE", "_MPP", in any order, each once),
// if all of them are among `allowed`; std::nullopt if `name` is not `base` with options.
std::optional<unsigned> matchOptions(std::string_view name, std::string_view base,
                                     unsigned allowed) {
    if (name.substr(0, base.size()) != base) return std::nullopt;
    std::string_view rest = name.substr(base.size());
    unsigned options = 0;
    while (!rest.empty()) {
        unsigned option = 0;
        std::string_view token;
        for (const auto& [text, bit] :
             {std::pair<std::string_view, unsigned>{"_ID", DeckBuilder::kOptionId},
              {"_TITLE", DeckBuilder::kOptionTitle},
              {"_MPP", DeckBuilder::kOptionMpp}})
            if (rest.substr(0, text.size()) == text &&
                (rest.size() == text.size() || rest[text.size()] == '_')) {
                option = bit;
                token = text;
            }
        if (option == 0 || (allowed & option) == 0 || (options & option) != 0) return std::nullopt;
        options |= option;
        rest.remove_prefix(token.size());
    }
    return options;
}

} // namespace

void DeckBuilder::dispatch(Block& block) {
    block.context.keyword = block.keyword;
    block.context.parameters = &_parameters;
    block.context.fileNames = &_fileNames;
    const std::string_view name = std::string_view(block.keyword).substr(1);

    if (name == "KEYWORD") return keywordLine(block);
    if (name == "TITLE") {
        if (block.cards.size() > 1)
            dyna::fail(blockWhere(block.context, block.cards[1]),
                       "*TITLE takes one line, the title", block.keyword);
        if (!_haveTitle && !block.cards.empty())
            _model.title = std::string(trim(block.cards[0].text));
        _haveTitle = true;
        return;
    }
    if (name == "INCLUDE") return include(block);
    if (name == "INCLUDE_PATH") return includePath(block, false);
    if (name == "INCLUDE_PATH_RELATIVE") return includePath(block, true);
    if (name.substr(0, 8) == "INCLUDE_")
        // Skipping it would drop a whole file of the model: refused even without strict.
        dyna::fail(blockWhere(block.context, block.header),
                   "not supported: the included file cannot be read as written (only *INCLUDE, "
                   "*INCLUDE_PATH and *INCLUDE_PATH_RELATIVE are)",
                   block.keyword);
    if (name == "PARAMETER") return parameter(block);

    for (const auto& spec : keywordSpecs()) {
        const auto options = matchOptions(name, spec.base, spec.options);
        if (!options) continue;
        block.base = std::string(spec.base);
        block.option = (*options & kOptionId)      ? Option::Id
                       : (*options & kOptionTitle) ? Option::Title
                                                   : Option::None;
        if ((*options & kOptionId) && (*options & kOptionTitle))
            dyna::fail(blockWhere(block.context, block.header),
                       "both the _ID and the _TITLE option", block.keyword);
        block.mpp = (*options & kOptionMpp) != 0;
        _currentKeyword = internKeyword(block.keyword);
        (this->*spec.handler)(block);
        return;
    }

    if (_options.keywordHandler &&
        _options.keywordHandler(KeywordBlock{block.keyword, &block.context, &block.header, block.cards}))
        return;
    // The co-simulation's cards (src/cosim) may share a deck with the structure: not the FE
    // model's business, and not unknown either.
    if (name.substr(0, 6) == "COSIM_") return;
    if (_options.strict)
        dyna::fail(blockWhere(block.context, block.header),
                   "keyword not supported (strict reading: unknown keywords are errors)",
                   block.keyword);
    const auto [it, inserted] = _unknownIndex.emplace(block.keyword, _unknown.size());
    if (inserted) {
        _unknown.emplace_back(block.keyword, 0);
        _unknownFirst.push_back(blockWhere(block.context, block.header));
    }
    ++_unknown[it->second].second;
}

void DeckBuilder::keywordLine(const Block& block) {
    if (!block.cards.empty())
        dyna::fail(blockWhere(block.context, block.cards.front()),
                   "data line after *KEYWORD (its options go on the keyword line: LONG=Y, I10=Y)",
                   block.keyword);
    CardFormat& format = *_fileFormats.back();
    std::string_view rest = block.header.text;
    rest = rest.substr(rest.find('*') + 1);
    const auto blank = rest.find_first_of(" \t");
    rest = blank == std::string_view::npos ? std::string_view{} : rest.substr(blank);
    while (!(rest = trim(rest)).empty()) {
        const auto end = rest.find_first_of(" \t");
        const std::string token = toUpper(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end);
        const auto eq = token.find('=');
        if (eq == std::string::npos) continue; // e.g. a memory size
        const std::string key = token.substr(0, eq);
        const std::string value = token.substr(eq + 1);
        if (key == "LONG") {
            // Y: long (20-wide fields); S and K: standard input (pydyna, OpenRadioss).
            if (value == "Y")
                format.longFormat = true;
            else if (value == "S" || value == "K" || value == "N")
                format.longFormat = false;
            else
                dyna::fail(blockWhere(block.context, block.header),
                           fmt::format("LONG={} is not understood (Y, S or K)", value),
                           block.keyword, "LONG");
        } else if (key == "I10") {
            if (value == "Y")
                format.i10 = true;
            else if (value == "N")
                format.i10 = false;
            else
                dyna::fail(blockWhere(block.context, block.header),
                           fmt::format("I10={} is not understood (Y or N)", value), block.keyword,
                           "I10");
        }
    }
}

namespace {

// The lines of a block as file or folder names: a line ending in " +" continues on the next one
// (dynareadout, citing *INCLUDE Remark 2 of the LS-DYNA manual). Each name with its first line.
std::vector<std::pair<std::string, const SourceLine*>> names(const std::vector<SourceLine>& cards) {
    std::vector<std::pair<std::string, const SourceLine*>> out;
    for (std::size_t k = 0; k < cards.size(); ++k) {
        const SourceLine& line = cards[k];
        if (isBlank(line.text)) continue;
        std::string name(trim(line.text));
        while (name.size() >= 2 && name.back() == '+' && name[name.size() - 2] == ' ' &&
               k + 1 < cards.size()) {
            name.pop_back();
            name = std::string(trim(name));
            name += trim(cards[++k].text);
        }
        out.emplace_back(std::move(name), &line);
    }
    return out;
}

} // namespace

void DeckBuilder::includePath(const Block& block, bool relative) {
    // *INCLUDE_PATH: folders to search for included files, absolute or relative to the deck's
    // folder (the working directory when LS-DYNA runs the deck where it lies); _RELATIVE: relative
    // to the deck's folder (dynareadout joins them with the root folder too).
    const fs::path root = _filePaths.front().parent_path();
    for (const auto& [name, line] : names(block.cards)) {
        const fs::path folder(name);
        _searchPaths.push_back(folder.is_absolute() && !relative ? folder : root / folder);
    }
}

void DeckBuilder::include(const Block& block) {
    for (const auto& [name, line] : names(block.cards)) {
        // Relative names: first the including file's folder, then the *INCLUDE_PATH folders.
        const fs::path includer = _filePaths[static_cast<std::size_t>(line->file)];
        fs::path path(name);
        std::error_code ec;
        std::string tried;
        if (path.is_relative()) {
            path = includer.parent_path() / name;
            tried = path.string();
            for (std::size_t i = 0; i < _searchPaths.size() && !fs::is_regular_file(path, ec);
                 ++i) {
                path = _searchPaths[i] / name;
                tried += ", " + path.string();
            }
        } else {
            tried = path.string();
        }
        if (!fs::is_regular_file(path, ec))
            dyna::fail(blockWhere(block.context, *line),
                       fmt::format("included file '{}' not found (looked for {})", name, tried),
                       block.keyword, "FILENAME");
        const auto canonical = fs::weakly_canonical(path, ec);
        if (std::find(_includeStack.begin(), _includeStack.end(), canonical) != _includeStack.end())
            dyna::fail(blockWhere(block.context, *line),
                       fmt::format("'{}' includes itself (an include cycle)", name), block.keyword,
                       "FILENAME");
        readFile(path, *_fileFormats.back());
    }
}

void DeckBuilder::parameter(const Block& block) {
    for (const SourceLine& line : block.cards) {
        if (isBlank(line.text)) continue;
        const Card card(block.context, line, kParameter);
        for (std::size_t pair = 0; pair < 4; ++pair) {
            const std::size_t n = 2 * pair;
            const std::size_t v = n + 1;
            if (card.blank(n)) {
                if (!card.blank(v)) card.fail(v, "a value without a parameter name");
                continue;
            }
            const std::string_view written = card.text(n);
            const char type =
                static_cast<char>(std::toupper(static_cast<unsigned char>(written[0])));
            if (type != 'R' && type != 'I' && type != 'C')
                card.fail(n, fmt::format("parameter '{}': the name must start with its type, R "
                                         "(real), I (integer) or C (character)",
                                         written));
            const std::string_view name = trim(written.substr(1));
            const bool valid =
                !name.empty() &&
                (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                std::all_of(name.begin(), name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                });
            if (!valid) card.fail(n, fmt::format("invalid parameter name '{}'", name));
            if (card.blank(v)) card.fail(v, fmt::format("parameter {} has no value", name));
            Parameter p;
            p.type = type;
            p.text = std::string(card.text(v));
            p.where = card.where();
            if (type == 'R') {
                const auto x = parseReal(p.text);
                if (!x)
                    card.fail(v, fmt::format("non-numeric value '{}' for real parameter {}", p.text,
                                             name));
                p.value = *x;
            } else if (type == 'I') {
                const auto x = parseInteger(p.text);
                if (!x)
                    card.fail(v, fmt::format("'{}' is not an integer (integer parameter {})",
                                             p.text, name));
                p.value = static_cast<double>(*x);
            }
            const auto key = toUpper(name);
            if (const auto it = _parameters.find(key); it != _parameters.end())
                card.fail(n, fmt::format("parameter {} is already defined at {}", name,
                                         it->second.where));
            _parameters.emplace(key, std::move(p));
        }
    }
}

DeckResult DeckBuilder::finish() {
    checkReferences();
    if (_options.checkGeometry) checkGeometry();
    expandHistorySets(_historyNodeSets, false, _model.database.historyNodes);
    expandHistorySets(_historySolidSets, true, _model.database.historySolids);
    if (_d3plotCount > 0 && _model.control.endTime > 0.0)
        _model.database.d3plotDt = _model.control.endTime / _d3plotCount;

    DeckResult result;
    for (std::size_t i = 0; i < _unknown.size(); ++i) {
        const auto& [name, count] = _unknown[i];
        result.warnings.push_back(
            fmt::format("{}: keyword not supported, skipped ({} time{}, first "
                        "at {})",
                        name, count, count == 1 ? "" : "s", _unknownFirst[i]));
    }
    for (const auto& w : _warnings)
        result.warnings.push_back(fmt::format("{} ({} card{}, first at {})", w.message, w.count,
                                              w.count == 1 ? "" : "s", w.firstWhere));
    for (const auto& w : result.warnings) _options.logger.warning(w);
    result.model = std::move(_model);
    result.unknownKeywords = std::move(_unknown);
    result.files = std::move(_filePaths);
    result.solidLocations.reserve(_solidNodeLoc.size());
    for (const Loc& loc : _solidNodeLoc) result.solidLocations.push_back({loc.file, loc.line});
    return result;
}

std::string DeckResult::where(SourceLocation location) const {
    const auto file = static_cast<std::size_t>(location.file);
    return fmt::format("{}:{}", file < files.size() ? files[file].string() : "?", location.line);
}

DeckResult readDeck(const fs::path& path, const ReadOptions& options) {
    DeckBuilder builder(options);
    builder.readFile(path, CardFormat{});
    return builder.finish();
}

} // namespace koppla::dyna
