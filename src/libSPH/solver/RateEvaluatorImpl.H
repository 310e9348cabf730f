#pragma once
// The OpenMP particle loops, templated on the enabled terms (Features): one
// loop per pass, each calling the per-particle function the CUDA kernels
// call too (ParticleInteractions.H).
#include "DistributionPasses.H"
#include "OpenBoundaryPasses.H"
#include "ParticleInteractions.H"
#include "RateEvaluator.H"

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
            const PackedParticle* P = packParticles(x, in);
            const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
            for (int i = 0; i < in.n; ++i)
            {
                wallStateOf<F>(i, grid, P, phases, k, out);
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
                          const ShiftingOutputs& out) const override
    {
        shiftingGradientPass<K>(cells, x, in, hMax, out);
    }

    void bufferState(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                     const PhaseTable& phases, const OpenBoundaryZone* zones, const int* zoneOf, const Vector& g,
                     double hMax, const Vector* uInlet, double t, double* rho, Vector* u) const override
    {
        bufferStatePass<K>(cells, x, in, phases, zones, zoneOf, g, hMax, uInlet, t, rho, u);
    }

    void surfaceTension(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                        double sigma, Vector* normal, Vector* ace) const override
    {
        surfaceTensionPass<K>(cells, x, in, hMax, sigma, F::dim, normal, ace);
    }

    void rates(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
               const PhaseTable& phases, const RateCoefficients& k, RateOutputs& out) const override
    {
        const auto* P = packParticles<typename F::Real>(x, in);
        const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
        for (int i = 0; i < in.n; ++i)
        {
            particleRatesOf<F>(i, grid, P, in.uViscous, phases, k, out);
        }
    }
};

} // namespace sph
