// Kernel functions: normalisation over the plane / space, compact support,
// the gradient against a finite difference, and the paper's eq. 4 values.
#include "CubicSplineKernel.H"
#include "TaitEquationOfState.H"
#include "WendlandC2Kernel.H"
#include "WendlandC4Kernel.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace
{

// Integral of W over the plane (2-D) or space (3-D) by the midpoint rule in r.
template<class K, int Dim>
double integral(double h)
{
    const int n = 20000;
    const double R = 2 * h, dr = R / n;
    double s = 0;
    for (int i = 0; i < n; ++i)
    {
        const double r = (i + 0.5) * dr;
        s += K::W(r, h) * (Dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r) * dr;
    }
    return s;
}

template<class K>
void checkGradient(double h)
{
    for (double q : {0.05, 0.3, 0.99, 1.0, 1.01, 1.5, 1.9})
    {
        const double r = q * h, e = 1e-7 * h;
        const double dWdr = (K::W(r + e, h) - K::W(r - e, h)) / (2 * e);
        EXPECT_NEAR(K::gradFactor(r, h) * r, dWdr, 1e-6 * std::abs(dWdr) + 1e-9) << "q = " << q;
    }
}

} // namespace

TEST(Kernels, wendlandIsNormalised)
{
    for (double h : {0.013, 1.0, 2.5})
    {
        EXPECT_NEAR((integral<WendlandC2Kernel<2>, 2>(h)), 1.0, 1e-7) << h;
        EXPECT_NEAR((integral<WendlandC2Kernel<3>, 3>(h)), 1.0, 1e-7) << h;
    }
}

TEST(Kernels, cubicSplineIsNormalised)
{
    for (double h : {0.013, 1.0})
    {
        EXPECT_NEAR((integral<CubicSplineKernel<2>, 2>(h)), 1.0, 1e-7);
        EXPECT_NEAR((integral<CubicSplineKernel<3>, 3>(h)), 1.0, 1e-7);
    }
}

TEST(Kernels, wendlandC4IsNormalised)
{
    for (double h : {0.013, 1.0, 2.5})
    {
        EXPECT_NEAR((integral<WendlandC4Kernel<2>, 2>(h)), 1.0, 1e-7) << h;
        EXPECT_NEAR((integral<WendlandC4Kernel<3>, 3>(h)), 1.0, 1e-7) << h;
    }
}

// C4 is flatter than C2 at the centre and smooth to the second derivative
// there and at the support's edge (where W, W' and W'' vanish): the
// properties that set it apart.
TEST(Kernels, wendlandC4ValuesAndSmoothness)
{
    const double h = 0.5;
    EXPECT_EQ((WendlandC4Kernel<2>::W(2 * h, h)), 0.0);
    EXPECT_EQ((WendlandC4Kernel<3>::gradFactor(2.01 * h, h)), 0.0);
    const double a2 = 9 / (4 * M_PI * h * h);
    EXPECT_DOUBLE_EQ((WendlandC4Kernel<2>::W(0, h)), a2);
    // q = 1: (1/2)^6 (35/12 + 3 + 1) = 83/768.
    EXPECT_DOUBLE_EQ((WendlandC4Kernel<2>::W(h, h)), a2 * 83.0 / 768.0);
    EXPECT_DOUBLE_EQ((WendlandC4Kernel<3>::alpha(h)), 495 / (256 * M_PI * h * h * h));
    // dW/dr -> 0 like r at the centre, so F = (dW/dr)/r is finite there:
    // -14/3 alpha / h^2.
    EXPECT_NEAR((WendlandC4Kernel<2>::gradFactor(0, h)), -14.0 / 3.0 * a2 / (h * h), 1e-12 * a2 / (h * h));
    // Near the edge W falls as (2 - q)^6: at q = 1.99 it is 1e-12 of alpha or less.
    EXPECT_LT((WendlandC4Kernel<2>::W(1.99 * h, h)), 1e-12 * a2);
    EXPECT_GT((WendlandC2Kernel<2>::W(1.99 * h, h)), 1e-9 * (WendlandC2Kernel<2>::alpha(h)));
}

TEST(Kernels, compactSupportAndPaperValues)
{
    const double h = 0.5;
    EXPECT_EQ((WendlandC2Kernel<2>::W(2 * h, h)), 0.0);
    EXPECT_EQ((WendlandC2Kernel<3>::W(3 * h, h)), 0.0);
    EXPECT_EQ((WendlandC2Kernel<2>::gradFactor(2.1 * h, h)), 0.0);
    EXPECT_EQ((CubicSplineKernel<2>::W(2 * h, h)), 0.0);
    // Eq. 4 at q = 0 and q = 1: alpha and alpha (1/2)^4 3.
    const double a2 = 7 / (4 * M_PI * h * h);
    EXPECT_DOUBLE_EQ((WendlandC2Kernel<2>::W(0, h)), a2);
    EXPECT_DOUBLE_EQ((WendlandC2Kernel<2>::W(h, h)), a2 * 3.0 / 16.0);
    EXPECT_DOUBLE_EQ((WendlandC2Kernel<3>::alpha(h)), 21 / (16 * M_PI * h * h * h));
}

TEST(Kernels, gradientMatchesFiniteDifference)
{
    checkGradient<WendlandC2Kernel<2>>(0.013);
    checkGradient<WendlandC2Kernel<3>>(0.7);
    checkGradient<CubicSplineKernel<2>>(0.013);
    checkGradient<CubicSplineKernel<3>>(0.7);
    checkGradient<WendlandC4Kernel<2>>(0.013);
    checkGradient<WendlandC4Kernel<3>>(0.7);
}

TEST(TaitEquationOfState, pressureAndDensityAreInverse)
{
    const TaitEquationOfState eos(1000, 7, TaitEquationOfState::bFromSoundSpeed(20, 1000, 7));
    EXPECT_DOUBLE_EQ(eos.B, 20.0 * 20.0 * 1000 / 7);
    EXPECT_EQ(eos.pressure(1000), 0.0);
    // 1% compression: B (1.01^7 - 1)
    EXPECT_NEAR(eos.pressure(1010), eos.B * (std::pow(1.01, 7) - 1), 1e-9);
    for (double p : {-1000.0, 0.0, 19620.0, 1e5})
    {
        EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-8 * std::max(1.0, std::abs(p)));
    }
    EXPECT_NEAR(eos.soundSpeed(1000), 20, 1e-12);
}
