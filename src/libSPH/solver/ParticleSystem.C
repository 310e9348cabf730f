#include "ParticleSystem.H"
#include "ParticleKind.H"
#include "SPHSystem.H"
#include "TaitEquationOfState.H"
#include "TimeSchemeUpdates.H"
#include "error.H"
#include "numberFormat.H"
#ifdef SPH_HAVE_CUDA
#include "CudaSystem.H"
#endif

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

static const char* const verletPrevU = "UPrev";
static const char* const verletPrevRho = "rhoPrev";

const std::vector<std::string>& deviceNames()
{
    static const std::vector<std::string> names{"cpu", "cuda", "auto"};
    return names;
}

DeviceChoice deviceFromName(const std::string& name)
{
    if (name == "cpu") return DeviceChoice::cpu;
    if (name == "cuda") return DeviceChoice::cuda;
    if (name == "auto") return DeviceChoice::automatic;
    throw FatalError("Unknown device '" + name + "'; valid devices: cpu cuda auto");
}

std::unique_ptr<ParticleSystem> makeParticleSystem(ParticleFields fields, const SolverSettings& settings,
                                                   DeviceChoice device)
{
#ifdef SPH_HAVE_CUDA
    std::string why;
    if (device != DeviceChoice::cpu && cudaDevicePresent(&why))
    {
        return makeCudaSystem(std::move(fields), settings);
    }
    if (device == DeviceChoice::cuda)
    {
        throw FatalError("device cuda: " + why + ". Use -device cpu (or device auto in system/controlDict).");
    }
#else
    if (device == DeviceChoice::cuda)
    {
        throw FatalError("device cuda: this build has no CUDA backend (nvcc was not found when it was built). "
                         "Use -device cpu, or build again with nvcc on PATH.");
    }
#endif
    return std::make_unique<SPHSystem>(std::move(fields), settings);
}

SystemBounds prepareParticles(ParticleFields& f, const SolverSettings& settings)
{
    f.checkSizes();
    if (f.size() == 0)
    {
        throw FatalError("The case holds no particles");
    }
    if (f.phaseNames != settings.phaseNames)
    {
        std::string a, b;
        for (const auto& n : f.phaseNames) a += " " + n;
        for (const auto& n : settings.phaseNames) b += " " + n;
        throw FatalError("The particles' phases (" + a + " ) differ from constant/phaseProperties (" + b
                         + " ): generate the particles again with sphParticles");
    }
    if (settings.openBoundaries.empty())
    {
        const auto byKind = f.countByKind();
        if (byKind[static_cast<std::size_t>(ParticleKind::inlet)] || byKind[static_cast<std::size_t>(ParticleKind::outlet)])
        {
            throw FatalError("The particles hold inlet or outlet buffers but the case has no constant/openBoundaries: "
                             "restore it, or generate the particles again with sphParticles");
        }
    }
    SystemBounds bounds;
    bounds.hMax = *std::max_element(f.h.begin(), f.h.end());
    bounds.hMin = *std::min_element(f.h.begin(), f.h.end());
    if (settings.variableSmoothingLength && !(settings.h0 > 0))
    {
        throw FatalError("The variable smoothing length needs h0 > 0 (constant/domain), got " + formatScalar(settings.h0));
    }
    double rhoMin = 1e300;
    for (int i = 0; i < settings.phases.n; ++i)
    {
        bounds.nuMax = std::max(bounds.nuMax, settings.phases[i].mu / settings.phases[i].rho0);
        rhoMin = std::min(rhoMin, settings.phases[i].rho0);
    }
    bounds.capillary = settings.surfaceTension ? settings.surfaceTensionSigma / rhoMin : 0;
    // Particles may travel half the initial extent beyond it before a run is
    // stopped as broken (periodic directions wrap instead).
    Vector lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (const Vector& x : f.position)
    {
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = std::min(lo[a], x[a]);
            hi[a] = std::max(hi[a], x[a]);
        }
    }
    // The open boundaries' buffers (an outlet's may start empty).
    for (const OpenBoundaryZone& z : settings.openBoundaries)
    {
        for (const double a : {-z.halfWidth1, z.halfWidth1})
        {
            for (const double b : {-z.halfWidth2, z.halfWidth2})
            {
                for (const double c : {0.0, z.depth})
                {
                    const Vector x = z.origin + a * z.tangent1 + b * z.tangent2 + c * z.normal;
                    for (int k = 0; k < settings.dimensions; ++k)
                    {
                        lo[k] = std::min(lo[k], x[k]);
                        hi[k] = std::max(hi[k], x[k]);
                    }
                }
            }
        }
    }
    for (int a = 0; a < 3; ++a)
    {
        const double margin = std::max(0.5 * (hi[a] - lo[a]), 10 * bounds.hMax);
        bounds.allowedMin[a] = lo[a] - margin;
        bounds.allowedMax[a] = hi[a] + margin;
    }
    if (settings.timeScheme == TimeScheme::verlet)
    {
        // Verlet steps from the previous level; a fresh start has none yet.
        if (!f.extraVectors.count(verletPrevU))
        {
            f.extraVectors[verletPrevU] = f.U;
        }
        if (!f.extraScalars.count(verletPrevRho))
        {
            f.extraScalars[verletPrevRho] = f.rho;
        }
    }
    for (auto& x : f.position)
    {
        x = settings.periodic.wrap(x);
    }
    return bounds;
}

