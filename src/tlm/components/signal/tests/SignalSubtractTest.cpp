#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = in1 - in2 (1.5 - 2.25 = -0.75), from the first sample on.
TEST(SignalSubtract, SubtractsSecondFromFirst) {
    TlmHarness h;
    h.add("SignalSubtract", "S", {{"in1#Value", 1.5}, {"in2#Value", 2.25}});
    h.run(0.05, 0.01);
    for (double y : h.series("S#out#Value")) EXPECT_EQ(y, -0.75);
}
