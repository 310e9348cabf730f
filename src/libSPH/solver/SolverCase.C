#include "SolverCase.H"
#include "ParticleKind.H"
#include "PhaseProperties.H"
#include "TimeDirectory.H"
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"
#include "reportUnusedKeys.H"
#include "timeSelection.H"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <optional>
#include <sys/stat.h>

namespace sph
{

namespace
{

volatile std::sig_atomic_t signalled = 0;

extern "C" void onSignal(int sig)
{
    signalled = sig;
}

std::time_t modificationTime(const std::string& path)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 ? st.st_mtime : 0;
}

const TimeDir* timeAt(const std::vector<TimeDir>& times, double value)
{
    for (const auto& t : times)
    {
        if (std::abs(t.value - value) <= 1e-12 * std::max(1.0, std::abs(value)))
        {
            return &t;
        }
    }
    return nullptr;
}

// The time to start from: -time T, -latestTime, or controlDict's startFrom.
std::string startTimeName(const ArgList& args, const TimeControls& c, const Dictionary& controlDict,
                          const std::string& caseDir)
{
    const std::vector<TimeDir> times = listTimes(caseDir);
    if (times.empty())
    {
        throw FatalError("No time directory in " + caseDir + ": generate the particles with sphParticles first");
    }
    if (args.found("time") && args.found("latestTime"))
    {
        throw FatalError("-time and -latestTime both given: pick one start time");
    }
    if (args.found("latestTime"))
    {
        return times.back().name;
    }
    if (args.found("time"))
    {
        const std::string text = args.option("time");
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0')
        {
            throw FatalError("-time " + text + ": not a number (the time to start from)");
        }
        if (const TimeDir* t = timeAt(times, value))
        {
            return t->name;
        }
        throw FatalError("-time " + text + ": no time directory for it in " + caseDir + "; the case has: "
                         + timeNameList(times));
    }
    switch (c.startFrom)
    {
        case StartFrom::firstTime: return times.front().name;
        case StartFrom::latestTime: return times.back().name;
        case StartFrom::startTime:
            if (const TimeDir* t = timeAt(times, c.startTime))
            {
                return t->name;
            }
            controlDict.fatal("startTime", "startFrom startTime: no time directory for startTime "
                                               + formatScalar(c.startTime) + " in " + caseDir
                                               + "; the case has: " + timeNameList(times));
    }
    return times.back().name;
}

} // namespace

