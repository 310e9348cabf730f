#pragma once
// Function object "steadyState": watches monitors of the run and stops it
// (writing the state) once they have settled, instead of a fixed end time:
//
//   functions
//   {
//       equilibrium
//       {
//           type        steadyState;
//           interval    100;        // steps between checks
//           window      0.5;        // s: the monitors are compared over this
//           tolerance   0.02;       // relative
//           minTime     1;          // no stop before (default: window)
//           massFlow    yes;        // open boundaries: outflow = inflow over the window
//           holdup      { phase water; min (1 0 0); max (2 0.02 0); }   // optional:
//                                   // its volume fraction in the box varies less
//           stop        yes;        // no: only report when steady
//       }
//   }
//
// Each check appends a row to postProcessing/<name>/<startTime>/steadyState.dat.
#include "FunctionObject.H"

#include <deque>
#include <fstream>
#include <string>

namespace sph
{

class SteadyStateFunctionObject : public FunctionObject
{
public:
    SteadyStateFunctionObject(const std::string& name, const Dictionary& dict);

    void execute(const RunState& state) override;
    void check(const RunState& state) const override;
    bool stopRequested() const override { return stop_ && steady_; }

private:
    struct Sample
    {
        double t, massIn, massOut, holdup;
    };

    double holdupOf(const ParticleFields& f) const;

    long interval_ = 100;
    double window_ = 0;
    double tolerance_ = 0.02;
    double minTime_ = 0;
    bool massFlow_ = true;
    bool holdup_ = false;
    std::string holdupPhase_;
    Vector boxMin_, boxMax_;
    bool stop_ = true;
    bool steady_ = false;
    bool checked_ = false;
    long lastIndex_ = -1;
    std::deque<Sample> samples_;
    std::ofstream file_;
};

} // namespace sph