const char* verletPreviousVelocityName() { return verletPrevU; }
const char* verletPreviousDensityName() { return verletPrevRho; }

double searchRadiusFor(const SolverSettings& settings, double support, double hMax)
{
    const double h = settings.variableSmoothingLength ? std::max(hMax, settings.h0) : hMax;
    double radius = (1 + settings.neighbourListSkin) * support * h;
    // A period of fewer than 2.5 slack radii keeps what slack it can: the
    // walk needs five half-radius cells per period, the support is what
    // must fit.
    const PeriodicBox& box = settings.periodic;
    for (int a = 0; a < settings.dimensions; ++a)
    {
        if (box.periodic[a])
        {
            radius = std::min(radius, std::max(support * h, (1 - 1e-12) * (box.max[a] - box.min[a]) / 2.5));
        }
    }
    return radius;
}

double combineStepLimits(const TimeStepLimits& limits, double dtForce, double dtAcoustic, double hMin,
                         const SystemBounds& bounds, std::string& limitedBy, double* viscousLimit)
{
    const double h = hMin > 0 ? hMin : bounds.hMin;
    const double dtViscous = bounds.nuMax > 0 && h > 0 ? viscousStepLimit(h, bounds.nuMax) : 0;
    if (viscousLimit)
    {
        *viscousLimit = dtViscous;
    }
    if (!limits.adjust)
    {
        limitedBy = "fixed";
        return limits.fixedDeltaT;
    }
    // Monaghan's force and acoustic limits (as DualSPHysics takes them), the
    // viscous diffusion limit of Morris et al. 1997.
    double dt = limits.maxCo * dtAcoustic;
    limitedBy = "acoustic";
    if (limits.maxCo * dtForce < dt)
    {
        dt = limits.maxCo * dtForce;
        limitedBy = "force";
    }
    if (dtViscous > 0)
    {
        if (dtViscous < dt)
        {
            dt = dtViscous;
            limitedBy = "viscous";
        }
    }
    if (bounds.capillary > 0)
    {
        // Brackbill et al. 1992: capillary waves resolved, dt <= 0.25 sqrt(rho h^3 / (2 pi sigma)).
        const double dtCapillary = 0.25 * std::sqrt(hMin * hMin * hMin / (2 * M_PI * bounds.capillary));
        if (dtCapillary < dt)
        {
            dt = dtCapillary;
            limitedBy = "capillary";
        }
    }
    if (limits.maxDeltaT < dt)
    {
        dt = limits.maxDeltaT;
        limitedBy = "maxDeltaT";
    }
    return dt;
}

