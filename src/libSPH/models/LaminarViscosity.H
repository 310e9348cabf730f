#pragma once
// Laminar viscosity (paper eq. 10) for two fluids:
//   dv_i/dt += sum_j m_j 2 mubar_ij / (rho_i rho_j) (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) v_ij
// For one fluid, mubar = rho nu and rho_i ~ rho_j, this is eq. 10's
// 4 nu0 / (rho_i + rho_j). Between phases mubar is a mean of the dynamic
// viscosities: the harmonic mean 2 mu_i mu_j / (mu_i + mu_j) keeps the shear
// stress continuous across the interface (doc/sphSchemes.md, the Couette case).
#include "Vector.H"

namespace sph
{

enum class ViscosityMean
{
    harmonic,
    arithmetic
};

template<ViscosityMean Mean, class Real = double>
SPH_HD inline Real interfaceViscosity(NoDeduce<Real> mui, NoDeduce<Real> muj)
{
    if constexpr (Mean == ViscosityMean::harmonic)
    {
        const Real s = mui + muj;
        return s > 0 ? 2 * mui * muj / s : Real(0);
    }
    else
    {
        return Real(0.5) * (mui + muj);
    }
}

// The pair's share of the kernel's second moment, sum_j V_j (r.grad W) r^2/(r^2 + eta^2):
// -dim in the continuum, a few per cent less on a lattice at h ~ 1.3-1.4 dp
// (and less again through eta). Dividing the viscous sum by it over -dim
// makes the operator exact for quadratic velocity fields on a full lattice,
// which removes the ~2 % excess speed of the two-layer channel flows
// (doc/sphSchemes.md, laplacianCorrection). Only for particles with a full
// support: at a free surface the sum is truncated.
template<class Real>
SPH_HD inline Real laplacianMoment(NoDeduce<Real> Vj, NoDeduce<Real> h, const VectorT<Real>& rij, NoDeduce<Real> r2,
                                   const VectorT<Real>& gradW)
{
    return Vj * dot(rij, gradW) * r2 / (r2 + Real(0.01) * h * h);
}

template<class Real>
SPH_HD inline VectorT<Real> laminarViscosityTerm(NoDeduce<Real> mj, NoDeduce<Real> mubar, NoDeduce<Real> rhoi,
                                                 NoDeduce<Real> rhoj, NoDeduce<Real> h, const VectorT<Real>& rij,
                                                 NoDeduce<Real> r2, const VectorT<Real>& gradW,
                                                 const VectorT<Real>& vij)
{
    return (mj * 2 * mubar / (rhoi * rhoj) * dot(rij, gradW) / (r2 + Real(0.01) * h * h)) * vij;
}

} // namespace sph
