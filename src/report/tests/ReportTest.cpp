// The report's HTML generation: what goes into the page's JSON, how names are escaped, how long
// series are reduced. Expected values are IEEE 754 bit patterns, RFC 4648 test vectors and unit
// definitions, not the code's own output.

#include "report/Report.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace koppla::report {
namespace {

using nlohmann::json;

// RFC 4648 decoding, written here independently of the encoder under test.
std::vector<unsigned char> decodeBase64(const std::string& text) {
    auto digit = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<unsigned char> out;
    unsigned bits = 0;
    int count = 0;
    for (char c : text) {
        if (c == '=') break;
        const int d = digit(c);
        EXPECT_GE(d, 0) << "not a base64 digit: " << c;
        bits = (bits << 6) | unsigned(d);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<unsigned char>((bits >> count) & 0xFF));
        }
    }
    return out;
}

template <typename T>
std::vector<double> decodeArray(const std::string& text) {
    const auto bytes = decodeBase64(text);
    EXPECT_EQ(bytes.size() % sizeof(T), 0u);
    std::vector<double> values(bytes.size() / sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        T v;
        std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
        values[i] = double(v);
    }
    return values;
}

std::vector<double> decodeValues(const json& encoded) {
    if (encoded.contains("f32")) return decodeArray<float>(encoded["f32"]);
    return decodeArray<double>(encoded["f64"]);
}

ResultFile file(std::string label, std::vector<std::string> names,
                std::vector<std::vector<double>> columns) {
    ResultFile f;
    f.label = std::move(label);
    f.table.names = std::move(names);
    f.table.columns = std::move(columns);
    return f;
}

struct Captured {
    std::vector<std::string> warnings;
    Logger logger() {
        return Logger([this](LogLevel level, std::string_view m) {
            if (level == LogLevel::Warning) warnings.emplace_back(m);
        });
    }
};

json payloadOf(const std::vector<ResultFile>& files, const Options& options,
               Captured* captured = nullptr) {
    Captured local;
    Captured& c = captured ? *captured : local;
    return json::parse(reportPayload(files, options, c.logger()));
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}

