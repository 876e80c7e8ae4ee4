#include "fmi/FmuCheck.hpp"

#include "fmi/Fmu.hpp"
#include "fmi/FmuSimulation.hpp"
#include "fmi/TemporaryDirectory.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <new>
#include <optional>
#include <poll.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

namespace koppla::fmi {

namespace {

// The error without the FMU path in front (the report names the file once).
std::string withoutFile(const std::string& message, const std::filesystem::path& file) {
    const std::string prefix = file.string() + ": ";
    return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

// Where the binary's stages report: `begin` as a stage starts, `end` with its result.
struct StageSink {
    std::function<void(const std::string&)> begin;
    std::function<void(CheckStage)> end;
};

// The stages that run the FMU's code: binary, instantiate, initialize, step, terminate. A failed
// stage ends them. `root`: where the archive is unzipped.
void runBinaryStages(const std::filesystem::path& file, const ModelDescription& md,
                     const FmuCheckOptions& options, const std::filesystem::path& root,
                     const StageSink& sink) {
    auto stage = [&](const std::string& name, auto&& body) {
        sink.begin(name);
        CheckStage s{name, true, {}};
        try {
            s.detail = body();
        } catch (const Error& e) {
            s.passed = false;
            s.detail = withoutFile(e.what(), file);
        }
        const bool passed = s.passed;
        sink.end(std::move(s));
        return passed;
    };

    std::optional<Fmu> fmu;
    if (!stage("binary", [&] {
            FmuOptions o;
            o.logger = options.logger;
            o.temporaryRoot = root;
            o.checkRules = false;
            fmu.emplace(file, o);
            return fmt::format("binaries/linux64/{}.so: all {} co-simulation functions",
                               md.coSimulation->modelIdentifier, kCoSimulationFunctions.size());
        }))
        return;

    std::optional<FmuInstance> instance;
    if (!stage("instantiate", [&] {
            instance.emplace(fmu->instantiate("check", {.loggingOn = true}));
            return fmt::format("instance 'check', GUID {}", md.guid);
        }))
        return;

    Experiment e = defaultExperiment(md);
    std::vector<double> t;
    if (!stage("initialize", [&] {
            t = communicationPoints(e);
            instance->setupExperiment(e.startTime, e.stopTime);
            for (const auto& [name, value] : options.sets)
                instance->setFromText(fmu->variable(name), value);
            instance->enterInitializationMode();
            instance->exitInitializationMode();
            return fmt::format("start {} s, stop {} s", e.startTime, e.stopTime);
        }))
        return;

    // Every numeric output must be readable and finite at each communication point.
    auto readOutputs = [&](double time) {
        for (const auto& v : md.modelVariables) {
            if (v.effectiveCausality() != Causality::Output || v.type == VariableType::String)
                continue;
            const double x = instance->getNumber(v);
            KOPPLA_CHECK(std::isfinite(x), "output '{}' is {} at t = {} s", v.name, x, time);
        }
    };
    const std::size_t n = std::min(options.steps, t.size() - 1);
    if (!stage("step", [&] {
            readOutputs(t[0]);
            for (std::size_t k = 0; k < n; ++k) {
                if (!instance->doStep(t[k], t[k + 1] - t[k])) {
                    const double reached = instance->lastSuccessfulTime();
                    KOPPLA_CHECK(instance->terminateRequested(),
                                 "fmi2DoStep from t = {} s returned fmi2Discard at {} s", t[k],
                                 reached);
                    readOutputs(reached);
                    return fmt::format("{} step(s) of {} s; the FMU ended the run at t = {} s",
                                       k + 1, e.stepSize, reached);
                }
                readOutputs(t[k + 1]);
            }
            return fmt::format("{} step(s) of {} s to t = {} s, outputs finite", n, e.stepSize,
                               t[n]);
        }))
        return;

    stage("terminate", [&] {
        instance->terminate();
        instance.reset(); // fmi2FreeInstance
        fmu.reset();      // dlclose, temporary folder removed
        return std::string("fmi2Terminate, fmi2FreeInstance");
    });
}

// ---- the child process ------------------------------------------------------------------------

// What the child shares with its parent: the stage running and the FMI call being made, for the
// report when the child dies.
struct SharedState {
    char stage[32];
    char call[96];
};

// A stage as bytes through the pipe: '1' or '0', then the name and the detail, each as
// "<length>:<bytes>".
std::string encode(const CheckStage& s) {
    return fmt::format("{}{}:{}{}:{}", s.passed ? '1' : '0', s.name.size(), s.name,
                       s.detail.size(), s.detail);
}

// The stages in `data`; a cut at the end (the child died while writing) is left out.
std::vector<CheckStage> decode(const std::string& data) {
    std::vector<CheckStage> out;
    std::size_t i = 0;
    auto field = [&](std::string& into) {
        const std::size_t colon = data.find(':', i);
        if (colon == std::string::npos) return false;
        const std::size_t n = std::strtoull(data.c_str() + i, nullptr, 10);
        if (colon + 1 + n > data.size()) return false;
        into.assign(data, colon + 1, n);
        i = colon + 1 + n;
        return true;
    };
    while (i < data.size()) {
        CheckStage s;
        s.passed = data[i++] == '1';
        if (!field(s.name) || !field(s.detail)) break;
        out.push_back(std::move(s));
    }
    return out;
}

void writeAll(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += std::size_t(n);
    }
}

std::string signalName(int signal) {
    const char* abbrev = sigabbrev_np(signal);
    const char* what = strsignal(signal);
    return fmt::format("SIG{} ({})", abbrev ? abbrev : std::to_string(signal).c_str(),
                       what ? what : "unknown signal");
}

// The binary's stages in a child process: whatever the FMU's code does (a crash, exit(), a call
// that never returns) ends the child only, and the report says what it did and in which call.
void runIsolated(const std::filesystem::path& file, const ModelDescription& md,
                 const FmuCheckOptions& options, FmuCheckReport& report) {
    TemporaryDirectory root("koppla-check-", options.temporaryRoot); // removed even after a crash
    void* memory = ::mmap(nullptr, sizeof(SharedState), PROT_READ | PROT_WRITE,
                          MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    KOPPLA_CHECK(memory != MAP_FAILED, "fmu check: cannot map shared memory: {}",
                 std::strerror(errno));
    auto* shared = new (memory) SharedState{};
    struct Unmap {
        void* p;
        ~Unmap() { ::munmap(p, sizeof(SharedState)); }
    } unmap{memory};
    int fds[2];
    KOPPLA_CHECK(::pipe2(fds, O_CLOEXEC) == 0, "fmu check: cannot create a pipe: {}",
                 std::strerror(errno));
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int error = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw Error(fmt::format("fmu check: cannot start a child process: {}", std::strerror(error)));
    }
    if (pid == 0) { // the child: run, report through the pipe, leave without cleaning up
        ::close(fds[0]);
        // A fault kills the child with its signal, also where a sanitizer's runtime would
        // catch it and exit, so that the parent can name it.
        for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
        setCallRecord(shared->call, sizeof(shared->call));
        StageSink sink;
        sink.begin = [&](const std::string& name) {
            std::strncpy(shared->stage, name.c_str(), sizeof(shared->stage) - 1);
            shared->call[0] = '\0';
        };
        sink.end = [&](CheckStage s) { writeAll(fds[1], encode(s)); };
        try {
            runBinaryStages(file, md, options, root.path(), sink);
        } catch (...) {
            ::_exit(70); // koppla's own failure, not the FMU's: reported as such
        }
        ::_exit(0);
    }
    ::close(fds[1]);

    // Read until the child closes the pipe (it ends), or the time is up.
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.timeout));
    std::string data;
    bool timedOut = false;
    char buffer[4096];
    for (;;) {
        int wait = -1;
        if (options.timeout > 0.0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - Clock::now());
            if (left.count() <= 0) {
                timedOut = true;
                break;
            }
            wait = int(std::min<long long>(left.count(), 1000000));
        }
        pollfd p{fds[0], POLLIN, 0};
        const int r = ::poll(&p, 1, wait);
        if (r < 0 && errno == EINTR) continue;
        if (r == 0) continue; // the deadline is checked above
        const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break; // closed: the child ended
        data.append(buffer, std::size_t(n));
    }
    ::close(fds[0]);
    if (timedOut) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }

    for (CheckStage& s : decode(data)) {
        if (!s.passed) ++report.errors;
        report.stages.push_back(std::move(s));
    }
    const std::string stage = shared->stage[0] ? shared->stage : "binary";
    const bool stageDone = !report.stages.empty() && report.stages.back().name == stage;
    const std::string call = shared->call[0]
                                 ? fmt::format("in {}", shared->call)
                                 : std::string("outside the FMU's functions");
    std::string what;
    if (timedOut)
        what = fmt::format("no answer {} within {:g} s (--timeout): the check's process was killed",
                           call, options.timeout);
    else if (WIFSIGNALED(status))
        what = fmt::format("the FMU's code crashed the check's process with {} {}",
                           signalName(WTERMSIG(status)), call);
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 70)
        what = "koppla's checker failed in its child process (an internal error)";
    else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        what = fmt::format("the FMU ended the check's process with exit code {} {}",
                           WEXITSTATUS(status), call);
    if (what.empty()) return;
    // Died after the last stage had reported: while freeing the instance or unloading the library.
    report.stages.push_back({stageDone ? std::string("unload") : stage, false, what});
    ++report.errors;
}

} // namespace

