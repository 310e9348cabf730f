#include "PhaseProperties.H"
#include "error.H"
#include "fileOps.H"

#include <algorithm>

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
