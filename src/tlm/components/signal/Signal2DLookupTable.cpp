#include "tlm/components/signal/Signal2DLookupTable.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <algorithm>

namespace koppla::tlm {

void Signal2DLookupTable::configure(Configurator& c) {
    c.description("2D lookup table: bilinear interpolation in a CSV grid table (file or text)");
    c.input("row", "", "", 0.0, _row);
    c.input("col", "", "", 0.0, _col);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    c.filePath("filename", "Data file (absolute or relative to model path)", _filename);
    c.constant("text", "Text input (instead of file)", "", _text);
    c.constant("numlineskip", "The number of lines to skip (from the top)", "", 0, _numlineskip);
    c.constant("comment", "Skip initial lines starting with character", "", _comment);
    c.constant("reload", "Reload csv file in initialize", "", true, _reload);
}

void Signal2DLookupTable::initialize() {
    if (_comment.size() > 1) fail("Comment character must be one character, got '{}'", _comment);
    const bool useText = !_text.empty();
    if (!useText && _filename.empty()) fail("no data: set filename or text");
    const std::string where = useText ? "the text input" : "'" + _filename + "'";
    try {
        _table = readGridTable(readCsvRows(useText ? _text : readTextFile(_filename),
                                           {',', _numlineskip, _comment}, where),
                               2, where);
    } catch (const Error& e) {
        fail("{}", e.what());
    }
    step(_startTime);
}

// Hopsan's LookupTable2D: the inputs limited to the grid, linear along the rows in the two
// bracketing columns, then linear between those columns.
void Signal2DLookupTable::step(double) {
    const auto& ri = _table.index[0];
    const auto& ci = _table.index[1];
    const double r = std::clamp(_row(), ri.front(), ri.back());
    const double c = std::clamp(_col(), ci.front(), ci.back());
    const std::size_t i = bracket(ri, r), j = bracket(ci, c), n = _table.stride[0];
    const double* v = _table.values.data();
    const double left = interpolate(r, ri[i], ri[i + 1], v[i * n + j], v[(i + 1) * n + j]);
    const double right = interpolate(r, ri[i], ri[i + 1], v[i * n + j + 1], v[(i + 1) * n + j + 1]);
    _out.set(interpolate(c, ci[j], ci[j + 1], left, right));
}

} // namespace koppla::tlm
