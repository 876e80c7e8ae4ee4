#include "tlm/components/signal/SignalLogger.hpp"

#include "core/TextFile.hpp"
#include "tlm/System.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <filesystem>

namespace koppla::tlm {

namespace {

enum FileType { PlainColumnWiseCsv = 0, PlainRowWiseCsv = 1, HopsanRowWiseCsv = 2, HopsanPlo = 3 };

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> parts;
    if (text.empty()) return parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = text.find(',', start);
        parts.push_back(text.substr(start, end == std::string::npos ? end : end - start));
        if (end == std::string::npos) return parts;
        start = end + 1;
    }
}

} // namespace

void SignalLogger::configure(Configurator& c) {
    c.description("Logs the signals on the multiport in to a file of its own");
    c.readMultiPort("in", _in, "Logged signals (any number of connections)");
    c.filePath("path", "Path to output log file", _path);
    // Hopsan's conditional constant: its choices 1-4 as 0-3.
    c.constant("filetype",
               "File type (0: plain column-wise CSV, 1: plain row-wise CSV, 2: Hopsan "
               "column-wise CSV (written row-wise, as Hopsan), 3: Hopsan PLO)",
               "", 0, _filetype);
    c.input("dt", "Logging Interval (0 = log every sample)", "s", 0.0, _dt);
    c.constant("names", "Variable names (comma separated)", "", _names);
    c.constant("aliases", "Variable aliases (comma separated)", "", _aliases);
    c.constant("units", "Variable units (comma separated)", "", _units);
}

// The lists must match the connections (aliases and units only for Hopsan's CSV); the file is
// created here, so an unwritable path is an error before the run. The sample buffer is reserved
// for the whole run: the step only appends.
void SignalLogger::initialize() {
    if (_filetype < 0 || _filetype > 3) fail("filetype must be 0, 1, 2 or 3, got {}", _filetype);
    if (_path.empty()) fail("no path for the log file");
    _nameList = splitList(_names);
    _aliasList = splitList(_aliases);
    _unitList = splitList(_units);
    const std::size_t n = _in.size();
    if (_nameList.size() != n)
        fail("Number of variable names ({}) must equal number of input variables ({})",
             _nameList.size(), n);
    if (_filetype == HopsanRowWiseCsv && _aliasList.size() != n)
        fail("Number of variable aliases must equal number of input variables");
    if (_filetype == HopsanRowWiseCsv && _unitList.size() != n)
        fail("Number of variable units must equal number of input variables");
    writeTextFile(_path, ""); // fails with the path if it cannot be written
    const double interval = std::max(_dt(), _timestep);
    const auto rows = static_cast<std::size_t>((_stopTime - _startTime) / interval + 2.5);
    _samples.clear();
    _samples.reserve(rows * (n + 1));
    _lastLogTime = _startTime - _dt();
    step(_startTime);
}

// A row every dt (at the first step at or after the previous row + dt), as Hopsan.
void SignalLogger::step(double time) {
    if (time < _lastLogTime + _dt()) return;
    _lastLogTime = time;
    _samples.push_back(time);
    for (const SignalIn& x : _in) _samples.push_back(x());
}

// Hopsan's layouts: ostream defaults (%.6g) for the plain column-wise CSV, 17 significant digits
// for the row-wise ones, %e for PLO.
void SignalLogger::finalize() {
    const std::size_t n = _in.size(), width = n + 1, rows = _samples.size() / width;
    std::string text;
    auto out = std::back_inserter(text);
    if (_filetype == PlainColumnWiseCsv) {
        fmt::format_to(out, "Time,{}\n", fmt::join(_nameList, ","));
        for (std::size_t r = 0; r < rows; ++r) {
            for (std::size_t v = 0; v < width; ++v)
                fmt::format_to(out, "{:.6g}{}", _samples[r * width + v],
                               v + 1 < width ? "," : "\n");
        }
    } else if (_filetype == PlainRowWiseCsv || _filetype == HopsanRowWiseCsv) {
        for (std::size_t v = 0; v < width; ++v) {
            if (_filetype == PlainRowWiseCsv)
                text += v == 0 ? "Time" : _nameList[v - 1];
            else if (v == 0)
                text += "Time,,";
            else
                text += _nameList[v - 1] + "," + _aliasList[v - 1] + "," + _unitList[v - 1];
            for (std::size_t r = 0; r < rows; ++r)
                fmt::format_to(out, ",{:.17g}", _samples[r * width + v]);
            text += "\n";
        }
    } else {
        const std::string file = std::filesystem::path(_path).filename().string();
        const std::string model = parent() ? parent()->name() : "";
        char date[100] = "";
        const std::time_t now = std::time(nullptr);
        std::strftime(date, sizeof date, "%a %b %d %H:%M:%S %Y", std::localtime(&now));
        fmt::format_to(out, "    'VERSION'\n    3\n    '{}' '{}' '{}' 'koppla'\n", file, model,
                       date);
        // Hopsan writes the number of lines of the file less one here; koppla the data rows.
        fmt::format_to(out, "    {}    {}\n    'Time'", width, rows);
        for (const auto& name : _nameList) fmt::format_to(out, ",    '{}'", name);
        text += "\n  Time";
        for (std::size_t v = 0; v < n; ++v) text += " 1";
        text += "\n";
        for (std::size_t r = 0; r < rows; ++r) {
            fmt::format_to(out, "  {:e}", _samples[r * width]);
            for (std::size_t v = 1; v < width; ++v) {
                const double x = _samples[r * width + v];
                fmt::format_to(out, "{}{:e}", x < 0 ? " " : "  ", x);
            }
            text += "\n";
        }
    }
    writeTextFile(_path, text);
}

} // namespace koppla::tlm
