#pragma once
// XSPH advection (Monaghan 1989; not in the paper): particles move with
// their velocity smoothed over the neighbours,
//     dr_i/dt = u_i + epsilon sum_j 2 m_j/(rho_i + rho_j) (u_j - u_i) W_ij,
// while the momentum equation keeps u_i. Why (doc/sphSchemes.md,
// advectionVelocity): in a sheared flow the particle-scale part of the
// velocity moves particles off their neighbours' paths; the disorder it
// makes carries the mean shear into particle-scale motion faster than the
// viscous term takes it out, and a laminar water layer at the oil-water
// pipe's speeds loses its profile in 0.3 s (tutorials/twoPhase/layeredChannel).
// The pair weight m_i m_j 2/(rho_i + rho_j) W_ij is symmetric, so sum_i m_i of the
// displacement is zero: the mean advection is the mean velocity.
#include "Vector.H"

namespace sph
{

// One fluid neighbour's part of the smoothing sum: 2 m_j/(rho_i + rho_j) W_ij (u_j - u_i).
SPH_HD inline Vector xsphTerm(double mj, double rhoi, double rhoj, double Wij, const Vector& uji)
{
    return (2 * mj / (rhoi + rhoj) * Wij) * uji;
}

// The displacement over a step dt that XSPH adds to dt u_i.
SPH_HD inline Vector xsphDisplacement(double epsilon, double dt, const Vector& sum)
{
    return (epsilon * dt) * sum;
}

} // namespace sph
