#include "gmsh/ElementShape.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::gmsh {

namespace {

Point sub(const Point& a, const Point& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Point scaled(const Point& a, double s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
// a . (b x c)
double triple(const Point& a, const Point& b, const Point& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Natural coordinates of the hexahedron's nodes and each node's neighbour along xi, eta, zeta.
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr int kNeighbour[8][3] = {{1, 3, 4}, {0, 2, 5}, {3, 1, 6}, {2, 0, 7},
                                  {5, 7, 0}, {4, 6, 1}, {7, 5, 2}, {6, 4, 3}};

} // namespace

SolidCheck checkSolid(std::span<const Point> x) {
    KOPPLA_ASSERT(x.size() == 4 || x.size() == 8);
    double h2 = 0.0;
    for (std::size_t j = 1; j < x.size(); ++j) {
        const Point d = sub(x[j], x[0]);
        h2 = std::max(h2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    const double small = 1e-12 * h2 * std::sqrt(h2);
    SolidCheck c;
    if (x.size() == 4) {
        c.volume = triple(sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0])) / 6.0;
        c.ok = std::isfinite(c.volume) && c.volume > small;
        return c;
    }
    // J(0) columns: dx/dxi = sum_a sign_a x_a / 8 (trilinear shape functions at the centre).
    std::array<Point, 3> j0{};
    for (int a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d)
            for (int k = 0; k < 3; ++k)
                j0[std::size_t(d)][std::size_t(k)] +=
                    kSign[a][d] * x[std::size_t(a)][std::size_t(k)] / 8.0;
    c.volume = 8.0 * triple(j0[0], j0[1], j0[2]);
    c.ok = std::isfinite(c.volume) && c.volume > small;
    for (int a = 0; a < 8 && c.ok; ++a) {
        std::array<Point, 3> e{};
        for (int d = 0; d < 3; ++d)
            e[std::size_t(d)] =
                scaled(sub(x[std::size_t(kNeighbour[a][d])], x[std::size_t(a)]), -kSign[a][d]);
        if (!(triple(e[0], e[1], e[2]) > 0.0)) {
            c.ok = false;
            c.badCorner = a;
        }
    }
    return c;
}

} // namespace koppla::gmsh
