// The co-simulation configuration (cosim/config/CosimConfig.hpp, docs/theory/cosim.md §2): the
// cards in fixed and free format with *INCLUDE and *PARAMETER, the text both sides hash, and bad
// input named by file and line.

#include "cosim/config/CosimConfig.hpp"
#include "cosim/config/CosimInterface.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace koppla::cosim {
namespace {

namespace fs = std::filesystem;

fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "koppla_cosim_config_test";
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
}

std::string errorOf(const std::string& name, const std::string& text) {
    try {
        readCosimConfig(writeFile(name, text));
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// The paper's percussion unit: four cavities and two moving parts, a quarter model.
constexpr const char* kPercussion = R"(*KEYWORD
$ four cavities, two moving parts
*COSIM_CONNECTION
$ HOST                                      PORT   TIMEOUT
127.0.0.1                                   5555      10.0
s3cret
*COSIM_HYDRAULIC_PORT
$ NAME              SSID       SYM
Cavity_A                 1       4.0
1.0       0.0       0.0       0.0       0.05
$ MINP                MAXP
                    Piston
*COSIM_HYDRAULIC_PORT
Cavity_B,2,4
*COSIM_MECHANICAL_PORT
$ NAME               PID      NSID       SYM        X0
Piston                  10                 4.0     0.002
1.0       0.0       0.0       20.0
*COSIM_MECHANICAL_PORT
Valve,,7,4
*COSIM_CONTROL
$ DT         START      STOP    SCHEME    HISTDT
1.0e-6         0.0       0.3    LAGGED    1.0e-5
*END
)";

TEST(CosimConfig, ReadsThePercussionUnitsConfiguration) {
    const CosimConfig c = readCosimConfig(writeFile("percussion.k", kPercussion));
    EXPECT_EQ(c.connection.host, "127.0.0.1");
    EXPECT_EQ(c.connection.port, 5555);
    EXPECT_DOUBLE_EQ(c.connection.timeout, 10.0);
    EXPECT_EQ(c.connection.token, "s3cret");
    ASSERT_EQ(c.ports.size(), 4u);
    EXPECT_EQ(c.count(PortKind::Hydraulic), 2u);
    EXPECT_EQ(c.count(PortKind::Mechanical), 2u);
    const PortConfig& a = c.ports[0];
    EXPECT_EQ(a.name, "Cavity_A");
    EXPECT_EQ(a.segmentSet, 1);
    EXPECT_DOUBLE_EQ(a.symmetry, 4.0);
    EXPECT_TRUE(a.region);
    EXPECT_DOUBLE_EQ(a.regionMax, 0.05);
    EXPECT_EQ(a.regionMinPort, "");       // MIN fixed
    EXPECT_EQ(a.regionMaxPort, "Piston"); // MAX moves with the piston
    EXPECT_DOUBLE_EQ(a.start, 1e5);          // P0 blank: 1e5
    EXPECT_TRUE(a.cavitation);               // CAV blank: 1
    EXPECT_FALSE(readCosimConfig(writeFile("cav0.k", "*COSIM_HYDRAULIC_PORT\nA,1,1,1e5,0\n"
                                                     "*COSIM_CONTROL\n1e-6,0,0.1\n"))
                     .ports[0]
                     .cavitation);
    EXPECT_DOUBLE_EQ(c.ports[2].start, 0.0); // F0 blank: 0
    EXPECT_FALSE(c.ports[1].region);         // free format, no region card
    EXPECT_EQ(c.ports[1].segmentSet, 2);
    EXPECT_EQ(c.ports[2].part, 10);
    EXPECT_DOUBLE_EQ(c.ports[2].x0, 0.002);
    EXPECT_DOUBLE_EQ(c.ports[2].friction, 20.0);
    EXPECT_DOUBLE_EQ(c.ports[3].friction, 0.0); // B blank: no friction
    EXPECT_EQ(c.ports[3].nodeSet, 7);
    EXPECT_EQ(c.ports[3].axis, (std::array<double, 3>{1.0, 0.0, 0.0})); // the default axis
    EXPECT_DOUBLE_EQ(c.control.dt, 1e-6);
    EXPECT_DOUBLE_EQ(c.control.stop, 0.3);
    EXPECT_EQ(c.control.scheme, Scheme::Lagged);
    EXPECT_DOUBLE_EQ(c.control.historyInterval, 1e-5);
    EXPECT_NE(c.ports[0].where.find("percussion.k:9"), std::string::npos);
}

TEST(CosimConfig, KeywordTextReadsBackAndTheHashIgnoresTheConnection) {
    const CosimConfig c = readCosimConfig(writeFile("percussion.k", kPercussion));
    const CosimConfig back = readCosimConfig(writeFile("back.k", toKeywordText(c)));
    EXPECT_EQ(toKeywordText(back), toKeywordText(c));
    EXPECT_EQ(back.connection.token, "s3cret");
    EXPECT_EQ(configHash(back), configHash(c));
    CosimConfig moved = c;
    moved.connection.port = 6000;
    moved.connection.host = "10.0.0.2";
    EXPECT_EQ(configHash(moved), configHash(c));
    CosimConfig other = c;
    other.ports[1].symmetry = 2.0;
    EXPECT_NE(configHash(other), configHash(c));
    other = c;
    other.control.scheme = Scheme::Exact;
    EXPECT_NE(configHash(other), configHash(c));
}

// P0 and F0: the start values of the FMU's NAME.c and NAME.p (NAME.f), what an importer that sets
// no input before initialization sends at t_0; 0 is a value, not "the default".
TEST(CosimConfig, StartEffortsBecomeTheFmusStartValues) {
    const CosimConfig c = readCosimConfig(
        writeFile("starts.k", "*COSIM_HYDRAULIC_PORT\nA,1,4,2.5e4\n*COSIM_HYDRAULIC_PORT\n"
                              "G,2,1,0.0\n*COSIM_MECHANICAL_PORT\nP,3,,1,0.01,-40\n"
                              "*COSIM_CONTROL\n1e-6,0,0.1\n"));
    EXPECT_DOUBLE_EQ(c.ports[0].start, 2.5e4);
    EXPECT_DOUBLE_EQ(c.ports[1].start, 0.0);
    EXPECT_DOUBLE_EQ(c.ports[2].start, -40.0);
    const auto v = cosimVariables(c);
    const auto start = [&](const std::string& name) -> double {
        for (const auto& x : v)
            if (x.name == name) return x.start;
        ADD_FAILURE() << name;
        return NAN;
    };
    EXPECT_DOUBLE_EQ(start("A.c"), 2.5e4);
    EXPECT_DOUBLE_EQ(start("A.p"), 2.5e4);
    EXPECT_DOUBLE_EQ(start("G.c"), 0.0);
    EXPECT_DOUBLE_EQ(start("P.c"), -40.0);
    EXPECT_DOUBLE_EQ(start("P.f"), -40.0);
    EXPECT_DOUBLE_EQ(start("P.x"), 0.01);
    EXPECT_DOUBLE_EQ(start("timeout"), 30.0);
    ASSERT_EQ(v.size(), 3u * 6u + 3u);
    EXPECT_EQ(v[3].name, "A.c"); // Hopsan's node order: q, p, T, c, Zc, Qdot
    EXPECT_EQ(v[12].name, "P.v");
    EXPECT_EQ(v.back().name, "timeout");
    CosimConfig other = c;
    other.ports[0].start = 3e4;
    EXPECT_NE(configHash(other), configHash(c));
}

TEST(CosimConfig, IncludesAndParameters) {
    writeFile("ports.k", "*COSIM_HYDRAULIC_PORT\nA,&ssid,1\n");
    const CosimConfig c =
        readCosimConfig(writeFile("main.k", "*KEYWORD\n*PARAMETER\nIssid     3\n*INCLUDE\nports.k\n"
                                            "*COSIM_CONTROL\n1e-5,0,0.01\n"));
    ASSERT_EQ(c.ports.size(), 1u);
    EXPECT_EQ(c.ports[0].segmentSet, 3);
    EXPECT_EQ(c.control.scheme, Scheme::Exact); // the default
    EXPECT_EQ(c.connection.port, 0);            // none given
    EXPECT_EQ(c.files.size(), 2u);
}

TEST(CosimConfig, BadInputNamesFileAndLine) {
    const auto has = [](const std::string& message, const std::string& part) {
        return message.find(part) != std::string::npos;
    };
    const std::string control = "*COSIM_CONTROL\n1e-6,0,0.1\n";
    std::string e = errorOf("a.k", "*COSIM_HYDRAULIC_PORT\n1A,1,1\n" + control);
    EXPECT_TRUE(has(e, "a.k:2") && has(e, "port name '1A'")) << e;
    e = errorOf("b.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n*COSIM_HYDRAULIC_PORT\nA,2,1\n" + control);
    EXPECT_TRUE(has(e, "b.k:4") && has(e, "already used at") && has(e, "b.k:2")) << e;
    e = errorOf("c.k", "*COSIM_HYDRAULIC_PORT\nA,0,1\n" + control);
    EXPECT_TRUE(has(e, "c.k:2") && has(e, "SSID")) << e;
    e = errorOf("d.k", "*COSIM_MECHANICAL_PORT\nP,1,2,1\n" + control);
    EXPECT_TRUE(has(e, "d.k:2") && has(e, "one of PID")) << e;
    e = errorOf("d2.k", "*COSIM_MECHANICAL_PORT\nP,1,,1\n1,0,0,-3\n" + control);
    EXPECT_TRUE(has(e, "d2.k:3") && has(e, "friction B") && has(e, "negative")) << e;
    e = errorOf("d3.k", "*COSIM_HYDRAULIC_PORT\nA,1,4,1e5,2\n" + control);
    EXPECT_TRUE(has(e, "d3.k:2") && has(e, "CAV") && has(e, "got 2")) << e;
    e = errorOf("e.k", "*COSIM_HYDRAULIC_PORT\nA,1,-4\n" + control);
    EXPECT_TRUE(has(e, "e.k:2") && has(e, "SYM") && has(e, "positive")) << e;
    e = errorOf("f.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n*COSIM_CONTROL\n1e-6,0,0.1,IMPLICIT\n");
    EXPECT_TRUE(has(e, "f.k:4") && has(e, "EXACT or LAGGED")) << e;
    e = errorOf("g.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n*COSIM_CONTROL\n1e-6,0.2,0.1\n");
    EXPECT_TRUE(has(e, "g.k:4") && has(e, "STOP")) << e;
    e = errorOf("h.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n");
    EXPECT_TRUE(has(e, "h.k") && has(e, "no *COSIM_CONTROL")) << e;
    e = errorOf("i.k", control);
    EXPECT_TRUE(has(e, "no port")) << e;
    e = errorOf("j.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n1,0,0,0.5,0.1\n" + control);
    EXPECT_TRUE(has(e, "j.k:3") && has(e, "MIN < MAX")) << e;
    e = errorOf("k.k",
                "*COSIM_CONNECTION\nlocalhost,70000\n*COSIM_HYDRAULIC_PORT\nA,1,1\n" + control);
    EXPECT_TRUE(has(e, "k.k:2") && has(e, "65535")) << e;
    e = errorOf("l.k", "*COSIM_PORT\nA,1,1\n" + control);
    EXPECT_TRUE(has(e, "l.k:1") && has(e, "unknown co-simulation keyword")) << e;
    e = errorOf("m.k", "*NODE\n1,0,0,0\n*COSIM_HYDRAULIC_PORT\nA,1,1\n" + control);
    EXPECT_TRUE(has(e, "m.k") && has(e, "not the FE model")) << e;
    e = errorOf("n.k", "*COSIM_HYDRAULIC_PORT\nA,x,1\n" + control);
    EXPECT_TRUE(has(e, "n.k:2") && has(e, "SSID")) << e;
    // Card 3: the region follows mechanical ports of this configuration, and needs a region.
    const std::string piston = "*COSIM_MECHANICAL_PORT\nP,1,,1\n";
    e = errorOf("o.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n1,0,0,0,0.1\n,Nope\n" + piston + control);
    EXPECT_TRUE(has(e, "o.k:4") && has(e, "'Nope'") && has(e, "*COSIM_MECHANICAL_PORT")) << e;
    e = errorOf("p.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n1,0,0,0,0.1\nB\n*COSIM_HYDRAULIC_PORT\nB,2,1\n" +
                           control);
    EXPECT_TRUE(has(e, "p.k:4") && has(e, "'B'")) << e;
    e = errorOf("q.k", "*COSIM_HYDRAULIC_PORT\nA,1,1\n\nP\n" + piston + control);
    EXPECT_TRUE(has(e, "q.k:4") && has(e, "card 2")) << e;
}

} // namespace
} // namespace koppla::cosim
