#include "Terminal.hpp"

#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace koppla::app {

namespace {
std::atomic<int> gStopSignal{0};
extern "C" void onStopSignal(int signal) { gStopSignal.store(signal); }
} // namespace

void catchStopSignals() {
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sa.sa_flags = SA_RESETHAND; // a second one: the default action
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

std::atomic<int>& stopSignal() { return gStopSignal; }
bool stopRequested() { return gStopSignal.load(std::memory_order_relaxed) != 0; }
int stopExitCode() { return 128 + (gStopSignal.load() != 0 ? gStopSignal.load() : SIGTERM); }

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label)
    : _label(std::move(label)), _start(std::chrono::steady_clock::now()), _enabled(stderrIsTerminal()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction) {
    if (!_enabled) return;
    const auto elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - _start).count();
    if (elapsed < 1.0) return;
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (percent == _lastPercent) return;
    _lastPercent = percent;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    fmt::print(stderr, "\r{} [{:<{}}] {:3d}%  {:.1f} s left ", _label, std::string(std::size_t(filled), '#'),
               kWidth, percent, eta);
    std::fflush(stderr);
    _drawn = true;
}

void ProgressBar::finish() {
    if (_drawn) {
        fmt::print(stderr, "\r\033[K");
        std::fflush(stderr);
        _drawn = false;
    }
}

Logger stderrLogger(bool verbose) {
    return Logger([verbose](LogLevel level, std::string_view message) {
        if (level == LogLevel::Debug || (level == LogLevel::Info && !verbose)) return;
        fmt::print(stderr, "koppla: {}: {}\n", toString(level), message);
    });
}

} // namespace koppla::app
