#include "SPHSystem.H"
#include "ParticleKind.H"
#include "ParticleShifting.H"
#include "TaitEquationOfState.H"
#include "VariableSmoothingLength.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

static const char* const verletPrevU = "UPrev";
static const char* const verletPrevRho = "rhoPrev";

static std::string str(const Vector& v)
{
    return "(" + formatScalar(v.x, 8) + " " + formatScalar(v.y, 8) + " " + formatScalar(v.z, 8) + ")";
}

SPHSystem::SPHSystem(ParticleFields fields, const SolverSettings& settings)
    : settings_(settings), f_(std::move(fields)), evaluator_(makeRateEvaluator(settings.features))
{
    f_.checkSizes();
    if (f_.size() == 0)
    {
        throw FatalError("The case holds no particles");
    }
    if (f_.phaseNames != settings_.phaseNames)
    {
        std::string a, b;
        for (const auto& n : f_.phaseNames) a += " " + n;
        for (const auto& n : settings_.phaseNames) b += " " + n;
        throw FatalError("The particles' phases (" + a + " ) differ from constant/phaseProperties (" + b
                         + " ): generate the particles again with sphParticles");
    }
    hMax_ = *std::max_element(f_.h.begin(), f_.h.end());
    if (settings_.variableSmoothingLength && !(settings_.h0 > 0))
    {
        throw FatalError("The variable smoothing length needs h0 > 0 (constant/domain), got " + formatScalar(settings_.h0));
    }
    for (int i = 0; i < settings_.phases.n; ++i)
    {
        nuMax_ = std::max(nuMax_, settings_.phases[i].mu / settings_.phases[i].rho0);
    }
    // Particles may travel half the initial extent beyond it before a run is
    // stopped as broken (periodic directions wrap instead).
    Vector lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (const Vector& x : f_.position)
    {
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = std::min(lo[a], x[a]);
            hi[a] = std::max(hi[a], x[a]);
        }
    }
    for (int a = 0; a < 3; ++a)
    {
        const double margin = std::max(0.5 * (hi[a] - lo[a]), 10 * hMax_);
        allowedMin_[a] = lo[a] - margin;
        allowedMax_[a] = hi[a] + margin;
    }
    if (settings_.timeScheme == TimeScheme::verlet)
    {
        // Verlet steps from the previous level; a fresh start has none yet.
        if (!f_.extraVectors.count(verletPrevU))
        {
            f_.extraVectors[verletPrevU] = f_.U;
        }
        if (!f_.extraScalars.count(verletPrevRho))
        {
            f_.extraScalars[verletPrevRho] = f_.rho;
        }
    }
    for (auto& x : f_.position)
    {
        x = settings_.periodic.wrap(x);
    }
    const std::size_t n = f_.size();
    p_.resize(n);
    c_.resize(n);
    uViscous_.resize(n);
    ace_.resize(n);
    arho_.resize(n);
    sigma_.resize(n);
}

double SPHSystem::searchRadius() const
{
    // h_var: the pilot density needs h0, and h may grow a little in a step;
    // 5 % slack spares a second cell build in most steps.
    return settings_.variableSmoothingLength ? 1.05 * evaluator_->support() * std::max(hMax_, settings_.h0)
                                             : evaluator_->support() * hMax_;
}

void SPHSystem::evaluate(const std::vector<Vector>& x, const std::vector<Vector>& u, std::vector<double>& rho)
{
    const int n = static_cast<int>(f_.size());
    // Right after reorderByCell the cells already describe these positions.
    if (!(cellsMatchPositions_ && &x == &f_.position))
    {
        cellRadius_ = searchRadius();
        cells_.build(x, cellRadius_, settings_.periodic, settings_.dimensions);
    }
    cellsMatchPositions_ = false;
    const PhaseTable& phases = settings_.phases;

#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const PhaseConstants& ph = phases[f_.phase[static_cast<std::size_t>(i)]];
        const TaitEquationOfState eos(ph.rho0, ph.gamma, ph.B);
        p_[static_cast<std::size_t>(i)] = eos.pressure(rho[static_cast<std::size_t>(i)]);
        c_[static_cast<std::size_t>(i)] = eos.soundSpeed(rho[static_cast<std::size_t>(i)]);
        uViscous_[static_cast<std::size_t>(i)] = u[static_cast<std::size_t>(i)];
    }

    RateInputs in;
    in.n = n;
    in.x = x.data();
    in.u = u.data();
    in.rho = rho.data();
    in.p = p_.data();
    in.c = c_.data();
    in.m = f_.mass.data();
    in.h = f_.h.data();
    in.phase = f_.phase.data();
    in.kind = f_.kind.data();
    in.uViscous = uViscous_.data();

    RateCoefficients k;
    k.bodyAcceleration = settings_.g + settings_.bodyForce;
    k.delta = settings_.densityDiffusionDelta;
    k.hMax = hMax_;

    if (settings_.features.boundary == BoundaryChoice::noSlip)
    {
        WallOutputs w{p_.data(), rho.data(), uViscous_.data()};
        evaluator_->wallState(cells_, x, in, phases, k, w);
    }
    RateOutputs out{ace_.data(), arho_.data(), sigma_.data()};
    evaluator_->rates(cells_, x, in, phases, k, out);

    const Vector body = settings_.g + settings_.bodyForce;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        if (f_.kind[static_cast<std::size_t>(i)] == static_cast<int>(ParticleKind::fluid))
        {
            ace_[static_cast<std::size_t>(i)] += body;
        }
    }
}

