#include "tlm/components/signal/Signal3DLookupTable.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <algorithm>

namespace koppla::tlm {

void Signal3DLookupTable::configure(Configurator& c) {
    c.description("3D lookup table: trilinear interpolation in a CSV grid table (file or text)");
    c.input("row", "", "", 0.0, _row);
    c.input("col", "", "", 0.0, _col);
    c.input("plane", "", "", 0.0, _plane);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    c.filePath("filename", "Data file (absolute or relative to model path)", _filename);
    c.constant("text", "Text input (instead of file)", "", _text);
    c.constant("numlineskip", "The number of lines to skip (from the top)", "", 0, _numlineskip);
    c.constant("comment", "Skip initial lines starting with character", "", _comment);
    c.constant("reload", "Reload csv file in initialize", "", true, _reload);
}

void Signal3DLookupTable::initialize() {
    if (_comment.size() > 1) fail("Comment character must be one character, got '{}'", _comment);
    const bool useText = !_text.empty();
    if (!useText && _filename.empty()) fail("no data: set filename or text");
    const std::string where = useText ? "the text input" : "'" + _filename + "'";
    try {
        _table = readGridTable(readCsvRows(useText ? _text : readTextFile(_filename),
                                           {',', _numlineskip, _comment}, where),
                               3, where);
    } catch (const Error& e) {
        fail("{}", e.what());
    }
    step(_startTime);
}

// Hopsan's LookupTable3D: the inputs limited to the grid, Signal2DLookupTable's bilinear
// interpolation in the two bracketing planes, then linear between the planes.
void Signal3DLookupTable::step(double) {
    const auto& ri = _table.index[0];
    const auto& ci = _table.index[1];
    const auto& pi = _table.index[2];
    const double r = std::clamp(_row(), ri.front(), ri.back());
    const double c = std::clamp(_col(), ci.front(), ci.back());
    const double p = std::clamp(_plane(), pi.front(), pi.back());
    const std::size_t i = bracket(ri, r), j = bracket(ci, c), k = bracket(pi, p);
    const std::size_t sr = _table.stride[0], sc = _table.stride[1];
    const double* v = _table.values.data();
    const auto inPlane = [&](std::size_t plane) {
        const auto at = [&](std::size_t a, std::size_t b) { return v[a * sr + b * sc + plane]; };
        const double left = interpolate(r, ri[i], ri[i + 1], at(i, j), at(i + 1, j));
        const double right = interpolate(r, ri[i], ri[i + 1], at(i, j + 1), at(i + 1, j + 1));
        return interpolate(c, ci[j], ci[j + 1], left, right);
    };
    _out.set(interpolate(p, pi[k], pi[k + 1], inPlane(k), inPlane(k + 1)));
}

} // namespace koppla::tlm
