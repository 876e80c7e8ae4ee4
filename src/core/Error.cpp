#include "core/Error.hpp"

#include <cstdio>
#include <cstdlib>

namespace koppla {

void assertionFailed(const char* expression, const char* file, int line) {
    // The only place library code writes to stderr: the process is about to abort.
    std::fprintf(stderr, "koppla: internal error: assertion '%s' failed at %s:%d\n", expression,
                 file, line);
    std::abort();
}

} // namespace koppla
