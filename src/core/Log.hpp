#pragma once
// Library code never prints: it reports through a Logger that the application connects.

#include <functional>
#include <string>
#include <string_view>

namespace koppla {

enum class LogLevel { Debug, Info, Warning, Error };

std::string_view toString(LogLevel level);

using LogSink = std::function<void(LogLevel, std::string_view message)>;

class Logger {
public:
    Logger() = default;
    explicit Logger(LogSink sink) : _sink(std::move(sink)) {}

    void log(LogLevel level, std::string_view message) const {
        if (_sink) _sink(level, message);
    }
    void info(std::string_view message) const { log(LogLevel::Info, message); }
    void warning(std::string_view message) const { log(LogLevel::Warning, message); }
    void debug(std::string_view message) const { log(LogLevel::Debug, message); }

private:
    LogSink _sink;
};

// Progress of a long run, as a fraction in [0, 1]; called a few hundred times per run at most.
using ProgressCallback = std::function<void(double fraction)>;

} // namespace koppla
