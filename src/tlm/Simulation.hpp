#pragma once
// A compiled, runnable model: node data in one contiguous array, components bound to it, the
// S/C/Q step order and the log (docs/theory/tlm.md §2).

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "tlm/System.hpp"

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace koppla::tlm {

struct SimulationSettings {
    double startTime = 0.0;
    double stopTime = 1.0;
    double timestep = 1e-3;
    std::size_t numSamples = 2048; // Hopsan: log points over [max(start, logStart), stop]
    double logStartTime = 0.0;
};

struct LoggedVariable {
    std::string name;   // Component#Port#Variable, subsystem components prefixed "Sub$"
    std::string unit;
    std::size_t offset; // into a log row
    bool hidden;        // Hopsan hides it by default (temperature, heat flow)
};

// A run that left the finite numbers (an unstable model or time step): run() throws it at the
// first logged sample with a NaN or an infinity, after logging that sample.
class NonFiniteState : public Error {
public:
    using Error::Error;
};

class Simulation {
public:
    // Compiles `model` (which must outlive the simulation): checks connections, sorts, binds.
    // Throws Error on any modelling error.
    Simulation(System& model, const SimulationSettings& settings, Logger logger = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Loads start values, initialises every component and logs the first sample.
    void initialize();
    // Runs all steps to the stop time. `progress` is called about 200 times. With a stop flag set
    // (setStopFlag), a non-zero flag ends the run after the current step (interrupted()). Throws
    // NonFiniteState at the first logged sample that holds a NaN or an infinity, naming the
    // variable and the time; the samples up to it stay logged. A component's stop request
    // (stopped()) ends the run after the step that made it.
    void run(const ProgressCallback& progress = {});
    // Read after every step of run(): a signal handler's flag (nullptr: none).
    void setStopFlag(const std::atomic<int>* flag) { _stopFlag = flag; }
    bool interrupted() const { return _interrupted; }
    // True if a component ended the run (Component::stopSimulation); then stopReason() says why.
    bool stopped() const { return _stop.requested; }
    const std::string& stopReason() const { return _stop.reason; }
    void finalize();
    // Takes `steps` more steps from wherever the run stands, past the stop time if need be (an
    // FMU's fmi2DoStep: the importer, not the model file, decides how far to go). Time
    // accumulates as in run(), so a run split into advance() calls gives the same numbers.
    // Samples are logged where the log plan has them.
    void advance(std::size_t steps);

    // Convenience: initialize + run + finalize.
    void simulate(const ProgressCallback& progress = {});

    std::size_t stepCount() const { return _stepCount; }
    std::size_t stepsTaken() const { return _stepsTaken; }
    // Components that take part in the simulation (not subsystems, not disabled).
    std::size_t componentCount() const { return _componentCount; }
    double time() const { return _time; }
    const SimulationSettings& settings() const { return _settings; }

    // The log: time of each sample and one row of node data per sample.
    const std::vector<double>& logTime() const { return _logTime; }
    std::size_t loggedSamples() const { return _logCount; }
    double loggedValue(std::size_t sample, std::size_t offset) const {
        return _logData[sample * _nodeData.size() + offset];
    }
    std::vector<double> series(const LoggedVariable& variable) const;

    // Every port variable by its Hopsan full name (model order); see LoggedVariable.
    const std::vector<LoggedVariable>& variables() const { return _variables; }
    const LoggedVariable* findVariable(std::string_view fullName) const;

    // Current value of a node variable (for tests and interfaces).
    double value(const LoggedVariable& variable) const { return _nodeData[variable.offset]; }
    double* data(std::size_t offset) { return &_nodeData[offset]; }

private:
    struct Impl;
    void compile();
    void logSample();
    void checkFinite() const; // the last logged sample
    void checkLogSize(std::size_t samples) const; // an Error if the log would not fit

    System& _model;
    SimulationSettings _settings;
    Logger _logger;
    std::vector<double, hot::Allocator<double>> _nodeData;
    std::vector<double> _initialNodeData; // node defaults, before start values
    std::vector<LoggedVariable> _variables;
    std::vector<std::size_t> _logSteps; // step numbers to log (Hopsan's mLogTheseTimeSteps)
    std::vector<double> _logTime;
    std::vector<double> _logData;
    std::size_t _logCount = 0;
    std::size_t _stepCount = 0;
    std::size_t _stepsTaken = 0;
    std::size_t _componentCount = 0;
    double _time = 0.0;
    bool _initialized = false;
    bool _interrupted = false;
    const std::atomic<int>* _stopFlag = nullptr;
    StopRequest _stop;
    std::unique_ptr<Impl> _impl;
};

} // namespace koppla::tlm
