// SignalVariableTimeDelay, SignalStaircase, SignalNoiseGenerator, SignalAdditiveNoise and
// SignalStopSimulation against closed forms, sample statistics and the C library's rand().
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {
// A ramp in = 2 + t (from t = 0), delayed by the component D with dT given by `dT` (a component
// with output `out`) or constant.
TlmHarness rampIntoDelay(double dt, double stop, double constantDelay,
                         const char* delaySource = nullptr) {
    TlmHarness h;
    h.add(
        "SignalRamp", "R",
        {{"y_0#Value", 2.0}, {"t_start#Value", 0.0}, {"t_end#Value", 100.0}, {"y_A#Value", 100.0}});
    h.add("SignalVariableTimeDelay", "D", {{"dT#Value", constantDelay}});
    h.connect("R", "out", "D", "in");
    if (delaySource) h.connect(delaySource, "out", "D", "dT");
    h.run(stop, dt);
    return h;
}
} // namespace

// out(t) = in(max(t - dT, t0)): the buffer starts full of the initial input.
TEST(SignalVariableTimeDelay, ConstantDelayShiftsByWholeSteps) {
    auto h = rampIntoDelay(1e-3, 0.3, 0.05);
    const auto in = h.series("R#out#Value"), out = h.series("D#out#Value");
    ASSERT_EQ(out.size(), 301u);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], in[i < 50 ? 0 : i - 50]) << i;
    // dT rounds to whole steps: 0.0504 s is 50 steps, 0.0506 s is 51.
    auto down = rampIntoDelay(1e-3, 0.2, 0.0504), up = rampIntoDelay(1e-3, 0.2, 0.0506);
    EXPECT_EQ(down.last("D#out#Value"), down.series("R#out#Value")[200 - 50]);
    EXPECT_EQ(up.last("D#out#Value"), up.series("R#out#Value")[200 - 51]);
}

TEST(SignalVariableTimeDelay, ZeroOrNegativeDelayPassesThrough) {
    for (double dT : {0.0, 1e-4, -0.3}) {
        auto h = rampIntoDelay(1e-3, 0.05, dT);
        EXPECT_EQ(h.series("D#out#Value"), h.series("R#out#Value")) << dT;
    }
}

// dT steps 0.02 -> 0.05 at t = 0.5 and back to 0.02 at t = 1 (a pulse): away from the switches the
// output is the input dT earlier; while the buffer refills after the increase it holds between the
// two delayed inputs (the ramp is increasing) and it never runs backwards.
TEST(SignalVariableTimeDelay, FollowsAChangingDelay) {
    TlmHarness h;
    h.add(
        "SignalRamp", "R",
        {{"y_0#Value", 2.0}, {"t_start#Value", 0.0}, {"t_end#Value", 100.0}, {"y_A#Value", 100.0}});
    h.add("SignalPulse", "P",
          {{"y_0#Value", 0.02}, {"y_A#Value", 0.03}, {"t_start#Value", 0.5}, {"t_end#Value", 1.0}});
    h.add("SignalVariableTimeDelay", "D");
    h.connect("R", "out", "D", "in");
    h.connect("P", "out", "D", "dT");
    const double dt = 1e-3;
    h.run(1.5, dt);
    const auto in = h.series("R#out#Value"), out = h.series("D#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 21; i < out.size(); ++i) {
        if (t[i] < 0.4995) {
            EXPECT_EQ(out[i], in[i - 20]) << t[i];
        } else if (t[i] > 0.5 + 0.05 + 0.03 && t[i] < 0.9995) {
            EXPECT_EQ(out[i], in[i - 50]) << t[i];
        } else if (t[i] > 1.0 + 0.02) {
            EXPECT_EQ(out[i], in[i - 20]) << t[i];
        }
        if (t[i] > 0.4995 && t[i] < 0.9995) {
            EXPECT_GE(out[i], in[i - 50]) << t[i];
            EXPECT_LE(out[i], in[i - 20]) << t[i];
        }
        EXPECT_GE(out[i], out[i - 1]) << t[i];
    }
}

