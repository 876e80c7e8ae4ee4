#pragma once
// fe::Model's mesh -> an LS-DYNA keyword deck (docs/theory/dyna.md §6): the file that a main deck
// *INCLUDEs and completes with *SECTION_SOLID, *MAT_*, loads and contacts. Written in fixed
// format that LS-DYNA and dyna::readDeck both read, *NODE in long format for full precision.

#include "fe/Model.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace koppla::dyna {

struct WriteOptions {
    // Comment lines ("$ " + text) after *KEYWORD: where the mesh came from, what it needs.
    std::vector<std::string> comments;
};

// The deck as text: *KEYWORD, *TITLE (if the model has a title), *PART (title; SECID, MID and
// HGID as in the model), *NODE+ (long format), *ELEMENT_SOLID (two-line layout), one
// *SET_NODE_LIST(_TITLE) per node set and one *SET_SEGMENT(_TITLE) per segment set (with _TITLE
// when the set has a title), *END. Only the mesh is written: a model that also holds sections,
// materials, loads or anything else is a koppla::Error saying so, as is an id or title that does
// not fit its field (ids of *ELEMENT_SOLID cards are 8 characters wide, titles 80).
std::string formatDeck(const fe::Model& model, const WriteOptions& options = {});

// formatDeck written to `path`; a koppla::Error naming the path if it cannot be written.
void writeDeck(const fe::Model& model, const std::filesystem::path& path,
               const WriteOptions& options = {});

// A real in at most `width` characters (>= 8): the shortest text that reads back as exactly
// `value` if it fits, otherwise, of the texts with the most significant digits that fit (fixed or
// exponent form; "-.00123" without the leading zero), the one that reads back closest. With width
// 20 (long format) that is exact for every value with 0.01 <= |value| < 1e16, and has at least 16
// significant digits (relative error <= 5e-16) for 1e-3 <= |value| < 0.01, 15 (5e-15) for
// 1e-9 <= |value| < 1e-3 and 14 (5e-14) for 1e-99 < |value| < 1e-9.
std::string formatReal(double value, std::size_t width);

} // namespace koppla::dyna
