#pragma once
// Both participants of a coupled run in one test process (the preCICE way): the FE side
// (cosim::serve) on a thread, the system model with the generated FMU on the test's thread,
// talking over loopback TCP exactly as two processes would.

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "cosim/FmuGenerator.hpp"
#include "cosim/Serve.hpp"
#include "dyna/DeckReader.hpp"
#include "fmi/components/FmiComponents.hpp"
#include "hmf/ModelFile.hpp"
#include "hmf/Results.hpp"
#include "tlm/Simulation.hpp"

#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <thread>
#include <vector>

namespace koppla::cosim::testing {

namespace fs = std::filesystem;

inline fs::path dataDir() {
    return fs::path(KOPPLA_SOURCE_DIR) / "tests" / "data" / "cosim";
}

inline fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "koppla_cosim_tests" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct CoupledRun {
    Table system;    // the system model's results
    ServeSummary fe; // the FE side's summary
    fs::path dir;    // the FE outputs are in dir / "fe"
};

// The system model `hmf` (copied into `dir`, so that the FMU it names is generated there) coupled
// to `deck` with `config`; `fmuComponent` is the model's FMIWrapperQ.
inline CoupledRun runCoupled(const fs::path& hmf, const fs::path& deck, const CosimConfig& config,
                             const fs::path& dir, const std::string& fmuComponent = "Link",
                             std::vector<std::pair<std::string, std::string>> overrides = {}) {
    const fs::path model = dir / hmf.filename();
    fs::copy_file(hmf, model, fs::copy_options::overwrite_existing);
    // The FMU where the model names it (its FMIWrapperQ's path, relative to the model).
    std::ifstream in(model);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("name=\"path\" value=\"");
    KOPPLA_CHECK(at != std::string::npos, "{}: no FMU path", model.string());
    const auto start = at + 19;
    const std::string fmuName = text.substr(start, text.find('"', start) - start);
    generateCosimFmu(config, dir / fmuName);

    const dyna::DeckResult d = dyna::readDeck(deck);
    std::promise<int> port;
    auto portReady = port.get_future();
    ServeOptions so;
    so.outputDir = dir / "fe";
    so.port = 0;
    so.listening = [&](const std::string&, int p) { port.set_value(p); };
    CoupledRun run;
    run.dir = dir;
    std::exception_ptr feError;
    bool listening = false;
    std::thread fe([&] {
        try {
            run.fe = serve(d.model, config, so);
        } catch (...) {
            feError = std::current_exception();
            if (!listening) port.set_exception(std::current_exception());
        }
    });
    try {
        const int p = portReady.get();
        listening = true;
        hmf::LoadOptions lo;
        lo.registry = &fmi::fmiRegistry();
        lo.overrides = std::move(overrides);
        lo.overrides.emplace_back(fmuComponent + "#port", std::to_string(p));
        hmf::ModelFile m = hmf::loadModel(model, lo);
        tlm::SimulationSettings s = m.settings;
        s.timestep = config.control.dt;
        s.stopTime = config.control.stop;
        s.numSamples = std::size_t(std::llround((s.stopTime - s.startTime) / s.timestep)) + 1;
        tlm::Simulation sim(*m.system, s);
        sim.initialize();
        sim.run();
        sim.finalize();
        run.system = hmf::resultsTable(sim);
    } catch (...) {
        fe.join();
        throw;
    }
    fe.join();
    if (feError) std::rethrow_exception(feError);
    return run;
}

// The 1D reference: the same kind of model without FMU.
inline Table runSystem(const fs::path& hmf, double dt, double stop,
                       std::vector<std::pair<std::string, std::string>> overrides = {}) {
    hmf::LoadOptions lo;
    lo.overrides = std::move(overrides);
    hmf::ModelFile m = hmf::loadModel(hmf, lo);
    tlm::SimulationSettings s = m.settings;
    s.timestep = dt;
    s.stopTime = stop;
    s.numSamples = std::size_t(std::llround((s.stopTime - s.startTime) / s.timestep)) + 1;
    tlm::Simulation sim(*m.system, s);
    sim.initialize();
    sim.run();
    sim.finalize();
    return hmf::resultsTable(sim);
}

// Largest |a - b| over the samples both have at the same time, relative to the range of a.
inline double relativeDifference(const Table& a, const Table& b, const std::string& column) {
    const auto& ta = a.column("time", "a");
    const auto& tb = b.column("time", "b");
    const auto& ya = a.column(column, "a");
    const auto& yb = b.column(column, "b");
    double lo = 1e300, hi = -1e300, worst = 0.0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < ta.size(); ++i) {
        lo = std::min(lo, ya[i]);
        hi = std::max(hi, ya[i]);
        while (j < tb.size() && tb[j] < ta[i] - 1e-12) ++j;
        if (j < tb.size() && std::fabs(tb[j] - ta[i]) < 1e-12)
            worst = std::max(worst, std::fabs(ya[i] - yb[j]));
    }
    return hi > lo ? worst / (hi - lo) : worst;
}

} // namespace koppla::cosim::testing
