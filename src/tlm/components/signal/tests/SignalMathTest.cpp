// The one-line math, rounding and routing components against the C library and closed forms,
// with Hopsan's handling of the domain edges (sqrt(-1), log(0), acos(2), sign(0), |in|^x).
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

// The first logged sample (computed in the initialisation) and the last one of a component whose
// input `in` is the constant x.
struct Outputs {
    double first, last, error;
};
Outputs evaluate(const std::string& type, double x, const char* port = "out") {
    TlmHarness h;
    auto& c = h.add(type, "F");
    c.setValue("in#Value", x);
    h.run(0.02, 0.01);
    const double error =
        h.simulation().findVariable("F#error#Value") ? h.last("F#error#Value") : 0.0;
    return {h.series(std::string("F#") + port + "#Value").front(),
            h.last(std::string("F#") + port + "#Value"), error};
}

const std::vector<double> kPoints = {-3.7, -1.0, -0.5, -1e-300, 0.0, 1e-300,
                                     0.25, 0.5,  1.0,  2.5,     10.0};

void expectFunction(const std::string& type, const std::function<double(double)>& f) {
    for (double x : kPoints) {
        const Outputs y = evaluate(type, x);
        // Within an ulp or two: the compiler may fold f(x) correctly rounded, libm may not.
        EXPECT_REL_NEAR_FLOOR(y.first, f(x), 5e-16, 1e-300) << type << "(" << x << ")";
        EXPECT_EQ(y.last, y.first) << type << "(" << x << ")";
    }
}

} // namespace

TEST(SignalMath, PlainFunctionsAreTheCLibrarys) {
    expectFunction("SignalExp", [](double x) { return std::exp(x); });
    expectFunction("SignalCos", [](double x) { return std::cos(x); });
    expectFunction("SignalSin", [](double x) { return std::sin(x); });
    expectFunction("SignalAtan", [](double x) { return std::atan(x); });
    expectFunction("SignalCosh", [](double x) { return std::cosh(x); });
    expectFunction("SignalSinh", [](double x) { return std::sinh(x); });
    expectFunction("SignalTanh", [](double x) { return std::tanh(x); });
    expectFunction("SignalSquare", [](double x) { return x * x; });
    expectFunction("SignalCeil", [](double x) { return std::ceil(x); });
    expectFunction("SignalFloor", [](double x) { return std::floor(x); });
    expectFunction("SignalRound", [](double x) { return std::round(x); });
}

TEST(SignalMath, ClosedFormValues) {
    EXPECT_EQ(evaluate("SignalExp", 0.0).first, 1.0);
    EXPECT_REL_NEAR(evaluate("SignalExp", 1.0).first, std::numbers::e, 1e-15);
    EXPECT_EQ(evaluate("SignalCos", 0.0).first, 1.0);
    EXPECT_REL_NEAR(evaluate("SignalSin", std::numbers::pi / 6).first, 0.5, 1e-15);
    EXPECT_REL_NEAR(evaluate("SignalAtan", 1.0).first, std::numbers::pi / 4, 1e-15);
    EXPECT_REL_NEAR(evaluate("SignalCosh", 1.0).first, (std::numbers::e + 1 / std::numbers::e) / 2,
                    1e-15);
    EXPECT_REL_NEAR(evaluate("SignalTanh", 20.0).first, 1.0, 1e-15);
    EXPECT_EQ(evaluate("SignalSquare", -3.0).first, 9.0);
    // Rounding: halves away from zero (C's round, as Hopsan on Linux).
    EXPECT_EQ(evaluate("SignalRound", 2.5).first, 3.0);
    EXPECT_EQ(evaluate("SignalRound", -2.5).first, -3.0);
    EXPECT_EQ(evaluate("SignalRound", 2.4999).first, 2.0);
    EXPECT_EQ(evaluate("SignalCeil", -0.5).first, 0.0);
    EXPECT_EQ(evaluate("SignalFloor", -0.5).first, -1.0);
}