SolverCase::SolverCase(const ArgList& args, std::ostream& log) : log_(log), caseDir_(args.caseDir())
{
    controlDictPath_ = args.path("system/controlDict");
    log_ << "Reading " << controlDictPath_ << '\n';
    const Dictionary controlDict = Dictionary::read(controlDictPath_);
    controlDictMTime_ = modificationTime(controlDictPath_);
    controls_ = TimeControls::read(controlDict);
    logInterval_ = controlDict.getCheckOrDefault<int>("logInterval", 100, [](const int& n) { return n > 0; },
                                                       "a positive number of steps");
    const double progressInterval = controlDict.getCheckOrDefault<double>(
        "progressInterval", 10, [](const double& s) { return s > 0; }, "positive (seconds)");
    // The backend: -device overrides controlDict's device (cpu, cuda, auto).
    const std::string deviceName = args.found("device")
        ? args.option("device")
        : controlDict.getChoiceOrDefault("device", deviceNames(), "auto");
    if (std::find(deviceNames().begin(), deviceNames().end(), deviceName) == deviceNames().end())
    {
        throw FatalError("-device " + deviceName + ": unknown device; valid devices: cpu cuda auto");
    }
    device_ = deviceFromName(deviceName);
    functions_ = makeFunctionObjects(controlDict);
    reportUnusedKeys(log_, controlDict);

    log_ << "Reading " << args.path("constant/phaseProperties") << '\n';
    const PhaseProperties phases = PhaseProperties::read(caseDir_);
    log_ << "Reading " << args.path("system/sphSchemes") << ", constant/g, constant/domain\n";
    settings_ = SolverSettings::read(caseDir_, phases);

    const std::string start = startTimeName(args, controls_, controlDict, caseDir_);
    log_ << "Reading particle fields from " << caseDir_ << "/" << start << "\n";
    TimeState state;
    ParticleFields fields = readTimeDirectory(caseDir_, start, &state);
    time_ = state.value;
    index_ = startIndex_ = state.index;
    lastDeltaT_ = state.deltaT > 0 ? state.deltaT : controls_.deltaT;
    lastWritten_ = start;
    lastWrittenTime_ = time_;

    system_ = makeParticleSystem(std::move(fields), settings_, device_);
    log_ << "Backend: " << system_->backendName() << '\n';
    // Write times lie on multiples of writeInterval from time 0 and step 0,
    // so that a restart keeps the grid of the run it continues.
    schedule_ = std::make_unique<WriteSchedule>(controls_.writeControl, controls_.writeInterval, 0.0, 0L);
    schedule_->isWriteTime(index_, time_);  // the start itself is not written again
    limits_.maxCo = controls_.maxCo;
    limits_.maxDeltaT = controls_.maxDeltaT;
    limits_.adjust = controls_.adjustTimeStep;
    limits_.fixedDeltaT = controls_.deltaT;
    monitor_ = std::make_unique<RunMonitor>(time_, controls_.endTime, system_->size(), progressInterval);
    if (const OpenBoundaryCounts* counts = system_->openBoundaryCounts())
    {
        openMonitor_ = std::make_unique<OpenBoundaryMonitor>(settings_.openBoundaryNames, settings_.openBoundaries,
                                                             caseDir_, start);
        openMonitor_->update(log_, time_, *counts, system_->size());
    }

    if (time_ >= controls_.endTime * (1 - 1e-12))
    {
        log_ << "\nThe start time " << time_ << " is at or past endTime " << controls_.endTime << ": nothing to do.\n";
        stop_ = true;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

void SolverCase::printSummary(std::ostream& os) const
{
    checkFunctionObjects();
    os << "\nTime controls:\n";
    controls_.print(os);
    os << '\n';
    settings_.print(os);
    const ParticleFields& f = system_->fields();
    const auto byKind = f.countByKind();
    os << "\nParticles: " << f.size();
    for (int k = 0; k < nParticleKinds; ++k)
    {
        if (byKind[static_cast<std::size_t>(k)])
        {
            os << ", " << kindName(static_cast<ParticleKind>(k)) << ' ' << byKind[static_cast<std::size_t>(k)];
        }
    }
    os << "\nBackend: " << system_->backendName() << "\n"
       << "Particle loop compiled for: " << system_->evaluator().key().name() << "\n"
       << "Start time " << time_ << " (step " << index_ << "), end time " << controls_.endTime << "\n"
       << "Function objects: " << functions_.size() << "\n\n";
}

double SolverCase::adjustForWrite(double dt) const
{
    double d = schedule_->adjustDeltaT(time_, dt);
    const double remaining = controls_.endTime - time_;
    if (remaining <= d * (1 + 1e-9))
    {
        d = remaining;
    }
    return d;
}

void SolverCase::rereadControlDict()
{
    if (!controls_.runTimeModifiable)
    {
        return;
    }
    const std::time_t m = modificationTime(controlDictPath_);
    if (m == controlDictMTime_)
    {
        return;
    }
    controlDictMTime_ = m;
    try
    {
        const TimeControls c = TimeControls::read(Dictionary::read(controlDictPath_));
        log_ << "Re-read " << controlDictPath_ << ": stopAt " << stopAtNames()[static_cast<std::size_t>(c.stopAt)]
             << ", endTime " << c.endTime << '\n';
        controls_.stopAt = c.stopAt;
        controls_.endTime = c.endTime;
        controls_.maxCo = c.maxCo;
        controls_.maxDeltaT = c.maxDeltaT;
        limits_.maxCo = c.maxCo;
        limits_.maxDeltaT = c.maxDeltaT;
    }
    catch (const FatalError& e)
    {
        // A half-edited controlDict must not kill a long run: keep going.
        log_ << "--> FOAM Warning : the modified controlDict is not valid, keeping the previous settings:\n"
             << e.what() << '\n';
    }
}

void SolverCase::write(const char* why)
{
    const int precision = controls_.timePrecision;
    const std::string name = distinctTimeName(time_, lastWrittenTime_, lastWritten_, controls_.timePrecision);
    if (controls_.timePrecision != precision)
    {
        log_ << "--> FOAM Warning : increased the timePrecision from " << precision << " to "
             << controls_.timePrecision << " to tell time " << formatScalar(time_) << " from the time "
             << lastWritten_ << " written before it\n";
    }
    writeTimeDirectory(caseDir_, name, system_->fieldsForWrite(), TimeState{time_, lastDeltaT_, index_}, controls_.format);
    lastWritten_ = name;
    lastWrittenTime_ = time_;
    log_ << "    Writing time " << name << " (" << why << ")\n";
}

RunState SolverCase::runState(bool writeTime) const
{
    const RateEvaluator& ev = system_->evaluator();
    const ParticleSystem* system = system_.get();
    // The fields as written (p from the equation of state), fetched once
    // and only when a function object samples them.
    auto cache = std::make_shared<std::optional<ParticleFields>>();
    const LazyFields fields([system, cache]() -> const ParticleFields& {
        if (!*cache)
        {
            *cache = system->fieldsForWrite();
        }
        return **cache;
    });
    RunState state{fields,
                   time_, index_, timeName(time_, controls_.timePrecision), writeTime, caseDir_, settings_.dimensions, [&ev](double r, double h) { return ev.W(r, h); }, ev.support(),
                   settings_.periodic};
    state.noSlipWalls = settings_.features.boundary == BoundaryChoice::noSlip;
    state.log = &log_;
    if (const OpenBoundaryCounts* c = system_->openBoundaryCounts())
    {
        state.openBoundaryMass = &c->massCrossed;
        for (const OpenBoundaryZone& z : settings_.openBoundaries)
        {
            state.openBoundaryIsInlet.push_back(z.type == OpenBoundaryType::inlet);
        }
    }
    return state;
}

void SolverCase::runFunctionObjects(bool writeTime)
{
    if (functions_.empty())
    {
        return;
    }
    const RunState state = runState(writeTime);
    for (auto& fo : functions_)
    {
        fo->execute(state);
    }
}

void SolverCase::checkFunctionObjects() const
{
    const RunState state = runState(false);
    for (const auto& fo : functions_)
    {
        fo->check(state);
    }
}

void SolverCase::start()
{
    runFunctionObjects(true);
}

void SolverCase::advance()
{
    StepReport report;
    try
    {
        report = system_->step(index_ + 1, time_, limits_, [this](double dt) { return adjustForWrite(dt); });
    }
    catch (const FatalError&)
    {
        // The state is still the last good one: keep it for inspection and
        // restart (where it is not on disk already: a failure in the first
        // step leaves the start as it was).
        if (time_ != lastWrittenTime_)
        {
            write("last good state before the failure");
        }
        throw;
    }
    // Kahan-compensated time, so that a long run meets its write times.
    const double y = report.deltaT - timeCompensation_;
    const double t = time_ + y;
    timeCompensation_ = (t - time_) - y;
    time_ = t;
    lastDeltaT_ = report.deltaT;
    ++index_;
    ++stepsDone_;
    if (stepsDone_ == 1)
    {
        firstDeltaT_ = report.deltaT;
    }

    const bool endReached = time_ >= controls_.endTime * (1 - 1e-14) - 1e-300;
    if (endReached)
    {
        time_ = controls_.endTime;
    }
    rereadControlDict();
    bool writeTime = schedule_->isWriteTime(index_, time_);
    const char* why = "write interval";
    if (signalled)
    {
        log_ << "\nSignal " << signalled << " received: writing the current state and stopping\n";
        writeTime = true;
        why = "signal";
        stop_ = true;
    }
    if (controls_.stopAt == StopAt::writeNow)
    {
        writeTime = true;
        why = "stopAt writeNow";
        stop_ = true;
    }
    if (controls_.stopAt == StopAt::noWriteNow)
    {
        stop_ = true;
    }
    if (controls_.stopAt == StopAt::nextWrite && writeTime)
    {
        stop_ = true;
    }
    if (endReached)
    {
        writeTime = true;
        why = "end time";
        stop_ = true;
    }

    if (writeTime || index_ % logInterval_ == 0 || stepsDone_ == 1)
    {
        log_ << "Time = " << timeName(time_, controls_.timePrecision) << "  step " << index_ << "  deltaT "
             << std::setprecision(6) << report.deltaT << " (" << report.limitedBy << ")\n";
        if (openMonitor_ && stepsDone_ > 1)
        {
            openMonitor_->update(log_, time_, *system_->openBoundaryCounts(), system_->size());
        }
    }
    if (writeTime)
    {
        write(why);
    }
    runFunctionObjects(writeTime);
    for (const auto& fo : functions_)
    {
        if (!stop_ && fo->stopRequested())
        {
            // A monitor has settled (steadyState): the run ends here.
            if (!writeTime)
            {
                write("steady state");
            }
            stop_ = true;
        }
    }
    monitor_->update(log_, time_, stepsDone_);

    const double minDeltaT = controls_.minDeltaT > 0 ? controls_.minDeltaT : 1e-6 * firstDeltaT_;
    if (!stop_ && limits_.adjust && report.deltaT < minDeltaT && report.limitedBy != "write time" && !endReached)
    {
        if (!writeTime)
        {
            write("time step collapse");
        }
        throw FatalError("The time step " + formatScalar(report.deltaT, 6) + " (limited by " + report.limitedBy
                         + ") fell below " + formatScalar(minDeltaT, 6)
                         + (controls_.minDeltaT > 0 ? " (minDeltaT)" : " (a millionth of the first step)")
                         + " at time " + formatScalar(time_, 10) + ": the run is unstable. "
                         + system_->stepLimitingParticle() + " The state is in time " + lastWritten_ + ".");
    }
}

void SolverCase::finish()
{
    log_ << '\n';
    monitor_->printSummary(log_, stepsDone_);
    log_ << system_->timingReport();
    log_ << "Last time written: " << lastWritten_ << "\n\nEnd\n";
}

} // namespace sph
