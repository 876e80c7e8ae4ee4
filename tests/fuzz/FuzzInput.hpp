#pragma once
// What the fuzz targets share: the input as a file for the readers that take a path, and the
// rule for what may come out of a reader. A reader may return or throw koppla::Error (bad input,
// said clearly); anything else escaping it (another exception, a crash, a sanitizer report, a
// hang) is a finding.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace koppla::fuzz {

// Writes the input to `name` in a folder of this process's own (made once under TMPDIR, removed
// at exit) and returns its path. The same name is overwritten by each input.
std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, std::string_view name);

// The folder of writeInput, for the files a target puts beside the input.
const std::filesystem::path& folder();

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

} // namespace koppla::fuzz
