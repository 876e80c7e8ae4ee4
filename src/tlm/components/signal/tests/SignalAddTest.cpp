#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = in1 + in2 (1.5 + 2.25 = 3.75, exact in binary), from the first sample on.
TEST(SignalAdd, AddsTwoInputs) {
    TlmHarness h;
    h.add("SignalAdd", "A", {{"in1#Value", 1.5}, {"in2#Value", 2.25}});
    h.add("SignalAdd", "Z"); // defaults 0 + 0
    h.run(0.05, 0.01);
    for (double y : h.series("A#out#Value")) EXPECT_EQ(y, 3.75);
    EXPECT_EQ(h.last("Z#out#Value"), 0.0);
}
