#pragma once
// The pressure part of the momentum equation for one pair, as an
// acceleration of particle i.
#include "Vector.H"

namespace sph
{

// Standard form (paper eq. 8): -m_j (P_j/rho_j^2 + P_i/rho_i^2 + Pi_ij) grad_i W_ij.
SPH_HD inline Vector pressureTermStandard(double mj, double Pi, double rhoi, double Pj, double rhoj,
                                          double viscousPi, const Vector& gradW)
{
    return -(mj * (Pj / (rhoj * rhoj) + Pi / (rhoi * rhoi) + viscousPi)) * gradW;
}

// Multiphase form (paper eq. 12, Colagrossi and Landrini 2003):
// -m_j ((P_i + P_j)/(rho_i rho_j) + Pi_ij) grad_i W_ij.
SPH_HD inline Vector pressureTermMultiphase(double mj, double Pi, double rhoi, double Pj, double rhoj,
                                            double viscousPi, const Vector& gradW)
{
    return -(mj * ((Pi + Pj) / (rhoi * rhoj) + viscousPi)) * gradW;
}

} // namespace sph
