#pragma once
// The OpenMP passes of the host backend: each packs the particles
// (ParticleRates.H) and calls the per-particle function the CUDA kernels
// call too (ParticleInteractions.H). The multiphase passes are templated
// on the kernel only: the pilot density of the variable smoothing length
// (eq. 17) and the concentration gradient and position divergence of
// shifting (eqs. 14-16); they run only when a case enables those models.
#include "CellList.H"
#include "ParticleInteractions.H"

#include <vector>

namespace sph
{

// The particles of `in` at positions x, packed for the pair loops (fields
// other than the position in R), in a buffer each pass reuses (no
// allocation per step).
template<class R = double>
const PackedParticleOf<R>* packParticles(const std::vector<Vector>& x, const RateInputs& in)
{
    // The calling thread's buffer, named by a reference: inside the parallel
    // loop the name of a thread_local would be each worker's own.
    static thread_local std::vector<PackedParticleOf<R>> buffer;
    std::vector<PackedParticleOf<R>>& packed = buffer;
    packed.resize(static_cast<std::size_t>(in.n));
    RateInputs at = in;
    at.x = x.data();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        packed[static_cast<std::size_t>(i)] = packParticle<R>(at, i);
    }
    return packed.data();
}

// rhoHat[i] for every fluid particle (walls and all kinds count as neighbours).
template<class K>
void pilotDensityPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double h0,
                      double* rhoHat)
{
    const PackedParticle* P = packParticles(x, in);
    const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        rhoHat[i] = pilotDensityOf<K>(i, grid, P, h0);
    }
}

// gradC[i] and divR[i] for every fluid particle, with the pair mean h;
// where not null, the interface normal towards the other phase, grad u and
// XSPH's smoothing sum.
template<class K>
void shiftingGradientPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                          const ShiftingOutputs& out)
{
    const PackedParticle* P = packParticles(x, in);
    const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        storeShiftingGradient(i, shiftingGradientOf<K>(i, grid, P, hMax, out.normal != nullptr, out.gradU != nullptr,
                                                         out.xsph != nullptr),
                              out);
    }
}

// Surface tension: ace[i] += its acceleration for every fluid particle;
// normal: scratch for the colour gradients (in.n long).
template<class K>
void surfaceTensionPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                        double sigma, int dim, Vector* normal, Vector* ace)
{
    const PackedParticle* P = packParticles(x, in);
    const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        normal[i] = colourGradientOf<K>(i, grid, P, hMax);
    }
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        ace[i] += surfaceTensionOf<K>(i, grid, P, normal, sigma, hMax, dim);
    }
}

} // namespace sph
