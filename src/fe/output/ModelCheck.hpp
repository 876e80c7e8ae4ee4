#pragma once
// What `koppla fe check` reports about a model before any run (docs/theory/fe-output.md §2):
// counts, parts with their section and material, the critical time step and the elements that
// set it, element quality, mass properties and the segment sets' areas. Computed from fe::Model
// alone.

#include "fe/Model.hpp"
#include "fe/output/SegmentArea.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace koppla::fe {

struct PartReport {
    int id = 0;
    std::string title;
    std::size_t hexes = 0, tets = 0;
    int section = 0, elform = 0;
    int material = 0;
    bool rigid = false;
    double rho = 0.0, E = 0.0, nu = 0.0;
    double volume = 0.0; // m^3
    double mass = 0.0;   // kg, rho V
    Vec3 centre{};       // m, centre of mass
};

// One element's stable-step estimate L / c (FE.md §3.3).
struct ElementStep {
    int element = 0; // deck id
    int part = 0;
    double length = 0.0;    // m, characteristic length
    double waveSpeed = 0.0; // m/s, dilatational
    double step = 0.0;      // s, L / c
};

struct QualityReport {
    double aspectRatioMax = 0.0, aspectRatioMean = 0.0;
    int aspectRatioWorst = 0; // element id
    double scaledJacobianMin = 0.0;
    int scaledJacobianWorst = 0;       // element id
    std::size_t highAspect = 0;        // aspect ratio > kHighAspectRatio
    std::size_t poorJacobian = 0;      // scaled Jacobian < kPoorScaledJacobian (inverted included)
    std::size_t inverted = 0;          // scaled Jacobian <= 0 or volume <= 0
    std::vector<int> invertedElements; // the first few, deck ids
};

struct ModelReport {
    std::size_t nodes = 0, hexes = 0, tets = 0;
    std::vector<PartReport> parts; // in the model's order
    // Deformable elements with the smallest L / c, ascending; rigid parts do not limit the step.
    std::vector<ElementStep> critical;
    double tssfac = 0.9;
    double criticalStep = 0.0; // s, min L / c over deformable elements (0 when there are none)
    double timeStep = 0.0;     // s, TSSFAC * criticalStep: the first step of a run
    QualityReport quality;
    double totalMass = 0.0;                    // kg
    Vec3 centre{};                             // m
    std::vector<SegmentSetReport> segmentSets; // in the model's order
};

constexpr double kHighAspectRatio = 5.0;
constexpr double kPoorScaledJacobian = 0.5;

// Checks references (an element's part and nodes, a part's section and material) and measures
// the model. A dangling reference is a koppla::Error naming the element or part and the field.
ModelReport checkModel(const Model& model, std::size_t criticalCount = 10);

} // namespace koppla::fe
