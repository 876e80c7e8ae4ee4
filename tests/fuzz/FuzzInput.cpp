#include "FuzzInput.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace koppla::fuzz {

namespace {

struct Folder {
    std::filesystem::path path;
    Folder() {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/koppla-fuzz-XXXXXX";
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot create " + pattern);
        path = pattern;
    }
    ~Folder() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

} // namespace

const std::filesystem::path& folder() {
    static const Folder f;
    return f.path;
}

std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, std::string_view name) {
    const std::filesystem::path p = folder() / std::string(name);
    std::FILE* f = std::fopen(p.c_str(), "wb");
    if (!f) throw std::runtime_error("fuzz: cannot write " + p.string());
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
    return p;
}

} // namespace koppla::fuzz
