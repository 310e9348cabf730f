#pragma once
// Surface tension as a continuum surface force (Brackbill et al. 1992, in
// the SPH form of Morris 2000), an option the paper does not have. With
// the colour c = 1 for the first phase and 0 for the others:
//     n_i     = sum_j V_j (c_j - c_i) grad_i W_ij       (towards the first phase)
//     kappa_i = -div n^_i, over the neighbours with a reliable normal
//               (|n| > 0.01/h), with the first-order corrected gradient
//               (Moments below), so that the sparse normal field at the
//               interface still gives the curvature
//     a_i     = sigma kappa_i n_i / rho_i
// For a drop of the first phase n points inwards and kappa = 1/R (2-D), so
// the force presses the drop and its pressure rises by sigma/R (Laplace).
// Wall particles take no part (they carry no colour).
#include "Vector.H"

namespace sph
{

// The colour of a phase: the first phase against the others.
SPH_HD inline double colourOf(int phase)
{
    return phase == 0 ? 1.0 : 0.0;
}

// One neighbour's part of n_i: V_j (c_j - c_i) grad_i W_ij.
SPH_HD inline Vector colourGradientTerm(double Vj, double dc, const Vector& gradW)
{
    return (Vj * dc) * gradW;
}

// A normal is reliable where it is longer than 0.01/h (Morris 2000).
SPH_HD inline bool reliableNormal(const Vector& n, double h)
{
    return magSqr(n) * h * h > 1e-4;
}

// The gradient of n^ with first-order consistency: G = sum_j V_j
// (n^_j - n^_i) (x) grad_i W_ij and M = sum_j V_j (x_j - x_i) (x) grad_i W_ij
// give grad n^ = G M^-1, whatever the shape of the support (one-sided at
// the edge of the band of reliable normals, where a scalar
// renormalisation is off by a third).
struct Moments
{
    double G[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double M[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

    SPH_HD void add(double Vj, const Vector& dnHat, const Vector& xji, const Vector& gradW)
    {
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b)
            {
                G[a][b] += Vj * dnHat[a] * gradW[b];
                M[a][b] += Vj * xji[a] * gradW[b];
            }
        }
    }
};

// kappa = -div n^ = -tr(G M^-1) over the first dim axes; 0 where M is
// singular (too few neighbours).
SPH_HD inline double curvatureFromMoments(const Moments& m, int dim)
{
    const auto& M = m.M;
    double inv[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    if (dim == 2)
    {
        const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
        if (!(det * det > 1e-12))
        {
            return 0;
        }
        inv[0][0] = M[1][1] / det;
        inv[0][1] = -M[0][1] / det;
        inv[1][0] = -M[1][0] / det;
        inv[1][1] = M[0][0] / det;
    }
    else
    {
        const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1])
            - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
        if (!(det * det > 1e-18))
        {
            return 0;
        }
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b)
            {
                // the adjugate's (a, b) entry is the cofactor of (b, a)
                const int r0 = (b + 1) % 3, r1 = (b + 2) % 3, c0 = (a + 1) % 3, c1 = (a + 2) % 3;
                inv[a][b] = (M[r0][c0] * M[r1][c1] - M[r0][c1] * M[r1][c0]) / det;
            }
        }
    }
    double div = 0;
    for (int a = 0; a < dim; ++a)
    {
        for (int b = 0; b < dim; ++b)
        {
            div += m.G[a][b] * inv[b][a];
        }
    }
    return -div;
}

// The acceleration sigma kappa n / rho.
SPH_HD inline Vector surfaceTensionAcceleration(double sigma, double kappa, const Vector& n, double rho)
{
    return (sigma * kappa / rho) * n;
}

} // namespace sph