StepReport adjustedStep(double dt, const std::string& limitedBy, const std::function<double(double)>& adjust,
                        double viscousLimit)
{
    StepReport report;
    report.limitedBy = limitedBy;
    report.viscousLimit = viscousLimit;
    const double adjusted = adjust(dt);
    if (adjusted < 0.99 * dt)
    {
        // Only a real shortening is named: spreading steps evenly trims each by far less.
        report.limitedBy = "write time";
    }
    report.deltaT = std::min(dt, adjusted);
    return report;
}

ParticleFields withPressureFromDensity(ParticleFields out, const SolverSettings& settings)
{
    const PhaseTable& phases = settings.phases;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        const PhaseConstants& ph = phases[out.phase[i]];
        out.p[i] = TaitEquationOfState(ph.rho0, ph.gamma, ph.B).pressure(out.rho[i]);
    }
    return out;
}

static std::string str(const Vector& v)
{
    return "(" + formatScalar(v.x, 8) + " " + formatScalar(v.y, 8) + " " + formatScalar(v.z, 8) + ")";
}

std::string stepLimitingParticleMessage(const ParticleFields& f, const std::vector<double>& h,
                                        const std::vector<Vector>& ace, const std::vector<double>& c,
                                        const std::vector<double>& sigma)
{
    std::size_t worst = f.size();
    double smallest = std::numeric_limits<double>::max();
    bool byForce = false;
    for (std::size_t s = 0; s < f.size(); ++s)
    {
        if (f.kind[s] != static_cast<int>(ParticleKind::fluid))
        {
            continue;
        }
        const StepLimits l = particleStepLimits(h[s], ace[s], c[s], sigma[s]);
        if (std::min(l.force, l.acoustic) < smallest)
        {
            smallest = std::min(l.force, l.acoustic);
            byForce = l.force < l.acoustic;
            worst = s;
        }
    }
    if (worst == f.size())
    {
        return "No fluid particle limits the step.";
    }
    const std::string what = byForce
        ? "its acceleration " + str(ace[worst]) + " (|a| " + formatScalar(mag(ace[worst]), 6)
            + " m/s^2) sets the force limit sqrt(h/|a|) = " + formatScalar(smallest, 6) + " s"
        : "its sound speed " + formatScalar(c[worst], 6) + " m/s and pair speed max_j h|u_ij . r_ij|/(r_ij^2 + eta^2) "
            + formatScalar(sigma[worst], 6) + " m/s set the acoustic limit h/(c + sigma) = " + formatScalar(smallest, 6)
            + " s";
    return "Particle " + std::to_string(worst) + " (fluid, phase " + f.phaseNames[static_cast<std::size_t>(f.phase[worst])]
        + ", at " + str(f.position[worst]) + ", h " + formatScalar(h[worst], 6) + "): " + what
        + " (before maxCo).";
}

std::string badParticleMessage(const ParticleFields& start, const SolverSettings&, std::size_t s, const Vector& x,
                               const Vector& u, double rho, const SystemBounds& bounds)
{
    std::string what;
    if (!(std::isfinite(rho) && rho > 0))
    {
        what = "density " + formatScalar(rho);
    }
    else if (!(std::isfinite(u.x) && std::isfinite(u.y) && std::isfinite(u.z)))
    {
        what = "velocity " + str(u);
    }
    else if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)))
    {
        what = "position " + str(x);
    }
    else
    {
        what = "position " + str(x) + ", outside the box " + str(bounds.allowedMin) + " - " + str(bounds.allowedMax)
            + " it may reach";
    }
    return "Particle " + std::to_string(s) + " (" + kindName(static_cast<ParticleKind>(start.kind[s])) + ", phase "
        + start.phaseNames[static_cast<std::size_t>(start.phase[s])] + ", at " + str(start.position[s])
        + " at the start of the step) has " + what + " after the step. Reduce maxCo or deltaT, or check the set-up.";
}

} // namespace sph
