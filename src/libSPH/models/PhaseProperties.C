#include "PhaseProperties.H"
#include "error.H"
#include "TaitEquationOfState.H"
#include "fileOps.H"

#include <algorithm>
#include <cmath>

namespace sph
{

PhaseProperties::PhaseProperties(const Dictionary& dict) : dict_(dict)
{
    const auto names = dict_.get<std::vector<std::string>>("phases");
    if (names.empty())
    {
        dict_.fatal("phases", "phaseProperties lists no phases");
    }
    auto positive = [](const double& v) { return v > 0; };
    for (const auto& n : names)
    {
        if (std::count(names.begin(), names.end(), n) > 1)
        {
            dict_.fatal("phases", "Phase '" + n + "' is listed twice in 'phases'");
        }
        const Dictionary& d = dict_.subDict(n);
        Phase p;
        p.name = n;
        p.rho0 = d.getDimensioned<double>("rho0", dimensions::density);
        if (!(p.rho0 > 0))
        {
            d.fatal("rho0", "rho0 of phase '" + n + "' must be positive");
        }
        p.gamma = d.getCheckOrDefault<double>("gamma", 7, positive, "positive");
        if (d.found("c0"))
        {
            p.c0 = d.getDimensioned<double>("c0", dimensions::velocity);
            if (!(p.c0 > 0))
            {
                d.fatal("c0", "c0 of phase '" + n + "' must be positive");
            }
        }
        if (d.found("nu"))
        {
            p.nu = d.getDimensioned<double>("nu", dimensions::kinematicViscosity);
            if (p.nu < 0)
            {
                d.fatal("nu", "nu of phase '" + n + "' must not be negative");
            }
        }
        p.alpha = d.getCheckOrDefault<double>("alpha", -1, [](const double& a) { return a >= 0; }, "zero or positive");
        phases_.push_back(p);
    }
    eos_ = dict_.getChoiceOrDefault("equationOfState", {"tait", "multiphaseTait"}, "tait") == "tait"
        ? EquationOfStateChoice::tait
        : EquationOfStateChoice::multiphaseTait;
    applyEquationOfState();
}

void PhaseProperties::applyEquationOfState()
{
    if (eos_ == EquationOfStateChoice::tait)
    {
        for (Phase& p : phases_)
        {
            p.B = p.c0 > 0 ? TaitEquationOfState::bFromSoundSpeed(p.c0, p.rho0, p.gamma) : 0;
        }
        return;
    }
    // Eq. 13: B of the heaviest phase, matched by every lighter one so that
    // the pressure is continuous at rest across an interface; each phase's
    // sound speed follows from it.
    const auto heaviest = std::max_element(phases_.begin(), phases_.end(),
                                           [](const Phase& a, const Phase& b) { return a.rho0 < b.rho0; });
    if (!(heaviest->c0 > 0))
    {
        dict_.subDict(heaviest->name).lookupEntry("c0");  // the standard "undefined" error, at the phase
    }
    const double B = TaitEquationOfState::bFromSoundSpeed(heaviest->c0, heaviest->rho0, heaviest->gamma);
    for (Phase& p : phases_)
    {
        p.B = B;
        p.c0 = std::sqrt(B * p.gamma / p.rho0);
    }
}

PhaseProperties PhaseProperties::read(const std::string& caseDir)
{
    return PhaseProperties(Dictionary::read(caseDir + "/constant/phaseProperties"));
}

int PhaseProperties::index(const std::string& name) const
{
    for (std::size_t i = 0; i < phases_.size(); ++i)
    {
        if (phases_[i].name == name)
        {
            return static_cast<int>(i);
        }
    }
    return -1;
}

std::vector<std::string> PhaseProperties::names() const
{
    std::vector<std::string> n;
    for (const auto& p : phases_)
    {
        n.push_back(p.name);
    }
    return n;
}

} // namespace sph
