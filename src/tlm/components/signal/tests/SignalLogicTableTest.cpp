// The FFBD sequencing blocks, SignalCounter, SignalJKlatch, SignalXor, SignalDeadZone,
// SignalHysteresis, SignalSampleAndHold, SignalSteadyStateIdentifier and the 1D, 2D and 3D lookup
// tables against truth tables, hand-derived sequences and closed forms.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

constexpr double kDt = 0.01;

// A pulse of 1 on the samples i in [first, last] (dt = 0.01; SignalPulse tests mid-step).
void addPulse(TlmHarness& h, const std::string& name, int first, int last) {
    h.add("SignalPulse", name, {{"t_start#Value", first * kDt}, {"t_end#Value", (last + 1) * kDt}});
}

// The samples where `y` is 1 (the others must be 0).
std::vector<int> ones(const std::vector<double>& y) {
    std::vector<int> at;
    for (std::size_t i = 0; i < y.size(); ++i) {
        EXPECT_TRUE(y[i] == 0.0 || y[i] == 1.0) << i << ": " << y[i];
        if (y[i] == 1.0) at.push_back(int(i));
    }
    return at;
}
std::vector<int> range(int first, int last) {
    std::vector<int> r;
    for (int i = first; i <= last; ++i) r.push_back(i);
    return r;
}

} // namespace

// Set by the rising flank of set (samples 10-19), left by the flank of exit (50-59): state on
// 10..49; exiting (and exitingb) pulses once, at 50, because the step was active. A leave flank
// ends the step without the exiting pulse.
TEST(SignalFFB, SetExitAndLeave) {
    TlmHarness h;
    addPulse(h, "Set", 10, 19);
    addPulse(h, "Exit", 50, 59);
    h.add("SignalFFB", "F");
    h.connect("Set", "out", "F", "set");
    h.connect("Exit", "out", "F", "exit");
    h.run(1.0, kDt);
    EXPECT_EQ(ones(h.series("F#state#Value")), range(10, 49));
    EXPECT_EQ(ones(h.series("F#exiting#Value")), std::vector<int>{50});
    EXPECT_EQ(ones(h.series("F#exitingb#Value")), std::vector<int>{50});

    TlmHarness left;
    addPulse(left, "Set", 10, 19);
    addPulse(left, "Leave", 30, 35);
    addPulse(left, "Exit", 50, 59);
    left.add("SignalFFB", "F");
    left.connect("Set", "out", "F", "set");
    left.connect("Leave", "out", "F", "leave");
    left.connect("Exit", "out", "F", "exit");
    left.run(1.0, kDt);
    EXPECT_EQ(ones(left.series("F#state#Value")), range(10, 29));
    EXPECT_TRUE(ones(left.series("F#exiting#Value")).empty()); // not active at the exit flank
}

// AND split: a rising flank on in0 gives a one-step pulse on state, out0 and out1.
TEST(SignalFFBandIn, OnePulsePerFlank) {
    TlmHarness h;
    addPulse(h, "In", 10, 19);
    h.add("SignalFFBandIn", "F");
    h.connect("In", "out", "F", "in0");
    h.run(0.5, kDt);
    for (const char* port : {"state", "out0", "out1"})
        EXPECT_EQ(ones(h.series(std::string("F#") + port + "#Value")), std::vector<int>{10})
            << port;
}

// Loop exit and OR split (the same equations): the flank's one-step pulse goes to out0, or to
// out1 while divert is true.
TEST(SignalFFBloop, DivertChoosesTheOutput) {
    for (const char* type : {"SignalFFBloop", "SignalFFBorIn"}) {
        for (double divert : {0.0, 1.0}) {
            TlmHarness h;
            addPulse(h, "In", 10, 19);
            h.add(type, "F", {{"divert#Value", divert}});
            h.connect("In", "out", "F", "in0");
            h.run(0.5, kDt);
            EXPECT_EQ(ones(h.series("F#state#Value")), std::vector<int>{10}) << type;
            EXPECT_EQ(ones(h.series("F#out0#Value")),
                      divert > 0.5 ? std::vector<int>{} : std::vector<int>{10})
                << type;
            EXPECT_EQ(ones(h.series("F#out1#Value")),
                      divert > 0.5 ? std::vector<int>{10} : std::vector<int>{})
                << type;
        }
    }
}

