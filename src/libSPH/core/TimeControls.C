#include "TimeControls.H"
#include "numberFormat.H"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace sph
{

const std::vector<std::string>& startFromNames()
{
    static const std::vector<std::string> n{"firstTime", "startTime", "latestTime"};
    return n;
}

const std::vector<std::string>& stopAtNames()
{
    static const std::vector<std::string> n{"endTime", "writeNow", "noWriteNow", "nextWrite"};
    return n;
}

const std::vector<std::string>& writeControlNames()
{
    static const std::vector<std::string> n{"timeStep", "runTime", "adjustableRunTime"};
    return n;
}

template<class E>
static E pick(const Dictionary& d, const std::string& key, const std::vector<std::string>& names,
              const std::string& deflt)
{
    const std::string w = d.getChoiceOrDefault(key, names, deflt);
    return static_cast<E>(std::find(names.begin(), names.end(), w) - names.begin());
}

TimeControls TimeControls::read(const Dictionary& d)
{
    auto positive = [](const double& v) { return v > 0; };
    auto nonNegative = [](const double& v) { return v >= 0; };
    TimeControls c;
    c.application = d.getOrDefault<std::string>("application", "sphFoam");
    c.startFrom = pick<StartFrom>(d, "startFrom", startFromNames(), "latestTime");
    c.startTime = d.getOrDefault<double>("startTime", 0);
    c.stopAt = pick<StopAt>(d, "stopAt", stopAtNames(), "endTime");
    c.endTime = d.getCheck<double>("endTime", nonNegative, "zero or positive");
    if (c.endTime < c.startTime)
    {
        d.fatal("endTime", "endTime " + formatScalar(c.endTime) + " is before startTime "
                               + formatScalar(c.startTime));
    }
    c.deltaT = d.getCheck<double>("deltaT", positive, "positive");
    c.writeControl = pick<WriteControl>(d, "writeControl", writeControlNames(), "timeStep");
    if (c.writeControl == WriteControl::timeStep)
    {
        c.writeInterval = d.getCheck<int>("writeInterval", [](const int& v) { return v > 0; },
                                          "a positive whole number of steps");
    }
    else
    {
        c.writeInterval = d.getCheck<double>("writeInterval", positive, "positive");
    }
    try
    {
        c.format.format = writeFormatFromName(d.getOrDefault<std::string>("writeFormat", "ascii"));
    }
    catch (const std::invalid_argument& e)
    {
        d.fatal("writeFormat", std::string("writeFormat: ") + e.what());
    }
    c.format.precision = d.getCheckOrDefault<int>(
        "writePrecision", 0, [](const int& v) { return v >= 0 && v <= 17; },
        "between 0 (shortest exact) and 17");
    c.timePrecision = d.getCheckOrDefault<int>(
        "timePrecision", 6, [](const int& v) { return v >= 1 && v <= 17; }, "between 1 and 17");
    c.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", false);
    c.maxCo = d.getCheckOrDefault<double>("maxCo", 0.2, positive, "positive");
    c.maxDeltaT = d.getCheckOrDefault<double>("maxDeltaT", 1e300, positive, "positive");
    c.minDeltaT = d.getCheckOrDefault<double>("minDeltaT", 0, nonNegative, "zero or positive");
    c.runTimeModifiable = d.getOrDefault<bool>("runTimeModifiable", true);
    if (const Dictionary* f = d.findDict("functions"))
    {
        // Read by the function objects themselves; marked here so that it is
        // not reported as an unknown keyword.
        (void)f;
    }
    return c;
}

void TimeControls::print(std::ostream& os) const
{
    os << "    startFrom      " << startFromNames()[static_cast<int>(startFrom)] << '\n'
       << "    startTime      " << startTime << '\n'
       << "    stopAt         " << stopAtNames()[static_cast<int>(stopAt)] << '\n'
       << "    endTime        " << endTime << '\n'
       << "    deltaT         " << deltaT << '\n'
       << "    writeControl   " << writeControlNames()[static_cast<int>(writeControl)] << '\n'
       << "    writeInterval  " << writeInterval << '\n'
       << "    writeFormat    " << writeFormatName(format.format) << '\n'
       << "    writePrecision " << format.precision << (format.precision == 0 ? " (shortest exact)" : "") << '\n'
       << "    timePrecision  " << timePrecision << '\n'
       << "    adjustTimeStep " << (adjustTimeStep ? "yes" : "no") << '\n'
       << "    maxCo          " << maxCo << '\n';
}

WriteSchedule::WriteSchedule(WriteControl control, double interval, double startTime, long startIndex)
    : control_(control), interval_(interval), start_(startTime), startIndex_(startIndex),
      lastInterval_(intervalIndex(startTime))
{
}

long WriteSchedule::intervalIndex(double t) const
{
    // A small relative tolerance so that t landing on a write time counts.
    return static_cast<long>(std::floor((t - start_) / interval_ + 1e-8));
}

double WriteSchedule::adjustDeltaT(double t, double deltaT) const
{
    if (control_ != WriteControl::adjustableRunTime)
    {
        return deltaT;
    }
    const double next = start_ + static_cast<double>(intervalIndex(t) + 1) * interval_;
    const double remaining = next - t;
    if (remaining <= 0)
    {
        return deltaT;
    }
    // Spread the remaining time over equal steps rather than leaving a sliver.
    const double nSteps = std::ceil(remaining / deltaT * (1 - 1e-10));
    return remaining / std::max(1.0, nSteps);
}

bool WriteSchedule::isWriteTime(long index, double t)
{
    if (control_ == WriteControl::timeStep)
    {
        const long every = static_cast<long>(std::llround(interval_));
        return (index - startIndex_) % every == 0;
    }
    const long k = intervalIndex(t);
    if (k > lastInterval_)
    {
        lastInterval_ = k;
        return true;
    }
    return false;
}

} // namespace sph
