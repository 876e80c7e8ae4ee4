// SignalLogger: the four file layouts, against the logged signals' closed forms.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}
std::vector<double> numbers(const std::string& csvTail) {
    std::vector<double> out;
    std::istringstream in(csvTail);
    for (std::string field; std::getline(in, field, ',');)
        out.push_back(std::strtod(field.c_str(), nullptr));
    return out;
}

// A constant 2.5 and a ramp y = t into the logger, a row every 0.1 s (dt = 0.095 s: the first
// step at or after the previous row + dt) over 1 s at dt = 0.01 s: rows at 0, 0.1, ..., 1.
std::string logWith(int filetype, const std::filesystem::path& path) {
    TlmHarness h;
    h.add("SignalConstant", "K", {{"y#Value", 2.5}});
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    auto& log = h.add("SignalLogger", "L", {{"filetype", double(filetype)}, {"dt#Value", 0.095}});
    log.setText("path", path.string());
    log.setText("names", "k,ramp");
    log.setText("aliases", "K,R");
    log.setText("units", "m,s");
    h.connect("K", "y", "L", "in");
    h.connect("R", "out", "L", "in");
    h.run(1.0, 0.01);
    return koppla::readTextFile(path);
}

} // namespace

TEST(SignalLogger, PlainColumnWiseCsv) {
    const auto path = std::filesystem::temp_directory_path() / "koppla_logger_0.csv";
    const auto l = lines(logWith(0, path));
    ASSERT_EQ(l.size(), 12u);
    EXPECT_EQ(l[0], "Time,k,ramp");
    for (std::size_t r = 0; r < 11; ++r) {
        const auto v = numbers(l[r + 1]);
        ASSERT_EQ(v.size(), 3u);
        EXPECT_NEAR(v[0], 0.1 * double(r), 1e-9);
        EXPECT_EQ(v[1], 2.5);
        EXPECT_NEAR(v[2], 0.1 * double(r), 1e-6); // 6 significant digits
    }
    std::filesystem::remove(path);
}

TEST(SignalLogger, RowWiseCsvAndHopsansCsv) {
    const auto path = std::filesystem::temp_directory_path() / "koppla_logger_1.csv";
    auto l = lines(logWith(1, path));
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].substr(0, 5), "Time,");
    EXPECT_EQ(l[1].substr(0, 2), "k,");
    auto ramp = numbers(l[2].substr(5));
    ASSERT_EQ(ramp.size(), 11u);
    for (std::size_t r = 0; r < 11; ++r) EXPECT_NEAR(ramp[r], 0.1 * double(r), 1e-12);
    l = lines(logWith(2, path));
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].substr(0, 7), "Time,,,");
    EXPECT_EQ(l[1].substr(0, 7), "k,K,m,2");
    EXPECT_EQ(l[2].substr(0, 11), "ramp,R,s,0,");
    std::filesystem::remove(path);
}

TEST(SignalLogger, PloWithTheRowCount) {
    const auto path = std::filesystem::temp_directory_path() / "koppla_logger_3.plo";
    const auto l = lines(logWith(3, path));
    ASSERT_EQ(l.size(), 6u + 11u);
    EXPECT_EQ(l[0], "    'VERSION'");
    EXPECT_EQ(l[1], "    3");
    EXPECT_EQ(l[3], "    3    11");
    EXPECT_EQ(l[4], "    'Time',    'k',    'ramp'");
    EXPECT_EQ(l[5], "  Time 1 1");
    EXPECT_EQ(l[6], "  0.000000e+00  2.500000e+00  0.000000e+00");
    std::filesystem::remove(path);
}

TEST(SignalLogger, ListsMustMatchTheConnections) {
    TlmHarness h;
    h.add("SignalConstant", "K");
    auto& log = h.add("SignalLogger", "L");
    log.setText("path", (std::filesystem::temp_directory_path() / "koppla_logger_x.csv").string());
    log.setText("names", "a,b");
    h.connect("K", "y", "L", "in");
    EXPECT_THROW(h.run(0.1, 0.01), koppla::Error);
}
