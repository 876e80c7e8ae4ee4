#pragma once
// Shared by the lookup-table components (docs/components/Signal1DLookupTable.md): Hopsan's CSV
// reading and its interpolation bracket.

#include "tlm/HotMemory.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::tlm {

struct CsvReadOptions {
    char separator = ',';
    int linesToSkip = 0;
    std::string comment; // empty or one character
};

// The numeric rows of CSV text, as Hopsan's parser reads them: skip `linesToSkip` lines, then
// the lines that begin with the comment character; every further non-empty line is a row, its
// fields split at the separator (a space separator takes runs of spaces as one) and trimmed.
// Throws koppla::Error naming `where` and the line for a field that is not a number.
std::vector<std::vector<double>> readCsvRows(std::string_view text, const CsvReadOptions& options,
                                             std::string_view where);

// A table on a grid of 2 or 3 dimensions (row, col, plane): values in row-major order.
struct GridTable {
    std::size_t dims = 0;
    HotVector<double> index[3];
    HotVector<double> values;
    std::size_t stride[3] = {0, 0, 0}; // values between neighbours along each dimension
};

// Hopsan's 2D/3D table layout: one row per grid point, "r,c,value" (2D) or "r,c,p,value" (3D),
// rows varying fastest along the last dimension, then a last line "nRows,nCols,..." (3D:
// "nRows,nCols,nPlanes,..."). An index that is strictly decreasing is reversed (with the
// values); each must then be strictly increasing with at least two points. Throws koppla::Error
// naming `where`.
GridTable readGridTable(const std::vector<std::vector<double>>& rows, std::size_t dims,
                        std::string_view where);

// The interval [x_i, x_i+1] Hopsan interpolates in for x (x_i < x <= x_i+1; i = 0 at x_0 and
// below, n - 2 at the end): x must be inside [x_0, x_n-1] or is treated as at its end.
inline std::size_t bracket(const HotVector<double>& index, double x) {
    const auto upper = std::lower_bound(index.begin(), index.end(), x);
    const auto i = upper == index.begin() ? std::size_t(0) : std::size_t(upper - index.begin()) - 1;
    return std::min(i, index.size() - 2);
}

// Hopsan's interp1: v1 + (x - i1)(v2 - v1)/(i2 - i1).
inline double interpolate(double x, double i1, double i2, double v1, double v2) {
    return v1 + (x - i1) * (v2 - v1) / (i2 - i1);
}

} // namespace koppla::tlm
