#pragma once
// Continuity equation (paper eq. 7): d rho_i/dt = sum_j m_j v_ij . grad_i W_ij.
#include "Vector.H"

namespace sph
{

SPH_HD inline double continuityTerm(double mj, const Vector& vij, const Vector& gradW)
{
    return mj * dot(vij, gradW);
}

} // namespace sph