// AND join, worked by hand from Hopsan's equations: in0 rises at 10, in1 at 30. Each branch
// holds from its flank; exiting is (s0 AND s1) of the previous step, so it is 1 at 31, and the
// branches clear one step after exiting rose; the exiting term then still sees both old branch
// states: exiting is 1 at 31 and 32 (two steps, not the single pulse Hopsan's note describes).
TEST(SignalFFBand, ExitsWhenBothInputsHaveRisen) {
    TlmHarness h;
    addPulse(h, "A", 10, 19);
    addPulse(h, "B", 30, 39);
    h.add("SignalFFBand", "F");
    h.connect("A", "out", "F", "in0");
    h.connect("B", "out", "F", "in1");
    h.run(1.0, kDt);
    EXPECT_EQ(ones(h.series("F#state#Value")), range(10, 31));
    EXPECT_EQ(ones(h.series("F#exiting#Value")), range(31, 32));
}

// OR join and loop entry (the same equations): a flank on either input; by hand, state on the
// flank's step and the next, exiting on the two steps after the flank. exitingb0/1 are never
// computed by Hopsan: they keep their start values.
TEST(SignalFFBor, ExitsAfterEitherInput) {
    for (const char* type : {"SignalFFBor", "SignalFFBloopIn"}) {
        for (const char* input : {"in0", "in1"}) {
            TlmHarness h;
            addPulse(h, "A", 10, 19);
            auto& f = h.add(type, "F");
            if (std::string(type) == "SignalFFBor") f.setValue("exitingb1#Value", 1.0);
            h.connect("A", "out", "F", input);
            h.run(0.5, kDt);
            EXPECT_EQ(ones(h.series("F#state#Value")), range(10, 11)) << type << " " << input;
            EXPECT_EQ(ones(h.series("F#exiting#Value")), range(11, 12)) << type << " " << input;
            if (std::string(type) == "SignalFFBor") {
                for (double v : h.series("F#exitingb0#Value")) EXPECT_EQ(v, 0.0);
                for (double v : h.series("F#exitingb1#Value")) EXPECT_EQ(v, 1.0);
            }
        }
    }
}

// 5 periods of a sine through 0.5 upwards and downwards: 5 rising, 5 falling flanks.
TEST(SignalCounter, CountsRisingAndFallingFlanks) {
    const auto count = [](bool rising, bool falling) {
        TlmHarness h;
        h.add("SignalSineWave", "W", {{"f#Value", 5.0}});
        h.add("SignalCounter", "C",
              {{"r", rising ? 1.0 : 0.0}, {"f", falling ? 1.0 : 0.0}, {"out#Value", 7.0}});
        h.connect("W", "out", "C", "in");
        h.run(1.0, 1e-3);
        EXPECT_EQ(h.series("C#out#Value").front(), 0.0); // starts at 0 whatever out's start value
        return h.last("C#out#Value");
    };
    EXPECT_EQ(count(true, true), 10.0);
    EXPECT_EQ(count(true, false), 5.0);
    EXPECT_EQ(count(false, true), 5.0);
    EXPECT_EQ(count(false, false), 0.0);
    TlmHarness high; // an input that is true from the start counts as one rising flank
    high.add("SignalCounter", "C", {{"in#Value", 1.0}});
    high.run(0.1, 1e-3);
    EXPECT_EQ(high.last("C#out#Value"), 1.0);
}

