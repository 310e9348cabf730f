#pragma once
// The particle interactions for one particle i, templated on the enabled
// terms (Features) and written once for both backends: the OpenMP loops
// (RateEvaluatorImpl, DistributionPasses) call them for each i on the host,
// the CUDA kernels (backends/cuda) for each i in a thread. Each pair term is
// a small function of its own header; these functions only decide which
// ones a combination calls.
#include "ArtificialViscosity.H"
#include "ContinuityTerm.H"
#include "DensityDiffusionTerm.H"
#include "InteractionFeatures.H"
#include "LaminarViscosity.H"
#include "NeighbourGrid.H"
#include "NoSlipWall.H"
#include "ParticleKind.H"
#include "ParticleRates.H"
#include "ParticleShifting.H"
#include "XsphAdvection.H"
#include "PressureTerm.H"
#include "SurfaceTension.H"
#include "TaitEquationOfState.H"
#include "VariableSmoothingLength.H"

#include <cmath>

namespace sph
{

// No-slip walls (Adami et al. 2012): pressure, density and viscous velocity
// of wall particle i from the fluid around it.
template<class F>
SPH_HD void wallStateOf(int i, const NeighbourGrid& grid, const PackedParticle* P, const PhaseTable& phases,
                        const RateCoefficients& k, WallOutputs& out)
{
    using K = typename F::Kernel;
    const PackedParticle self = P[i];
    if (!isBoundaryKind(self.kind))
    {
        return;
    }
    double sumW = 0, sumP = 0;
    Vector sumRhoR, sumU;
    const PackedRecordCursor records{P};
    grid.forEachNeighbour(i, self.x, records, K::support * k.hMax, [&](int j, const Vector& rij, double r2) {
        const PackedParticle pj = records.record(j);
        if (isBoundaryKind(pj.kind))
        {
            return;
        }
        const double hij = 0.5 * (self.h + pj.h);
        const double w = K::W(std::sqrt(r2), hij);
        sumW += w;
        sumP += pj.p * w;
        sumRhoR += (pj.rho * w) * rij;
        sumU += w * pj.u;
    });
    const PhaseConstants& ph = phases[self.phase];
    if (sumW > 0)
    {
        // Adami et al. 2012, eq. 27: the fluid pressure carried to the
        // wall particle along the body force (walls do not accelerate).
        double pw = (sumP + dot(k.bodyAcceleration, sumRhoR)) / sumW;
        pw = pw > -0.99 * ph.B ? pw : -0.99 * ph.B;
        out.p[i] = pw;
        out.rho[i] = TaitEquationOfState(ph.rho0, ph.gamma, ph.B).density(pw);
        out.uViscous[i] = noSlipWallVelocity(self.u, sumU / sumW);
    }
    else
    {
        out.p[i] = 0;
        out.rho[i] = ph.rho0;
        out.uViscous[i] = self.u;
    }
}

// dv/dt (without body forces), drho/dt and the time-step sigma of particle i.
// uViscous: the velocity the viscous term sees (walls: their model's). The
// pair terms are evaluated in F::Real (double, or float with
// precision float): the float records keep their positions split in two
// floats, so r_ij comes in float from the list walk (in double from the
// cells, converted here), as accurate as the double difference rounded to
// float (SplitPosition.H); the records hold the other fields in F::Real
// (ParticleRates.H).
template<class F>
SPH_HD void particleRatesOf(int i, const NeighbourGrid& grid, const PackedParticleOf<typename F::Real>* P,
                            const Vector* uViscous, const PhaseTable& phases, const RateCoefficients& k,
                            RateOutputs& out)
{
    using R = typename F::Real;
    using V = VectorT<R>;
    using K = typename F::PairKernel;
    const PackedParticleOf<R> self = P[i];
    const bool iWall = isBoundaryKind(self.kind);
    if (iWall && F::boundary == BoundaryChoice::noSlip)
    {
        out.ace[i] = Vector();
        out.arho[i] = 0;
        out.sigma[i] = 0;
        return;
    }
    const V ui = vectorCast<R>(self.u);
    const R rhoi = R(self.rho), pi = R(self.p), ci = R(self.c), hi = R(self.h);
    const int phi = self.phase;
    const PhaseConstants& phasei = phases[phi];
    V acc, accViscous;
    R drho = 0, sigma = 0, moment = 0;
    // What depends on i's phase alone, formed before the neighbours: the
    // compiler does not hoist it out of the branches that use it.
    const R alphai = R(phasei.alpha);
    const V gravity = vectorCast<R>(k.bodyAcceleration);
    const R deltaC0 = R(k.delta) * R(phasei.c0);

    const double radius = F::Kernel::support * k.hMax;
    const PackedRecordCursor<R> records{P};
    grid.forEachNeighbour(i, self.x, records, radius, [&](int j, const auto& rijIn, auto r2In) {
        const PackedParticleOf<R> pj = records.record(j);
        const R hij = R(0.5) * (hi + R(pj.h));
        const R r2 = R(r2In);
        const R r = std::sqrt(r2);
        if (r >= K::support * hij)
        {
            return;
        }
        const V rij = vectorCast<R>(rijIn);
        const V gradW = K::gradFactor(r, hij) * rij;
        const InverseSquareDistance<R> inverse = inverseSquareDistance<R>(r2, hij);
        const bool jWall = isBoundaryKind(pj.kind);
        const V vij = ui - vectorCast<R>(pj.u);
        const R mj = R(pj.m), rhoj = R(pj.rho);
        const R continuity = F::momentum == MomentumChoice::multiphase
            ? continuityTermVolume<R>(rhoi, mj, rhoj, vij, gradW)
            : continuityTerm<R>(mj, vij, gradW);
        if (iWall)
        {
            // Dynamic boundary particles (Crespo et al. 2007): their density
            // follows the continuity equation with the fluid around them.
            if (!jWall)
            {
                drho += continuity;
            }
            return;
        }
        drho += continuity;
        if constexpr (F::diffusion != DiffusionChoice::none)
        {
            if (!jWall && pj.phase == phi)
            {
                R drhoji = rhoj - rhoi;
                if constexpr (F::diffusion == DiffusionChoice::fourtakas)
                {
                    drhoji -= k.template hydrostaticOf<R>(phi).difference(-dot(gravity, rij));
                }
                drho += densityDiffusionTerm<R>(deltaC0 * hij, drhoji, mj, rhoj, rij, inverse, gradW);
            }
        }
        R viscousPi = 0;
        if constexpr (!F::laminar)
        {
            // the same value for a pair of one phase, without a conversion a pair
            const R alpha = pj.phase == phi ? alphai : R(0.5 * (phasei.alpha + phases[pj.phase].alpha));
            viscousPi = artificialViscosityPi<R>(alpha, hij, ci, R(pj.c), rhoi, rhoj, vij, rij, inverse);
        }
        if constexpr (F::momentum == MomentumChoice::standard)
        {
            acc += pressureTermStandard<R>(mj, pi, rhoi, R(pj.p), rhoj, viscousPi, gradW);
        }
        else
        {
            acc += pressureTermMultiphase<R>(mj, pi, rhoi, R(pj.p), rhoj, viscousPi, gradW);
        }
        if constexpr (F::laminar)
        {
            // A wall takes the viscosity of the fluid it touches.
            const R muj = R(jWall ? phasei.mu : phases[pj.phase].mu);
            const R mubar = interfaceViscosity<F::mean, R>(R(phasei.mu), muj);
            const V uj = jWall ? vectorCast<R>(uViscous[j]) : vectorCast<R>(pj.u);
            accViscous += laminarViscosityTerm<R>(mj, mubar, rhoi, rhoj, hij, rij, r2, gradW, ui - uj);
            if constexpr (F::laplacianCorrection)
            {
                moment += laplacianMoment<R>(mj / rhoj, hij, rij, r2, gradW);
            }
        }
        const R s = std::fabs(hij * dot(vij, rij) * inverse.value);
        sigma = s > sigma ? s : sigma;
    });
    if constexpr (F::laplacianCorrection)
    {
        if (moment < 0)
        {
            accViscous *= R(-F::dim) / moment;
        }
    }
    acc += accViscous;
    out.ace[i] = iWall ? Vector() : vectorCast<double>(acc);
    out.arho[i] = drho;
    out.sigma[i] = sigma;
}

// Variable smoothing length: the pilot density (eq. 17) of fluid particle i
// (walls and all kinds count as neighbours); 0 for the others.
template<class K>
SPH_HD double pilotDensityOf(int i, const NeighbourGrid& grid, const PackedParticle* P, double h0)
{
    const PackedParticle self = P[i];
    if (!isFluidKind(self.kind))
    {
        return 0;
    }
    double sum = pilotDensityTerm(self.m, K::W(0, h0));
    grid.forEachNeighbour(i, self.x, PackedPositions{P}, K::support * h0, [&](int j, const Vector&, double r2) {
        sum += pilotDensityTerm(P[j].m, K::W(std::sqrt(r2), h0));
    });
    return sum;
}

struct ShiftingGradient
{
    Vector gradC;
    double divR = 0;
    Vector normal;  // towards the other phase
    VelocityGradient gradU;
    Vector xsph;    // the XSPH smoothing sum
};

// Shifting: grad C (eq. 16), div r, the interface normal and grad u (from
// every neighbour, walls at their velocity) of fluid particle i with the
// pair mean h, and XSPH's smoothing sum over the fluid neighbours only:
// walls and open-boundary buffers do not take the XSPH displacement, and a
// pair with one of them would break the sum's symmetry (the fluid's mean
// advection would no longer be its mean velocity; with buffers in the sum
// a 0.3 m copy of the oil-water pipe failed at 0.13 s, without at 0.25 s:
// doc/validation.md, "XSPH in the pipe"); zeros for the others.
template<class K>
SPH_HD ShiftingGradient shiftingGradientOf(int i, const NeighbourGrid& grid, const PackedParticle* P, double hMax,
                                           bool withNormal, bool withVelocityGradient, bool withXsph = false)
{
    ShiftingGradient s;
    const PackedParticle self = P[i];
    if (!isFluidKind(self.kind))
    {
        return s;
    }
    const PackedRecordCursor records{P};
    grid.forEachNeighbour(i, self.x, records, K::support * hMax, [&](int j, const Vector& rij, double r2) {
        const PackedParticle pj = records.record(j);
        const double hij = 0.5 * (self.h + pj.h);
        const double r = std::sqrt(r2);
        if (r >= K::support * hij)
        {
            return;
        }
        const Vector gradW = K::gradFactor(r, hij) * rij;
        const double Vj = pj.m / pj.rho;
        s.gradC += concentrationGradientTerm(Vj, gradW);
        s.divR += positionDivergenceTerm(Vj, rij, gradW);
        if (withNormal)
        {
            s.normal += interfaceNormalTerm(Vj, isFluidKind(pj.kind) && pj.phase != self.phase, gradW);
        }
        if (withVelocityGradient)
        {
            addVelocityGradientTerm(s.gradU, Vj, pj.u - self.u, gradW);
        }
        if (withXsph && isFluidKind(pj.kind))
        {
            s.xsph += xsphTerm(pj.m, self.rho, pj.rho, K::W(r, hij), pj.u - self.u);
        }
    });
    return s;
}

// Writes particle i's shifting quantities into the outputs that are not null.
SPH_HD inline void storeShiftingGradient(int i, const ShiftingGradient& s, const ShiftingOutputs& out)
{
    out.gradC[i] = s.gradC;
    out.divR[i] = s.divR;
    if (out.normal)
    {
        out.normal[i] = s.normal;
    }
    if (out.gradU)
    {
        out.gradU[i] = s.gradU;
    }
    if (out.xsph)
    {
        out.xsph[i] = s.xsph;
    }
}

// Surface tension, first pass: the colour gradient n_i (SurfaceTension.H)
// of fluid particle i; zero for the others. Walls carry no colour.
template<class K>
SPH_HD Vector colourGradientOf(int i, const NeighbourGrid& grid, const PackedParticle* P, double hMax)
{
    const PackedParticle self = P[i];
    Vector n;
    if (!isFluidKind(self.kind))
    {
        return n;
    }
    const double ci = colourOf(self.phase);
    const PackedRecordCursor records{P};
    grid.forEachNeighbour(i, self.x, records, K::support * hMax, [&](int j, const Vector& rij, double r2) {
        const PackedParticle pj = records.record(j);
        const double hij = 0.5 * (self.h + pj.h);
        const double r = std::sqrt(r2);
        if (isBoundaryKind(pj.kind) || r >= K::support * hij)
        {
            return;
        }
        n += colourGradientTerm(pj.m / pj.rho, colourOf(pj.phase) - ci, K::gradFactor(r, hij) * rij);
    });
    return n;
}

// Second pass: the surface-tension acceleration of fluid particle i from
// the colour gradients n of all particles; zero where i has no reliable normal.
template<class K>
SPH_HD Vector surfaceTensionOf(int i, const NeighbourGrid& grid, const PackedParticle* P, const Vector* n,
                               double sigma, double hMax, int dim)
{
    const PackedParticle self = P[i];
    if (!isFluidKind(self.kind) || !reliableNormal(n[i], self.h))
    {
        return Vector();
    }
    const Vector nHat = n[i] / mag(n[i]);
    Moments moments;
    const PackedRecordCursor records{P};
    grid.forEachNeighbour(i, self.x, records, K::support * hMax, [&](int j, const Vector& rij, double r2) {
        const PackedParticle pj = records.record(j);
        const double hij = 0.5 * (self.h + pj.h);
        const double r = std::sqrt(r2);
        if (isBoundaryKind(pj.kind) || r >= K::support * hij || !reliableNormal(n[j], pj.h))
        {
            return;
        }
        moments.add(pj.m / pj.rho, n[j] / mag(n[j]) - nHat, -rij, K::gradFactor(r, hij) * rij);
    });
    return surfaceTensionAcceleration(sigma, curvatureFromMoments(moments, dim), n[i], self.rho);
}

} // namespace sph
