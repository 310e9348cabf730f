#pragma once
// 1/(r_ij^2 + eta^2), eta^2 = 0.01 h^2: the regularised inverse square
// distance that the artificial viscosity (eq. 9), the density diffusion
// term and the time step's sigma each divide by. A pair loop forms it once
// and hands it to all three (three divisions a pair become one; a float
// division is five instructions on the GPU, doc/cuda.md "Pair
// arithmetic"); its own type keeps it from being passed where r^2 is meant.
#include "hostDevice.H"

namespace sph
{

template<class Real>
struct InverseSquareDistance
{
    Real value;
};

template<class Real>
SPH_HD inline InverseSquareDistance<Real> inverseSquareDistance(Real r2, Real h)
{
    return {Real(1) / (r2 + Real(0.01) * h * h)};
}

} // namespace sph
