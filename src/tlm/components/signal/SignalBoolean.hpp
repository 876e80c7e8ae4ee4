#pragma once
// Booleans carried by signals (docs/theory/tlm.md §3): x > 0.5 is true; true/false are 1.0/0.0.

namespace koppla::tlm {

constexpr bool isTrue(double x) { return x > 0.5; }
constexpr double toSignal(bool b) { return b ? 1.0 : 0.0; }

} // namespace koppla::tlm
