// CSV time histories: exact header lines and rows from known states.

#include "fe/output/HistoryWriters.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"

#include "Tolerance.hpp"

#include <filesystem>
#include <sstream>

using namespace koppla;
using namespace koppla::fe;

namespace {

std::filesystem::path tempDir(const char* name) {
    auto d = std::filesystem::temp_directory_path() / "koppla_fe_output_tests" / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

std::vector<std::string> lines(const std::filesystem::path& p) {
    std::istringstream in(readTextFile(p));
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// Two tets sharing nothing but the mesh: node ids 11..18, element ids 7 and 9.
struct Fixture {
    std::vector<int> nodeIds{11, 12, 13, 14, 15, 16, 17, 18};
    std::vector<int> elementIds{7, 9}, parts{1, 2};
    std::vector<std::array<int, 8>> elementNodes{{0, 1, 2, 3, 3, 3, 3, 3},
                                                 {4, 5, 6, 7, 7, 7, 7, 7}};
    MeshView mesh{nodeIds, elementIds, parts, elementNodes};
    std::vector<double> x0 = std::vector<double>(24, 1.0), x = std::vector<double>(24, 1.0),
                        v = std::vector<double>(24, 0.0), s = std::vector<double>(12, 0.0);
};

} // namespace

TEST(HistoryWriters, NodoutRowsAreDisplacementAndVelocity) {
    const auto dir = tempDir("nodout");
    Fixture f;
    {
        NodoutWriter w(dir / "nodout.csv", f.mesh, std::vector<int>{13, 11});
        f.x[3 * 2 + 1] = 1.25; // node 13 moved +0.25 m in y
        f.v[3 * 2 + 2] = -3.0; // and moves at -3 m/s in z
        w.write({0.5, f.x0, f.x, f.v, {}, {}});
        EXPECT_EQ(w.rows(), 2u);
    }
    const auto l = lines(dir / "nodout.csv");
    ASSERT_EQ(l.size(), 3u); // a plain CSV: the header in line 1
    EXPECT_EQ(l[0], "time,node,ux,uy,uz,vx,vy,vz");
    EXPECT_EQ(l[1], "0.5,13,0,0.25,0,0,0,-3");
    EXPECT_EQ(l[2], "0.5,11,0,0,0,0,0,0");
    // The units, for summary.json: one per column, in order.
    const CsvColumns& c = NodoutWriter::columns();
    ASSERT_EQ(c.size(), 8u);
    EXPECT_EQ(c[2], (std::pair<std::string, std::string>{"ux", "m"}));
    EXPECT_EQ(c[7], (std::pair<std::string, std::string>{"vz", "m/s"}));
    const Table t = readCsv(dir / "nodout.csv");
    EXPECT_EQ(t.names[3], "uy");
    EXPECT_EQ(t.rowCount(), 2u);
}

TEST(HistoryWriters, EloutRowsHaveVonMises) {
    const auto dir = tempDir("elout");
    Fixture f;
    {
        EloutWriter w(dir / "elout.csv", f.mesh, std::vector<int>{9, 7});
        f.s[6 + 0] = -2e8; // element 9: uniaxial -200 MPa: von Mises 200 MPa
        f.s[3] = 1e6;      // element 7: pure shear xy 1 MPa: von Mises sqrt(3) MPa
        w.write({1e-4, f.x0, f.x, f.v, f.s, {}});
        w.write({2e-4, f.x0, f.x, f.v, f.s, {}});
        EXPECT_EQ(w.rows(), 4u);
    }
    const auto l = lines(dir / "elout.csv");
    ASSERT_EQ(l.size(), 5u);
    EXPECT_EQ(l[0], "time,element,sxx,syy,szz,sxy,syz,szx,von_mises");
    EXPECT_EQ(l[1], "0.0001,9,-200000000,0,0,0,0,0,200000000");
    EXPECT_EQ(EloutWriter::columns().back(), (std::pair<std::string, std::string>{"von_mises", "Pa"}));
    const Table t = readCsv(dir / "elout.csv");
    EXPECT_REL_NEAR(t.column("von_mises", "elout")[1], std::sqrt(3.0) * 1e6, 1e-15);
    EXPECT_EQ(t.column("element", "elout")[3], 7.0);
}

TEST(HistoryWriters, GlstatRowPerOutputTime) {
    const auto dir = tempDir("glstat");
    {
        GlstatWriter w(dir / "glstat.csv");
        Energies e;
        e.kinetic = 3.0;
        e.internal = 1.5;
        e.damping = 0.5;
        e.externalWork = 2.0;
        w.write(0.0, 1e-7, e);
    }
    const auto l = lines(dir / "glstat.csv");
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l[0], "time,dt,kinetic,internal,hourglass,contact,damping,external_work,total");
    EXPECT_EQ(l[1], "0,1e-07,3,1.5,0,0,0.5,2,5");
}

TEST(HistoryWriters, RowsAreOnDiskBeforeTheWriterCloses) {
    // A run that throws keeps what was written: each output time is flushed.
    const auto dir = tempDir("flush");
    GlstatWriter w(dir / "glstat.csv");
    w.write(0.0, 1e-7, {});
    EXPECT_EQ(lines(dir / "glstat.csv").size(), 2u);
}

TEST(HistoryWriters, UnknownHistoryNodeIsAnError) {
    const auto dir = tempDir("unknown");
    Fixture f;
    try {
        NodoutWriter w(dir / "nodout.csv", f.mesh, std::vector<int>{11, 99});
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "*DATABASE_HISTORY_NODE: node 99 is not in the model");
    }
    EXPECT_THROW(EloutWriter(dir / "elout.csv", f.mesh, std::vector<int>{8}), Error);
}

TEST(OutputSchedule, MultiplesOfTheInterval) {
    // Steps of 0.3 with an interval of 1: outputs at the first states at or past 0, 1, 2.
    OutputSchedule s(1.0);
    std::vector<double> written;
    for (int k = 0; k <= 7; ++k) {
        const double t = 0.3 * k;
        if (s.due(t)) {
            written.push_back(t);
            s.advance(t);
        }
    }
    ASSERT_EQ(written.size(), 3u);
    EXPECT_DOUBLE_EQ(written[1], 1.2);
    EXPECT_DOUBLE_EQ(written[2], 2.1);
    EXPECT_FALSE(OutputSchedule(0.0).due(5.0));
    // 0.1 * 3 = 0.30000000000000004 > 0.3: still due at 0.3 (tolerance 1e-9 dt).
    OutputSchedule f(0.1);
    f.advance(0.0);
    f.advance(0.1);
    f.advance(0.2);
    EXPECT_TRUE(f.due(0.3));
}
