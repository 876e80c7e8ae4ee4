#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = in1 in2; unconnected inputs default to 1, so the product of nothing is 1.
TEST(SignalMultiply, MultipliesTwoInputs) {
    TlmHarness h;
    h.add("SignalMultiply", "M", {{"in1#Value", 3.0}, {"in2#Value", -4.0}});
    h.add("SignalMultiply", "One");
    h.add("SignalMultiply", "Half", {{"in2#Value", 0.5}});
    h.run(0.05, 0.01);
    for (double y : h.series("M#out#Value")) EXPECT_EQ(y, -12.0);
    EXPECT_EQ(h.last("One#out#Value"), 1.0);
    EXPECT_EQ(h.last("Half#out#Value"), 0.5);
}
