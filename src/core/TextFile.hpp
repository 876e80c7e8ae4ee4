#pragma once
// File input/output with errors that name the file.

#include <fmt/os.h>

#include <filesystem>
#include <string>

namespace koppla {

// The whole file as text; a koppla::Error naming the path if it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// Opens (truncating) a file for buffered writing; a koppla::Error naming the path on failure.
fmt::ostream openOutputFile(const std::filesystem::path& path);

// Writes text to a file in one go.
void writeTextFile(const std::filesystem::path& path, std::string_view text);

} // namespace koppla
