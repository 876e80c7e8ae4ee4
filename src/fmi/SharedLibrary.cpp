#include "fmi/SharedLibrary.hpp"

#include "core/Error.hpp"
#include "fmi/Fmu.hpp"

#include <dlfcn.h>

namespace koppla::fmi {

SharedLibrary::SharedLibrary(const std::filesystem::path& path) : _path(path) {
    ::dlerror();
    _handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!_handle) {
        const char* reason = ::dlerror(); // a second call would return NULL
        std::string why = reason ? reason : "";
        // dlerror() starts with the path; the caller names the file its own way.
        const std::string prefix = path.string() + ": ";
        if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
        throw Error(fmt::format("cannot load: {}", why.empty() ? "unknown error" : why));
    }
}

SharedLibrary::~SharedLibrary() {
    if (_handle) {
        detail::recordCall("dlclose (the library's finalisers)");
        ::dlclose(_handle);
    }
}

void* SharedLibrary::symbol(const char* name) const { return ::dlsym(_handle, name); }

} // namespace koppla::fmi
