// The co-simulation's cost (issue 11, docs/performance.md "Co-simulation"), both sides in this
// process (the FE side on a thread) over loopback TCP, as the tests run them:
//   BM_CoupledStep       one system step through the generated FMU (koppla's importer: set the
//                        inputs, fmi2DoStep, get the outputs) against the FE side's rigid piston
//                        (tests/data/cosim/piston.k, 3 ports, one FE cycle per step): median and
//                        99th percentile of the whole step, and the FMU's own round trip less the
//                        FE compute (the exchange latency) from the FE side's summary;
//                        goal median <= 15 us round trip (the paper: ~1.4 ms per coupled step);
//   BM_PistonCoSimulation  the rigid-piston co-simulation (tests/data/cosim/piston_cosim.hmf)
//                        for 3e5 steps of 1e-6 s: goal <= 10 s wall (the paper: ~7 min);
//   BM_PercussionCase1   the paper's Case 1 (examples/percussion/case1: the reference model with
//                        the rigid FE deck of 17,267 elements, 4 + 2 ports) for 0.3 s at 1e-6 s:
//                        goal <= 10 s wall (issue 12; the paper: ~7 min).
// Run: build/release/benchmarks/koppla_cosim_benchmark (on an otherwise idle machine).

#include "CoupledRun.hpp"

#include "fmi/Fmu.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

using namespace koppla;
using namespace koppla::cosim;
using namespace koppla::cosim::testing;
using Clock = std::chrono::steady_clock;

namespace {

double percentile(std::vector<double> v, double q) {
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
}

void BM_CoupledStep(benchmark::State& state) {
    CosimConfig config = readCosimConfig(dataDir() / "piston_cosim.k");
    config.control.stop = 10.0; // far more steps than the benchmark takes
    const fs::path dir = freshDir("bench_step");
    generateCosimFmu(config, dir / "link.fmu");
    const dyna::DeckResult deck = dyna::readDeck(dataDir() / "piston.k");
    std::promise<int> port;
    auto ready = port.get_future();
    ServeOptions so;
    so.outputDir = dir / "fe";
    so.port = 0;
    so.listening = [&](const std::string&, int p) { port.set_value(p); };
    ServeSummary summary;
    std::thread fe([&] { summary = serve(deck.model, config, so); });
    std::vector<double> seconds;
    {
        fmi::Fmu fmu(dir / "link.fmu");
        fmi::FmuInstance inst = fmu.instantiate("bench");
        inst.setupExperiment(0.0, config.control.stop);
        inst.setInteger(fmu.variable("port").valueReference, ready.get());
        inst.enterInitializationMode();
        std::vector<fmi2ValueReference> in, out;
        for (const auto& v : fmu.modelDescription().modelVariables) {
            if (v.effectiveCausality() == fmi::Causality::Input) in.push_back(v.valueReference);
            if (v.effectiveCausality() == fmi::Causality::Output) out.push_back(v.valueReference);
        }
        std::vector<double> inputs(in.size(), 0.0), outputs(out.size(), 0.0);
        inputs[0] = 2e6; // A.c: the piston moves
        inst.setReal(in, inputs);
        inst.exitInitializationMode();
        const double dt = config.control.dt;
        std::int64_t n = 0;
        seconds.reserve(std::size_t(state.max_iterations));
        for (auto _ : state) {
            const auto t0 = Clock::now();
            inst.setReal(in, inputs);
            inst.doStep(double(n) * dt, dt);
            inst.getReal(out, outputs);
            const double s = std::chrono::duration<double>(Clock::now() - t0).count();
            state.SetIterationTime(s);
            seconds.push_back(s);
            ++n;
        }
        inst.terminate();
    }
    fe.join();
    state.counters["median_us"] = 1e6 * percentile(seconds, 0.5);
    state.counters["p99_us"] = 1e6 * percentile(seconds, 0.99);
    state.counters["latency_median_us"] = 1e6 * summary.latencyMedian;
    state.counters["latency_p99_us"] = 1e6 * summary.latencyP99;
    state.counters["fe_us_per_step"] =
        1e6 * summary.solverSeconds / double(std::max<std::int64_t>(1, summary.steps));
}
BENCHMARK(BM_CoupledStep)->UseManualTime()->Iterations(100000)->Unit(benchmark::kMicrosecond);

void BM_PistonCoSimulation(benchmark::State& state) {
    CosimConfig config = readCosimConfig(dataDir() / "piston_cosim.k");
    config.control.dt = 1e-6;
    config.control.stop = 0.3;
    config.control.historyInterval = 1e-5;
    CoupledRun run;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        run = runCoupled(dataDir() / "piston_cosim.hmf", dataDir() / "piston.k", config,
                         freshDir("bench_piston"));
        state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    state.counters["steps"] = double(run.fe.steps);
    state.counters["latency_median_us"] = 1e6 * run.fe.latencyMedian;
    state.counters["latency_p99_us"] = 1e6 * run.fe.latencyP99;
    state.counters["fe_s"] = run.fe.solverSeconds;
    state.counters["fe_waiting_s"] = run.fe.waitSeconds;
}
BENCHMARK(BM_PistonCoSimulation)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

void BM_PercussionCase1(benchmark::State& state) {
    const fs::path dir = fs::path(KOPPLA_SOURCE_DIR) / "examples/percussion/case1";
    const CosimConfig config = readCosimConfig(dir / "cosim.k");
    CoupledRun run;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        run = runCoupled(dir / "system.hmf", dir / "case1.k", config, freshDir("bench_case1"));
        state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    state.counters["steps"] = double(run.fe.steps);
    state.counters["fe_cycles"] = double(run.fe.cycles);
    state.counters["latency_median_us"] = 1e6 * run.fe.latencyMedian;
    state.counters["fe_s"] = run.fe.solverSeconds;
    state.counters["fe_waiting_s"] = run.fe.waitSeconds;
}
BENCHMARK(BM_PercussionCase1)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
