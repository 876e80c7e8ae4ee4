// The percussion unit's reference model (examples/percussion/reference.hmf) against the paper's
// facts (Andersson et al., SICFP'17; ../shared/design/PERCUSSION.md).
#include "Tolerance.hpp"

#include "core/analysis/Cycles.hpp"
#include "core/analysis/Peaks.hpp"
#include "hmf/ModelFile.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

using namespace koppla;

namespace {
const std::filesystem::path kModel =
    std::filesystem::path(KOPPLA_SOURCE_DIR) / "examples/percussion/reference.hmf";
}

// Table 2 of the paper: the characteristic impedances of cavities A, B, C, D at dt = 1e-6 s.
// The cavities are multi-port TLM volumes (N = 3, 2, 3, 2 connections); the value a cavity sets
// is read at the cylinder port it shares a node with.
TEST(PercussionReference, CavityImpedancesReproduceTable2) {
    auto model = hmf::loadModel(kModel);
    model.settings.stopTime = 1e-5; // ten steps: Zc is set from the first one
    tlm::Simulation sim(*model.system, model.settings);
    sim.simulate();
    const struct {
        const char* variable;
        double table2;
    } cavities[] = {
        {"Main_Piston#P1#CharImpedance", 1.76e7},   // A
        {"Main_Piston#P2#CharImpedance", 8.35e7},   // B
        {"Control_Valve#P1#CharImpedance", 35.6e7}, // C
        {"Control_Valve#P2#CharImpedance", 68.2e7}, // D
    };
    for (const auto& c : cavities) {
        const auto* v = sim.findVariable(c.variable);
        ASSERT_NE(v, nullptr) << c.variable;
        EXPECT_REL_NEAR(sim.value(*v), c.table2, 0.005) << c.variable;
    }
    EXPECT_DOUBLE_EQ(model.settings.timestep, 1e-6);
}

// The pressurised areas follow from Table 2's parasitic masses m = Zc A^2 dt (two digits given).
TEST(PercussionReference, AreasMatchTable2ParasiticMasses) {
    const auto model = hmf::loadModel(kModel);
    auto param = [&](const std::string& name) {
        for (const auto& p : model.parameters)
            if (p.name == name) return p.value;
        ADD_FAILURE() << "no parameter " << name;
        return 0.0;
    };
    const double dt = 1e-6;
    const struct {
        const char* area;
        double Zc, mass;
    } cavities[] = {{"A_A", 1.76e7, 7.9e-6}, {"A_B", 8.35e7, 3.2e-6}, {"A_C", 35.6e7, 14e-6}, {"A_D", 68.2e7, 39e-6}};
    for (const auto& c : cavities) {
        const double A = param(c.area);
        EXPECT_REL_NEAR(c.Zc * A * A * dt, c.mass, 0.05) << c.area; // masses given to two digits
    }
}

// --- behaviour over 0.3 s, measured from the third cycle on (the paper's Figure 7) -----------
// Both models: the paper's topology (reference.hmf) and the hydraulic signal-port variant
// (signal_ports.hmf, PERCUSSION.md parameter set A).

namespace {

struct ModelRun {
    std::vector<double> t, xPiston, xValve, pA;
    double pistonStop = 0.0, valveStop = 0.0; // the cylinders' strokes s_l
};

const ModelRun& runOf(const std::string& file) {
    static std::map<std::string, ModelRun> runs;
    auto it = runs.find(file);
    if (it != runs.end()) return it->second;
    auto model = hmf::loadModel(std::filesystem::path(KOPPLA_SOURCE_DIR) / "examples/percussion" / file);
    tlm::Simulation sim(*model.system, model.settings);
    sim.simulate();
    ModelRun r;
    r.t.assign(sim.logTime().begin(), sim.logTime().begin() + long(sim.loggedSamples()));
    r.xPiston = sim.series(*sim.findVariable("x_piston#out#Value"));
    r.xValve = sim.series(*sim.findVariable("x_valve#out#Value"));
    r.pA = sim.series(*sim.findVariable("p_A#out#Value"));
    for (const auto& c : model.system->components()) {
        if (c->typeName() != "HydraulicCylinderQ") continue;
        const double stroke = *c->numberValue("s_l");
        (c->numberValue("m_l").value() > 1.0 ? r.pistonStop : r.valveStop) = stroke;
    }
    return runs.emplace(file, std::move(r)).first->second;
}

class PercussionBehaviour : public ::testing::TestWithParam<const char*> {};

} // namespace

