#pragma once
// The particle-distribution passes of the multiphase model on the host,
// templated on the kernel only: the pilot density of the variable smoothing
// length (eq. 17) and the concentration gradient and position divergence of
// shifting (eqs. 14-16). They run only when a case enables those models;
// the per-particle work is in ParticleInteractions.H, shared with CUDA.
#include "CellList.H"
#include "ParticleInteractions.H"

#include <vector>

namespace sph
{

// rhoHat[i] for every fluid particle (walls and all kinds count as neighbours).
template<class K>
void pilotDensityPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double h0,
                      double* rhoHat)
{
    const NeighbourGrid grid = cells.view();
    RateInputs at = in;
    at.x = x.data();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        rhoHat[i] = pilotDensityOf<K>(i, grid, at, h0);
    }
}

// gradC[i] and divR[i] for every fluid particle, with the pair mean h;
// normal[i] (when not null): the interface normal towards the other phase.
template<class K>
void shiftingGradientPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                          Vector* gradC, double* divR, Vector* normal = nullptr)
{
    const NeighbourGrid grid = cells.view();
    RateInputs at = in;
    at.x = x.data();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        const ShiftingGradient s = shiftingGradientOf<K>(i, grid, at, hMax, normal != nullptr);
        gradC[i] = s.gradC;
        divR[i] = s.divR;
        if (normal)
        {
            normal[i] = s.normal;
        }
    }
}

} // namespace sph