TEST(SignalVariableTimeDelay, MemoryLimitIsAnError) {
    TlmHarness h;
    h.add("SignalVariableTimeDelay", "D", {{"dT#Value", 1.0}, {"maxMem", 1.0}}); // 8 MB needed
    try {
        h.run(1e-4, 1e-6);
        FAIL() << "no error";
    } catch (const koppla::Error& e) {
        EXPECT_NE(std::string(e.what()).find("maxMem"), std::string::npos) << e.what();
    }
}

// out = H_step j on [T_start + j W_step, T_start + (j + 1) W_step), 0 before T_start; a stair
// edge on a sample time is taken at that sample.
TEST(SignalStaircase, StairsOfHeightAndWidth) {
    const double tStart = 0.1, width = 0.25, height = 2.0, dt = 1e-3;
    TlmHarness h;
    h.add("SignalStaircase", "S",
          {{"T_start#Value", tStart}, {"W_step#Value", width}, {"H_step#Value", height}});
    h.run(1.2, dt);
    const auto y = h.series("S#out#Value");
    const auto& t = h.time();
    EXPECT_EQ(y[0], 0.0); // the start value: Hopsan computes nothing before the first step
    for (std::size_t i = 1; i < y.size(); ++i) {
        int stairs = 0;
        for (int j = 1; tStart + j * width <= t[i] + dt / 4; ++j) ++stairs;
        EXPECT_EQ(y[i], height * stairs) << t[i];
    }
    EXPECT_EQ(y[350], 2.0); // the edge at t = 0.35 s
    EXPECT_EQ(y[349], 0.0);
}

namespace {
struct Moments {
    double mean, variance;
};
Moments moments(const std::vector<double>& x) {
    double sum = 0.0, sum2 = 0.0;
    for (double v : x) sum += v;
    const double mean = sum / double(x.size());
    for (double v : x) sum2 += (v - mean) * (v - mean);
    return {mean, sum2 / double(x.size() - 1)};
}
} // namespace

// 200001 samples of std_dev N(0, 1): the mean within 5 sigma/sqrt(n), the variance within 2 %
// (its standard error is sigma^2 sqrt(2/n) = 0.3 %).
TEST(SignalNoiseGenerator, MeanAndVariance) {
    const double sigma = 0.7;
    TlmHarness h;
    h.add("SignalNoiseGenerator", "N", {{"std_dev#Value", sigma}});
    h.run(0.2, 1e-6);
    const auto y = h.series("N#out#Value");
    ASSERT_EQ(y.size(), 200001u);
    const auto m = moments(y);
    EXPECT_NEAR(m.mean, 0.0, 5 * sigma / std::sqrt(double(y.size())));
    EXPECT_REL_NEAR(m.variance, sigma * sigma, 0.02);
    // Independent successive samples: the lag-1 correlation is ~ 0 (within 5/sqrt(n)).
    double c = 0.0;
    for (std::size_t i = 1; i < y.size(); ++i) c += (y[i] - m.mean) * (y[i - 1] - m.mean);
    EXPECT_NEAR(c / double(y.size() - 1) / m.variance, 0.0, 5 / std::sqrt(double(y.size())));
}

// The same seed (or name) gives the same numbers in every run; another name, other numbers.
TEST(SignalNoiseGenerator, SeedsAreReproducible) {
    const auto run = [](const char* name, double seed) {
        TlmHarness h;
        h.add("SignalNoiseGenerator", name, {{"seed", seed}});
        h.run(0.01, 1e-4);
        return h.series(std::string(name) + "#out#Value");
    };
    EXPECT_EQ(run("A", 0), run("A", 0));
    EXPECT_NE(run("A", 0), run("B", 0));
    EXPECT_EQ(run("A", 42), run("B", 42));
    EXPECT_NE(run("A", 42), run("A", 43));
    // Two generators in one model draw independently (not the same sequence twice).
    TlmHarness two;
    two.add("SignalNoiseGenerator", "N1");
    two.add("SignalNoiseGenerator", "N2");
    two.run(0.01, 1e-4);
    EXPECT_NE(two.series("N1#out#Value"), two.series("N2#out#Value"));
}

