"""Linear, inviscid stability of a shear layer with Rayleigh's broken-line
velocity profile (u = -dU/2 below -d/2, dU y/d across, +dU/2 above d/2)
and a density jump at y = 0 (rho1 below, rho2 above), no gravity. In each
of the four layers the streamfunction amplitude is A e^{ky} + B e^{-ky}
(u'' = 0 there); continuity of the displacement and of the pressure at
the three interfaces is linear in the phase speed c, so c follows from a
generalised eigenvalue problem. The growth rate is k Im(c): the vortex
sheet's k dU sqrt(rho1 rho2)/(rho1 + rho2) as d -> 0, Rayleigh's (dU/2d)
sqrt(exp(-2kd) - (1 - kd)^2) for rho1 = rho2."""
import math

import numpy as np
import scipy.linalg


def growthRate(k, dU, d, rho1, rho2):
    """The largest growth rate [1/s] of wavenumber k for layer thickness d."""
    if k * d < 1e-4:  # the sheet (the 6 x 6 system is ill-conditioned below)
        return k * dU * math.sqrt(rho1 * rho2) / (rho1 + rho2)
    ys = (-d / 2, 0.0, d / 2)
    U = lambda y: max(-dU / 2, min(dU / 2, dU * y / d))
    # unknowns: the coefficients of e^{ky} and e^{-ky} per region, bounded
    # far away: (a0, a1, b1, a2, b2, b3)
    def basis(region, y):
        e, f = math.exp(k * y), math.exp(-k * y)
        row = np.zeros(6)
        drow = np.zeros(6)
        if region == 0:
            row[0], drow[0] = e, k * e
        elif region == 3:
            row[5], drow[5] = f, -k * f
        else:
            i = 1 + 2 * (region - 1)
            row[i], row[i + 1] = e, f
            drow[i], drow[i + 1] = k * e, -k * f
        return row, drow
    rho = [rho1, rho1, rho2, rho2]
    slope = [0.0, dU / d, dU / d, 0.0]
    M0 = np.zeros((6, 6))
    M1 = np.zeros((6, 6))
    for m, y in enumerate(ys):
        below, above = m, m + 1
        pb, dpb = basis(below, y)
        pa, dpa = basis(above, y)
        # phi continuous (U is, and U != c for an unstable mode)
        M0[2 * m] = pa - pb
        # pressure: rho ((U - c) phi' - U' phi) continuous
        u = U(y)
        M0[2 * m + 1] = rho[above] * (u * dpa - slope[above] * pa) - rho[below] * (u * dpb - slope[below] * pb)
        M1[2 * m + 1] = -(rho[above] * dpa - rho[below] * dpb)
    c = scipy.linalg.eigvals(M0, -M1)
    c = c[np.isfinite(c)]
    return float(max(0.0, (k * c.imag).max())) if c.size else 0.0


def _rayleighProblem(y, U, rho, k):
    """A phi = c B phi for the interior points of the uniform grid y (phi = 0
    at its ends): the Rayleigh equation with variable density in flux form
    (see profileGrowthRate)."""
    y, U, rho = (np.asarray(a, dtype=float) for a in (y, U, rho))
    dy = y[1] - y[0]
    n = len(y) - 2                     # interior points
    rh = 0.5 * (rho[1:] + rho[:-1])    # half points i + 1/2, i = 0 .. n
    Uh = 0.5 * (U[1:] + U[:-1])
    dUh = (U[1:] - U[:-1]) / dy
    A = np.zeros((n, n))
    B = np.zeros((n, n))
    for i in range(n):
        j = i + 1                      # grid index
        # flux F_{j+1/2} = rh [Uh (phi_{j+1} - phi_j)/dy - dUh (phi_{j+1} + phi_j)/2]
        for half, sign in ((j, 1.0), (j - 1, -1.0)):
            cNext = rh[half] * (Uh[half] / dy - 0.5 * dUh[half]) * sign / dy
            cThis = rh[half] * (-Uh[half] / dy - 0.5 * dUh[half]) * sign / dy
            gNext = rh[half] / dy * sign / dy
            gThis = -rh[half] / dy * sign / dy
            lo, hi = (half, half + 1)  # the flux's two grid points
            for g, ca, cb in ((lo, cThis, gThis), (hi, cNext, gNext)):
                if 1 <= g <= n:
                    A[i, g - 1] += ca
                    B[i, g - 1] += cb
        A[i, i] -= k * k * rho[j] * U[j]
        B[i, i] -= k * k * rho[j]
    return A, B


def profileGrowthRate(y, U, rho, k):
    """The largest growth rate [1/s] of wavenumber k for any sampled profile
    U(y), rho(y) on a uniform grid y between walls at its ends (phi = 0
    there). The linearised inviscid equations without gravity give, for the
    streamfunction amplitude phi and the phase speed c,
        (rho ((U - c) phi' - U' phi))' = k^2 rho (U - c) phi,
    linear in c: a generalised eigenvalue problem A phi = c B phi, written in
    flux form (rho, U and U' at the half points), so that a density jump
    keeps the pressure continuous. What a measured (smooth, density-
    weighted) SPH profile supports, where the broken line only matches its
    thickness."""
    c = scipy.linalg.eigvals(*_rayleighProblem(y, U, rho, k))
    c = c[np.isfinite(c)]
    return float(max(0.0, (k * c.imag).max())) if c.size else 0.0


def profileEigenmode(y, U, rho, k):
    """The fastest-growing mode of the same problem: (growth rate [1/s], its
    complex phase speed c, its streamfunction amplitude phi on every point
    of y, zero at the walls; the perturbation is Re(phi(y) e^{i k (x - c t)}),
    u = dpsi/dy, v = -dpsi/dx). Normalised to phi = 1 where |phi| is largest."""
    c, V = scipy.linalg.eig(*_rayleighProblem(y, U, rho, k))
    keep = np.isfinite(c)
    c, V = c[keep], V[:, keep]
    m = int(np.argmax(c.imag))
    phi = np.zeros(len(y), dtype=complex)
    phi[1:-1] = V[:, m]
    phi /= phi[np.argmax(np.abs(phi))]
    return float(max(0.0, k * c[m].imag)), complex(c[m]), phi


def selfCheck():
    """The two limits above; a list of what failed."""
    k, failures = 2 * math.pi * 6, []
    sheet = k * math.sqrt(2e6) / 3000
    if abs(growthRate(k, 1.0, 1e-5, 1000, 2000) / sheet - 1) > 1e-3:
        failures.append("shearLayerTheory: the thin layer does not give the vortex sheet's rate")
    for d in (0.004, 0.02):
        kd = k * d
        rayleigh = math.sqrt(math.exp(-2 * kd) - (1 - kd) ** 2) / (2 * d)
        if abs(growthRate(k, 1.0, d, 1000, 1000) / rayleigh - 1) > 1e-9:
            failures.append("shearLayerTheory: one density does not give Rayleigh's rate at d = %g" % d)
    return failures


if __name__ == "__main__":
    problems = selfCheck()
    print("\n".join(problems) or "shearLayerTheory: both limits hold")
    raise SystemExit(1 if problems else 0)
