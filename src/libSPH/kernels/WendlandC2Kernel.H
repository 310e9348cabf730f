#pragma once
// Wendland C2 kernel (paper eq. 4): W = alpha_D (1 - q/2)^4 (2q + 1), 0 <= q <= 2,
// q = r/h, alpha_D = 7/(4 pi h^2) in 2-D and 21/(16 pi h^3) in 3-D (the paper
// prints h^2 for 3-D; h^3 is what normalises it).
#include "hostDevice.H"

namespace sph
{

template<int Dim, class Real = double>
struct WendlandC2Kernel
{
    static_assert(Dim == 2 || Dim == 3, "2-D or 3-D");

    // Support radius in units of h.
    static constexpr Real support = 2;

    // alpha_D h^Dim: W and grad W take 1/h once and multiply by its powers
    // (one division a call instead of three: doc/cuda.md, "Pair arithmetic").
    static constexpr Real alphaUnit =
        Dim == 2 ? Real(7) / (Real(4) * Real(3.14159265358979323846)) : Real(21) / (Real(16) * Real(3.14159265358979323846));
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
        const Real a = 1 - Real(0.5) * q;
        return alphaUnit * inverseLengthPower(ih) * a * a * a * a * (2 * q + 1);
    }

    // grad_i W_ij = F(r, h) (r_i - r_j): dW/dr = -5 alpha q (1 - q/2)^3 / h,
    // divided by r.
    SPH_HD static Real gradFactor(Real r, Real h)
    {
        const Real ih = 1 / h;
        const Real q = r * ih;
        if (q >= support)
        {
            return 0;
        }
        const Real a = 1 - Real(0.5) * q;
        return Real(-5) * alphaUnit * inverseLengthPower(ih) * (ih * ih) * a * a * a;
    }
};

} // namespace sph
