#pragma once
// The terminal belongs to the application: progress bars, messages, the error line.

#include "core/Log.hpp"

#include <atomic>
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

// SIGINT and SIGTERM during a long run. The first one sets stopSignal(), which the run checks after
// each step: it ends there as "interrupted", with its output complete and its summary written. A
// second one of the same kind kills at once (the default action is restored).
void catchStopSignals();
std::atomic<int>& stopSignal(); // the signal number caught, 0 before
bool stopRequested();
int stopExitCode(); // 128 + the signal: 130 after SIGINT, 143 after SIGTERM

// Logger that prints warnings (and info with --verbose) to stderr.
Logger stderrLogger(bool verbose);

} // namespace koppla::app