#ifdef __GLIBC__
// Seed 1 is Hopsan's stream: its Box-Muller on glibc's unseeded rand().
TEST(SignalNoiseGenerator, SeedOneIsHopsansRandStream) {
    TlmHarness h;
    h.add("SignalNoiseGenerator", "N", {{"seed", 1}, {"std_dev#Value", 2.0}});
    h.run(0.1, 1e-3);
    const auto y = h.series("N#out#Value");
    std::srand(1);
    for (std::size_t i = 0; i < y.size(); ++i) {
        double u1 = 0.0;
        while (u1 == 0.0) u1 = double(std::rand()) / double(RAND_MAX);
        const double u2 = double(std::rand()) / double(RAND_MAX);
        EXPECT_EQ(y[i], 2.0 * (std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2))) << i;
    }
}
#endif

TEST(SignalAdditiveNoise, AddsZeroMeanNoiseOfTheDeviation) {
    const double sigma = 0.05;
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", 3.0}});
    h.add("SignalAdditiveNoise", "N", {{"std_dev#Value", sigma}});
    h.connect("W", "out", "N", "in");
    h.run(0.1, 1e-6);
    const auto in = h.series("W#out#Value"), out = h.series("N#out#Value");
    std::vector<double> noise(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) noise[i] = out[i] - in[i];
    const auto m = moments(noise);
    EXPECT_NEAR(m.mean, 0.0, 5 * sigma / std::sqrt(double(noise.size())));
    EXPECT_REL_NEAR(m.variance, sigma * sigma, 0.03);
    TlmHarness quiet; // std_dev = 0: the input itself
    quiet.add("SignalAdditiveNoise", "N", {{"in#Value", 1.5}, {"std_dev#Value", 0.0}});
    quiet.run(0.01, 1e-3);
    for (double v : quiet.series("N#out#Value")) EXPECT_EQ(v, 1.5);
}

// A step (true from t = 0.301 s) into the stop: the run ends after that step, with that step
// logged (all components computed), and the reason names the component or gives the message.
TEST(SignalStopSimulation, EndsTheRunAfterTheStep) {
    for (const std::string message : {"", "pressure too high"}) {
        TlmHarness h;
        h.add("SignalStep", "S", {{"t_step#Value", 0.3005}});
        h.add("SignalTime", "T");
        auto& stop = h.add("SignalStopSimulation", "Stop");
        if (!message.empty()) stop.setText("message", message);
        h.connect("S", "out", "Stop", "in");
        auto& sim = h.run(1.0, 1e-3);
        EXPECT_TRUE(sim.stopped());
        EXPECT_FALSE(sim.interrupted());
        EXPECT_EQ(sim.stepsTaken(), 301u);
        EXPECT_NEAR(sim.time(), 0.301, 1e-12);
        EXPECT_EQ(sim.loggedSamples(), 302u);
        EXPECT_NEAR(h.last("T#out#Value"), 0.301, 1e-12);
        EXPECT_NEAR(h.time()[sim.loggedSamples() - 1], 0.301, 1e-12);
        EXPECT_EQ(sim.stopReason(), message.empty() ? "Caused by component: Stop" : message);
    }
    TlmHarness never;
    never.add("SignalStopSimulation", "Stop", {{"in#Value", 0.5}}); // 0.5 is not true
    auto& sim = never.run(0.1, 1e-3);
    EXPECT_FALSE(sim.stopped());
    EXPECT_EQ(sim.stepsTaken(), 100u);
}
