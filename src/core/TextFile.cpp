#include "core/TextFile.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace koppla {

std::string readTextFile(const std::filesystem::path& path) {
    std::error_code ec;
    KOPPLA_CHECK(std::filesystem::exists(path, ec), "{}: no such file", path.string());
    KOPPLA_CHECK(!std::filesystem::is_directory(path, ec), "{}: is a directory, not a file",
                 path.string());
    std::ifstream in(path, std::ios::binary);
    KOPPLA_CHECK(in.good(), "{}: cannot open: {}", path.string(), std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return std::move(buffer).str();
}

fmt::ostream openOutputFile(const std::filesystem::path& path) {
    try {
        return fmt::output_file(path.string());
    } catch (const std::system_error& e) {
        throw Error(fmt::format("{}: cannot write: {}", path.string(), e.code().message()));
    }
}

void writeTextFile(const std::filesystem::path& path, std::string_view text) {
    auto out = openOutputFile(path);
    out.print("{}", text);
}

} // namespace koppla
