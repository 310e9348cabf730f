#pragma once
// Wendland C4 kernel (Wendland 1995; Dehnen and Aly 2012), a higher-order
// alternative to eq. 4 with the same support: W = alpha_D (1 - q/2)^6
// (35/12 q^2 + 3 q + 1), 0 <= q <= 2, q = r/h, alpha_D = 9/(4 pi h^2) in 2-D
// and 495/(256 pi h^3) in 3-D. Smoother than C2 and free of the pairing
// instability at larger h/dp, at about 1.4 times C2's work per pair.
#include "hostDevice.H"

namespace sph
{

template<int Dim, class Real = double>
struct WendlandC4Kernel
{
    static_assert(Dim == 2 || Dim == 3, "2-D or 3-D");

    static constexpr Real support = 2;

    // alpha_D h^Dim: W and grad W take 1/h once and multiply by its powers
    // (one division a call instead of three: doc/cuda.md, "Pair arithmetic").
    static constexpr Real alphaUnit =
        Dim == 2 ? Real(9) / (Real(4) * Real(3.14159265358979323846)) : Real(495) / (Real(256) * Real(3.14159265358979323846));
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
        const Real a2 = a * a;
        return alphaUnit * inverseLengthPower(ih) * a2 * a2 * a2 * ((Real(35) / Real(12)) * q * q + 3 * q + 1);
    }

    // grad_i W_ij = F(r, h) (r_i - r_j): dW/dq = -14/3 alpha q (1 - q/2)^5
    // (1 + 5/2 q), divided by h r = h^2 q.
    SPH_HD static Real gradFactor(Real r, Real h)
    {
        const Real ih = 1 / h;
        const Real q = r * ih;
        if (q >= support)
        {
            return 0;
        }
        const Real a = 1 - Real(0.5) * q;
        const Real a2 = a * a;
        return (Real(-14) / Real(3)) * alphaUnit * inverseLengthPower(ih) * (ih * ih) * a2 * a2 * a * (1 + Real(2.5) * q);
    }
};

} // namespace sph
