#pragma once
// The terminal belongs to the application: progress bars, messages, the error line.

#include "core/Log.hpp"

#include <chrono>
#include <string>
#include <string_view>

namespace koppla::app {

bool stderrIsTerminal();

// A progress bar on stderr, drawn only when stderr is a terminal and the run has lasted longer
// than a second.
class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    void update(double fraction);
    void finish();

private:
    std::string _label;
    std::chrono::steady_clock::time_point _start;
    bool _enabled;
    bool _drawn = false;
    int _lastPercent = -1;
};

// Logger that prints warnings (and info with --verbose) to stderr.
Logger stderrLogger(bool verbose);

} // namespace koppla::app
