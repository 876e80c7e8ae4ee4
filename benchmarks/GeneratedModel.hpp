#pragma once
#include <string>

namespace koppla::bench {

// A Hopsan model of a long hydraulic line with instrumentation, using only default-library
// components: a pressure source feeding `segments` (laminar orifice -> volume) pairs into a tank,
// each volume read by a pressure sensor whose signal is scaled by a gain. 4 components per
// segment plus the source, the tank and a step driving the source: 4*segments + 3.
std::string generatedLineModel(int segments, double stop, double timestep);

} // namespace koppla::bench
