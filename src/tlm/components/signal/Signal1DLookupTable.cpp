#include "tlm/components/signal/Signal1DLookupTable.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "tlm/components/signal/LookupTableData.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace koppla::tlm {

void Signal1DLookupTable::configure(Configurator& c) {
    c.description("1D lookup table: linear interpolation in two columns of a CSV file or text");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    c.filePath("filename", "Data file (absolute or relative to model path)", _filename);
    c.constant("text", "Text input (instead of file)", "", _text);
    c.constant("csvsep", "csv separator character", ",", _csvsep);
    c.constant("inid", "csv file index column (0-based index)", "", 0, _inid);
    c.constant("outid", "csv file value column (0-based index)", "", 1, _outid);
    c.constant("numlineskip", "The number of lines to skip (from the top)", "", 0, _numlineskip);
    c.constant("comment", "Skip initial lines starting with character", "", _comment);
    // The table is read in every initialisation; `reload` is accepted for Hopsan's files.
    c.constant("reload", "Reload csv file in initialize", "", true, _reload);
}

// The rows are put in increasing index order (reversed if strictly decreasing, else sorted, as
// Hopsan), which must then be strictly increasing.
void Signal1DLookupTable::load() {
    if (_csvsep.size() != 1) fail("Separator character must be ONE character, got '{}'", _csvsep);
    if (_comment.size() > 1) fail("Comment character must be one character, got '{}'", _comment);
    if (_inid < 0 || _outid < 0)
        fail("inid ({}) and outid ({}) must not be negative", _inid, _outid);
    const bool useText = !_text.empty();
    if (!useText && _filename.empty()) fail("no data: set filename or text");
    const std::string where = useText ? "the text input" : "'" + _filename + "'";
    std::vector<std::vector<double>> rows;
    try {
        rows = readCsvRows(useText ? _text : readTextFile(_filename),
                           {_csvsep[0], _numlineskip, _comment}, where);
    } catch (const Error& e) {
        fail("{}", e.what());
    }
    if (rows.empty()) fail("no data rows in {}", where);
    std::vector<double> x, y;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (std::size_t(std::max(_inid, _outid)) >= rows[i].size())
            fail("inid: {} or outid: {} is out of range in data row {} of {}", _inid, _outid, i + 1,
                 where);
        x.push_back(rows[i][std::size_t(_inid)]);
        y.push_back(rows[i][std::size_t(_outid)]);
    }
    const auto strictly = [&](auto less) {
        return std::adjacent_find(x.begin(), x.end(),
                                  [&](double a, double b) { return !less(a, b); }) == x.end();
    };
    if (x.size() > 1 && strictly(std::greater<>())) {
        std::reverse(x.begin(), x.end());
        std::reverse(y.begin(), y.end());
    } else if (!strictly(std::less<>())) {
        std::vector<std::size_t> order(x.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return x[a] < x[b]; });
        std::vector<double> xs(x.size()), ys(x.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            xs[i] = x[order[i]];
            ys[i] = y[order[i]];
        }
        x.swap(xs);
        y.swap(ys);
        if (!strictly(std::less<>()))
            fail("The LookupTable data is not OK after reading from {}: even after sorting, the "
                 "index column is still not strictly increasing",
                 where);
    }
    _x.assign(x.begin(), x.end());
    _y.assign(y.begin(), y.end());
}

void Signal1DLookupTable::initialize() {
    load();
    step(_startTime);
}

// Hopsan's interpolation: the end values outside, else within the bracket x_i < in <= x_i+1.
void Signal1DLookupTable::step(double) {
    const double u = _in();
    if (u < _x.front()) {
        _out.set(_y.front());
        return;
    }
    if (u >= _x.back()) {
        _out.set(_y.back());
        return;
    }
    const std::size_t i = bracket(_x, u);
    _out.set(interpolate(u, _x[i], _x[i + 1], _y[i], _y[i + 1]));
}

} // namespace koppla::tlm
