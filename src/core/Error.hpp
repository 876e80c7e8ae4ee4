#pragma once
// Two error channels (ARCHITECTURE.md §3.5): bad input is a koppla::Error whose message names the
// file, line, component or port; broken internal invariants are KOPPLA_ASSERT failures.

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace koppla {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

[[noreturn]] void assertionFailed(const char* expression, const char* file, int line);

} // namespace koppla

// Throws koppla::Error with a fmt-formatted message when `cond` is false.
#define KOPPLA_CHECK(cond, ...)                                                                    \
    do {                                                                                           \
        if (!(cond)) throw ::koppla::Error(fmt::format(__VA_ARGS__));                              \
    } while (false)

// Internal invariant: aborts with file and line when violated (also in Release builds).
#define KOPPLA_ASSERT(cond)                                                                        \
    do {                                                                                           \
        if (!(cond)) ::koppla::assertionFailed(#cond, __FILE__, __LINE__);                         \
    } while (false)
