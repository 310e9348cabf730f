#include "generation/ParticleGenerator.H"
#include "OpenBoundaries.H"
#include "ParticleKind.H"
#include "generation/BufferZoneShape.H"
#include "generation/LatticeJitter.H"
#include "TaitEquationOfState.H"
#include "error.H"
#include "geometry/BoxShape.H"
#include "geometry/SubtractionShape.H"
#include "numberFormat.H"
#include "generation/shapeFromDict.H"

#include <array>
#include <cmath>
#include <iomanip>
#include <unordered_map>

namespace sph
{

static const char* const axisNames[3] = {"x", "y", "z"};

static std::string str(const Vector& v)
{
    return "(" + formatScalar(v.x, 6) + " " + formatScalar(v.y, 6) + " " + formatScalar(v.z, 6) + ")";
}

ParticleGenerator::ParticleGenerator(const Dictionary& dict, const PhaseProperties& phases,
                                     const Dictionary* openBoundaries)
    : dict_(dict), phases_(phases)
{
    dims_ = dict.getCheck<int>("dimensions", [](const int& d) { return d == 2 || d == 3; }, "2 or 3");
    dp_ = dict.getCheck<double>("dp", [](const double& v) { return v > 0 && std::isfinite(v); }, "positive");
    if (dict.found("h0") && dict.found("hByDp"))
    {
        dict.fatal("h0", "Give either h0 or hByDp, not both");
    }
    h0_ = dict.found("h0")
        ? dict.getCheck<double>("h0", [](const double& v) { return v > 0; }, "positive")
        : dp_ * dict.getCheckOrDefault<double>("hByDp", 1.3, [](const double& v) { return v > 0; }, "positive");
    readDomain(dict);

    const Dictionary& fluid = dict.subDict("fluid");
    for (const auto& e : fluid.entries())
    {
        regions_.push_back(readRegion(fluid.subDict(e.keyword()), e.keyword(), false));
    }
    if (regions_.empty())
    {
        dict.fatal("fluid", "Dictionary 'fluid' defines no region");
    }
    if (const Dictionary* walls = dict.findDict("walls"))
    {
        for (const auto& e : walls->entries())
        {
            regions_.push_back(readRegion(walls->subDict(e.keyword()), e.keyword(), true));
        }
    }
    if (openBoundaries)
    {
        readOpenBoundaries(*openBoundaries);
    }
}

// Each zone's buffer as a region (kind inlet or outlet, the zone's phase,
// its U, p and rho), which may lie outside the domain box like a wall.
void ParticleGenerator::readOpenBoundaries(const Dictionary& dict)
{
    const double support = 2;  // both kernels: W vanishes beyond 2h
    const OpenBoundarySet set = sph::readOpenBoundaries(dict, dims_, dp_, support * h0_, phases_.names());
    dict.markUsed("transferInterval");  // the solver's
    for (std::size_t z = 0; z < set.size(); ++z)
    {
        const OpenBoundaryZone& zone = set.zones[z];
        Region r;
        r.name = set.names[z];
        r.dict = set.dicts[z];
        r.wall = true;
        r.shape = std::make_shared<BufferZoneShape>(zone, dp_);
        r.phase = zone.phase;
        r.U = std::make_shared<VectorInitialValue>(*r.dict, "U", Vector());
        r.p = std::make_shared<ScalarInitialValue>(*r.dict, "p",
                                                   zone.type == OpenBoundaryType::outlet ? zone.pressure : 0.0);
        if (r.dict->found("rho"))
        {
            r.rho = std::make_shared<ScalarInitialValue>(*r.dict, "rho", 0.0);
        }
        r.kind = static_cast<int>(zone.type == OpenBoundaryType::inlet ? ParticleKind::inlet : ParticleKind::outlet);
        regions_.push_back(std::move(r));
    }
}

void ParticleGenerator::readDomain(const Dictionary& dict)
{
    const Dictionary& d = dict.subDict("domain");
    domain_.min = d.get<Vector>("min");
    domain_.max = d.get<Vector>("max");
    if (dims_ == 2)
    {
        domain_.min.z = domain_.max.z = 0;
    }
    for (int a = 0; a < dims_; ++a)
    {
        if (!(domain_.max[a] > domain_.min[a]))
        {
            d.fatal("max", std::string("Domain max must exceed min in ") + axisNames[a] + ": min "
                               + str(domain_.min) + ", max " + str(domain_.max));
        }
    }
    for (const auto& axis : d.getOrDefault<std::vector<std::string>>("periodic", {}))
    {
        int a = -1;
        for (int i = 0; i < dims_; ++i)
        {
            if (axis == axisNames[i])
            {
                a = i;
            }
        }
        if (a < 0)
        {
            d.fatal("periodic", "Unknown periodic direction '" + axis + "'; valid: x y" + (dims_ == 3 ? " z" : ""));
        }
        const double L = domain_.max[a] - domain_.min[a];
        const double n = L / dp_;
        const long nRound = std::lround(n);
        if (nRound < 1 || std::abs(n - static_cast<double>(nRound)) > 1e-6 * std::max(1.0, n))
        {
            const long lo = std::max(1L, static_cast<long>(std::floor(n))), hi = static_cast<long>(std::ceil(n));
            d.fatal("periodic", std::string("The domain length ") + formatScalar(L) + " in the periodic direction "
                                    + axisNames[a] + " is not a whole number of dp = " + formatScalar(dp_) + " ("
                                    + formatScalar(n, 8) + " spacings). Use dp = " + formatScalar(L / static_cast<double>(hi), 10)
                                    + " or " + formatScalar(L / static_cast<double>(lo), 10) + ", or change the domain.");
        }
        periodic_[static_cast<std::size_t>(a)] = true;
        nPeriodic_[static_cast<std::size_t>(a)] = nRound;
    }
}

ParticleGenerator::Region ParticleGenerator::readRegion(const Dictionary& d, const std::string& name, bool wall) const
{
    Region r;
    r.name = name;
    r.dict = &d;
    r.wall = wall;
    if (wall)
    {
        const bool hasShape = d.found("shape"), hasLayers = d.found("layers");
        if (hasShape == hasLayers)
        {
            d.fatal(hasShape ? "layers" : "shape",
                    "Wall region '" + name + "' needs either a 'shape' or 'layers' (with 'sides'), and not both");
        }
        r.shape = hasShape ? shapeFromDict(d.subDict("shape"), dims_) : wallLayers(d);
    }
    else
    {
        r.shape = shapeFromDict(d.subDict("shape"), dims_);
        // Below half a spacing each point stays inside its own lattice cell,
        // so no two meet and none leaves the domain box.
        r.jitter = d.getCheckOrDefault<double>(
            "jitter", 0, [](const double& v) { return v >= 0 && v < 0.5; }, "in [0, 0.5) (a fraction of dp)");
    }
    if (wall && d.found("jitter"))
    {
        d.fatal("jitter", "Wall region '" + name + "' cannot be jittered: walls stay on the lattice");
    }
    readPhase(d, r);
    r.U = std::make_shared<VectorInitialValue>(d, "U", Vector());
    r.p = std::make_shared<ScalarInitialValue>(d, "p", 0.0);
    if (d.found("rho"))
    {
        r.rho = std::make_shared<ScalarInitialValue>(d, "rho", 0.0);
    }
    r.kind = static_cast<int>(!wall ? ParticleKind::fluid
                                    : (r.U->given() ? ParticleKind::movingWall : ParticleKind::wall));
    return r;
}

void ParticleGenerator::readPhase(const Dictionary& d, Region& r) const
{
    const auto checkName = [&](const Dictionary& where, const std::string& key, const std::string& phase) {
        const int i = phases_.index(phase);
        if (i < 0)
        {
            std::string valid;
            for (const auto& n : phases_.names())
            {
                valid += " " + n;
            }
            where.fatal(key, "Unknown phase '" + phase + "' in region '" + r.name
                                 + "'; the phases of constant/phaseProperties are:" + valid);
        }
        return i;
    };
    if (!d.found("phase"))
    {
        if (!r.wall)
        {
            d.lookupEntry("phase");  // the standard "undefined keyword" error
        }
        r.phase = 0;  // walls default to the first phase
        return;
    }
    if (const Dictionary* rules = d.findDict("phase"))
    {
        // phase { heavy "y > 1 - 0.15*sin(2*pi*x)"; light "1"; }: first true rule wins
        for (const auto& e : rules->entries())
        {
            const int i = checkName(*rules, e.keyword(), e.keyword());
            r.phaseRules.emplace_back(i, expressionFromEntry(*rules, e.keyword(), 1));
        }
        if (r.phaseRules.empty())
        {
            d.fatal("phase", "Phase rules of region '" + r.name + "' are empty");
        }
        return;
    }
    r.phase = checkName(d, "phase", d.get<std::string>("phase"));
}

ShapePtr ParticleGenerator::wallLayers(const Dictionary& d) const
{
    const int layers = d.getCheck<int>("layers", [](const int& n) { return n > 0; }, "a positive integer");
    const double t = layers * dp_;
    const std::vector<std::string> valid{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax", "all"};
    Vector lo = domain_.min, hi = domain_.max;
    for (const auto& side : d.get<std::vector<std::string>>("sides"))
    {
        std::size_t s = 0;
        while (s < valid.size() && valid[s] != side)
        {
            ++s;
        }
        if (s == valid.size() || (s >= 4 && s < 6 && dims_ == 2))
        {
            d.fatal("sides", "Unknown wall side '" + side + "'; valid: xMin xMax yMin yMax"
                                 + std::string(dims_ == 3 ? " zMin zMax" : "") + " all");
        }
        for (int a = 0; a < dims_; ++a)
        {
            const bool thisAxis = s == 6 || static_cast<int>(s / 2) == a;
            if (!thisAxis)
            {
                continue;
            }
            if (periodic_[static_cast<std::size_t>(a)])
            {
                if (s == 6)
                {
                    continue;  // "all" means every non-periodic side
                }
                d.fatal("sides", "Wall side '" + side + "' lies across the periodic direction " + axisNames[a]);
            }
            if (s == 6 || s % 2 == 0)
            {
                lo[a] = domain_.min[a] - t;
            }
            if (s == 6 || s % 2 == 1)
            {
                hi[a] = domain_.max[a] + t;
            }
        }
    }
    // The thickened box less the domain: N layers on each chosen side, corners included.
    auto outer = std::make_shared<BoxShape>(lo, hi, dims_);
    auto inner = std::make_shared<BoxShape>(domain_.min, domain_.max, dims_);
    return std::make_shared<SubtractionShape>(outer, std::vector<ShapePtr>{inner});
}

int ParticleGenerator::phaseAt(const Region& r, const Vector& x) const
{
    if (r.phase >= 0)
    {
        return r.phase;
    }
    for (const auto& rule : r.phaseRules)
    {
        if (rule.second->value(x, 0) != 0)
        {
            return rule.first;
        }
    }
    r.dict->fatal("phase", "No phase rule of region '" + r.name + "' holds at " + str(x)
                               + "; end the rules with a catch-all such as: lastPhase \"1\";");
}

ParticleFields ParticleGenerator::generate()
{
    const Lattice lattice(domain_.min, dp_, dims_);
    std::unordered_map<LatticeIndex, std::size_t, LatticeIndexHash> owner;
    std::vector<std::pair<std::size_t, LatticeIndex>> points;  // (region, index)

    for (std::size_t r = 0; r < regions_.size(); ++r)
    {
        Region& reg = regions_[r];
        std::array<long, 3> lo{}, hi{};
        lattice.range(reg.shape->bounds(), lo, hi);
        for (int a = 0; a < 3; ++a)
        {
            if (periodic_[static_cast<std::size_t>(a)])
            {
                // Periodic images are not particles: keep one period.
                lo[static_cast<std::size_t>(a)] = std::max(lo[static_cast<std::size_t>(a)], 0L);
                hi[static_cast<std::size_t>(a)] = std::min(hi[static_cast<std::size_t>(a)], nPeriodic_[static_cast<std::size_t>(a)] - 1);
            }
        }
        for (long k = lo[2]; k <= hi[2]; ++k)
        {
            for (long j = lo[1]; j <= hi[1]; ++j)
            {
                for (long i = lo[0]; i <= hi[0]; ++i)
                {
                    const LatticeIndex n{i, j, k};
                    const Vector x = lattice.point(n);
                    if (!reg.shape->inside(x))
                    {
                        continue;
                    }
                    if (!reg.wall && !domain_.contains(x, 1e-9 * dp_))
                    {
                        reg.dict->fatal("shape", "Fluid region '" + reg.name + "' reaches outside the domain box "
                                                     + str(domain_.min) + " - " + str(domain_.max) + " at "
                                                     + str(x));
                    }
                    const auto ins = owner.emplace(n, r);
                    if (!ins.second)
                    {
                        reg.dict->fatal(reg.wall ? (reg.dict->found("shape") ? "shape" : "layers") : "shape",
                                        "Regions '" + regions_[ins.first->second].name + "' and '" + reg.name
                                            + "' overlap: the lattice point " + str(x)
                                            + " belongs to both. Subtract one shape from the other"
                                              " (type subtraction).");
                    }
                    points.emplace_back(r, n);
                    ++reg.count;
                }
            }
        }
        if (reg.count == 0)
        {
            reg.dict->fatal(reg.dict->found("shape") ? "shape" : "layers",
                            "Region '" + reg.name + "' holds no particle at dp = " + formatScalar(dp_)
                                + " (shape smaller than a spacing, or outside the lattice)");
        }
    }

    ParticleFields f;
    f.phaseNames = phases_.names();
    f.reserve(points.size());
    const double volume = std::pow(dp_, dims_);
    for (const auto& pt : points)
    {
        const Region& reg = regions_[pt.first];
        Vector x = lattice.point(pt.second);
        if (reg.jitter > 0)
        {
            x += (reg.jitter * dp_) * latticeJitter(pt.second, dims_);
        }
        const int ph = phaseAt(reg, x);
        const Phase& phase = phases_[static_cast<std::size_t>(ph)];
        const double p = (*reg.p)(x);
        double rho = phase.rho0;
        if (reg.rho)
        {
            rho = (*reg.rho)(x);
        }
        else if (p != 0)
        {
            if (phase.B <= 0)
            {
                reg.dict->fatal("p", "Phase '" + phase.name + "' needs c0 in constant/phaseProperties to turn the "
                                         "initial pressure of region '" + reg.name + "' into a density (or give rho)");
            }
            // The solver's equation of state (PhaseProperties), so the start is at rest.
            const TaitEquationOfState eos(phase.rho0, phase.gamma, phase.B);
            if (p <= -eos.B)
            {
                reg.dict->fatal("p", "Initial pressure " + formatScalar(p) + " at " + str(x)
                                         + " is below -B of the Tait equation: no density carries it");
            }
            rho = eos.density(p);
        }
        if (!(rho > 0) || !std::isfinite(rho))
        {
            reg.dict->fatal(reg.rho ? "rho" : "p", "Initial density " + formatScalar(rho) + " at " + str(x)
                                                       + " in region '" + reg.name + "' is not positive");
        }
        f.append(x, (*reg.U)(x), rho, p, phase.rho0 * volume, h0_, ph, reg.kind);
    }
    return f;
}

void ParticleGenerator::printSummary(std::ostream& os, const ParticleFields& f) const
{
    os << "Lattice: " << dims_ << "-D, dp = " << dp_ << ", h0 = " << h0_ << " (h0/dp = " << h0_ / dp_ << ")\n"
       << "Domain : " << str(domain_.min) << " - " << str(domain_.max);
    for (int a = 0; a < dims_; ++a)
    {
        if (periodic_[static_cast<std::size_t>(a)])
        {
            os << ", periodic in " << axisNames[a] << " (" << nPeriodic_[static_cast<std::size_t>(a)] << " spacings)";
        }
    }
    os << "\n\nRegions:\n";
    for (const auto& r : regions_)
    {
        os << "    " << std::left << std::setw(20) << r.name << std::setw(12) << kindName(static_cast<ParticleKind>(r.kind))
           << std::right << std::setw(12) << r.count;
        if (r.jitter > 0)
        {
            os << "   (jittered by up to " << r.jitter << " dp)";
        }
        os << '\n';
    }
    os << "\nParticles by kind:\n";
    const auto byKind = f.countByKind();
    for (int k = 0; k < nParticleKinds; ++k)
    {
        if (byKind[static_cast<std::size_t>(k)])
        {
            os << "    " << std::left << std::setw(20) << kindName(static_cast<ParticleKind>(k)) << std::right
               << std::setw(12) << byKind[static_cast<std::size_t>(k)] << '\n';
        }
    }
    // Every phase's particles of each kind present (walls take a phase too:
    // their density and equation of state).
    std::vector<std::array<std::size_t, nParticleKinds>> byPhase(f.phaseNames.size());
    for (auto& counts : byPhase)
    {
        counts.fill(0);
    }
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        ++byPhase[static_cast<std::size_t>(f.phase[i])][static_cast<std::size_t>(f.kind[i])];
    }
    os << "\nParticles by phase: " << std::right;
    for (int k = 0; k < nParticleKinds; ++k)
    {
        if (byKind[static_cast<std::size_t>(k)])
        {
            os << std::setw(12) << kindName(static_cast<ParticleKind>(k));
        }
    }
    os << '\n';
    for (std::size_t i = 0; i < byPhase.size(); ++i)
    {
        os << "    " << std::left << std::setw(16) << f.phaseNames[i] << std::right;
        for (int k = 0; k < nParticleKinds; ++k)
        {
            if (byKind[static_cast<std::size_t>(k)])
            {
                os << std::setw(12) << byPhase[i][static_cast<std::size_t>(k)];
            }
        }
        os << "   (rho0 " << phases_[i].rho0 << ")\n";
    }
    BoundBox bb;
    for (const auto& x : f.position)
    {
        bb.add(x);
    }
    os << "\nBounding box of the particles: " << str(bb.min) << " - " << str(bb.max) << '\n'
       << "Total particles: " << f.size() << "\n\n";
}

Dictionary ParticleGenerator::domainDict(const ParticleFields& f) const
{
    Dictionary d("domain");
    d.set("dimensions", std::to_string(dims_));
    d.set("dp", formatScalar(dp_));
    d.set("h0", formatScalar(h0_));
    d.set("min", "(" + formatScalar(domain_.min.x) + " " + formatScalar(domain_.min.y) + " " + formatScalar(domain_.min.z) + ")");
    d.set("max", "(" + formatScalar(domain_.max.x) + " " + formatScalar(domain_.max.y) + " " + formatScalar(domain_.max.z) + ")");
    std::string periodic = "(";
    for (int a = 0; a < dims_; ++a)
    {
        if (periodic_[static_cast<std::size_t>(a)])
        {
            periodic += std::string(periodic.size() > 1 ? " " : "") + axisNames[a];
        }
    }
    d.set("periodic", periodic + ")");
    d.set("nParticles", std::to_string(f.size()));
    return d;
}

} // namespace sph
