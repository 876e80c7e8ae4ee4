#pragma once
#include <string>

namespace koppla::bench {

// A Hopsan model of a long hydraulic line with instrumentation, using only default-library
// components: a pressure source feeding `segments` (laminar orifice -> volume) pairs into a tank,
// each volume read by a pressure sensor whose signal is scaled by a gain. 4 components per
// segment plus the step driving the source, the source, an outlet orifice and the tank: 4*segments + 4.
std::string generatedLineModel(int segments, double stop, double timestep);

} // namespace koppla::bench
