#pragma once
// Function object "sets": samples fields along lines during a run, as
// OpenFOAM's sets function object does.
//
//   functions
//   {
//       profile
//       {
//           type            sets;
//           libs            (sampling);    // accepted, ignored
//           writeControl    writeTime;     // or timeStep (the default), runTime
//           writeInterval   1;             // every N steps / N write times /
//                                          // every interval of simulated time
//           fields          (U p);
//           setFormat       raw;
//           interpolationScheme cellPoint; // accepted, ignored
//           sets            ( centreLine { type uniform; axis y; start (0.5 0 0); end (0.5 1 0); nPoints 21; } );
//       }
//   }
//
// Files go to <case>/postProcessing/<name>/<time>/ (see LineSampler.H).
#include "FunctionObject.H"
#include "LineSampler.H"

#include <climits>
#include <string>

namespace sph
{

class SetsFunctionObject : public FunctionObject
{
public:
    enum class WriteControl { timeStep, writeTime, runTime };

    SetsFunctionObject(const std::string& name, const Dictionary& dict);

    // Checks the field names the first time (so a misspelt field stops the
    // run at its start, not at the first write), then samples and writes
    // when writeControl says so.
    void execute(const RunState& state) override;
    void check(const RunState& state) const override;

    static const std::vector<std::string>& writeControlNames();

    WriteControl writeControl() const { return control_; }
    // Steps or write times (timeStep, writeTime), seconds (runTime).
    double writeInterval() const { return interval_; }
    LineSampler& sampler() { return sampler_; }

    // <caseDir>/postProcessing/<name>/<timeName>
    std::string outputDir(const RunState& state) const;

private:
    LineSampler sampler_;
    WriteControl control_ = WriteControl::timeStep;
    double interval_ = 1;
    long writeTimesSeen_ = 0;
    // runTime: the number of whole intervals of the last time sampled
    // (the first step samples, then the first step past each multiple,
    // as OpenFOAM's runTime control does; a restart goes on in step).
    long lastInterval_ = LONG_MIN;
    bool checked_ = false;
    long lastIndex_ = LONG_MIN;  // a step executed twice is written once
};

} // namespace sph
