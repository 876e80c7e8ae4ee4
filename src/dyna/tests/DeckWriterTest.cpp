// The mesh writer (docs/theory/dyna.md §6): what formatReal promises about precision, and a mesh
// written, included by a main deck that defines its sections and materials, and read back by
// readDeck is the same mesh: ids, coordinates, connectivity, parts, sets and their titles.

#include "DeckTestSupport.hpp"

#include "dyna/DeckWriter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace koppla;
using namespace koppla::dyna;
using namespace koppla::dyna::test;

namespace {

double relativeError(double back, double value) {
    return value == 0.0 ? std::fabs(back) : std::fabs(back - value) / std::fabs(value);
}

// Random values with 17 significant digits in each decade of `lo`..`hi`, both signs.
std::vector<double> samples(int lo, int hi) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> mantissa(1.0, 10.0);
    std::vector<double> out;
    for (int e = lo; e < hi; ++e)
        for (int k = 0; k < 200; ++k) {
            const double v = mantissa(rng) * std::pow(10.0, e);
            out.push_back(v);
            out.push_back(-v);
        }
    return out;
}

TEST(DeckWriter, RealsInTwentyCharacters) {
    for (const double v : {0.0, -0.0, 1.0, -0.5, 0.1, 1e-5, -2.5e-7, 123456.789, 1e20, -1e-300}) {
        const std::string text = formatReal(v, 20);
        EXPECT_LE(text.size(), 20u) << text;
        EXPECT_EQ(parseReal(text), v) << text; // short values: exact
    }
    // 0.01 <= |v| < 1e16: exact.
    for (const double v : samples(-2, 16)) {
        const std::string text = formatReal(v, 20);
        ASSERT_LE(text.size(), 20u) << text;
        ASSERT_EQ(parseReal(text), v) << text;
    }
    // 1e-3 <= |v| < 0.01: 16 significant digits or more, 1e-9 <= |v| < 1e-3: 15,
    // 1e-99 < |v| < 1e-9: 14.
    for (const auto& [lo, hi, bound] :
         {std::tuple{-3, -2, 5e-16}, std::tuple{-9, -3, 5e-15}, std::tuple{-99, -9, 5e-14}})
        for (const double v : samples(lo, hi)) {
            const std::string text = formatReal(v, 20);
            ASSERT_LE(text.size(), 20u) << text;
            ASSERT_LE(relativeError(*parseReal(text), v), bound) << text << " for " << v;
        }
    // The short forms: "-.00123...", exponents without padding.
    EXPECT_EQ(formatReal(-0.0012345678901234567, 20), "-.001234567890123457");
    EXPECT_EQ(formatReal(1.2345678901234567e-5, 20), "1.234567890123457e-5");
    EXPECT_EQ(formatReal(0.1, 8), "0.1");
    EXPECT_EQ(formatReal(1.0 / 3.0, 8), ".3333333");
}

// Two hexes side by side and a tetrahedron on top, in two parts, with coordinates that need all
// 17 digits; node sets with and without a title, a segment set of quads and one of a triangle.
fe::Model sampleMesh() {
    fe::Model m;
    m.title = "writer sample";
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
    const double h = 0.0123456789012345678;
    int id = 100;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i)
                m.nodes.push_back({++id,
                                   {(i - 1) * h + jitter(rng) * h, (j - 0.5) * h + jitter(rng) * h,
                                    k * h - 0.3 * h + jitter(rng) * h},
                                   0,
                                   0});
    m.nodes.push_back({++id, {0.5 * h, 0.0, 1.5 * h}, 7, 7}); // the apex, fixed
    // Node ids 101..112 on the 3 x 2 x 2 grid: (i, j, k) -> 101 + i + 3 j + 6 k.
    const auto n = [](int i, int j, int k) { return 101 + i + 3 * j + 6 * k; };
    for (int i = 0; i < 2; ++i)
        m.solids.push_back({7 + i,
                            1,
                            {n(i, 0, 0), n(i + 1, 0, 0), n(i + 1, 1, 0), n(i, 1, 0), n(i, 0, 1),
                             n(i + 1, 0, 1), n(i + 1, 1, 1), n(i, 1, 1)}});
    m.solids.push_back({20, 3, {n(1, 0, 1), n(2, 0, 1), n(1, 1, 1), 113, 113, 113, 113, 113}});
    m.parts.push_back({1, "piston, hexahedra", 1, 1, 0});
    m.parts.push_back({3, "", 3, 3, 0});
    m.nodeSets.push_back({2, {101, 104, 107, 110, 102, 105, 108, 111, 113}, "symmetry y=0"});
    m.nodeSets.push_back({1000001, {113}, ""});
    m.segmentSets.push_back(
        {4, {{n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)}, {101, 107, 110, 104}}, "cavity A"});
    m.segmentSets.push_back({5, {{n(1, 0, 1), n(2, 0, 1), 113, 113}}, ""});
    return m;
}