// sign(0) = 1, as Hopsan's sign().
TEST(SignalMath, SignOfZeroIsOne) {
    EXPECT_EQ(evaluate("SignalSign", -2.0).first, -1.0);
    EXPECT_EQ(evaluate("SignalSign", -1e-300).first, -1.0);
    EXPECT_EQ(evaluate("SignalSign", 0.0).first, 1.0);
    EXPECT_EQ(evaluate("SignalSign", 3.0).first, 1.0);
}

// Outside their domains: out = 0 (sqrt, log, log10) or the nearer end's value (acos, asin), and
// the error output is 1; inside, the C library's value and error 0.
TEST(SignalMath, DomainEdgesRaiseTheErrorFlag) {
    struct Case {
        const char* type;
        double x, out, error;
    };
    const double pi = std::numbers::pi;
    const Case cases[] = {
        {"SignalSqrt", 4.0, 2.0, 0.0},     {"SignalSqrt", 0.0, 0.0, 0.0},
        {"SignalSqrt", -1.0, 0.0, 1.0},    {"SignalSqrt", -1e-300, 0.0, 1.0},
        {"SignalLog", 1.0, 0.0, 0.0},      {"SignalLog", std::numbers::e, 1.0, 0.0},
        {"SignalLog", 0.0, 0.0, 1.0},      {"SignalLog", -2.0, 0.0, 1.0},
        {"SignalLog10", 1000.0, 3.0, 0.0}, {"SignalLog10", 0.0, 0.0, 1.0},
        {"SignalLog10", -1.0, 0.0, 1.0},   {"SignalAcos", 1.0, 0.0, 0.0},
        {"SignalAcos", -1.0, pi, 0.0},     {"SignalAcos", 0.0, pi / 2, 0.0},
        {"SignalAcos", 2.0, 0.0, 1.0},     {"SignalAcos", -1.0000001, pi, 1.0},
        {"SignalAsin", 0.5, pi / 6, 0.0},  {"SignalAsin", 1.0, pi / 2, 0.0},
        {"SignalAsin", 1.5, pi / 2, 1.0},  {"SignalAsin", -7.0, -pi / 2, 1.0},
    };
    for (const Case& c : cases) {
        const Outputs y = evaluate(c.type, c.x);
        EXPECT_REL_NEAR_FLOOR(y.first, c.out, 1e-15, 1e-300) << c.type << "(" << c.x << ")";
        EXPECT_REL_NEAR_FLOOR(y.last, c.out, 1e-15, 1e-300) << c.type << "(" << c.x << ")";
        EXPECT_EQ(y.error, c.error) << c.type << "(" << c.x << ")";
    }
    for (double x : {0.1, 0.9, 7.0}) {
        EXPECT_REL_NEAR(evaluate("SignalSqrt", x).first, std::sqrt(x), 5e-16);
        EXPECT_REL_NEAR(evaluate("SignalLog", x).first, std::log(x), 5e-16);
        EXPECT_REL_NEAR(evaluate("SignalLog10", x).first, std::log10(x), 5e-16);
    }
    for (double x : {-0.9, -0.3, 0.3, 0.9}) {
        EXPECT_REL_NEAR(evaluate("SignalAcos", x).first, std::acos(x), 5e-16);
        EXPECT_REL_NEAR(evaluate("SignalAsin", x).first, std::asin(x), 5e-16);
    }
}

// out = |in|^x: Hopsan takes the magnitude of the base, so (-2)^3 = 8 and (-4)^0.5 = 2.
TEST(SignalMath, PowerOfTheMagnitude) {
    const auto power = [](double base, double exponent) {
        TlmHarness h;
        h.add("SignalPower", "P", {{"in#Value", base}, {"x#Value", exponent}});
        h.run(0.01, 0.01);
        return h.series("P#out#Value").front();
    };
    EXPECT_EQ(power(2.0, 10.0), 1024.0);
    EXPECT_EQ(power(-2.0, 3.0), 8.0);
    EXPECT_EQ(power(-4.0, 0.5), 2.0);
    EXPECT_EQ(power(0.0, 0.0), 1.0);
    EXPECT_EQ(power(5.0, 0.0), 1.0); // x defaults to 0 in Hopsan: out = 1
    EXPECT_REL_NEAR(power(3.0, -1.0), 1.0 / 3.0, 5e-16);
}

