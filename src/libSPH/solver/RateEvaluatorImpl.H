#pragma once
// The OpenMP particle loops, templated on the enabled terms (Features).
// Each pair term is a small function of its own header; this file only
// decides which ones a combination calls.
#include "ArtificialViscosity.H"
#include "ContinuityTerm.H"
#include "DensityDiffusionTerm.H"
#include "DistributionPasses.H"
#include "LaminarViscosity.H"
#include "NoSlipWall.H"
#include "ParticleKind.H"
#include "PressureTerm.H"
#include "RateEvaluator.H"
#include "TaitEquationOfState.H"

#include <algorithm>
#include <cmath>

namespace sph
{

template<class F>
class RateEvaluatorImpl final : public RateEvaluator
{
    using K = typename F::Kernel;

public:
    FeatureKey key() const override { return featureKeyOf<F>(); }
    double support() const override { return K::support; }
    double W(double r, double h) const override { return K::W(r, h); }

    void wallState(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                   const PhaseTable& phases, const RateCoefficients& k, WallOutputs& out) const override
    {
        if constexpr (F::boundary == BoundaryChoice::noSlip)
        {
            const double radius = K::support * k.hMax;
#pragma omp parallel for schedule(static)
            for (int i = 0; i < in.n; ++i)
            {
                if (!isBoundaryKind(in.kind[i]))
                {
                    continue;
                }
                double sumW = 0, sumP = 0;
                Vector sumRhoR, sumU;
                cells.forEachNeighbour(i, x[static_cast<std::size_t>(i)], x, radius, [&](int j, const Vector& rij, double r2) {
                    if (isBoundaryKind(in.kind[j]))
                    {
                        return;
                    }
                    const double hij = 0.5 * (in.h[i] + in.h[j]);
                    const double w = K::W(std::sqrt(r2), hij);
                    sumW += w;
                    sumP += in.p[j] * w;
                    sumRhoR += (in.rho[j] * w) * rij;
                    sumU += w * in.u[j];
                });
                const PhaseConstants& ph = phases[in.phase[i]];
                if (sumW > 0)
                {
                    // Adami et al. 2012, eq. 27: the fluid pressure carried to the
                    // wall particle along the body force (walls do not accelerate).
                    double pw = (sumP + dot(k.bodyAcceleration, sumRhoR)) / sumW;
                    pw = std::max(pw, -0.99 * ph.B);
                    out.p[i] = pw;
                    out.rho[i] = TaitEquationOfState(ph.rho0, ph.gamma, ph.B).density(pw);
                    out.uViscous[i] = noSlipWallVelocity(in.u[i], sumU / sumW);
                }
                else
                {
                    out.p[i] = 0;
                    out.rho[i] = ph.rho0;
                    out.uViscous[i] = in.u[i];
                }
            }
        }
        else
        {
            (void)cells, (void)x, (void)in, (void)phases, (void)k, (void)out;
        }
    }

    void pilotDensity(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double h0,
                      double* rhoHat) const override
    {
        pilotDensityPass<K>(cells, x, in, h0, rhoHat);
    }

    void shiftingGradient(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                          Vector* gradC, double* divR, Vector* normal) const override
    {
        shiftingGradientPass<K>(cells, x, in, hMax, gradC, divR, normal);
    }

    void rates(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
               const PhaseTable& phases, const RateCoefficients& k, RateOutputs& out) const override
    {
        const double radius = K::support * k.hMax;
#pragma omp parallel for schedule(static)
        for (int i = 0; i < in.n; ++i)
        {
            const bool iWall = isBoundaryKind(in.kind[i]);
            if (iWall && F::boundary == BoundaryChoice::noSlip)
            {
                out.ace[i] = Vector();
                out.arho[i] = 0;
                out.sigma[i] = 0;
                continue;
            }
            const Vector xi = x[static_cast<std::size_t>(i)];
            const Vector ui = in.u[i];
            const double rhoi = in.rho[i], pi = in.p[i], ci = in.c[i], hi = in.h[i];
            const int phi = in.phase[i];
            const PhaseConstants& phasei = phases[phi];
            Vector acc, accViscous;
            double drho = 0, sigma = 0, moment = 0;

            cells.forEachNeighbour(i, xi, x, radius, [&](int j, const Vector& rij, double r2) {
                const double hij = 0.5 * (hi + in.h[j]);
                const double r = std::sqrt(r2);
                if (r >= K::support * hij)
                {
                    return;
                }
                const Vector gradW = K::gradFactor(r, hij) * rij;
                const bool jWall = isBoundaryKind(in.kind[j]);
                const Vector vij = ui - in.u[j];
                const double continuity = F::momentum == MomentumChoice::multiphase
                    ? continuityTermVolume(rhoi, in.m[j], in.rho[j], vij, gradW)
                    : continuityTerm(in.m[j], vij, gradW);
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
                    if (!jWall && in.phase[j] == phi)
                    {
                        double drhoji = in.rho[j] - rhoi;
                        if constexpr (F::diffusion == DiffusionChoice::fourtakas)
                        {
                            drhoji -= hydrostaticDensityDifference(phasei.rho0, phasei.B, phasei.gamma,
                                                                   -dot(k.bodyAcceleration, rij));
                        }
                        drho += densityDiffusionTerm(k.delta * hij * phasei.c0, drhoji, in.m[j], in.rho[j], rij,
                                                     r2, hij, gradW);
                    }
                }
                double viscousPi = 0;
                if constexpr (!F::laminar)
                {
                    const double alpha = 0.5 * (phasei.alpha + phases[in.phase[j]].alpha);
                    viscousPi = artificialViscosityPi(alpha, hij, ci, in.c[j], rhoi, in.rho[j], vij, rij, r2);
                }
                if constexpr (F::momentum == MomentumChoice::standard)
                {
                    acc += pressureTermStandard(in.m[j], pi, rhoi, in.p[j], in.rho[j], viscousPi, gradW);
                }
                else
                {
                    acc += pressureTermMultiphase(in.m[j], pi, rhoi, in.p[j], in.rho[j], viscousPi, gradW);
                }
                if constexpr (F::laminar)
                {
                    // A wall takes the viscosity of the fluid it touches.
                    const double muj = jWall ? phasei.mu : phases[in.phase[j]].mu;
                    const double mubar = interfaceViscosity<F::mean>(phasei.mu, muj);
                    const Vector uj = jWall ? in.uViscous[j] : in.u[j];
                    accViscous += laminarViscosityTerm(in.m[j], mubar, rhoi, in.rho[j], hij, rij, r2, gradW, ui - uj);
                    if constexpr (F::laplacianCorrection)
                    {
                        moment += laplacianMoment(in.m[j] / in.rho[j], hij, rij, r2, gradW);
                    }
                }
                sigma = std::max(sigma, std::abs(hij * dot(vij, rij) / (r2 + 0.01 * hij * hij)));
            });
            if constexpr (F::laplacianCorrection)
            {
                if (moment < 0)
                {
                    accViscous *= -F::dim / moment;
                }
            }
            acc += accViscous;
            out.ace[i] = iWall ? Vector() : acc;
            out.arho[i] = drho;
            out.sigma[i] = sigma;
        }
    }
};

} // namespace sph