// JK truth table: J=1,K=0 sets; J=0,K=1 resets; J=K=1 toggles every step; J=K=0 holds.
TEST(SignalJKlatch, TruthTable) {
    const auto run = [](double j, double k, double q0) {
        TlmHarness h;
        h.add("SignalJKlatch", "L",
              {{"setCond#Value", j},
               {"resetCond#Value", k},
               {"Qstate#Value", q0},
               {"notQstate#Value", 1 - q0}});
        h.run(0.05, 0.01);
        return std::make_pair(h.series("L#Qstate#Value"), h.series("L#notQstate#Value"));
    };
    for (double q0 : {0.0, 1.0}) {
        EXPECT_EQ(run(1, 0, q0).first, (std::vector<double>{q0, 1, 1, 1, 1, 1}));
        EXPECT_EQ(run(0, 1, q0).first, (std::vector<double>{q0, 0, 0, 0, 0, 0}));
        EXPECT_EQ(run(0, 0, q0).first, (std::vector<double>(6, q0)));
        const double p = 1 - q0;
        EXPECT_EQ(run(1, 1, q0).first, (std::vector<double>{q0, p, q0, p, q0, p}));
        EXPECT_EQ(run(1, 1, q0).second, (std::vector<double>{p, q0, p, q0, p, q0}));
    }
}

TEST(SignalXor, TruthTable) {
    const auto run = [](double a, double b) {
        TlmHarness h;
        h.add("SignalXor", "X", {{"in1#Value", a}, {"in2#Value", b}});
        h.run(0.01, 0.01);
        return h.series("X#out#Value").front();
    };
    EXPECT_EQ(run(0, 0), 0.0);
    EXPECT_EQ(run(1, 0), 1.0);
    EXPECT_EQ(run(0, 1), 1.0);
    EXPECT_EQ(run(1, 1), 0.0);
    EXPECT_EQ(run(0.6, 0.5), 1.0); // true is > 0.5
    EXPECT_EQ(run(0.5, 0.5), 0.0);
}

// 0 inside (u_dstart, u_dend), shifted outside; at in = u_dstart Hopsan takes the upper branch.
TEST(SignalDeadZone, PiecewiseLinear) {
    const auto run = [](double in) {
        TlmHarness h;
        h.add("SignalDeadZone", "D",
              {{"in#Value", in}, {"u_dstart#Value", -1.0}, {"u_dend#Value", 1.5}});
        h.run(0.01, 0.01);
        return h.series("D#out#Value").front();
    };
    EXPECT_EQ(run(-3.0), -2.0);
    EXPECT_EQ(run(-1.0000001), -1.0000001 + 1.0);
    EXPECT_EQ(run(-0.99), 0.0);
    EXPECT_EQ(run(0.0), 0.0);
    EXPECT_EQ(run(1.49), 0.0);
    EXPECT_EQ(run(1.5), 0.0);
    EXPECT_EQ(run(4.0), 2.5);
    EXPECT_EQ(run(-1.0), -2.5); // Hopsan's edge case: in - u_dend at in = u_dstart
}

// Backlash of width h on a unit sine: out = max(0, sin - h/2) while it rises to the peak, then
// min(1 - h/2, sin + h/2) on the way down.
TEST(SignalHysteresis, BacklashOnASine) {
    const double h2 = 0.2;
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", 1.0}});
    h.add("SignalHysteresis", "H", {{"y_h#Value", 2 * h2}});
    h.connect("W", "out", "H", "in");
    h.run(0.75, 1e-3);
    const auto in = h.series("W#out#Value"), out = h.series("H#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (t[i] <= 0.25) {
            EXPECT_EQ(out[i], std::max(0.0, in[i] - h2)) << t[i];
        } else {
            EXPECT_EQ(out[i], std::min(out[250], in[i] + h2)) << t[i];
        }
    }
    EXPECT_NEAR(out[250], 1.0 - h2, 1e-12);
}

