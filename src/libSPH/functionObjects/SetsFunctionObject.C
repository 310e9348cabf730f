#include "SetsFunctionObject.H"

#include <algorithm>
#include <cmath>

namespace sph
{

const std::vector<std::string>& SetsFunctionObject::writeControlNames()
{
    // In the order of the WriteControl enumeration.
    static const std::vector<std::string> n{"timeStep", "writeTime", "runTime"};
    return n;
}

SetsFunctionObject::SetsFunctionObject(const std::string& name, const Dictionary& dict)
    : FunctionObject(name), sampler_(dict)
{
    if (dict.found("libs"))
    {
        dict.lookupEntry("libs");  // OpenFOAM loads libsampling; everything is built in here
    }
    // OpenFOAM's default: every time step.
    const std::string wc = dict.getChoiceOrDefault("writeControl", writeControlNames(), "timeStep");
    control_ = static_cast<WriteControl>(std::find(writeControlNames().begin(), writeControlNames().end(), wc)
                                         - writeControlNames().begin());
    if (control_ == WriteControl::runTime)
    {
        interval_ = dict.getCheck<double>("writeInterval", [](const double& dt) { return dt > 0; }, "positive");
    }
    else
    {
        interval_ = dict.getCheckOrDefault<int>("writeInterval", 1, [](const int& n) { return n >= 1; }, "at least 1");
    }
}

std::string SetsFunctionObject::outputDir(const RunState& state) const
{
    return state.caseDir + "/postProcessing/" + name() + "/" + state.timeName;
}

void SetsFunctionObject::check(const RunState& state) const
{
    sampler_.checkFields(state.fields);
}

void SetsFunctionObject::execute(const RunState& state)
{
    if (!checked_)
    {
        sampler_.checkFields(state.fields);
        checked_ = true;
    }
    if (state.index == lastIndex_)
    {
        return;
    }
    bool due = false;
    if (control_ == WriteControl::timeStep)
    {
        due = state.index % static_cast<long>(interval_) == 0;
    }
    else if (control_ == WriteControl::runTime)
    {
        // The tolerance keeps a time landing on a multiple (up to round-off
        // in its sum of steps) in the interval it ends.
        const long k = static_cast<long>(std::floor(state.time / interval_ + 1e-9));
        due = k != lastInterval_;
        lastInterval_ = k;
    }
    else if (state.writeTime)
    {
        // Every interval-th write time, the first one included.
        due = writeTimesSeen_ % static_cast<long>(interval_) == 0;
        ++writeTimesSeen_;
    }
    if (!due)
    {
        return;
    }
    lastIndex_ = state.index;
    sampler_.write(sampler_.sample(state), outputDir(state));
}

} // namespace sph