FmuCheckReport checkFmu(const std::filesystem::path& file, const FmuCheckOptions& options) {
    KOPPLA_CHECK(std::filesystem::is_regular_file(file), "{}: no such file", file.string());
    KOPPLA_CHECK(std::isfinite(options.timeout) && options.timeout >= 0.0,
                 "fmu check: the timeout must be a number of seconds >= 0, got {}", options.timeout);
    FmuCheckReport report;
    report.file = file;

    ModelDescription md;
    try {
        md = readFmuModelDescription(file, options.temporaryRoot);
        report.stages.push_back({"archive", true,
                                 fmt::format("modelDescription.xml: FMI {}, model '{}'",
                                             md.fmiVersion, md.modelName)});
    } catch (const Error& e) {
        report.stages.push_back({"archive", false, withoutFile(e.what(), file)});
        ++report.errors;
        return report;
    }

    report.violations = checkModelDescription(md);
    const std::size_t ruleErrors = errorCount(report.violations);
    report.errors += ruleErrors;
    report.warnings = report.violations.size() - ruleErrors;
    report.stages.push_back({"rules", ruleErrors == 0,
                             fmt::format("{} error(s), {} warning(s)", ruleErrors,
                                         report.warnings)});
    if (!md.coSimulation) {
        report.stages.push_back({"binary", false, "no <CoSimulation>: nothing to run"});
        ++report.errors;
        return report;
    }

    // The dynamic part runs even after rule errors, so that one check shows all it can.
    if (options.isolate) {
        runIsolated(file, md, options, report);
        return report;
    }
    StageSink sink;
    sink.begin = [](const std::string&) {};
    sink.end = [&](CheckStage s) {
        if (!s.passed) ++report.errors;
        report.stages.push_back(std::move(s));
    };
    runBinaryStages(file, md, options, options.temporaryRoot, sink);
    return report;
}

} // namespace koppla::fmi