TEST(SignalMath, Atan2CoversFourQuadrants) {
    const double pi = std::numbers::pi;
    const auto atan2 = [](double y, double x) {
        TlmHarness h;
        h.add("SignalAtan2", "A", {{"inY#Value", y}, {"inX#Value", x}});
        h.run(0.01, 0.01);
        return h.series("A#out#Value").front();
    };
    EXPECT_REL_NEAR(atan2(1.0, 1.0), pi / 4, 1e-15);
    EXPECT_REL_NEAR(atan2(1.0, -1.0), 3 * pi / 4, 1e-15);
    EXPECT_REL_NEAR(atan2(-1.0, -1.0), -3 * pi / 4, 1e-15);
    EXPECT_REL_NEAR(atan2(-1.0, 1.0), -pi / 4, 1e-15);
    EXPECT_EQ(atan2(0.0, 0.0), 0.0);
    EXPECT_REL_NEAR(atan2(2.0, 0.0), pi / 2, 1e-15);
}

// Segment of height x in a circle of radius r = d/2: A = r^2 acos((r - x)/r) - (r - x) sqrt(2 r x -
// x^2), the chord 2 sqrt(x (d - x)); x limited to [0, d]: nothing below, the whole circle above.
TEST(SignalMath, CircleSegmentAreaAndWidth) {
    const double d = 0.02, r = d / 2, pi = std::numbers::pi;
    const auto run = [&](const char* type, const char* port, double x) {
        TlmHarness h;
        h.add(type, "S", {{"x#Value", x}, {"diameter#Value", d}});
        h.run(0.01, 0.01);
        return h.series(std::string("S#") + port + "#Value").front();
    };
    for (double x : {0.001, 0.005, 0.01, 0.013, 0.019}) {
        const double area = r * r * std::acos((r - x) / r) - (r - x) * std::sqrt(2 * r * x - x * x);
        EXPECT_REL_NEAR(run("SignalSegare", "area", x), area, 1e-12) << x;
        EXPECT_REL_NEAR(run("SignalDxSegare", "width", x), 2 * std::sqrt(x * (d - x)), 1e-12) << x;
        // The width is the derivative of the area (central difference).
        const double h = 1e-7;
        const double dA =
            (run("SignalSegare", "area", x + h) - run("SignalSegare", "area", x - h)) / (2 * h);
        EXPECT_REL_NEAR(dA, run("SignalDxSegare", "width", x), 1e-6) << x;
    }
    EXPECT_REL_NEAR(run("SignalSegare", "area", r), pi * d * d / 8, 1e-14);
    EXPECT_REL_NEAR(run("SignalSegare", "area", d), pi * d * d / 4, 1e-14);
    EXPECT_REL_NEAR(run("SignalSegare", "area", 2 * d), pi * d * d / 4, 1e-14);
    EXPECT_EQ(run("SignalSegare", "area", -0.001), 0.0);
    EXPECT_EQ(run("SignalDxSegare", "width", -0.001), 0.0);
    EXPECT_EQ(run("SignalDxSegare", "width", 2 * d), 0.0);
    EXPECT_REL_NEAR(run("SignalDxSegare", "width", r), d, 1e-15);
}

namespace {
// Constants into the multiport `port` of a component F.
void connectConstants(TlmHarness& h, const char* port, std::initializer_list<double> values,
                      const char* prefix = "K") {
    int i = 0;
    for (double v : values) {
        const std::string name = prefix + std::to_string(i++);
        h.add("SignalConstant", name, {{"y#Value", v}});
        h.connect(name, "y", "F", port);
    }
}
} // namespace

