#include "SPHSystem.H"
#include "GeometryInputs.H"
#include "OpenBoundaryState.H"
#include "ParticleKind.H"
#include "ParticleShifting.H"
#include "XsphAdvection.H"
#include "TaitEquationOfState.H"
#include "TimeSchemeUpdates.H"
#include "VariableSmoothingLength.H"
#include "error.H"
#include "numberFormat.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

namespace sph
{

SPHSystem::SPHSystem(ParticleFields fields, const SolverSettings& settings)
    : settings_(settings), f_(std::move(fields)), evaluator_(makeRateEvaluator(settings.features)),
      open_(settings.openBoundaries, settings.dp)
{
    open_.prepare(f_);
    bounds_ = prepareParticles(f_, settings_);
    hMax_ = bounds_.hMax;
}

double SPHSystem::searchRadius() const
{
    return searchRadiusFor(settings_, evaluator_->support(), hMax_);
}

std::string SPHSystem::backendName() const
{
    return "OpenMP, " + std::to_string(omp_get_max_threads()) + " threads";
}

RateInputs SPHSystem::stateInputs(const std::vector<Vector>& x, const std::vector<Vector>& u,
                                  const std::vector<double>& rho)
{
    const int n = static_cast<int>(f_.size());
    // Open boundaries change the particle count between steps.
    p_.resize(f_.size());
    c_.resize(f_.size());
    uViscous_.resize(f_.size());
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
    return in;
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
    const RateInputs in = stateInputs(x, u, rho);
    ace_.resize(f_.size());
    arho_.resize(f_.size());
    sigma_.resize(f_.size());

    const RateCoefficients k = rateCoefficientsOf(settings_.g + settings_.bodyForce, settings_.densityDiffusionDelta,
                                                   hMax_, phases);

    if (settings_.features.boundary == BoundaryChoice::noSlip)
    {
        WallOutputs w{p_.data(), rho.data(), uViscous_.data()};
        evaluator_->wallState(cells_, x, in, phases, k, w);
    }
    RateOutputs out{ace_.data(), arho_.data(), sigma_.data()};
    RateInputs momentumIn = in;
    if (settings_.backgroundPressure)
    {
        pGauge_.resize(f_.size());
#pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i)
        {
            const auto s = static_cast<std::size_t>(i);
            pGauge_[s] = p_[s] - backgroundPressureAt(settings_.background, x[s]);
        }
        momentumIn.p = pGauge_.data();
    }
    evaluator_->rates(cells_, x, momentumIn, phases, k, out);
    if (settings_.surfaceTension)
    {
        colourGradient_.resize(f_.size());
        evaluator_->surfaceTension(cells_, x, in, hMax_, settings_.surfaceTensionSigma, colourGradient_.data(),
                                   ace_.data());
    }

    const Vector body = settings_.g + settings_.bodyForce;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const auto s = static_cast<std::size_t>(i);
        if (f_.kind[s] == static_cast<int>(ParticleKind::fluid))
        {
            ace_[s] += body;
            if (settings_.backgroundPressure)
            {
                ace_[s] += backgroundPressureAcceleration(settings_.background, x[s], rho[s]);
            }
        }
    }
}

std::string SPHSystem::stepLimitingParticle() const
{
    return stepLimitingParticleMessage(f_, f_.h, ace_, c_, sigma_);
}

double SPHSystem::deltaT(const TimeStepLimits& limits, std::string& limitedBy, double* viscousLimit) const
{
    if (!limits.adjust)
    {
        return combineStepLimits(limits, 0, 0, 0, bounds_, limitedBy, viscousLimit);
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
        const StepLimits l = particleStepLimits(f_.h[s], ace_[s], c_[s], sigma_[s]);
        dtForce = std::min(dtForce, l.force);
        dtAcoustic = std::min(dtAcoustic, l.acoustic);
    }
    const double hMin = *std::min_element(f_.h.begin(), f_.h.end());
    return combineStepLimits(limits, dtForce, dtAcoustic, hMin, bounds_, limitedBy, viscousLimit);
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
        const bool ok = !isBadState(x[s], u[s], rho[s], settings_.periodic, bounds_.allowedMin, bounds_.allowedMax);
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
    throw FatalError(badParticleMessage(f_, settings_, s, x[s], u[s], rho[s], bounds_));
}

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
        if (isFluidKind(f_.kind[static_cast<std::size_t>(i)]))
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
        if (isFluidKind(f_.kind[s]))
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
    const bool correct = settings_.shiftingCoeffs.correctVelocity;
    interfaceNormal_.resize(tangential ? f_.size() : 0);
    gradU_.resize(correct ? f_.size() : 0);
    xsph_.resize(settings_.xsph ? f_.size() : 0);
    evaluator_->shiftingGradient(cells_, f_.position, geometryInputs(f_), hMax_,
                                 {gradC_.data(), divR_.data(), tangential ? interfaceNormal_.data() : nullptr,
                                  correct ? gradU_.data() : nullptr, settings_.xsph ? xsph_.data() : nullptr});
}

