#pragma once
// The state of a buffer particle of an open boundary, written once for both
// backends. Inlets prescribe the velocity and take the pressure from the
// fluid; outlets take the velocity from the fluid and prescribe the
// pressure or take it from the fluid too. "From the fluid" is a zero-gradient extrapolation along the
// normal: the Shepard mean over the fluid around the point that mirrors
// the buffer particle across the boundary plane (as DualSPHysics' inlet and
// outlet buffers do, Tafuni et al. 2018), with the hydrostatic pressure
// difference between the two points added.
#include "NeighbourGrid.H"
#include "OpenBoundaryZone.H"
#include "ParticleKind.H"
#include "ParticleRates.H"
#include "TaitEquationOfState.H"

#include <cmath>

namespace sph
{

// The zone whose buffer holds x, or -1.
SPH_HD inline int bufferZoneOf(const Vector& x, const OpenBoundaryZone* zones, int nZones, double tolerance)
{
    for (int z = 0; z < nZones; ++z)
    {
        if (zones[z].inBuffer(x, tolerance))
        {
            return z;
        }
    }
    return -1;
}

struct BufferState
{
    double rho = 0;
    Vector u;
};

// The density and velocity of buffer particle i of zone z at time t.
// uInlet: the inlet's prescribed velocity of i (before the ramp).
template<class K>
SPH_HD BufferState bufferStateOf(int i, const OpenBoundaryZone& z, const NeighbourGrid& grid, const PackedParticle* P,
                                 const PhaseTable& phases, const Vector& g, double hMax, const Vector& uInlet, double t)
{
    const PackedParticle self = P[i];
    const Vector xm = z.mirror(self.x);
    double sumW = 0, sumP = 0;
    Vector sumU;
    const PackedRecordCursor records{P};
    grid.forEachNeighbour(-1, xm, records, K::support * hMax, [&](int j, const Vector&, double r2) {
        const PackedParticle pj = records.record(j);
        if (!isFluidKind(pj.kind))
        {
            return;
        }
        const double w = K::W(std::sqrt(r2), 0.5 * (self.h + pj.h));
        sumW += w;
        sumP += w * pj.p;
        sumU += w * pj.u;
    });
    const PhaseConstants& ph = phases[self.phase];
    BufferState s;
    s.rho = self.rho;
    s.u = self.u;
    double p = self.p;
    const bool inlet = z.type == OpenBoundaryType::inlet;
    if (inlet)
    {
        s.u = z.ramp(t) * uInlet;
    }
    else if (sumW > 0)
    {
        s.u = sumU / sumW;
    }
    if (inlet || z.extrapolatePressure)
    {
        if (sumW > 0)
        {
            p = sumP / sumW + ph.rho0 * dot(g, self.x - xm);
        }
    }
    else
    {
        p = z.pressure + (z.hydrostatic ? ph.rho0 * dot(g, self.x - z.origin) : 0.0);
    }
    p = p > -0.99 * ph.B ? p : -0.99 * ph.B;
    s.rho = TaitEquationOfState(ph.rho0, ph.gamma, ph.B).density(p);
    return s;
}

} // namespace sph
