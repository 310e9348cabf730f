#pragma once
// Fickian particle shifting (paper eqs. 14-16; Xu et al. 2009, in the form
// DualSPHysics uses, Skillen et al. 2013): particles move from high to low
// particle concentration by
//     delta r_i = -A h_i |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,
// added to the position update (eq. 15). The paper writes eq. 14 as
// -K grad C with "K = -2": that is DualSPHysics' ShiftCoef = -2, which
// multiplies h |v| dt grad C; here A = -K = 2 is the positive coefficient and
// the sign is in the formula. Two guards, written down in doc/sphSchemes.md:
//   - free surface: where the divergence of position, div r_i =
//     -sum_j V_j r_ij . grad_i W_ij (= dimension inside the fluid), falls below
//     a threshold the kernel is truncated and grad C points out of the fluid;
//     such particles are not shifted (DualSPHysics' ShiftTFS criterion);
//   - the displacement per step is bounded by maxDisplacement * h_i, so a
//     fast particle in a sparse region cannot jump across the kernel.
// An option the paper does not have (interface tangential): at an interface
// between phases, grad C also points across the interface, and the shift
// carries particles into the other phase; with it the component along the
// interface normal n_i = sum_j V_j [phase_j != phase_i] grad_i W_ij is
// removed (as Mokos et al. 2017 do in multiphase DualSPHysics).
// A second option the paper does not have (correctVelocity): a shifted
// particle carries its velocity to its new place unchanged, which in a
// sheared flow mixes the velocities of neighbouring layers; with it the
// velocity is corrected to first order, u(r + dr) = u + (dr . grad) u
// (Xu et al. 2009, Lind et al. 2012), with grad u = sum_j V_j (u_j - u_i)
// grad_i W_ij from the shifting pass. Measured on a shear wave
// (doc/validation.md): it helps at h = 2 dp, not at h = 1.3 dp, where the
// shifting's damping has another cause.
#include "Vector.H"

namespace sph
{

// One neighbour's part of grad C_i (eq. 16): V_j grad_i W_ij.
SPH_HD inline Vector concentrationGradientTerm(double Vj, const Vector& gradW)
{
    return Vj * gradW;
}

// One neighbour's part of the interface normal n_i (towards the other phase).
SPH_HD inline Vector interfaceNormalTerm(double Vj, bool otherPhase, const Vector& gradW)
{
    return otherPhase ? Vj * gradW : Vector();
}

// One neighbour's part of div r_i: -V_j r_ij . grad_i W_ij.
SPH_HD inline double positionDivergenceTerm(double Vj, const Vector& rij, const Vector& gradW)
{
    return -Vj * dot(rij, gradW);
}

// grad u of a particle as its three columns: x = d u / dx, and so on.
struct VelocityGradient
{
    Vector x, y, z;
};

// One neighbour's part of grad u_i: V_j (u_j - u_i) grad_i W_ij, by column.
SPH_HD inline void addVelocityGradientTerm(VelocityGradient& g, double Vj, const Vector& uji, const Vector& gradW)
{
    g.x += (Vj * gradW.x) * uji;
    g.y += (Vj * gradW.y) * uji;
    g.z += (Vj * gradW.z) * uji;
}

// The change of a particle's velocity when it is shifted by dr: (dr . grad) u.
SPH_HD inline Vector shiftedVelocityChange(const Vector& dr, const VelocityGradient& g)
{
    return dr.x * g.x + dr.y * g.y + dr.z * g.z;
}

struct ShiftingCoefficients
{
    double A = 2;                       // -K of eq. 14
    double maxDisplacement = 0.1;       // in units of h
    double freeSurfaceThreshold = 1.5;  // on div r (2-D; 2.75 in 3-D)
    bool tangentialAtInterface = false;
    bool correctVelocity = false;
};

// What the shifting pass writes per particle; a null pointer is not written
// (normal: the tangential option only; gradU: correctVelocity only; xsph:
// advectionVelocity xsph only, XsphAdvection.H).
struct ShiftingOutputs
{
    Vector* gradC = nullptr;
    double* divR = nullptr;
    Vector* normal = nullptr;
    VelocityGradient* gradU = nullptr;
    Vector* xsph = nullptr;
};

// Eq. 14: the shift of particle i over a step dt; normal: n_i (zero away
// from an interface or without the tangential option).
SPH_HD inline Vector shiftingDisplacement(const ShiftingCoefficients& k, double hi, double speed, double dt,
                                          const Vector& gradC, double divR, const Vector& normal = Vector())
{
    if (divR < k.freeSurfaceThreshold)
    {
        return Vector();
    }
    Vector dr = (-k.A * hi * speed * dt) * gradC;
    const double n2 = dot(normal, normal);
    if (k.tangentialAtInterface && n2 > 0)
    {
        dr -= (dot(dr, normal) / n2) * normal;
    }
    const double len = mag(dr), bound = k.maxDisplacement * hi;
    if (len > bound)
    {
        dr *= bound / len;
    }
    return dr;
}

} // namespace sph
