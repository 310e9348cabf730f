#pragma once
// system/controlDict: start, stop, time step and write settings, OpenFOAM style.
#include "Dictionary.H"
#include "FieldIO.H"

#include <string>
#include <vector>

namespace sph
{

enum class StartFrom { firstTime, startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime };

struct TimeControls
{
    std::string application;
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    double writeInterval = 1;
    FieldFormat format;        // writeFormat, writePrecision
    int timePrecision = 6;
    bool adjustTimeStep = false;
    double maxCo = 0.2;        // acoustic Courant number limit
    double maxDeltaT = 1e300;
    double minDeltaT = 0;      // below this the run stops (time-step collapse)
    bool runTimeModifiable = true;

    // Reads and checks every keyword; errors name file, line and keyword.
    static TimeControls read(const Dictionary& controlDict);

    // Prints the resolved settings (for -dry-run and the log).
    void print(std::ostream& os) const;
};

const std::vector<std::string>& startFromNames();
const std::vector<std::string>& stopAtNames();
const std::vector<std::string>& writeControlNames();

// Decides when to write. For runTime and adjustableRunTime a write happens
// each time the run crosses a multiple of writeInterval from startTime;
// adjustableRunTime also shortens the step so that it lands on it.
class WriteSchedule
{
public:
    WriteSchedule(WriteControl control, double interval, double startTime, long startIndex);

    // Step to use from time t so as to land on the next write time.
    double adjustDeltaT(double t, double deltaT) const;

    // Whether the state after the step that reached (index, t) is written.
    bool isWriteTime(long index, double t);

private:
    long intervalIndex(double t) const;

    WriteControl control_;
    double interval_;
    double start_;
    long startIndex_;
    long lastInterval_;
};

} // namespace sph
