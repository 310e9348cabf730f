#include "OpenBoundaries.H"
#include "ParticleKind.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sph
{

namespace
{

std::string str(const Vector& v)
{
    return "(" + formatScalar(v.x) + " " + formatScalar(v.y) + " " + formatScalar(v.z) + ")";
}

// The shortest lattice vector (integer components up to 4) along the unit
// normal n, as a length in spacings; 0 when there is none. A buffer moved
// by a whole number of these lands on lattice points again.
double latticePeriodAlong(const Vector& n, int dims)
{
    double best = 0;
    for (int a = -4; a <= 4; ++a)
    {
        for (int b = -4; b <= 4; ++b)
        {
            for (int c = (dims == 3 ? -4 : 0); c <= (dims == 3 ? 4 : 0); ++c)
            {
                const Vector v(a, b, c);
                const double len = mag(v);
                if (len == 0 || dot(v, n) <= 0 || mag(v / len - n) > 1e-9)
                {
                    continue;
                }
                if (best == 0 || len < best)
                {
                    best = len;
                }
            }
        }
    }
    return best;
}

OpenBoundaryZone readZone(const Dictionary& d, const std::string& name, int dims, double dp, double support,
                          const std::vector<std::string>& phaseNames)
{
    OpenBoundaryZone z;
    z.dimensions = dims;
    z.type = d.getChoice("type", {"inlet", "outlet"}) == "inlet" ? OpenBoundaryType::inlet : OpenBoundaryType::outlet;
    z.origin = d.get<Vector>("origin");
    Vector n = d.get<Vector>("normal");
    if (dims == 2)
    {
        z.origin.z = 0;
        n.z = 0;
    }
    if (!(mag(n) > 0))
    {
        d.fatal("normal", "The normal of open boundary '" + name + "' is zero");
    }
    z.normal = n / mag(n);
    const double period = latticePeriodAlong(z.normal, dims);
    if (period == 0)
    {
        d.fatal("normal", "The normal " + str(z.normal) + " of open boundary '" + name
                              + "' is not along a lattice direction (an axis, a diagonal, or (a b c) with small "
                                "integers): its buffer particles could not be recycled onto the lattice");
    }
    const int layers = d.getCheck<int>("layers", [](const int& l) { return l > 0; }, "a positive number");
    z.depth = layers * period * dp;
    if (z.depth < support * (1 - 1e-9))
    {
        d.fatal("layers", "The buffer of open boundary '" + name + "' (" + std::to_string(layers) + " layers, "
                              + formatScalar(z.depth) + ") is thinner than the kernel support " + formatScalar(support)
                              + ": use layers >= " + std::to_string(static_cast<int>(std::ceil(support / (period * dp) - 1e-9))));
    }
    if (dims == 2)
    {
        z.halfWidth1 = 0.5 * d.getCheck<double>("width", [](const double& w) { return w > 0; }, "positive");
        z.tangent1 = Vector(-z.normal.y, z.normal.x, 0);
        z.tangent2 = Vector(0, 0, 1);
    }
    else
    {
        const std::vector<double> w = d.get<std::vector<double>>("width");
        if (w.size() != 2 || !(w[0] > 0) || !(w[1] > 0))
        {
            d.fatal("width", "In 3-D the width of open boundary '" + name
                                 + "' is two positive lengths (along tangent, and across both)");
        }
        Vector t = d.get<Vector>("tangent");
        t -= dot(t, z.normal) * z.normal;
        if (!(mag(t) > 1e-9))
        {
            d.fatal("tangent", "The tangent of open boundary '" + name + "' is zero or along its normal");
        }
        z.tangent1 = t / mag(t);
        z.tangent2 = cross(z.normal, z.tangent1);
        z.halfWidth1 = 0.5 * w[0];
        z.halfWidth2 = 0.5 * w[1];
    }
    const std::string phase = d.get<std::string>("phase");
    const auto it = std::find(phaseNames.begin(), phaseNames.end(), phase);
    if (it == phaseNames.end())
    {
        std::string valid;
        for (const auto& p : phaseNames) valid += " " + p;
        d.fatal("phase", "Unknown phase '" + phase + "' of open boundary '" + name + "'; valid phases:" + valid);
    }
    z.phase = static_cast<int>(it - phaseNames.begin());
    if (z.type == OpenBoundaryType::outlet)
    {
        // pressure <value> | extrapolated
        const Entry* e = d.findEntry("pressure");
        if (e && e->tokens().size() == 1 && e->tokens()[0].isWord())
        {
            if (d.get<std::string>("pressure") != "extrapolated")
            {
                d.fatal("pressure", "The pressure of outlet '" + name + "' is a number or 'extrapolated', not '"
                                        + d.get<std::string>("pressure") + "'");
            }
            z.extrapolatePressure = true;
        }
        else
        {
            z.pressure = d.getOrDefault<double>("pressure", 0.0);
        }
        z.hydrostatic = d.getOrDefault<bool>("hydrostatic", false);
        if (z.extrapolatePressure && d.found("hydrostatic"))
        {
            d.fatal("hydrostatic", "Outlet '" + name + "' extrapolates its pressure: hydrostatic applies to a "
                                   "prescribed pressure only");
        }
    }
    else
    {
        z.rampTime = d.getCheckOrDefault<double>("rampTime", 0.0, [](const double& t) { return t >= 0; },
                                                 "zero or positive (seconds)");
    }
    return z;
}

} // namespace

OpenBoundarySet readOpenBoundaries(const Dictionary& dict, int dimensions, double dp, double support,
                                   const std::vector<std::string>& phaseNames)
{
    OpenBoundarySet set;
    for (const auto& e : dict.entries())
    {
        if (!dict.isDict(e.keyword()) || e.keyword() == "FoamFile")
        {
            continue;  // the header; plain entries serve as $macros
        }
        const Dictionary& d = dict.subDict(e.keyword());
        set.zones.push_back(readZone(d, e.keyword(), dimensions, dp, support, phaseNames));
        set.names.push_back(e.keyword());
        set.dicts.push_back(&d);
    }
    if (set.empty())
    {
        throw FatalError("Open boundary dictionary " + dict.fileName() + " defines no zone (one sub-dictionary each)");
    }
    return set;
}

std::string openBoundariesPath(const std::string& caseDir)
{
    return caseDir + "/constant/openBoundaries";
}

const char* inletVelocityName()
{
    return "UInlet";
}

OpenBoundaryTransfer::OpenBoundaryTransfer(std::vector<OpenBoundaryZone> zones, double dp)
    : zones_(std::move(zones)), tolerance_(0.5 * dp)
{
    totals_.massCrossed.assign(zones_.size(), 0.0);
    totals_.created.assign(zones_.size(), 0);
    totals_.removed.assign(zones_.size(), 0);
}

void OpenBoundaryTransfer::prepare(ParticleFields& f) const
{
    if (zones_.empty() || f.extraVectors.count(inletVelocityName()))
    {
        return;
    }
    std::vector<Vector> uInlet(f.size());
    for (std::size_t s = 0; s < f.size(); ++s)
    {
        if (f.kind[s] == static_cast<int>(ParticleKind::inlet))
        {
            uInlet[s] = f.U[s];
        }
    }
    f.extraVectors[inletVelocityName()] = std::move(uInlet);
}

void OpenBoundaryTransfer::transfer(ParticleFields& f)
{
    apply(plan(f.position, f.kind, f.mass), f);
}

void OpenBoundaryTransfer::apply(const OpenBoundaryPlan& plan, ParticleFields& f)
{
    if (plan.reorders)
    {
        f.select(plan.order);
        for (std::size_t k = plan.firstSpawn; k < plan.order.size(); ++k)
        {
            f.position[k] += plan.shift[k - plan.firstSpawn];
        }
    }
    if (plan.kindsChange)
    {
        f.kind = plan.kind;
    }
}

OpenBoundaryPlan OpenBoundaryTransfer::plan(const std::vector<Vector>& position, const std::vector<int>& kindIn,
                                            const std::vector<double>& mass)
{
    OpenBoundaryPlan plan;
    plan.kind = kindIn;
    std::vector<int>& kindOf = plan.kind;
    const int inletKind = static_cast<int>(ParticleKind::inlet);
    const int outletKind = static_cast<int>(ParticleKind::outlet);
    const int fluidKind = static_cast<int>(ParticleKind::fluid);
    const int nZones = static_cast<int>(zones_.size());
    // The zone of the given type whose section holds x, within a buffer
    // depth of its plane on either side (where particles of that zone are).
    auto zoneNear = [&](const Vector& x, OpenBoundaryType type) {
        for (int z = 0; z < nZones; ++z)
        {
            const OpenBoundaryZone& zone = zones_[static_cast<std::size_t>(z)];
            const double d = zone.distance(x);
            if (zone.type == type && zone.acrossSection(x, tolerance_) && d > -zone.depth && d <= 2 * zone.depth)
            {
                return z;
            }
        }
        return -1;
    };

    const std::size_t n = position.size();
    std::vector<int>& order = plan.order;
    order.reserve(n + n / 8);
    std::vector<std::pair<int, int>> spawns;  // (source particle, zone)
    for (std::size_t s = 0; s < n; ++s)
    {
        const Vector& x = position[s];
        const int kind = kindOf[s];
        bool keep = true;
        if (kind == inletKind)
        {
            const int z = zoneNear(x, OpenBoundaryType::inlet);
            if (z < 0 || zones_[static_cast<std::size_t>(z)].distance(x) <= 0)
            {
                kindOf[s] = fluidKind;
                if (z >= 0)
                {
                    totals_.massCrossed[static_cast<std::size_t>(z)] += mass[s];
                    spawns.emplace_back(static_cast<int>(s), z);
                }
            }
        }
        else if (kind == fluidKind)
        {
            for (int z = 0; z < nZones; ++z)
            {
                const OpenBoundaryZone& zone = zones_[static_cast<std::size_t>(z)];
                const double d = zone.distance(x);
                if (!(d > 0 && d <= 2 * zone.depth && zone.acrossSection(x, tolerance_)))
                {
                    continue;
                }
                if (zone.type == OpenBoundaryType::outlet)
                {
                    kindOf[s] = outletKind;
                    totals_.massCrossed[static_cast<std::size_t>(z)] += mass[s];
                }
                else if (d > 0.5 * zone.depth)
                {
                    // Fluid pushed deep into an inlet buffer would overlap it.
                    // Shallower intrusions, a fraction of a spacing (the
                    // nearest fluid row of a diagonal inlet sits 0.35 dp
                    // from its plane), stay fluid and are pushed back.
                    keep = false;
                    totals_.massCrossed[static_cast<std::size_t>(z)] -= mass[s];
                    ++totals_.removed[static_cast<std::size_t>(z)];
                }
                break;
            }
        }
        else if (kind == outletKind)
        {
            const int z = zoneNear(x, OpenBoundaryType::outlet);
            const double d = z >= 0 ? zones_[static_cast<std::size_t>(z)].distance(x) : 0;
            if (z < 0 || d > zones_[static_cast<std::size_t>(z)].depth)
            {
                keep = false;  // left through the far end (or sideways)
                if (z >= 0)
                {
                    ++totals_.removed[static_cast<std::size_t>(z)];
                }
            }
            else if (d <= 0)
            {
                kindOf[s] = fluidKind;  // came back into the domain
                totals_.massCrossed[static_cast<std::size_t>(z)] -= mass[s];
            }
        }
        if (keep)
        {
            order.push_back(static_cast<int>(s));
        }
    }
    plan.kindsChange = kindOf != kindIn;
    if (spawns.empty() && order.size() == n)
    {
        return plan;
    }
    plan.reorders = true;
    plan.kindsChange = true;
    plan.firstSpawn = order.size();
    std::vector<int> kindAfter(order.size() + spawns.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        kindAfter[k] = kindOf[static_cast<std::size_t>(order[k])];
    }
    for (std::size_t k = 0; k < spawns.size(); ++k)
    {
        const OpenBoundaryZone& zone = zones_[static_cast<std::size_t>(spawns[k].second)];
        order.push_back(spawns[k].first);
        kindAfter[plan.firstSpawn + k] = inletKind;
        plan.shift.push_back(zone.depth * zone.normal);
        ++totals_.created[static_cast<std::size_t>(spawns[k].second)];
    }
    plan.kind = std::move(kindAfter);
    return plan;
}

} // namespace sph