TEST(SignalMath, MaxMinOfAnyNumberOfInputs) {
    for (const char* type : {"SignalMax", "SignalMin"}) {
        TlmHarness h;
        h.add(type, "F");
        connectConstants(h, "in", {3.0, -1.0, 7.0, 2.0});
        h.run(0.02, 0.01);
        EXPECT_EQ(h.series("F#out#Value").front(), std::string(type) == "SignalMax" ? 7.0 : -1.0);
        EXPECT_EQ(h.last("F#out#Value"), std::string(type) == "SignalMax" ? 7.0 : -1.0);
        TlmHarness one;
        one.add(type, "F");
        connectConstants(one, "in", {-4.0});
        one.run(0.02, 0.01);
        EXPECT_EQ(one.last("F#out#Value"), -4.0);
        TlmHarness none; // Hopsan reads one dummy input of 0
        none.add(type, "F");
        none.run(0.02, 0.01);
        EXPECT_EQ(none.last("F#out#Value"), 0.0);
    }
}

TEST(SignalMath, SubIsSumMinusSum) {
    TlmHarness h;
    h.add("SignalSub", "F");
    connectConstants(h, "insum", {3.0, 4.0}, "A");
    connectConstants(h, "insub", {1.0, 0.5, 2.0}, "B");
    h.run(0.02, 0.01);
    EXPECT_EQ(h.series("F#out#Value").front(), 3.5);
    EXPECT_EQ(h.last("F#out#Value"), 3.5);
    TlmHarness onlySub;
    onlySub.add("SignalSub", "F");
    connectConstants(onlySub, "insub", {2.0}, "B");
    onlySub.run(0.02, 0.01);
    EXPECT_EQ(onlySub.last("F#out#Value"), -2.0);
}

// The route signal picks in_k by the limits (strictly below a limit picks the lower input).
TEST(SignalMath, DualAndQuadRoute) {
    const auto dual = [](double route) {
        TlmHarness h;
        h.add("SignalDualRoute", "R",
              {{"in1#Value", 10.0}, {"in2#Value", 20.0}, {"route#Value", route}});
        h.run(0.01, 0.01);
        return h.last("R#out#Value");
    };
    EXPECT_EQ(dual(0.0), 10.0);
    EXPECT_EQ(dual(0.4999), 10.0);
    EXPECT_EQ(dual(0.5), 20.0);
    EXPECT_EQ(dual(3.0), 20.0);
    const auto quad = [](double route) {
        TlmHarness h;
        h.add("SignalQuadRoute", "R",
              {{"in1#Value", 1.0},
               {"in2#Value", 2.0},
               {"in3#Value", 3.0},
               {"in4#Value", 4.0},
               {"route#Value", route}});
        h.run(0.01, 0.01);
        return h.last("R#out#Value");
    };
    EXPECT_EQ(quad(-1.0), 1.0);
    EXPECT_EQ(quad(0.5), 2.0);
    EXPECT_EQ(quad(1.49), 2.0);
    EXPECT_EQ(quad(1.5), 3.0);
    EXPECT_EQ(quad(2.5), 4.0);
    EXPECT_EQ(quad(100.0), 4.0);
}

// A route that switches during the run: the output follows the selected input in the same step.
TEST(SignalMath, RouteFollowsAStep) {
    TlmHarness h;
    h.add("SignalStep", "S", {{"t_step#Value", 0.05}});
    h.add("SignalSineWave", "W", {{"f#Value", 3.0}});
    h.add("SignalDualRoute", "R", {{"in1#Value", -5.0}});
    h.connect("S", "out", "R", "route");
    h.connect("W", "out", "R", "in2");
    h.run(0.1, 0.01);
    const auto out = h.series("R#out#Value"), wave = h.series("W#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 1; i < out.size(); ++i)
        EXPECT_EQ(out[i], t[i] < 0.05 ? -5.0 : wave[i]) << t[i];
}

TEST(SignalMath, TimestepIsTheStep) {
    TlmHarness h;
    h.add("SignalTimestep", "T");
    h.run(0.01, 2.5e-4);
    EXPECT_EQ(h.series("T#ts#Value").front(), 2.5e-4);
    EXPECT_EQ(h.last("T#ts#Value"), 2.5e-4);
}
