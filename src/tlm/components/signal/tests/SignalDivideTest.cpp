#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <string>

using koppla::testing::TlmHarness;

// out = in1 / in2 (3 / 4 = 0.75), from the first sample on.
TEST(SignalDivide, DividesFirstBySecond) {
    TlmHarness h;
    h.add("SignalDivide", "D", {{"in1#Value", 3.0}, {"in2#Value", 4.0}});
    h.run(0.05, 0.01);
    for (double y : h.series("D#out#Value")) EXPECT_EQ(y, 0.75);
}

// A divisor that is zero only at the start gives out = 0 there (as Hopsan), then 1/t.
TEST(SignalDivide, ZeroDivisorAtStartGivesZero) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.add("SignalDivide", "D", {{"in1#Value", 1.0}});
    h.connect("R", "out", "D", "in2");
    h.run(0.05, 0.01);
    const auto y = h.series("D#out#Value");
    EXPECT_EQ(y[0], 0.0);
    for (std::size_t i = 1; i < y.size(); ++i) EXPECT_REL_NEAR(y[i], 1.0 / (0.01 * double(i)), 1e-12);
}

// A zero divisor during the run stops the simulation with an error naming the component.
TEST(SignalDivide, ZeroDivisorDuringRunIsAnError) {
    TlmHarness h;
    h.add("SignalDivide", "D", {{"in1#Value", 1.0}, {"in2#Value", 0.0}});
    try {
        h.run(0.05, 0.01);
        FAIL() << "no error";
    } catch (const koppla::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("division by zero"), std::string::npos) << what;
        EXPECT_NE(what.find("'D'"), std::string::npos) << what;
    }
}
