#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// The output holds its start value y#Value from the first sample to the last.
TEST(SignalConstant, HoldsItsValue) {
    TlmHarness h;
    h.add("SignalConstant", "C", {{"y#Value", 2.5}});
    h.add("SignalConstant", "D"); // default 1
    h.add("SignalGain", "G", {{"k#Value", 1.0}});
    h.connect("C", "y", "G", "in");
    h.run(0.1, 0.01);
    for (double y : h.series("C#y#Value")) EXPECT_EQ(y, 2.5);
    for (double y : h.series("G#in#Value")) EXPECT_EQ(y, 2.5);
    for (double y : h.series("D#y#Value")) EXPECT_EQ(y, 1.0);
}