double SPHSystem::deltaT(const TimeStepLimits& limits, std::string& limitedBy) const
{
    if (!limits.adjust)
    {
        limitedBy = "fixed";
        return limits.fixedDeltaT;
    }
    double dtForce = std::numeric_limits<double>::max(), dtAcoustic = dtForce;
    const int n = static_cast<int>(f_.size());
#pragma omp parallel for reduction(min : dtForce, dtAcoustic) schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        if (f_.kind[s] != static_cast<int>(ParticleKind::fluid))
        {
            continue;
        }
        const double a = mag(ace_[s]);
        if (a > 0)
        {
            dtForce = std::min(dtForce, std::sqrt(f_.h[s] / a));
        }
        dtAcoustic = std::min(dtAcoustic, f_.h[s] / (c_[s] + sigma_[s]));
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
    if (nuMax_ > 0)
    {
        double hMin = *std::min_element(f_.h.begin(), f_.h.end());
        const double dtViscous = 0.125 * hMin * hMin / nuMax_;
        if (dtViscous < dt)
        {
            dt = dtViscous;
            limitedBy = "viscous";
        }
    }
    if (limits.maxDeltaT < dt)
    {
        dt = limits.maxDeltaT;
        limitedBy = "maxDeltaT";
    }
    return dt;
}

double SPHSystem::stableDeltaT(const TimeStepLimits& limits, std::string* limitedBy)
{
    evaluate(f_.position, f_.U, f_.rho);
    std::string by;
    TimeStepLimits l = limits;
    l.adjust = true;
    const double dt = deltaT(l, by);
    if (limitedBy)
    {
        *limitedBy = by;
    }
    return dt;
}

void SPHSystem::reorderByCell()
{
    cellRadius_ = searchRadius();
    cells_.build(f_.position, cellRadius_, settings_.periodic, settings_.dimensions);
    if (!cells_.isIdentity())
    {
        f_.permute(cells_.sorted());
        cells_.markReordered();
    }
    cellsMatchPositions_ = true;
}

void SPHSystem::check(const std::vector<Vector>& x, const std::vector<Vector>& u, const std::vector<double>& rho) const
{
    const int n = static_cast<int>(f_.size());
    int bad = -1;
#pragma omp parallel for reduction(max : bad) schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        bool ok = std::isfinite(rho[s]) && rho[s] > 0;
        for (int a = 0; a < 3 && ok; ++a)
        {
            ok = std::isfinite(x[s][a]) && std::isfinite(u[s][a]);
            if (ok && !settings_.periodic.periodic[static_cast<std::size_t>(a)])
            {
                ok = x[s][a] >= allowedMin_[a] && x[s][a] <= allowedMax_[a];
            }
        }
        if (!ok)
        {
            bad = std::max(bad, i);
        }
    }
    if (bad < 0)
    {
        return;
    }
    const std::size_t s = static_cast<std::size_t>(bad);
    std::string what;
    if (!(std::isfinite(rho[s]) && rho[s] > 0))
    {
        what = "density " + formatScalar(rho[s]);
    }
    else if (!(std::isfinite(u[s].x) && std::isfinite(u[s].y) && std::isfinite(u[s].z)))
    {
        what = "velocity " + str(u[s]);
    }
    else if (!(std::isfinite(x[s].x) && std::isfinite(x[s].y) && std::isfinite(x[s].z)))
    {
        what = "position " + str(x[s]);
    }
    else
    {
        what = "position " + str(x[s]) + ", outside the box " + str(allowedMin_) + " - " + str(allowedMax_)
            + " it may reach";
    }
    throw FatalError("Particle " + std::to_string(bad) + " (" + kindName(static_cast<ParticleKind>(f_.kind[s]))
                     + ", phase " + f_.phaseNames[static_cast<std::size_t>(f_.phase[s])] + ", at "
                     + str(f_.position[s]) + " at the start of the step) has " + what
                     + " after the step. Reduce maxCo or deltaT, or check the set-up.");
}

