#pragma once
// Booleans carried by signals (docs/theory/tlm.md §3): x > 0.5 is true; true/false are 1.0/0.0.

namespace koppla::tlm {

constexpr bool isTrue(double x) { return x > 0.5; }
constexpr double toSignal(bool b) { return b ? 1.0 : 0.0; }
// Hopsan's onPositive(): 1 for x > 0, else 0 (the FFB sequencing blocks are written in it).
constexpr double onPositive(double x) { return x <= 0.0 ? 0.0 : 1.0; }

} // namespace koppla::tlm