// f_s = 10 Hz on a ramp, dt = 3 ms: out holds in from the first step at or after each k/f_s.
TEST(SignalSampleAndHold, HoldsBetweenSamples) {
    const double dt = 3e-3, fs = 10.0;
    TlmHarness h;
    h.add("SignalRamp", "R",
          {{"y_0#Value", 1.0}, {"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.add("SignalSampleAndHold", "S", {{"f_s#Value", fs}});
    h.connect("R", "out", "S", "in");
    h.run(1.0, dt);
    const auto in = h.series("R#out#Value"), out = h.series("S#out#Value");
    const auto& t = h.time();
    EXPECT_EQ(out[0], in[0]);
    for (std::size_t i = 1; i < out.size(); ++i) {
        const double k = std::floor(t[i] * fs); // the last sample time k/f_s <= t
        std::size_t j = 1;
        while (t[j] < k / fs) ++j; // the first step at or after it
        EXPECT_EQ(out[i], in[j]) << t[i];
    }
}

// Method 0: a step of 10 at t = 0.5 with tol 1 and a 0.1 s window: steady before, not while the
// window holds both levels, steady again once it is full of the new level.
TEST(SignalSteadyStateIdentifier, SlidingWindowRange) {
    TlmHarness h;
    h.add("SignalStep", "S", {{"t_step#Value", 0.5}, {"y_A#Value", 10.0}});
    h.add("SignalSteadyStateIdentifier", "D", {{"wl#Value", 0.1}});
    h.connect("S", "out", "D", "in");
    h.run(1.0, 1e-3);
    const auto y = h.series("D#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (t[i] < 0.4995) {
            EXPECT_EQ(y[i], 1.0) << t[i];
        } else if (t[i] > 0.5005 && t[i] < 0.598) {
            EXPECT_EQ(y[i], 0.0) << t[i];
        } else if (t[i] > 0.602) {
            EXPECT_EQ(y[i], 1.0) << t[i];
        }
    }
    TlmHarness small; // a window of 2 samples is refused, as in Hopsan
    small.add("SignalSteadyStateIdentifier", "D", {{"wl#Value", 0.002}});
    EXPECT_THROW(small.run(0.01, 1e-3), koppla::Error);
}

// Methods 1 (variance ratio) and 2 (R-test) with their added noise: a constant reads as steady
// (the ratio's expectation is about 1/2 and 0.1, below tol 1), a steep ramp never does.
TEST(SignalSteadyStateIdentifier, NoiseBasedTests) {
    for (int method : {1, 2}) {
        TlmHarness flat;
        flat.add("SignalSteadyStateIdentifier", "D",
                 {{"method", double(method)}, {"in#Value", 3.0}});
        flat.run(1.0, 1e-3);
        const auto y = flat.series("D#out#Value");
        double steady = 0.0;
        for (double v : y) steady += v;
        EXPECT_GT(steady / double(y.size()), 0.9) << method;

        TlmHarness ramp;
        ramp.add("SignalRamp", "R",
                 {{"t_start#Value", 0.0}, {"t_end#Value", 1.0}, {"y_A#Value", 100.0}});
        ramp.add("SignalSteadyStateIdentifier", "D", {{"method", double(method)}});
        ramp.connect("R", "out", "D", "in");
        ramp.run(0.9, 1e-3);
        const auto r = ramp.series("D#out#Value");
        const auto& t = ramp.time();
        for (std::size_t i = 0; i < r.size(); ++i)
            if (t[i] > 0.2) {
                EXPECT_EQ(r[i], 0.0) << method << " " << t[i];
            }
    }
}

namespace {
double lookup(const std::string& text, double in,
              std::initializer_list<std::pair<const char*, double>> values = {},
              const std::string& sep = ",", const std::string& comment = "") {
    TlmHarness h;
    auto& c = h.add("Signal1DLookupTable", "L", values);
    c.setValue("in#Value", in);
    c.setText("text", text);
    c.setText("csvsep", sep);
    if (!comment.empty()) c.setText("comment", comment);
    h.run(0.01, 0.01);
    return h.last("L#out#Value");
}
} // namespace

// y = x^2 tabulated at 0..3: linear in between, the end values outside.
TEST(Signal1DLookupTable, InterpolatesAndHoldsTheEnds) {
    const std::string table = "0,0\n1,1\n2,4\n3,9\n";
    EXPECT_EQ(lookup(table, 1.5), 2.5);
    EXPECT_EQ(lookup(table, 0.25), 0.25);
    EXPECT_EQ(lookup(table, 2.0), 4.0);
    EXPECT_EQ(lookup(table, 0.0), 0.0);
    EXPECT_EQ(lookup(table, 3.0), 9.0);
    EXPECT_EQ(lookup(table, -1.0), 0.0);
    EXPECT_EQ(lookup(table, 100.0), 9.0);
    // Unsorted and decreasing rows are put in order.
    EXPECT_EQ(lookup("3,9\n0,0\n2,4\n1,1", 2.5), 6.5);
    EXPECT_EQ(lookup("3,9\n2,4\n1,1\n0,0", 2.5), 6.5);
    // Other columns, a separator, skipped lines and comment lines, spaces around the numbers.
    EXPECT_EQ(lookup("0,0,5\n1,1,6\n2,4,7", 2.5, {{"inid", 1}, {"outid", 2}}), 6.5);
    EXPECT_EQ(lookup("x;y\n# note\n#\n 0 ; 0\n1;10\n", 0.5, {{"numlineskip", 1}}, ";", "#"), 5.0);
    EXPECT_EQ(lookup("0  0\n2    8\n", 1.0, {}, " "), 4.0);
}

TEST(Signal1DLookupTable, ReadsAFileAndReportsBadData) {
    const auto path = std::filesystem::temp_directory_path() / "koppla_1dlookup_test.csv";
    std::ofstream(path) << "0,10\n1,20\n";
    TlmHarness h;
    auto& c = h.add("Signal1DLookupTable", "L", {{"in#Value", 0.25}});
    c.setText("filename", path.string());
    h.run(0.01, 0.01);
    EXPECT_EQ(h.last("L#out#Value"), 12.5);
    std::filesystem::remove(path);

    const auto fails = [](const std::string& text, const char* what) {
        TlmHarness bad;
        auto& l = bad.add("Signal1DLookupTable", "L");
        if (!text.empty()) l.setText("text", text);
        try {
            bad.run(0.01, 0.01);
            ADD_FAILURE() << "no error for '" << text << "'";
        } catch (const koppla::Error& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    fails("0,0\n0,1\n", "strictly increasing");
    fails("0,0\n1,x\n", "not a number");
    fails("0\n1\n", "out of range");
    fails("", "no data");
}

namespace {
// f(r, c) = 1 + 2r + 3c + 0.5 r c (and + p (3 + r + c + r c) in 3D) is multilinear, so the
// tables reproduce it exactly between their grid points.
double f2(double r, double c) {
    return 1 + 2 * r + 3 * c + 0.5 * r * c;
}
double f3(double r, double c, double p) {
    return f2(r, c) + p * (3 + r + c + r * c);
}

std::string grid2(const std::vector<double>& rows, const std::vector<double>& cols) {
    std::string s;
    for (double r : rows)
        for (double c : cols) s += fmt::format("{},{},{}\n", r, c, f2(r, c));
    return s + fmt::format("{},{},0\n", rows.size(), cols.size());
}
std::string grid3(const std::vector<double>& rows, const std::vector<double>& cols,
                  const std::vector<double>& planes) {
    std::string s;
    for (double r : rows)
        for (double c : cols)
            for (double p : planes) s += fmt::format("{},{},{},{}\n", r, c, p, f3(r, c, p));
    return s + fmt::format("{},{},{},0\n", rows.size(), cols.size(), planes.size());
}
double lookup2(const std::string& text, double r, double c) {
    TlmHarness h;
    auto& l = h.add("Signal2DLookupTable", "L", {{"row#Value", r}, {"col#Value", c}});
    l.setText("text", text);
    h.run(0.01, 0.01);
    return h.last("L#out#Value");
}
double lookup3(const std::string& text, double r, double c, double p) {
    TlmHarness h;
    auto& l =
        h.add("Signal3DLookupTable", "L", {{"row#Value", r}, {"col#Value", c}, {"plane#Value", p}});
    l.setText("text", text);
    h.run(0.01, 0.01);
    return h.last("L#out#Value");
}
} // namespace

TEST(Signal2DLookupTable, BilinearIsExactAndInputsAreLimited) {
    const std::string table = grid2({0, 1, 3}, {-1, 2});
    for (double r : {0.0, 0.3, 1.0, 2.2, 3.0})
        for (double c : {-1.0, 0.5, 2.0})
            EXPECT_NEAR(lookup2(table, r, c), f2(r, c), 1e-12) << r << "," << c;
    EXPECT_NEAR(lookup2(table, -5, 0.5), f2(0, 0.5), 1e-12);
    EXPECT_NEAR(lookup2(table, 9, 7), f2(3, 2), 1e-12);
    // Decreasing indices are reversed with their values.
    EXPECT_NEAR(lookup2(grid2({3, 1, 0}, {2, -1}), 2.2, 0.5), f2(2.2, 0.5), 1e-12);
    TlmHarness bad;
    bad.add("Signal2DLookupTable", "L").setText("text", "0,0,1\n1,0,2\n3,1,0\n"); // 3x1 announced
    EXPECT_THROW(bad.run(0.01, 0.01), koppla::Error);
}

TEST(Signal3DLookupTable, TrilinearIsExactAndInputsAreLimited) {
    const std::string table = grid3({0, 1, 3}, {-1, 2}, {0, 0.5, 2});
    for (double r : {0.0, 0.3, 2.2, 3.0})
        for (double c : {-1.0, 0.5, 2.0})
            for (double p : {0.0, 0.25, 1.0, 2.0})
                EXPECT_NEAR(lookup3(table, r, c, p), f3(r, c, p), 1e-12)
                    << r << "," << c << "," << p;
    EXPECT_NEAR(lookup3(table, -1, 5, -3), f3(0, 2, 0), 1e-12);
    EXPECT_NEAR(lookup3(grid3({0, 1, 3}, {2, -1}, {2, 0.5, 0}), 0.3, 0.5, 1.0), f3(0.3, 0.5, 1.0),
                1e-12);
    TlmHarness bad;
    bad.add("Signal3DLookupTable", "L")
        .setText("text", "0,0,1\n1,0,2\n2,1,0\n"); // 3 columns, not 4
    EXPECT_THROW(bad.run(0.01, 0.01), koppla::Error);
}

// A version-1 PLO text (Time is not counted among the columns): linear between its rows,
// unsorted rows ordered, the end values outside; a missing variable is an error.
TEST(Signal1DPLOLookupTable, InterpolatesNamedColumns) {
    const std::string plo = "'VERSION'\n1\n'test model'\n2 3\n'Time', 'Data', 'Other',\n1 1 1\n"
                            "0 10 5\n3 0 6\n1 20 7\n'DAT'\n'model'\n";
    const auto run = [&](double in, const char* outvar) {
        TlmHarness h;
        auto& l = h.add("Signal1DPLOLookupTable", "L", {{"in#Value", in}});
        l.setText("text", plo);
        l.setText("outvar", outvar);
        h.run(0.01, 0.01);
        return h.last("L#out#Value");
    };
    EXPECT_EQ(run(0.5, "Data"), 15.0);
    EXPECT_EQ(run(2.0, "Data"), 10.0);
    EXPECT_EQ(run(-1.0, "Data"), 10.0);
    EXPECT_EQ(run(7.0, "Data"), 0.0);
    EXPECT_EQ(run(2.0, "Other"), 6.5);
    TlmHarness bad;
    auto& l = bad.add("Signal1DPLOLookupTable", "L");
    l.setText("text", plo);
    l.setText("outvar", "Missing");
    EXPECT_THROW(bad.run(0.01, 0.01), koppla::Error);
}
