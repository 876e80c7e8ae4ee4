#include "tlm/components/signal/Signal1DPLOLookupTable.hpp"

#include "core/TextFile.hpp"
#include "tlm/components/signal/LookupTableData.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <vector>

namespace koppla::tlm {

void Signal1DPLOLookupTable::configure(Configurator& c) {
    c.description(
        "1D lookup table: linear interpolation in two named columns of a PLO file or text");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    c.filePath("filename", "Data file (absolute or relative to model path)", _filename);
    c.constant("text", "Text input (instead of file)", "", _text);
    c.constant("invar", "Name of input variable (in file)", "Time", _invar);
    c.constant("outvar", "Name of output variable (in file)", "Data", _outvar);
    // The table is read in every initialisation; `reload` is accepted for Hopsan's files.
    c.constant("reload", "Reload plo file in initialize", "", true, _reload);
}

// Hopsan's PLO reader (whitespace-separated tokens): 'VERSION', the version (1 or 2), a name
// line, the number of columns and rows, the column names ('Time', 'Data', ...; in versions 1
// and 2 a first column named Time or Frequency is not counted), one scale per column, then the
// data row by row.
void Signal1DPLOLookupTable::load() {
    const bool useText = !_text.empty();
    if (!useText && _filename.empty()) fail("no data: set filename or text");
    const std::string where = useText ? "the text input" : "'" + _filename + "'";
    std::istringstream in(useText ? _text : readTextFile(_filename));
    std::string token;
    int version = 0;
    if (!(in >> token) || token != "'VERSION'")
        fail("{} does not begin with 'VERSION': not a PLO file", where);
    if (!(in >> version) || version < 1 || version > 2)
        fail("{}: incorrect PLO version {}", where, version);
    std::getline(in, token); // the rest of the version line
    std::getline(in, token); // the name line
    long cols = 0, rows = 0;
    if (!(in >> cols >> rows) || cols < 1 || rows < 1)
        fail("{}: the number of data rows or columns is less than one", where);
    std::vector<std::string> names;
    for (long i = 0; i < cols; ++i) {
        if (!(in >> token)) fail("{}: missing column names", where);
        if (i == 0 && (token == "'Time'," || token == "'Frequency',")) ++cols;
        std::string name;
        for (char ch : token)
            if (ch != '\'' && ch != ',') name += ch;
        names.push_back(name);
    }
    for (long i = 0; i < cols; ++i)
        if (!(in >> token)) fail("{}: missing plot scales", where);
    std::vector<double> data(std::size_t(cols * rows));
    for (double& v : data)
        if (!(in >> v)) fail("{}: fewer than {} x {} numbers of data", where, rows, cols);
    const auto column = [&](const std::string& name) {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end())
            fail("invar: {} or outvar: {} does not exist in {}", _invar, _outvar, where);
        return std::size_t(it - names.begin());
    };
    const std::size_t ix = column(_invar), iy = column(_outvar);
    std::vector<double> x, y;
    for (long r = 0; r < rows; ++r) {
        x.push_back(data[std::size_t(r * cols) + ix]);
        y.push_back(data[std::size_t(r * cols) + iy]);
    }
    // In increasing index order, as Signal1DLookupTable.
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), 0);
    const bool decreasing =
        x.size() > 1 && std::adjacent_find(x.begin(), x.end(), std::less_equal<>()) == x.end();
    if (decreasing)
        std::reverse(order.begin(), order.end());
    else
        std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return x[a] < x[b]; });
    _x.clear();
    _y.clear();
    for (std::size_t i : order) {
        _x.push_back(x[i]);
        _y.push_back(y[i]);
    }
    if (std::adjacent_find(_x.begin(), _x.end(), std::greater_equal<>()) != _x.end())
        fail("The LookupTable data is not OK after reading from {}: even after sorting, the "
             "index column is still not strictly increasing",
             where);
}

void Signal1DPLOLookupTable::initialize() {
    load();
    step(_startTime);
}

void Signal1DPLOLookupTable::step(double) {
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
