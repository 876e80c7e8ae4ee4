#include "tlm/components/signal/LookupTableData.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <charconv>
#include <functional>

namespace koppla::tlm {

namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string_view> splitFields(std::string_view line, char sep) {
    std::vector<std::string_view> fields;
    if (sep == ' ') {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && line[i] == ' ') ++i;
            if (i == line.size()) break;
            const std::size_t end = std::min(line.find(' ', i), line.size());
            fields.push_back(line.substr(i, end - i));
            i = end;
        }
        return fields;
    }
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(sep, start);
        fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) return fields;
        start = end + 1;
    }
}

} // namespace

std::vector<std::vector<double>> readCsvRows(std::string_view text, const CsvReadOptions& options,
                                             std::string_view where) {
    std::vector<std::vector<double>> rows;
    std::size_t lineNo = 0, pos = 0;
    bool inHeader = true;
    while (pos <= text.size()) {
        const std::size_t eol = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, eol - pos);
        pos = eol + 1;
        ++lineNo;
        if (lineNo <= std::size_t(std::max(options.linesToSkip, 0))) continue;
        if (inHeader && !options.comment.empty() && !line.empty() &&
            line.front() == options.comment[0])
            continue;
        inHeader = false;
        if (trim(line).empty()) continue;
        std::vector<double>& row = rows.emplace_back();
        for (std::string_view field : splitFields(line, options.separator)) {
            const std::string_view f = trim(field);
            double v = 0.0;
            const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
            if (f.empty() || ec != std::errc() || end != f.data() + f.size())
                throw Error(fmt::format("line {} of {}: '{}' is not a number", lineNo, where, f));
            row.push_back(v);
        }
    }
    return rows;
}

GridTable readGridTable(const std::vector<std::vector<double>>& rows, std::size_t dims,
                        std::string_view where) {
    const char* names[3] = {"row", "column", "plane"};
    const std::size_t width = dims + 1;
    if (rows.size() < 2) throw Error(fmt::format("{}: no data rows before the size line", where));
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].size() != width)
            throw Error(fmt::format("{}: wrong number of data columns in data row {}: {} != {}",
                                    where, i + 1, rows[i].size(), width));
    GridTable t;
    t.dims = dims;
    std::size_t n[3] = {1, 1, 1}, count = 1;
    for (std::size_t d = 0; d < dims; ++d) {
        const double v = rows.back()[d];
        if (!(v >= 2.0) || v != double(std::size_t(v)))
            throw Error(fmt::format("{}: the last line must give the number of {}s (at least 2), "
                                    "got {}",
                                    where, names[d], v));
        n[d] = std::size_t(v);
        count *= n[d];
    }
    if (rows.size() - 1 != count)
        throw Error(fmt::format("{}: {} data rows, but the last line specifies {}", where,
                                rows.size() - 1, count));
    for (std::size_t d = dims; d-- > 0;)
        t.stride[d] = d + 1 == dims ? 1 : t.stride[d + 1] * n[d + 1];
    // As Hopsan, the index of each dimension is read from the first row of each of its slices.
    for (std::size_t d = 0; d < dims; ++d)
        for (std::size_t k = 0; k < n[d]; ++k) t.index[d].push_back(rows[k * t.stride[d]][d]);
    for (std::size_t i = 0; i < count; ++i) t.values.push_back(rows[i][dims]);
    for (std::size_t d = 0; d < dims; ++d) {
        auto& x = t.index[d];
        const bool decreasing =
            std::adjacent_find(x.begin(), x.end(), std::less_equal<>()) == x.end();
        if (decreasing) { // reverse the index and the values along d
            std::reverse(x.begin(), x.end());
            HotVector<double> v(t.values.size());
            for (std::size_t i = 0; i < count; ++i) {
                const std::size_t k = (i / t.stride[d]) % n[d];
                v[i - k * t.stride[d] + (n[d] - 1 - k) * t.stride[d]] = t.values[i];
            }
            t.values.swap(v);
        }
        if (std::adjacent_find(x.begin(), x.end(), std::greater_equal<>()) != x.end())
            throw Error(fmt::format("{}: the {} index is not strictly increasing (nor decreasing)",
                                    where, names[d]));
    }
    return t;
}

} // namespace koppla::tlm
