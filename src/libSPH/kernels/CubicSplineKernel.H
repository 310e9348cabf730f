#pragma once
// Cubic spline kernel (Monaghan and Lattanzio 1985), the paper's alternative
// to eq. 4: W = alpha_D [1 - 3/2 q^2 + 3/4 q^3] for q < 1, alpha_D/4 (2 - q)^3
// for 1 <= q < 2, with alpha_D = 10/(7 pi h^2) in 2-D and 1/(pi h^3) in 3-D.
#include "hostDevice.H"

namespace sph
{

template<int Dim, class Real = double>
struct CubicSplineKernel
{
    static_assert(Dim == 2 || Dim == 3, "2-D or 3-D");

    static constexpr Real support = 2;

    // alpha_D h^Dim: W and grad W take 1/h once and multiply by its powers
    // (one division a call instead of three: doc/cuda.md, "Pair arithmetic").
    static constexpr Real alphaUnit =
        Dim == 2 ? Real(10) / (Real(7) * Real(3.14159265358979323846)) : Real(1) / Real(3.14159265358979323846);
    SPH_HD static Real inverseLengthPower(Real ih) { return Dim == 2 ? ih * ih : ih * ih * ih; }
    // alpha_D itself (the normalisation tests check it)
    SPH_HD static Real alpha(Real h) { return alphaUnit * inverseLengthPower(1 / h); }

    SPH_HD static Real W(Real r, Real h)
    {
        const Real ih = 1 / h;
        const Real q = r * ih;
        if (q >= support)
        {
            return 0;
        }
        const Real a = alphaUnit * inverseLengthPower(ih);
        if (q < 1)
        {
            return a * (1 - Real(1.5) * q * q + Real(0.75) * q * q * q);
        }
        const Real b = 2 - q;
        return a * Real(0.25) * b * b * b;
    }

    // grad_i W_ij = F(r, h) (r_i - r_j), F = (dW/dq) / (h r).
    SPH_HD static Real gradFactor(Real r, Real h)
    {
        const Real ih = 1 / h;
        const Real q = r * ih;
        if (q >= support)
        {
            return 0;
        }
        const Real a = alphaUnit * inverseLengthPower(ih) * (ih * ih);
        if (q < 1)
        {
            // dW/dq / q = alpha (-3 + 9/4 q): finite at q = 0.
            return a * (Real(-3) + Real(2.25) * q);
        }
        const Real b = 2 - q;
        return a * Real(-0.75) * b * b / q;
    }
};

} // namespace sph