TEST_P(PercussionBehaviour, StrokeAndFrequencyAreThePapers) {
    const ModelRun& r = runOf(GetParam());
    ASSERT_NEAR(r.t.back(), 0.3, 1e-9);
    const auto cycles = analysis::analyzeCycles(r.t, r.xPiston);
    ASSERT_GE(cycles.counted().size(), 3u);
    EXPECT_REL_NEAR(cycles.meanStroke, 0.08, 0.10); // paper: stroke ~ 0.08 m
    EXPECT_REL_NEAR(cycles.frequency, 23.0, 0.10);  // paper: impact frequency ~ 23 Hz
    // Steady after two working cycles: from the third cycle on, every period and stroke within
    // 0.2 % of each other (max / min - 1 over all counted cycles, not only neighbours; the
    // reference model measured 0.054 % / 0.06 %, before issue 12's dissipative cushion 1.0 %).
    ASSERT_GE(cycles.counted().size(), 4u);
    double pMin = 1e9, pMax = 0.0, sMin = 1e9, sMax = 0.0;
    for (const auto& c : cycles.counted()) {
        pMin = std::min(pMin, c.period), pMax = std::max(pMax, c.period);
        sMin = std::min(sMin, c.stroke()), sMax = std::max(sMax, c.stroke());
    }
    EXPECT_LT(pMax / pMin - 1.0, 0.002);
    EXPECT_LT(sMax / sMin - 1.0, 0.002);
    // Inside the piston's mechanical end stops: the cushion stops it first.
    ASSERT_GT(r.pistonStop, 0.0);
    for (const auto& c : cycles.counted()) {
        EXPECT_GT(c.min, 0.0);
        EXPECT_LT(c.max, r.pistonStop - 1e-3);
    }
}

TEST_P(PercussionBehaviour, ValveTravelsItsFullRangeEveryCycle) {
    const ModelRun& r = runOf(GetParam());
    const auto cycles = analysis::analyzeCycles(r.t, r.xValve);
    ASSERT_GE(cycles.counted().size(), 3u);
    for (const auto& c : cycles.counted()) {
        EXPECT_NEAR(c.min, 0.0, 1e-5); // paper: moves 0.01 m between its end positions
        EXPECT_NEAR(c.max, 0.01, 1e-5);
    }
}

TEST_P(PercussionBehaviour, ShortHighPressurePeaksInCavityA) {
    const ModelRun& r = runOf(GetParam());
    const double supply = 15e6;
    analysis::PeakOptions options;
    options.threshold = 1.5 * supply; // "well above supply"
    const auto peaks = analysis::findPeaks(r.t, r.pA, options);
    std::size_t counted = 0;
    for (const auto& p : peaks.peaks) {
        if (p.time < 0.08) continue; // from the third cycle on
        ++counted;
        ASSERT_TRUE(p.width().has_value());
        EXPECT_GT(*p.width(), 0.5e-3); // paper: ~1.5 ms
        EXPECT_LT(*p.width(), 3e-3);
    }
    EXPECT_GE(counted, 4u); // one per working cycle
}

INSTANTIATE_TEST_SUITE_P(Models, PercussionBehaviour, ::testing::Values("reference.hmf", "signal_ports.hmf"),
                         [](const auto& param) {
                             const std::string n = param.param;
                             return n.substr(0, n.find('.'));
                         });
