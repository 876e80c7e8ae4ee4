// Explicit FE throughput (issue 4 §5, docs/performance.md): element-cycles per second of
// Solver::step() on a 20,000-element steel block (50 x 20 x 20 hexahedra of 2 mm), ELFORM 1
// (one point, Flanagan-Belytschko hourglass control) and ELFORM 2 (selectively reduced, 8 points),
// 1 and 2 OpenMP threads. The block moves at 10 m/s onto a wall (its x = 0 face fixed in x), so
// that every element deforms. Output is not part of the timing.
// Run: build/release/benchmarks/koppla_fe_benchmark. Counters: element_cycles_per_s (wall clock),
// per_core (that / threads) and per_cpu_s (element-cycles per CPU second of all threads).
// Goals (per core): >= 15e6 element-cycles/s for ELFORM 1, >= 3e6 for ELFORM 2; the paper's
// LS-DYNA run managed about 0.6e6 (FE.md §2.4).

#include "fe/Solver.hpp"
#include "fe/mesh/BlockMesh.hpp"

#include "core/Error.hpp"

#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

using namespace koppla;
using namespace koppla::fe;

namespace {

Model blockModel(int elform) {
    BlockMeshSpec spec;
    spec.size = {0.1, 0.04, 0.04};
    spec.divisions = {50, 20, 20};
    const BlockMesh mesh(spec);
    Model m = makeElasticBlockModel(mesh, 7850.0, 2.1e11, 0.3, elform, 1.0);
    m.nodeSets.push_back({1, mesh.faceNodes(BlockFace::XMin), {}});
    Spc wall;
    wall.nodeSet = 1;
    wall.dof = {true, false, false, false, false, false};
    m.spcs.push_back(wall);
    NodeSet all{2, {}, {}};
    for (const auto& n : mesh.nodes()) all.nodes.push_back(n.id);
    m.nodeSets.push_back(all);
    InitialVelocity iv;
    iv.nodeSet = 2;
    iv.v = {-10.0, 0.0, 0.0};
    m.initialVelocities.push_back(iv);
    return m;
}

// CPU seconds of the whole process (all threads): on a shared machine the wall-clock rate
// depends on the other load, the rate per CPU second much less.
double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void BM_FeBlock(benchmark::State& state) {
    const int elform = int(state.range(0));
    const int threads = int(state.range(1));
    const Model model = blockModel(elform);
    std::unique_ptr<Solver> solver;
    try {
        SolverOptions options;
        options.threads = threads;
        solver = std::make_unique<Solver>(model, options);
        for (int k = 0; k < 20; ++k) solver->step(); // past the first wave front, caches warm
    } catch (const Error& e) {
        state.SkipWithError(e.what());
        for (auto _ : state) {
        }
        return;
    }
    const double elements = double(solver->mesh().elementIds.size());
    const double cpu0 = processCpuSeconds();
    for (auto _ : state) solver->step();
    const double cpu = processCpuSeconds() - cpu0;
    const double elementCycles = elements * double(state.iterations());
    state.counters["elements"] = elements;
    state.counters["element_cycles_per_s"] =
        benchmark::Counter(elementCycles, benchmark::Counter::kIsRate);
    state.counters["per_core"] =
        benchmark::Counter(elementCycles / threads, benchmark::Counter::kIsRate);
    state.counters["per_cpu_s"] = cpu > 0.0 ? elementCycles / cpu : 0.0;
    state.counters["rebalances"] = solver->rebalances();
}

} // namespace

// Arguments: ELFORM, threads. Real time: the OpenMP threads' work is not the main thread's CPU
// time.
BENCHMARK(BM_FeBlock)
    ->ArgNames({"elform", "threads"})
    ->ArgsProduct({{1, 2}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

BENCHMARK_MAIN();