static RateInputs geometryInputs(const ParticleFields& f)
{
    RateInputs in;
    in.n = static_cast<int>(f.size());
    in.x = f.position.data();
    in.u = f.U.data();
    in.rho = f.rho.data();
    in.m = f.mass.data();
    in.h = f.h.data();
    in.phase = f.phase.data();
    in.kind = f.kind.data();
    return in;
}

static bool isFluid(int k) { return k == static_cast<int>(ParticleKind::fluid); }

void SPHSystem::updateSmoothingLength()
{
    const int n = static_cast<int>(f_.size());
    rhoHat_.resize(f_.size());
    evaluator_->pilotDensity(cells_, f_.position, geometryInputs(f_), settings_.h0, rhoHat_.data());
    double sumLog = 0;
    long nFluid = 0;
#pragma omp parallel for reduction(+ : sumLog, nFluid) schedule(static)
    for (int i = 0; i < n; ++i)
    {
        if (isFluid(f_.kind[static_cast<std::size_t>(i)]))
        {
            sumLog += std::log(rhoHat_[static_cast<std::size_t>(i)]);
            ++nFluid;
        }
    }
    if (nFluid == 0)
    {
        return;
    }
    const double logG = sumLog / static_cast<double>(nFluid);  // eq. 19
    double hMax = 0;
#pragma omp parallel for reduction(max : hMax) schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        if (isFluid(f_.kind[s]))
        {
            f_.h[s] = bandwidthFactor(settings_.smoothingLengthCoeffs, rhoHat_[s], logG) * settings_.h0;  // eq. 20
        }
        hMax = std::max(hMax, f_.h[s]);
    }
    hMax_ = hMax;
    if (evaluator_->support() * hMax_ > cellRadius_)
    {
        // h grew past the cells' slack: cells for the same positions, larger (the
        // particles are not reordered again; the loops follow the cells).
        cellRadius_ = searchRadius();
        cells_.build(f_.position, cellRadius_, settings_.periodic, settings_.dimensions);
    }
}

void SPHSystem::shiftingGradient()
{
    gradC_.resize(f_.size());
    divR_.resize(f_.size());
    const bool tangential = settings_.shiftingCoeffs.tangentialAtInterface;
    interfaceNormal_.resize(tangential ? f_.size() : 0);
    evaluator_->shiftingGradient(cells_, f_.position, geometryInputs(f_), hMax_, gradC_.data(), divR_.data(),
                                 tangential ? interfaceNormal_.data() : nullptr);
}

Vector SPHSystem::shift(std::size_t s, double dt) const
{
    if (!settings_.shifting || !isFluid(f_.kind[s]))
    {
        return Vector();
    }
    const Vector normal = interfaceNormal_.empty() ? Vector() : interfaceNormal_[s];
    return shiftingDisplacement(settings_.shiftingCoeffs, f_.h[s], mag(f_.U[s]), dt, gradC_[s], divR_[s], normal);
}

StepReport SPHSystem::step(long index, const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    reorderByCell();
    if (settings_.variableSmoothingLength)
    {
        updateSmoothingLength();
    }
    if (settings_.shifting)
    {
        shiftingGradient();
    }
    return settings_.timeScheme == TimeScheme::symplectic ? symplectic(limits, adjust) : verlet(index, limits, adjust);
}

StepReport SPHSystem::ratesAndDeltaT(const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    evaluate(f_.position, f_.U, f_.rho);
    StepReport report;
    const double dt = deltaT(limits, report.limitedBy);
    const double adjusted = adjust(dt);
    if (adjusted < 0.99 * dt)
    {
        // Only a real shortening is named: spreading steps evenly trims each by far less.
        report.limitedBy = "write time";
    }
    report.deltaT = std::min(dt, adjusted);
    return report;
}

