#include "SteadyStateFunctionObject.H"
#include "ParticleKind.H"
#include "error.H"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

namespace sph
{

SteadyStateFunctionObject::SteadyStateFunctionObject(const std::string& name, const Dictionary& dict)
    : FunctionObject(name)
{
    interval_ = dict.getCheckOrDefault<int>("interval", 100, [](const int& n) { return n > 0; }, "a positive number of steps");
    window_ = dict.getCheck<double>("window", [](const double& w) { return w > 0; }, "positive (seconds)");
    tolerance_ = dict.getCheckOrDefault<double>("tolerance", 0.02, [](const double& v) { return v > 0; }, "positive");
    minTime_ = dict.getCheckOrDefault<double>("minTime", window_, [](const double& v) { return v >= 0; }, "zero or positive");
    massFlow_ = dict.getOrDefault<bool>("massFlow", true);
    stop_ = dict.getOrDefault<bool>("stop", true);
    if (const Dictionary* h = dict.findDict("holdup"))
    {
        holdup_ = true;
        holdupPhase_ = h->get<std::string>("phase");
        boxMin_ = h->get<Vector>("min");
        boxMax_ = h->get<Vector>("max");
    }
    if (!massFlow_ && !holdup_)
    {
        dict.fatal("massFlow", "Function " + name + " watches nothing: give massFlow yes or a holdup dictionary");
    }
    dict.getOrDefault<bool>("enabled", true);
}

void SteadyStateFunctionObject::check(const RunState& state) const
{
    if (massFlow_ && !state.openBoundaryMass)
    {
        throw FatalError("Function " + name() + ": massFlow needs open boundaries (constant/openBoundaries)");
    }
    if (holdup_)
    {
        const ParticleFields& f = state.fields;
        if (std::find(f.phaseNames.begin(), f.phaseNames.end(), holdupPhase_) == f.phaseNames.end())
        {
            std::string valid;
            for (const auto& p : f.phaseNames) valid += " " + p;
            throw FatalError("Function " + name() + ": unknown holdup phase '" + holdupPhase_ + "'; valid phases:" + valid);
        }
    }
}

double SteadyStateFunctionObject::holdupOf(const ParticleFields& f) const
{
    const int phase = static_cast<int>(std::find(f.phaseNames.begin(), f.phaseNames.end(), holdupPhase_) - f.phaseNames.begin());
    double v = 0, vPhase = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const Vector& x = f.position[i];
        if (!isFluidKind(f.kind[i]) || x.x < boxMin_.x || x.x > boxMax_.x || x.y < boxMin_.y || x.y > boxMax_.y
            || x.z < boxMin_.z || x.z > boxMax_.z)
        {
            continue;
        }
        const double Vi = f.mass[i] / f.rho[i];
        v += Vi;
        vPhase += f.phase[i] == phase ? Vi : 0;
    }
    return v > 0 ? vPhase / v : 0;
}

void SteadyStateFunctionObject::execute(const RunState& state)
{
    if (state.index == lastIndex_ || state.index % interval_ != 0)
    {
        return;
    }
    lastIndex_ = state.index;
    if (!checked_)
    {
        check(state);
        checked_ = true;
    }
    Sample s{state.time, 0, 0, 0};
    if (massFlow_ && state.openBoundaryMass)
    {
        for (std::size_t z = 0; z < state.openBoundaryMass->size(); ++z)
        {
            (state.openBoundaryIsInlet[z] ? s.massIn : s.massOut) += (*state.openBoundaryMass)[z];
        }
    }
    if (holdup_)
    {
        s.holdup = holdupOf(state.fields);
    }
    samples_.push_back(s);
    while (samples_.size() > 2 && state.time - samples_[1].t >= window_)
    {
        samples_.pop_front();
    }
    const Sample& first = samples_.front();
    const double span = s.t - first.t;
    double in = 0, out = 0, hMin = s.holdup, hMax = s.holdup;
    bool steady = span >= window_ * (1 - 1e-9) && s.t >= minTime_;
    if (massFlow_ && span > 0)
    {
        in = (s.massIn - first.massIn) / span;
        out = (s.massOut - first.massOut) / span;
        steady = steady && in > 0 && std::abs(out - in) <= tolerance_ * in;
    }
    if (holdup_)
    {
        for (const Sample& k : samples_)
        {
            hMin = std::min(hMin, k.holdup);
            hMax = std::max(hMax, k.holdup);
        }
        steady = steady && hMax - hMin <= tolerance_ * std::max(1e-12, 0.5 * (hMax + hMin));
    }
    if (!file_.is_open())
    {
        const std::string dir = state.caseDir + "/postProcessing/" + name() + "/" + state.timeName;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        file_.open(dir + "/steadyState.dat");
        if (!file_)
        {
            throw FatalError("Function " + name() + ": cannot write " + dir + "/steadyState.dat");
        }
        file_ << "# time  inflow [kg/s]  outflow [kg/s]  holdup  holdupRange  (over the last " << window_
              << " s)  steady\n";
    }
    file_ << std::setprecision(8) << s.t << ' ' << in << ' ' << out << ' ' << s.holdup << ' ' << hMax - hMin << ' '
          << (steady ? 1 : 0) << '\n';
    file_.flush();
    if (steady && !steady_)
    {
        std::ostream& log = state.log ? *state.log : std::cout;
        log << "steadyState " << name() << ": steady at time " << s.t << " over the last " << span << " s";
        if (massFlow_)
        {
            log << ", inflow " << in << " kg/s, outflow " << out << " kg/s";
        }
        if (holdup_)
        {
            log << ", " << holdupPhase_ << " holdup " << s.holdup << " (range " << hMax - hMin << ")";
        }
        log << (stop_ ? ": stopping" : "") << '\n';
    }
    steady_ = steady;
}

} // namespace sph
