// Segment areas against closed forms: a unit cube's faces (each +-1 along its axis, 0 in sum), a
// triangle, a trapezoid, a non-plane quadrangle's vector area, and a dangling node.

#include "fe/output/SegmentArea.hpp"

#include "core/Error.hpp"

#include "Tolerance.hpp"

using namespace koppla;
using namespace koppla::fe;

namespace {

// The unit cube's 8 corners, node id = 1 + x + 2 y + 4 z.
Model cube() {
    Model m;
    for (int k = 0; k < 8; ++k)
        m.nodes.push_back({1 + k, {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)}});
    return m;
}

TEST(SegmentArea, ClosedCubeIsZeroInSum) {
    Model m = cube();
    // The six faces, outward by the right-hand rule: -z, +z, -y, +y, -x, +x.
    m.segmentSets.push_back(
        {7,
         {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}},
         "cube"});
    m.segmentSets.push_back({8, {{2, 4, 8, 6}}, "x = 1"});
    const auto r = segmentSetReports(m);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].id, 7);
    EXPECT_EQ(r[0].title, "cube");
    EXPECT_EQ(r[0].segments, 6u);
    EXPECT_REL_NEAR(r[0].area, 6.0, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r[0].areaVector[k], 0.0);
    EXPECT_REL_NEAR(r[1].area, 1.0, 1e-15);
    EXPECT_EQ(r[1].areaVector, (Vec3{1.0, 0.0, 0.0}));
}

TEST(SegmentArea, TriangleTrapezoidAndWarpedQuad) {
    // A right triangle of legs 3 and 4 in the xy plane: area 6 along +z.
    const std::array<Vec3, 4> t{{{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {0, 4, 0}}};
    EXPECT_REL_NEAR(segmentArea(t, true), 6.0, 1e-15);
    EXPECT_EQ(segmentAreaVector(t, true), (Vec3{0, 0, 6.0}));
    // A trapezoid of parallel sides 4 and 2, height 1: area 3 (2 x 2 Gauss is exact).
    const std::array<Vec3, 4> q{{{0, 0, 0}, {4, 0, 0}, {3, 1, 0}, {1, 1, 0}}};
    EXPECT_REL_NEAR(segmentArea(q, false), 3.0, 1e-15);
    EXPECT_REL_NEAR(segmentAreaVector(q, false)[2], 3.0, 1e-15);
    // A unit square with one corner lifted by 1: its projections on the axes' planes are the
    // diagonals' cross product / 2 = (-1/2, -1/2, 1).
    const std::array<Vec3, 4> w{{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}}};
    const Vec3 v = segmentAreaVector(w, false);
    EXPECT_REL_NEAR(v[0], -0.5, 1e-15);
    EXPECT_REL_NEAR(v[1], -0.5, 1e-15);
    EXPECT_REL_NEAR(v[2], 1.0, 1e-15);
    EXPECT_GT(segmentArea(w, false), std::sqrt(1.5)); // a curved patch is larger than |n A|
}

TEST(SegmentArea, UnknownNodeIsAnError) {
    Model m = cube();
    m.segmentSets.push_back({3, {{1, 2, 99, 99}}, ""});
    try {
        segmentSetReports(m);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "segment set 3: node 99 is not a *NODE");
    }
}

} // namespace
