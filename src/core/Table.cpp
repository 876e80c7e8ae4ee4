#include "core/Table.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <charconv>
#include <cmath>

namespace koppla {

std::optional<std::size_t> Table::find(std::string_view name) const {
    for (std::size_t j = 0; j < names.size(); ++j)
        if (names[j] == name) return j;
    return std::nullopt;
}

std::size_t Table::require(std::string_view name, std::string_view context) const {
    if (auto j = find(name)) return *j;
    throw Error(fmt::format("{}: no column named '{}'", context, name));
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '"'))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

bool parseNumber(std::string_view field, double& value) {
    if (field.empty()) return false;
    if (field.front() == '+') field.remove_prefix(1);
    const char* end = field.data() + field.size();
    auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (ec == std::errc::result_out_of_range) {
        // Denormal or overflowing literals: keep the closest representable value.
        value = std::strtod(std::string(field).c_str(), nullptr);
        return true;
    }
    return ec == std::errc() && ptr == end;
}

} // namespace

Table parseCsv(std::string_view text, std::string_view origin) {
    Table table;
    bool sawData = false;
    bool sawHeader = false;
    std::size_t lineNo = 0;
    std::size_t pos = 0;
    std::vector<double> row;
    while (pos <= text.size()) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos) eol = text.size();
        std::string_view line = text.substr(pos, eol - pos);
        pos = eol + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (trim(line).empty() || trim(line).front() == '#') {
            if (eol == text.size()) break;
            continue;
        }
        const auto fields = splitFields(line);
        row.assign(fields.size(), 0.0);
        bool numeric = true;
        for (std::size_t j = 0; j < fields.size() && numeric; ++j) numeric = parseNumber(fields[j], row[j]);
        if (!numeric) {
            KOPPLA_CHECK(!sawData, "{}:{}: expected numbers, found '{}'", origin, lineNo,
                         trim(line).substr(0, 60));
            if (!sawHeader) {
                for (auto f : fields) table.names.emplace_back(f);
                sawHeader = true;
            }
            continue;
        }
        for (double v : row)
            KOPPLA_CHECK(std::isfinite(v), "{}:{}: non-finite value", origin, lineNo);
        if (!sawData) {
            sawData = true;
            KOPPLA_CHECK(table.names.empty() || table.names.size() == row.size(),
                         "{}:{}: {} values but the header names {} columns", origin, lineNo,
                         row.size(), table.names.size());
            table.columns.resize(row.size());
            if (table.names.empty()) table.names.resize(row.size());
        }
        KOPPLA_CHECK(row.size() == table.columns.size(), "{}:{}: {} values, expected {}", origin,
                     lineNo, row.size(), table.columns.size());
        for (std::size_t j = 0; j < row.size(); ++j) table.columns[j].push_back(row[j]);
        if (eol == text.size()) break;
    }
    KOPPLA_CHECK(sawData, "{}: no numeric data", origin);
    return table;
}

Table readCsv(const std::filesystem::path& path) {
    return parseCsv(readTextFile(path), path.string());
}

void writeCsv(const std::filesystem::path& path, const Table& table) {
    KOPPLA_ASSERT(table.names.size() == table.columns.size());
    auto out = openOutputFile(path);
    std::string line;
    for (std::size_t j = 0; j < table.names.size(); ++j) {
        if (j) line += ',';
        line += table.names[j];
    }
    line += '\n';
    out.print("{}", line);
    const std::size_t rows = table.rowCount();
    for (std::size_t i = 0; i < rows; ++i) {
        line.clear();
        for (std::size_t j = 0; j < table.columns.size(); ++j) {
            if (j) line += ',';
            fmt::format_to(std::back_inserter(line), "{}", table.columns[j][i]);
        }
        line += '\n';
        out.print("{}", line);
    }
}

} // namespace koppla
