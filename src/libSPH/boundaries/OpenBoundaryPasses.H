#pragma once
// The OpenMP pass of the open boundaries: the state of every buffer particle
// (OpenBoundaryState.H, the function a CUDA kernel would call too).
#include "CellList.H"
#include "DistributionPasses.H"
#include "OpenBoundaryState.H"

#include <vector>

namespace sph
{

// rho[i] and u[i] of every particle with zoneOf[i] >= 0 (its zone), from
// the fluid at the mirror point; the others are left as they are.
template<class K>
void bufferStatePass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in,
                     const PhaseTable& phases, const OpenBoundaryZone* zones, const int* zoneOf, const Vector& g,
                     double hMax, const Vector* uInlet, double t, double* rho, Vector* u)
{
    const PackedParticle* P = packParticles(x, in);
    const NeighbourGrid grid = cells.view();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        if (zoneOf[i] >= 0)
        {
            const BufferState s = bufferStateOf<K>(i, zones[zoneOf[i]], grid, P, phases, g, hMax, uInlet[i], t);
            rho[i] = s.rho;
            u[i] = s.u;
        }
    }
}

} // namespace sph