TEST(DeckWriter, MeshRoundTrip) {
    const fe::Model m = sampleMesh();
    TempDir dir;
    writeDeck(m, dir.path() / "mesh.k", {{"written by DeckWriterTest"}});
    // The main deck completes the parts: SECID = MID = the part id.
    const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\nmesh.k\n"
                                          "*SECTION_SOLID\n1,2\n*SECTION_SOLID\n3,10\n"
                                          "*MAT_ELASTIC\n1,7850,2.1e11,0.3\n"
                                          "*MAT_ELASTIC\n3,7850,2.1e11,0.3\n");
    ReadOptions options;
    options.checkGeometry = true; // the hexes and the tet read back right-handed
    const fe::Model r = readDeck(main, options).model;
    EXPECT_EQ(r.title, "writer sample");
    ASSERT_EQ(r.nodes.size(), m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        EXPECT_EQ(r.nodes[i].id, m.nodes[i].id);
        // formatReal's promise: exact for |x| >= 0.01, 16 digits down to 1e-3, 15 below (the
        // jittered coordinates near 0 are about 1e-5).
        for (int c = 0; c < 3; ++c) {
            const double x = m.nodes[i].x[c];
            EXPECT_LE(relativeError(r.nodes[i].x[c], x), std::fabs(x) >= 1e-3 ? 5e-16 : 5e-15)
                << i;
        }
        EXPECT_EQ(r.nodes[i].tc, m.nodes[i].tc);
        EXPECT_EQ(r.nodes[i].rc, m.nodes[i].rc);
    }
    ASSERT_EQ(r.solids.size(), m.solids.size());
    for (std::size_t i = 0; i < m.solids.size(); ++i) {
        EXPECT_EQ(r.solids[i].id, m.solids[i].id);
        EXPECT_EQ(r.solids[i].part, m.solids[i].part);
        EXPECT_EQ(r.solids[i].nodes, m.solids[i].nodes);
    }
    EXPECT_TRUE(r.solids[2].isTetrahedron());
    ASSERT_EQ(r.parts.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.parts[i].id, m.parts[i].id);
        EXPECT_EQ(r.parts[i].title, m.parts[i].title);
        EXPECT_EQ(r.parts[i].section, m.parts[i].id);
        EXPECT_EQ(r.parts[i].material, m.parts[i].id);
    }
    ASSERT_EQ(r.nodeSets.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.nodeSets[i].id, m.nodeSets[i].id);
        EXPECT_EQ(r.nodeSets[i].title, m.nodeSets[i].title);
        EXPECT_EQ(r.nodeSets[i].nodes, m.nodeSets[i].nodes);
    }
    ASSERT_EQ(r.segmentSets.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.segmentSets[i].id, m.segmentSets[i].id);
        EXPECT_EQ(r.segmentSets[i].title, m.segmentSets[i].title);
        EXPECT_EQ(r.segmentSets[i].segments, m.segmentSets[i].segments);
    }
}

TEST(DeckWriter, RefusesWhatItCannotWrite) {
    const auto errorOfWrite = [](const fe::Model& m) -> std::string {
        try {
            formatDeck(m);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    };
    fe::Model m = sampleMesh();
    m.materials.push_back({});
    EXPECT_TRUE(contains(errorOfWrite(m), {"writes meshes only", "1 material(s)"}));
    m = sampleMesh();
    m.parts[0].title = std::string(81, 'x');
    EXPECT_TRUE(contains(errorOfWrite(m), {"part 1", "80-character title line"}));
    m = sampleMesh();
    m.segmentSets[0].title = "$ not a comment";
    EXPECT_TRUE(contains(errorOfWrite(m), {"segment set 4", "would be read as a comment"}));
    m = sampleMesh();
    m.solids[0].id = 100'000'000;
    EXPECT_TRUE(contains(errorOfWrite(m), {"element id 100000000", "8-character fields"}));
}

} // namespace
