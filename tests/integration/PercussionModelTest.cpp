// The percussion unit's reference model (examples/percussion/reference.hmf) against the paper's
// facts (Andersson et al., SICFP'17; ../shared/design/PERCUSSION.md).
#include "Tolerance.hpp"

#include "hmf/ModelFile.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