TEST(Base64, Rfc4648TestVectors) {
    auto enc = [](std::string s) {
        return base64(std::span(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
    };
    EXPECT_EQ(enc(""), "");
    EXPECT_EQ(enc("f"), "Zg==");
    EXPECT_EQ(enc("fo"), "Zm8=");
    EXPECT_EQ(enc("foo"), "Zm9v");
    EXPECT_EQ(enc("foob"), "Zm9vYg==");
    EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
    EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

TEST(DisplayUnit, UnitsFromTheVariableName) {
    const auto p = displayUnit("p_A#P1#Pressure");
    EXPECT_EQ(p.unit, "Pa");
    EXPECT_EQ(p.displayUnit, "MPa");
    EXPECT_DOUBLE_EQ(p.scale, 1e-6);
    EXPECT_EQ(p.axisLabel, "Pressure [MPa]");
    // 1 m^3/s = 1000 L/s = 60 000 L/min.
    const auto q = displayUnit("Orifice#P1#Flow");
    EXPECT_EQ(q.displayUnit, "L/min");
    EXPECT_DOUBLE_EQ(q.scale, 60000.0);
    EXPECT_DOUBLE_EQ(displayUnit("Piston#P1#Position").scale, 1000.0);
    EXPECT_EQ(displayUnit("Piston#P1#Position").axisLabel, "Position [mm]");
    EXPECT_EQ(displayUnit("Piston#P1#Velocity").axisLabel, "Velocity [m/s]");
    EXPECT_DOUBLE_EQ(displayUnit("Piston#P2#Force").scale, 1e-3);
    EXPECT_EQ(displayUnit("Sub$Mass#P1#Force").displayUnit, "kN");
}

TEST(DisplayUnit, DeclaredUnitsOfOtherColumns) {
    const auto p = displayUnit("p_A#out#Value", "Pa"); // a sensor: its unit from the summary
    EXPECT_EQ(p.displayUnit, "MPa");
    EXPECT_DOUBLE_EQ(p.scale, 1e-6);
    EXPECT_EQ(p.axisLabel, "p_A#out#Value [MPa]");
    EXPECT_EQ(displayUnit("von_mises", "Pa").axisLabel, "von_mises [MPa]");
    EXPECT_DOUBLE_EQ(displayUnit("x_piston#out#Value", "m").scale, 1e3);
    EXPECT_EQ(displayUnit("kinetic", "J").axisLabel, "kinetic [J]"); // no display unit: SI
    EXPECT_DOUBLE_EQ(displayUnit("kinetic", "J").scale, 1.0);
    EXPECT_EQ(displayUnit("element", "-").axisLabel, "element"); // dimensionless: no unit
    EXPECT_EQ(displayUnit("p_A#P1#Pressure", "Pa").axisLabel, "Pressure [MPa]"); // the name first
}

TEST(DisplayUnit, SignalsWithoutAUnitShowTheirName) {
    const auto x = displayUnit("x_piston#out#Value");
    EXPECT_EQ(x.unit, "");
    EXPECT_EQ(x.displayUnit, "");
    EXPECT_DOUBLE_EQ(x.scale, 1.0);
    EXPECT_EQ(x.axisLabel, "x_piston#out#Value");
    EXPECT_EQ(displayUnit("speed").axisLabel, "speed");
    // Pa in a hydraulic node, N in a mechanic one: no unit rather than a wrong one.
    EXPECT_EQ(displayUnit("Volume#P1#WaveVariable").unit, "");
    EXPECT_EQ(displayUnit("Volume#P1#Pressure2").unit, "");
}

TEST(ReportPayload, UniformTimeAndExactSinglePrecisionValues) {
    const auto f =
        file("a.csv", {"time", "Chamber#P1#Pressure"}, {{0.0, 0.5, 1.0}, {1e6, 2e6, 4e6}});
    Options o;
    o.signals = {"Chamber#P1#Pressure"};
    const json p = payloadOf({f}, o);
    EXPECT_EQ(p["times"][0]["uniform"]["start"], 0.0);
    EXPECT_EQ(p["times"][0]["uniform"]["step"], 0.5);
    EXPECT_EQ(p["times"][0]["uniform"]["count"], 3);
    EXPECT_EQ(p["files"][0]["step"], 0.5);
    EXPECT_EQ(p["time"]["unit"], "ms"); // a 1 s run
    EXPECT_EQ(p["time"]["scale"], 1000.0);
    ASSERT_EQ(p["plots"].size(), 1u);
    const json& plot = p["plots"][0];
    EXPECT_EQ(plot["signal"], "Chamber#P1#Pressure");
    EXPECT_EQ(plot["axisLabel"], "Pressure [MPa]");
    EXPECT_EQ(plot["scale"], 1e-6);
    ASSERT_EQ(plot["series"].size(), 1u);
    const json& s = plot["series"][0];
    EXPECT_EQ(s["file"], 0);
    EXPECT_EQ(s["time"], 0);
    EXPECT_EQ(s["points"], 3);
    ASSERT_TRUE(s["values"].contains("f32")); // 1e6, 2e6, 4e6 < 2^24 are exact floats
    EXPECT_EQ(decodeValues(s["values"]), (std::vector<double>{1e6, 2e6, 4e6}));
    EXPECT_TRUE(p["notes"].empty());
}

TEST(ReportPayload, SingleAndDoubleBitPatterns) {
    // 1.0f = 0x3F800000 and 2.0f = 0x40000000, little-endian: 00 00 80 3F 00 00 00 40.
    const auto f = file("a.csv", {"time", "y"}, {{0.0, 1.0}, {1.0, 2.0}});
    Options o;
    o.signals = {"y"};
    EXPECT_EQ(payloadOf({f}, o)["plots"][0]["series"][0]["values"]["f32"], "AACAPwAAAEA=");
    // Unequal steps: times as doubles, 0.0, 1.0 = 0x3FF0000000000000, 3.0 = 0x4008000000000000.
    const auto g = file("b.csv", {"time", "y"}, {{0.0, 1.0, 3.0}, {1.0, 2.0, 2.0}});
    const json p = payloadOf({g}, o);
    EXPECT_EQ(p["times"][0]["f64"], "AAAAAAAAAAAAAAAAAADwPwAAAAAAAAhA");
    EXPECT_TRUE(p["files"][0]["step"].is_null());
}

TEST(ReportPayload, DoublePrecisionWhenFloatWouldBlurTheSignal) {
    // A 2 Pa ripple on 20 MPa: float's spacing there is 2 Pa; the values must stay doubles.
    const std::vector<double> v{2e7 + 0.25, 2e7 + 1.5, 2e7 + 2.25};
    const auto f = file("a.csv", {"time", "V#P1#Pressure"}, {{0.0, 1.0, 2.0}, v});
    Options o;
    o.signals = {"V#P1#Pressure"};
    const json values = payloadOf({f}, o)["plots"][0]["series"][0]["values"];
    ASSERT_TRUE(values.contains("f64"));
    EXPECT_EQ(decodeValues(values), v);
}

TEST(ReportPayload, MissingDefaultSignalsAreSkippedWithAWarning) {
    const auto f = file("run.csv", {"time", "p_A#out#Value", "x_piston#out#Value"},
                        {{0.0, 1.0}, {1.0, 2.0}, {3.0, 4.0}});
    Captured c;
    const json p = payloadOf({f}, Options{}, &c);
    ASSERT_EQ(p["plots"].size(), 2u); // in the order of the defaults, not of the file
    EXPECT_EQ(p["plots"][0]["signal"], "x_piston#out#Value");
    EXPECT_EQ(p["plots"][1]["signal"], "p_A#out#Value");
    ASSERT_EQ(c.warnings.size(), 2u);
    EXPECT_NE(c.warnings[0].find("'x_valve#out#Value'"), std::string::npos) << c.warnings[0];
    EXPECT_NE(c.warnings[1].find("'p_C#out#Value'"), std::string::npos) << c.warnings[1];
    EXPECT_EQ(p["notes"].size(), 2u);
}

TEST(ReportPayload, NoDefaultSignalAtAllIsAnError) {
    const auto f = file("run.csv", {"time", "y"}, {{0.0, 1.0}, {1.0, 2.0}});
    try {
        (void)reportPayload({f}, Options{}, Logger{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("run.csv: none of the default signals"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ReportPayload, ANamedSignalMissingFromAnyFileIsAnErrorNamingThatFile) {
    auto a = file("a.csv", {"time", "y"}, {{0.0, 1.0}, {1.0, 2.0}});
    auto b = file("b.csv", {"time", "z"}, {{0.0, 1.0}, {1.0, 2.0}});
    b.source = "runs/b.csv";
    Options o;
    o.signals = {"y"};
    try {
        (void)reportPayload({a, b}, o, Logger{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "runs/b.csv: no column named 'y'");
    }
}

TEST(ReportPayload, SecondFileOverlaysEverySignalItHas) {
    const auto a = file("ref.csv", {"time", "x_piston#out#Value", "p_C#out#Value"},
                        {{0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, {5.0, 6.0, 7.0}});
    const auto b = file("cosim.csv", {"time", "x_piston#out#Value"}, {{0.0, 0.5}, {0.0, 0.25}});
    Captured c;
    const json p = payloadOf({a, b}, Options{}, &c);
    EXPECT_EQ(p["title"], "koppla report: ref.csv vs cosim.csv");
    ASSERT_EQ(p["files"].size(), 2u);
    ASSERT_EQ(p["plots"].size(), 2u);
    const json& x = p["plots"][0]["series"];
    ASSERT_EQ(x.size(), 2u);
    EXPECT_EQ(x[0]["file"], 0);
    EXPECT_EQ(x[0]["label"], "ref.csv");
    EXPECT_EQ(x[1]["file"], 1);
    EXPECT_EQ(x[1]["label"], "cosim.csv");
    EXPECT_EQ(x[1]["time"], 1); // each file on its own time base
    EXPECT_EQ(p["times"][1]["uniform"]["step"], 0.5);
    EXPECT_EQ(decodeValues(x[1]["values"]), (std::vector<double>{0.0, 0.25}));
    ASSERT_EQ(p["plots"][1]["series"].size(), 1u);
    bool warned = false;
    for (const auto& w : c.warnings)
        warned =
            warned || w == "cosim.csv has no column 'p_C#out#Value': plotted from ref.csv only";
    EXPECT_TRUE(warned);
}

TEST(ReportPayload, TimeMustNotDecreaseAndMustExist) {
    Options o;
    o.signals = {"y"};
    const auto back = file("a.csv", {"time", "y"}, {{0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}});
    try {
        (void)reportPayload({back}, o, Logger{});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "a.csv: time decreases at data row 3 (1 s after 2 s)");
    }
    const auto none = file("b.csv", {"t", "y"}, {{0.0, 1.0}, {1.0, 2.0}});
    EXPECT_THROW((void)reportPayload({none}, o, Logger{}), Error);
    // Hopsan's layout calls it Time.
    const auto hopsan = file("c.csv", {"y", "Time"}, {{1.0, 2.0}, {0.0, 20.0}});
    const json p = payloadOf({hopsan}, o);
    EXPECT_EQ(p["time"]["unit"], "s"); // a 20 s run
    EXPECT_EQ(p["times"][0]["uniform"]["step"], 20.0);
}

TEST(ReduceMinMax, KeepsEndsAndEveryExtremeInTimeOrder) {
    std::vector<double> t(1001), v(1001);
    for (std::size_t i = 0; i < t.size(); ++i) {
        t[i] = double(i);
        v[i] = double(i % 7) * 0.1; // small ripple
    }
    v[500] = 7.0;  // the peak
    v[700] = -3.0; // the dip
    const Reduced r = reduceMinMax(t, v, 100);
    ASSERT_LE(r.time.size(), 100u);
    ASSERT_EQ(r.time.size(), r.values.size());
    EXPECT_EQ(r.time.front(), 0.0);
    EXPECT_EQ(r.time.back(), 1000.0);
    for (std::size_t i = 1; i < r.time.size(); ++i) EXPECT_LT(r.time[i - 1], r.time[i]);
    bool peak = false, dip = false;
    for (std::size_t i = 0; i < r.time.size(); ++i) {
        EXPECT_EQ(r.values[i], v[std::size_t(r.time[i])]); // only real samples
        peak = peak || (r.time[i] == 500.0 && r.values[i] == 7.0);
        dip = dip || (r.time[i] == 700.0 && r.values[i] == -3.0);
    }
    EXPECT_TRUE(peak);
    EXPECT_TRUE(dip);
    // 49 blocks of about 20 samples each hold every ripple level: each keeps its 0 and its 0.6
    // (6 * 0.1), except the blocks of the dip and of the peak; the first sample is 0 (0 % 7), the
    // last 0.6 (1000 % 7 = 6).
    std::size_t lows = 0, highs = 0;
    for (double x : r.values) {
        lows += x == 0.0;
        highs += x == 6 * 0.1;
    }
    EXPECT_EQ(lows, 49u);
    EXPECT_EQ(highs, 49u);
}

TEST(ReduceMinMax, ShortSeriesStayWhole) {
    const std::vector<double> t{0.0, 1.0, 2.0}, v{3.0, 1.0, 2.0};
    const Reduced r = reduceMinMax(t, v, 4);
    EXPECT_EQ(r.time, t);
    EXPECT_EQ(r.values, v);
}

TEST(ReportPayload, LongSeriesAreReducedOnTheirOwnTimeBase) {
    std::vector<double> t(101), v(101);
    for (std::size_t i = 0; i < t.size(); ++i) {
        t[i] = double(i) * 1e-3;
        v[i] = i == 37 ? 9.0 : 1.0;
    }
    const auto f = file("long.csv", {"time", "y"}, {t, v});
    Options o;
    o.signals = {"y"};
    o.maxPointsPerSeries = 10;
    Captured c;
    const json p = payloadOf({f}, o, &c);
    const json& s = p["plots"][0]["series"][0];
    EXPECT_EQ(s["rows"], 101);
    EXPECT_LE(s["points"].get<int>(), 10);
    EXPECT_EQ(s["time"], 1); // its own, after the file's
    const auto times = decodeValues(p["times"][1]);
    const auto values = decodeValues(s["values"]);
    ASSERT_EQ(times.size(), values.size());
    bool peak = false;
    for (std::size_t i = 0; i < times.size(); ++i)
        peak = peak || (times[i] == t[37] && values[i] == 9.0);
    EXPECT_TRUE(peak);
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_NE(c.warnings[0].find("reduced"), std::string::npos);
}

TEST(RenderPage, NamesCannotEndTheScriptElementAndTheTitleIsEscaped) {
    const std::string evil = "a</script><script>alert(1)</script>#out#Value";
    const auto f = file("a.csv", {"time", evil}, {{0.0, 1.0}, {1.0, 2.0}});
    Options o;
    o.signals = {evil};
    o.title = "Run <b>&\"1\"";
    const Report r = buildReport({f}, o);
    // The template's three script elements (uPlot, data, page script) close; nothing else does.
    EXPECT_EQ(count(r.html, "</script"), 3u);
    EXPECT_EQ(r.html.find("<script>alert"), std::string::npos);
    EXPECT_NE(r.html.find("a\\u003c/script\\u003e\\u003cscript\\u003ealert(1)"), std::string::npos);
    EXPECT_NE(r.html.find("<title>Run &lt;b&gt;&amp;&quot;1&quot;</title>"), std::string::npos);
    EXPECT_EQ(r.html.find("<b>&"), std::string::npos);
    // The payload still parses back to the name (the \u escapes are JSON).
    const auto begin = r.html.find("type=\"application/json\">") + 24;
    const auto end = r.html.find("</script>", begin);
    const json p = json::parse(r.html.substr(begin, end - begin));
    EXPECT_EQ(p["plots"][0]["signal"], evil);
    EXPECT_EQ(p["title"], o.title);
}

TEST(RenderPage, EverythingIsInlined) {
    const auto f = file("a.csv", {"time", "y"}, {{0.0, 1.0}, {1.0, 2.0}});
    Options o;
    o.signals = {"y"};
    const Report r = buildReport({f}, o);
    EXPECT_EQ(r.html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(r.html.find("<link"), std::string::npos);
    EXPECT_EQ(r.html.find("<script src"), std::string::npos);
    EXPECT_EQ(r.html.find("@import"), std::string::npos);
    EXPECT_EQ(r.html.find("@KOPPLA_"), std::string::npos); // every placeholder filled
    EXPECT_NE(r.html.find("Permission is hereby granted"),
              std::string::npos); // uPlot's MIT licence
    EXPECT_NE(r.html.find("var uPlot="), std::string::npos);
    ASSERT_EQ(r.plots.size(), 1u);
    EXPECT_EQ(r.plots[0].series[0].points, 2u);
    EXPECT_EQ(r.title, "koppla report: a.csv");
}

} // namespace
} // namespace koppla::report
