#pragma once
// The particle-distribution passes of the multiphase model, templated on the
// kernel only: the pilot density of the variable smoothing length (eq. 17)
// and the concentration gradient and position divergence of shifting
// (eqs. 14-16). They run only when a case enables those models.
#include "CellList.H"
#include "ParticleKind.H"
#include "ParticleRates.H"
#include "ParticleShifting.H"
#include "VariableSmoothingLength.H"

#include <cmath>
#include <vector>

namespace sph
{

// rhoHat[i] for every fluid particle (walls and all kinds count as neighbours).
template<class K>
void pilotDensityPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double h0,
                      double* rhoHat)
{
    const double radius = K::support * h0;
    const double W0 = K::W(0, h0);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        if (in.kind[i] != static_cast<int>(ParticleKind::fluid))
        {
            rhoHat[i] = 0;
            continue;
        }
        double sum = pilotDensityTerm(in.m[i], W0);
        cells.forEachNeighbour(i, x[static_cast<std::size_t>(i)], x, radius, [&](int j, const Vector&, double r2) {
            sum += pilotDensityTerm(in.m[j], K::W(std::sqrt(r2), h0));
        });
        rhoHat[i] = sum;
    }
}

// gradC[i] and divR[i] for every fluid particle, with the pair mean h;
// normal[i] (when not null): the interface normal towards the other phase.
template<class K>
void shiftingGradientPass(const CellList& cells, const std::vector<Vector>& x, const RateInputs& in, double hMax,
                          Vector* gradC, double* divR, Vector* normal = nullptr)
{
    const double radius = K::support * hMax;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < in.n; ++i)
    {
        Vector g, n;
        double div = 0;
        if (in.kind[i] == static_cast<int>(ParticleKind::fluid))
        {
            const double hi = in.h[i];
            const int phi = in.phase[i];
            cells.forEachNeighbour(i, x[static_cast<std::size_t>(i)], x, radius, [&](int j, const Vector& rij, double r2) {
                const double hij = 0.5 * (hi + in.h[j]);
                const double r = std::sqrt(r2);
                if (r >= K::support * hij)
                {
                    return;
                }
                const Vector gradW = K::gradFactor(r, hij) * rij;
                const double Vj = in.m[j] / in.rho[j];
                g += concentrationGradientTerm(Vj, gradW);
                div += positionDivergenceTerm(Vj, rij, gradW);
                if (normal)
                {
                    const bool other = in.kind[j] == static_cast<int>(ParticleKind::fluid) && in.phase[j] != phi;
                    n += interfaceNormalTerm(Vj, other, gradW);
                }
            });
        }
        gradC[i] = g;
        divR[i] = div;
        if (normal)
        {
            normal[i] = n;
        }
    }
}

} // namespace sph
