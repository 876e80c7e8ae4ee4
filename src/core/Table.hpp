#pragma once
// A column-oriented numeric table: time series from simulations, reference data, analysis input.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace koppla {

struct Table {
    std::vector<std::string> names;          // one per column; empty strings when the file had none
    std::vector<std::vector<double>> columns; // columns[j][i] is row i of column j

    std::size_t rowCount() const { return columns.empty() ? 0 : columns.front().size(); }
    std::size_t columnCount() const { return columns.size(); }

    // Index of the column with this exact name, if any.
    std::optional<std::size_t> find(std::string_view name) const;
    // Like find(), but a missing column is a koppla::Error naming `context` (usually the file).
    std::size_t require(std::string_view name, std::string_view context) const;
    const std::vector<double>& column(std::string_view name, std::string_view context) const {
        return columns[require(name, context)];
    }
};

// Reads a comma-separated numeric file. Lines that do not parse as numbers before the first
// numeric line are header lines: the first one gives the column names (a units row may follow,
// as in Hopsan's exports). Blank lines and lines starting with '#' are skipped. Errors name the
// file and line.
Table readCsv(const std::filesystem::path& path);

// Parses CSV text; `origin` names the source in error messages.
Table parseCsv(std::string_view text, std::string_view origin);

// Writes a table with one header line (names) and full-precision values.
void writeCsv(const std::filesystem::path& path, const Table& table);

} // namespace koppla