StepReport SPHSystem::symplectic(const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    const int n = static_cast<int>(f_.size());
    const bool dynamicWalls = settings_.features.boundary == BoundaryChoice::dynamic;
    const StepReport report = ratesAndDeltaT(limits, adjust);
    const double dt = report.deltaT;

    // Predictor: half a step with the rates at n.
    xHalf_.resize(f_.size());
    uHalf_.resize(f_.size());
    rhoHalf_.resize(f_.size());
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const bool fluid = isFluid(f_.kind[s]);
        uHalf_[s] = fluid ? f_.U[s] + half * ace_[s] : f_.U[s];
        rhoHalf_[s] = (fluid || dynamicWalls) ? f_.rho[s] + half * arho_[s] : f_.rho[s];
        xHalf_[s] = settings_.periodic.wrap(f_.position[s] + half * f_.U[s]);
    }
    evaluate(xHalf_, uHalf_, rhoHalf_);

    // Corrector (DualSPHysics' form): v from the half-step rates, x with the
    // mean velocity, rho by the exact solution of a linear rate.
    resizeNewState();
    const PhaseTable& phases = settings_.phases;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const bool fluid = isFluid(f_.kind[s]);
        if (fluid || dynamicWalls)
        {
            const double eps = -arho_[s] / rhoHalf_[s] * dt;
            rhoNew_[s] = f_.rho[s] * (2 - eps) / (2 + eps);
            if (!fluid)
            {
                // Keeps walls from drawing fluid in (as DualSPHysics does).
                rhoNew_[s] = std::max(rhoNew_[s], phases[f_.phase[s]].rho0);
            }
        }
        else
        {
            rhoNew_[s] = rhoHalf_[s];  // no-slip walls: the extrapolated density
        }
        uNew_[s] = fluid ? f_.U[s] + dt * ace_[s] : f_.U[s];
        xNew_[s] = settings_.periodic.wrap(f_.position[s] + (0.5 * dt) * (f_.U[s] + uNew_[s]) + shift(s, dt));
    }
    acceptNewState(nullptr, nullptr);
    return report;
}

StepReport SPHSystem::verlet(long index, const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    const int n = static_cast<int>(f_.size());
    const bool dynamicWalls = settings_.features.boundary == BoundaryChoice::dynamic;
    const StepReport report = ratesAndDeltaT(limits, adjust);
    const double dt = report.deltaT;

    // Every verletCorrectorInterval steps an Euler step decouples the two
    // leapfrog levels (Monaghan 1994; DualSPHysics' VerletSteps).
    const bool euler = index % settings_.verletCorrectorInterval == 0;
    std::vector<Vector>& uPrev = f_.extraVectors[verletPrevU];
    std::vector<double>& rhoPrev = f_.extraScalars[verletPrevRho];
    resizeNewState();
    const PhaseTable& phases = settings_.phases;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const bool fluid = isFluid(f_.kind[s]);
        if (fluid)
        {
            uNew_[s] = (euler ? f_.U[s] : uPrev[s]) + (euler ? dt : 2 * dt) * ace_[s];
            xNew_[s] = settings_.periodic.wrap(f_.position[s] + dt * f_.U[s] + (0.5 * dt * dt) * ace_[s] + shift(s, dt));  // eq. 15
        }
        else
        {
            uNew_[s] = f_.U[s];
            xNew_[s] = settings_.periodic.wrap(f_.position[s] + dt * f_.U[s]);
        }
        if (fluid || dynamicWalls)
        {
            rhoNew_[s] = (euler ? f_.rho[s] : rhoPrev[s]) + (euler ? dt : 2 * dt) * arho_[s];
            if (!fluid)
            {
                rhoNew_[s] = std::max(rhoNew_[s], phases[f_.phase[s]].rho0);
            }
        }
        else
        {
            rhoNew_[s] = f_.rho[s];
        }
    }
    acceptNewState(&uPrev, &rhoPrev);
    return report;
}

void SPHSystem::resizeNewState()
{
    xNew_.resize(f_.size());
    uNew_.resize(f_.size());
    rhoNew_.resize(f_.size());
}

void SPHSystem::acceptNewState(std::vector<Vector>* uPrevious, std::vector<double>* rhoPrevious)
{
    check(xNew_, uNew_, rhoNew_);  // throws with the state still at the start of the step
    if (uPrevious)
    {
        uPrevious->swap(f_.U);  // the level now current becomes the previous one
        rhoPrevious->swap(f_.rho);
    }
    f_.position.swap(xNew_);
    f_.U.swap(uNew_);
    f_.rho.swap(rhoNew_);
}

ParticleFields SPHSystem::fieldsForWrite() const
{
    ParticleFields out = f_;
    const PhaseTable& phases = settings_.phases;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        const PhaseConstants& ph = phases[out.phase[i]];
        out.p[i] = TaitEquationOfState(ph.rho0, ph.gamma, ph.B).pressure(out.rho[i]);
    }
    return out;
}

} // namespace sph
