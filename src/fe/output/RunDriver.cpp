#include "fe/output/RunDriver.hpp"

#include "fe/mesh/NodeOrder.hpp"

#include "core/Error.hpp"
#include "fe/Solver.hpp"
#include "fe/output/RunOutputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace koppla::fe {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

void runLoop(const Model& model, const RunOptions& o, RunSummary& s,
             std::unique_ptr<Solver>& solver) {
    const Control& c = model.control;
    KOPPLA_CHECK(c.endTime > 0.0 || c.endCycles > 0,
                 "*CONTROL_TERMINATION: ENDTIM and ENDCYC are both 0, the run would not end");
    SolverOptions so;
    so.threads = o.threads;
    so.logger = o.logger;
    so.balance = o.balance;
    solver = std::make_unique<Solver>(model, so);
    Solver& sv = *solver;
    s.elements = sv.mesh().elementIds.size();
    s.nodes = sv.mesh().nodeIds.size();
    s.endTime = sv.endTime();
    s.dtFirst = sv.timeStep();
    s.dtMin = std::numeric_limits<double>::infinity();

    RunOutputs out(model, sv, o.outputDir, s);
    out.write(sv, sv.timeStep(), false);
    const double endTime = sv.endTime();
    const std::int64_t endCycle = sv.endCycle();
    auto done = [&] {
        return (endTime > 0.0 && sv.time() >= endTime) || (endCycle > 0 && sv.cycle() >= endCycle);
    };
    auto fraction = [&] {
        double f = 0.0;
        if (endTime > 0.0) f = sv.time() / endTime;
        if (endCycle > 0) f = std::max(f, double(sv.cycle()) / double(endCycle));
        return std::min(f, 1.0);
    };
    const auto loop0 = Clock::now();
    double reported = 0.0;
    auto finalState = [&] {
        out.write(sv, sv.timeStep(), true);
        s.peakStresses = out.peakStresses();
        s.solverSeconds = std::max(0.0, secondsSince(loop0) - out.seconds());
        if (s.cycles == 0) s.dtMin = 0.0;
        s.energies = sv.energies();
        if (s.solverSeconds > 0.0)
            s.elementCyclesPerSecond = double(s.elements) * double(s.cycles) / s.solverSeconds;
    };
    try {
        while (!done()) {
            const double t0 = sv.time();
            sv.step();
            const double dt = sv.time() - t0;
            s.dtMin = std::min(s.dtMin, dt);
            s.cycles = sv.cycle();
            s.time = sv.time();
            out.write(sv, dt, false);
            if (o.progress) {
                const double f = fraction();
                if (f - reported >= 0.002) {
                    o.progress(f);
                    reported = f;
                }
            }
            if (o.stopRequested && o.stopRequested()) {
                s.status = "interrupted";
                s.error = fmt::format("interrupted at t = {:.6g} s, cycle {}", sv.time(), sv.cycle());
                break;
            }
        }
    } catch (const Error&) {
        // The state it stopped at, as the final fields: where an instability began.
        try {
            finalState();
        } catch (const Error&) {
        }
        throw;
    }
    finalState();
}

} // namespace

RunSummary runModel(const Model& model, const RunOptions& o) {
    const auto wall0 = Clock::now();
    std::error_code ec;
    std::filesystem::create_directories(o.outputDir, ec);
    KOPPLA_CHECK(!ec, "{}: cannot create the output folder: {}", o.outputDir.string(),
                 ec.message());
    RunSummary s;
    s.threads = o.threads;
    s.balance = o.balance;
    s.inputFiles = o.inputFiles;
    s.unknownKeywords = o.unknownKeywords;
    s.warnings = o.warnings;
    std::unique_ptr<Solver> solver;
    auto finish = [&] {
        s.wallSeconds = secondsSince(wall0);
        if (solver) {
            s.time = solver->time();
            s.cycles = solver->cycle();
            s.energies = solver->energies();
            s.rebalances = solver->rebalances();
        }
        if (!std::isfinite(s.dtMin)) s.dtMin = 0.0;
        s.files.push_back("summary.json");
        writeSummaryJson(o.outputDir / "summary.json", s);
    };
    // Nodes numbered at random: renumbered along the mesh for the solver's memory order and its
    // threads (fe/mesh/NodeOrder.hpp); ids, and so the output, are unchanged.
    Model renumbered;
    const Model* run = &model;
    if (const NodeNumbering numbering = nodeNumbering(model); !numbering.coherent) {
        renumbered = model;
        renumberNodes(renumbered);
        run = &renumbered;
        s.nodesRenumbered = true;
        o.logger.info(fmt::format("fe: the nodes are not numbered along the mesh (the median element of part {} "
                                  "spans {} node indices): renumbered for the solver, ids unchanged",
                                  numbering.part, numbering.span));
    }
    try {
        runLoop(*run, o, s, solver);
    } catch (const Instability& e) {
        s.status = "failed";
        s.failure = "instability";
        s.error = e.what();
        finish();
        throw;
    } catch (const Error& e) {
        s.status = "failed";
        s.failure = "error";
        s.error = e.what();
        finish();
        throw;
    }
    finish();
    return s;
}

} // namespace koppla::fe