Vector SPHSystem::shiftVelocityChange(std::size_t s, const Vector& dr) const
{
    return gradU_.empty() ? Vector() : shiftedVelocityChange(dr, gradU_[s]);
}

Vector SPHSystem::xsphShift(std::size_t s, double dt) const
{
    return xsph_.empty() ? Vector() : xsphDisplacement(settings_.xsphEpsilon, dt, xsph_[s]);
}

Vector SPHSystem::shift(std::size_t s, double dt) const
{
    if (!settings_.shifting || !isFluidKind(f_.kind[s]))
    {
        return Vector();
    }
    const Vector normal = interfaceNormal_.empty() ? Vector() : interfaceNormal_[s];
    return shiftingDisplacement(settings_.shiftingCoeffs, f_.h[s], mag(f_.U[s]), dt, gradC_[s], divR_[s], normal);
}

void SPHSystem::updateBuffers(double t)
{
    const int n = static_cast<int>(f_.size());
    const std::vector<OpenBoundaryZone>& zones = open_.zones();
    const double tolerance = 0.5 * settings_.dp;
    zoneOf_.resize(f_.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const bool buffer = f_.kind[s] == static_cast<int>(ParticleKind::inlet)
            || f_.kind[s] == static_cast<int>(ParticleKind::outlet);
        zoneOf_[s] = buffer ? bufferZoneOf(f_.position[s], zones.data(), static_cast<int>(zones.size()), tolerance) : -1;
    }
    const RateInputs in = stateInputs(f_.position, f_.U, f_.rho);
    evaluator_->bufferState(cells_, f_.position, in, settings_.phases, zones.data(), zoneOf_.data(),
                            settings_.g + settings_.bodyForce, hMax_, f_.extraVectors[inletVelocityName()].data(), t,
                            f_.rho.data(), f_.U.data());
}

StepReport SPHSystem::step(long index, double t, const TimeStepLimits& limits,
                           const std::function<double(double)>& adjust)
{
    if (!open_.empty() && index % settings_.openBoundaryTransferInterval == 0)
    {
        open_.transfer(f_);
    }
    reorderByCell();
    if (!open_.empty())
    {
        updateBuffers(t);
    }
    if (settings_.variableSmoothingLength)
    {
        updateSmoothingLength();
    }
    if (settings_.shifting || settings_.xsph)
    {
        shiftingGradient();
    }
    return settings_.timeScheme == TimeScheme::symplectic ? symplectic(limits, adjust) : verlet(index, limits, adjust);
}

StepReport SPHSystem::ratesAndDeltaT(const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    evaluate(f_.position, f_.U, f_.rho);
    std::string limitedBy;
    double viscousLimit = 0;
    const double dt = deltaT(limits, limitedBy, &viscousLimit);
    return adjustedStep(dt, limitedBy, adjust, viscousLimit);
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
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const ParticleUpdate r = symplecticPredictor(f_.kind[s], dynamicWalls, dt, f_.position[s], f_.U[s],
                                                     f_.rho[s], ace_[s], arho_[s], settings_.periodic);
        xHalf_[s] = r.x;
        uHalf_[s] = r.u;
        rhoHalf_[s] = r.rho;
    }
    evaluate(xHalf_, uHalf_, rhoHalf_);

    resizeNewState();
    const PhaseTable& phases = settings_.phases;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const Vector dr = shift(s, dt);
        const ParticleUpdate r = symplecticCorrector(f_.kind[s], dynamicWalls, dt, phases[f_.phase[s]].rho0,
                                                     f_.position[s], f_.U[s], f_.rho[s], rhoHalf_[s], ace_[s], arho_[s],
                                                     dr + xsphShift(s, dt), settings_.periodic);
        xNew_[s] = r.x;
        uNew_[s] = r.u + shiftVelocityChange(s, dr);
        rhoNew_[s] = r.rho;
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
    // leapfrog levels (Monaghan 1994; DualSPHysics' VerletSteps), sooner
    // where viscous diffusion would let them drift apart first.
    const bool euler = index % verletEulerInterval(settings_.verletCorrectorInterval, dt, report.viscousLimit) == 0;
    std::vector<Vector>& uPrev = f_.extraVectors[verletPreviousVelocityName()];
    std::vector<double>& rhoPrev = f_.extraScalars[verletPreviousDensityName()];
    resizeNewState();
    const PhaseTable& phases = settings_.phases;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        const std::size_t s = static_cast<std::size_t>(i);
        const Vector dr = shift(s, dt);
        const ParticleUpdate r = verletUpdate(f_.kind[s], dynamicWalls, euler, dt, phases[f_.phase[s]].rho0,
                                              f_.position[s], f_.U[s], f_.rho[s], uPrev[s], rhoPrev[s], ace_[s],
                                              arho_[s], dr + xsphShift(s, dt), settings_.periodic);
        xNew_[s] = r.x;
        uNew_[s] = r.u + shiftVelocityChange(s, dr);
        rhoNew_[s] = r.rho;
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
    return withPressureFromDensity(f_, settings_);
}

} // namespace sph
