#pragma once
// A run of the solver on one case: reads it (controlDict, sphSchemes,
// phaseProperties, g, domain, the start time's fields), advances it step by
// step, writes time directories per controlDict, runs the function objects,
// logs progress, and stops cleanly on endTime, stopAt writeNow (the
// controlDict is re-read while running), SIGINT/SIGTERM, a NaN, an escaping
// particle or a collapsing time step.
#include "FunctionObject.H"
#include "OpenBoundaryMonitor.H"
#include "RunMonitor.H"
#include "ParticleSystem.H"
#include "SolverSettings.H"
#include "TimeControls.H"
#include "argList.H"

#include <ctime>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

class SolverCase
{
public:
    SolverCase(const ArgList& args, std::ostream& log);

    // Settings and what would run, for -dry-run.
    void printSummary(std::ostream& os) const;

    // Runs the function objects on the start time (samples the initial
    // state and stops a run whose function objects are set up wrongly).
    void start();

    bool running() const { return !stop_; }
    // One time step, its log lines, writing and function objects.
    void advance();
    // The end-of-run summary.
    void finish();

    double time() const { return time_; }
    long index() const { return index_; }
    const ParticleSystem& system() const { return *system_; }

private:
    void write(const char* why);
    void runFunctionObjects(bool writeTime);
    RunState runState(bool writeTime) const;
    void checkFunctionObjects() const;
    void rereadControlDict();
    double adjustForWrite(double dt) const;

    std::ostream& log_;
    std::string caseDir_;
    std::string controlDictPath_;
    std::time_t controlDictMTime_ = 0;
    TimeControls controls_;
    SolverSettings settings_;
    std::unique_ptr<ParticleSystem> system_;
    std::unique_ptr<WriteSchedule> schedule_;
    std::vector<std::unique_ptr<FunctionObject>> functions_;
    std::unique_ptr<RunMonitor> monitor_;
    std::unique_ptr<OpenBoundaryMonitor> openMonitor_;
    TimeStepLimits limits_;
    DeviceChoice device_ = DeviceChoice::automatic;

    double time_ = 0;
    double timeCompensation_ = 0;  // Kahan summation: long runs land on write times
    double lastDeltaT_ = 0;
    double firstDeltaT_ = 0;
    long index_ = 0;
    long startIndex_ = 0;
    long stepsDone_ = 0;
    std::string lastWritten_;
    double lastWrittenTime_ = 0;
    bool stop_ = false;
    long logInterval_ = 100;
};

} // namespace sph
