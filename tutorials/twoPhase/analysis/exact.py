#!/usr/bin/python3
"""Exact steady solutions of the two-layer channel flows of the twoPhase tutorials.

A 2-D channel of height H between walls at y = -H/2 and y = +H/2, periodic in
x, holds two immiscible fluids: the bottom one in -H/2 < y < yi, the top one
in yi < y < H/2 (yi = 0 in the paper). Each has a density rho_k and a
kinematic viscosity nu_k; the dynamic viscosity is mu_k = rho_k nu_k. A body
force F per unit mass and a pressure gradient dp/dx = -G act along x on both
fluids, a force f_k = rho_k F + G per unit volume; the walls move along x at
U_bottom and U_top. The steady, fully developed flow u(y) satisfies

    d/dy (mu du/dy) = -f                    in each layer,
    u(-H/2) = U_bottom,  u(H/2) = U_top     (no slip),
    u and mu du/dy continuous at y = yi     (velocity and shear stress).

With the shear stress tau = mu du/dy, tau' = -f, so tau is linear in each
layer: tau(y) = tau_i - f_k (y - yi), tau_i the interface stress.
Integrating du/dy = tau/mu from each wall, with d_b = yi + H/2 and
d_t = H/2 - yi the layer thicknesses:

    u_b(y) = U_bottom + [tau_i (y + H/2) - (f_b / 2) ((y - yi)^2 - d_b^2)] / mu_b
    u_t(y) = U_top    - [tau_i (H/2 - y) - (f_t / 2) (d_t^2 - (y - yi)^2)] / mu_t

and continuity of u at yi fixes tau_i:

    tau_i (d_b/mu_b + d_t/mu_t) = (U_top - U_bottom) + (f_t d_t^2/mu_t - f_b d_b^2/mu_b) / 2.

Poiseuille (F > 0 or G > 0, walls fixed) is piecewise quadratic; Couette
(F = G = 0, top wall moving) is piecewise linear with tau = tau_i
everywhere. stratified() inverts the layers' flow rates for the interface
height and G (the developed state of the oil-water pipe,
tutorials/openBoundaries/analysis/oilWaterPipe.py).

Pure Python (math only) so that it runs wherever /usr/bin/python3 does;
numpy is not needed.
"""

import math
import sys

# --------------------------------------------------------------------------
# The cases (paper Tables 1 and 3; viscosities read as kinematic, m^2/s)

H = 1.0e-3            # channel height [m], walls at y = -H/2 and y = +H/2
LENGTH = 1.0e-3       # periodic length in x [m]

CASES = {
    "poiseuille": {
        # Table 1: phase I (lower density, less viscous) on top, phase II at
        # the bottom; body force F = 1e-4 m/s^2 along x; walls fixed.
        "bottom": {"name": "phaseII", "rho": 1000.0, "nu": 1.0e-6},
        "top": {"name": "phaseI", "rho": 500.0, "nu": 0.5e-6},
        "F": 1.0e-4,
        "U_bottom": 0.0,
        "U_top": 0.0,
        # Paper Table 2: (particles, dp [m], h0 [m], %RMSE)
        "paper": [(700, 4.0e-5, 5.65e-5, 8.44e-5),
                  (1188, 3.0e-5, 4.24e-5, 6.01e-5),
                  (2600, 2.0e-5, 2.82e-5, 3.55e-5)],
    },
    "couette": {
        # Table 3: phase 1 (rho 1000, nu 0.5e-6) at the bottom, phase 2
        # (rho 2000, nu 1e-6) on top; top wall moves at Vp = 1e-3 m/s.
        "bottom": {"name": "phase1", "rho": 1000.0, "nu": 0.5e-6},
        "top": {"name": "phase2", "rho": 2000.0, "nu": 1.0e-6},
        "F": 0.0,
        "U_bottom": 0.0,
        "U_top": 1.0e-3,
        # Paper Table 4 (its second h0, 0.0424 mm, is not sqrt(2)*0.04 mm)
        "paper": [(2277, 5.0e-5, 7.07e-5, 1.0e-6),
                  (5976, 4.0e-5, 4.24e-5, 1.31e-6),
                  (12948, 2.0e-5, 2.82e-5, 9.63e-7)],
    },
}

# The paper's numbers for its printed formulas
PAPER_DELTA_P = 1.83e-7   # Pa, section 3.1
PAPER_L = 1.0e-3          # m, "the length of the container"
PAPER_B = 0.5e-3          # m, b (Poiseuille) and b1 = b2 (Couette)


class TwoLayerFlow:
    """Steady two-layer channel flow; see the module docstring."""

    def __init__(self, rho_bottom, nu_bottom, rho_top, nu_top, F=0.0,
                 U_bottom=0.0, U_top=0.0, y_interface=0.0, height=H, G=0.0):
        if not -0.5 * height < y_interface < 0.5 * height:
            raise ValueError("the interface must lie inside the channel")
        for v in (rho_bottom, nu_bottom, rho_top, nu_top, height):
            if not v > 0:
                raise ValueError("densities, viscosities and height must be positive")
        self.H = float(height)
        self.yB = -0.5 * self.H
        self.yT = 0.5 * self.H
        self.yi = float(y_interface)
        self.rho_b, self.nu_b = float(rho_bottom), float(nu_bottom)
        self.rho_t, self.nu_t = float(rho_top), float(nu_top)
        self.mu_b = self.rho_b * self.nu_b
        self.mu_t = self.rho_t * self.nu_t
        self.F, self.G = float(F), float(G)
        self.f_b = self.rho_b * self.F + self.G
        self.f_t = self.rho_t * self.F + self.G
        self.U_b, self.U_t = float(U_bottom), float(U_top)
        self.d_b = self.yi - self.yB
        self.d_t = self.yT - self.yi
        self.tau_i = ((self.U_t - self.U_b)
                      + 0.5 * (self.f_t * self.d_t ** 2 / self.mu_t - self.f_b * self.d_b ** 2 / self.mu_b)) \
            / (self.d_b / self.mu_b + self.d_t / self.mu_t)

    # layer properties -----------------------------------------------------
    def in_bottom(self, y):
        return y <= self.yi

    def rho(self, y):
        return self.rho_b if self.in_bottom(y) else self.rho_t

    def nu(self, y):
        return self.nu_b if self.in_bottom(y) else self.nu_t

    def mu(self, y):
        return self.mu_b if self.in_bottom(y) else self.mu_t

    def force(self, y):
        """The driving force per unit volume, rho F + G."""
        return self.f_b if self.in_bottom(y) else self.f_t

    # solution ------------------------------------------------------------
    def u_bottom(self, y):
        """The bottom layer's formula (also evaluated beyond its layer)."""
        return self.U_b + (self.tau_i * (y - self.yB)
                           - 0.5 * self.f_b * ((y - self.yi) ** 2 - self.d_b ** 2)) / self.mu_b

    def u_top(self, y):
        """The top layer's formula (also evaluated beyond its layer)."""
        return self.U_t - (self.tau_i * (self.yT - y)
                           - 0.5 * self.f_t * (self.d_t ** 2 - (y - self.yi) ** 2)) / self.mu_t

    def u(self, y):
        return self.u_bottom(y) if self.in_bottom(y) else self.u_top(y)

    def tau(self, y):
        """Shear stress mu du/dy."""
        return self.tau_i - self.force(y) * (y - self.yi)

    def dudy(self, y):
        return self.tau(y) / self.mu(y)

    def u_interface(self):
        return self.u_bottom(self.yi)

    def flow_rates(self):
        """(bottom, top) flow rates per unit depth [m^2/s]: the integrals of
        u_b and u_t over their layers."""
        q_b = self.U_b * self.d_b + (0.5 * self.tau_i * self.d_b ** 2 + self.f_b * self.d_b ** 3 / 3) / self.mu_b
        q_t = self.U_t * self.d_t - (0.5 * self.tau_i * self.d_t ** 2 - self.f_t * self.d_t ** 3 / 3) / self.mu_t
        return q_b, q_t

    def umax(self):
        """max |u| over the channel: at a wall, the interface, or where tau = 0."""
        return max(abs(self.u(y)) for y in self.candidates())

    def argmax(self):
        return max(self.candidates(), key=lambda y: abs(self.u(y)))

    def candidates(self):
        """Where |u| may peak: the walls, the interface and where tau = 0."""
        ys = [self.yB, self.yi, self.yT]
        for f, lo, hi in ((self.f_b, self.yB, self.yi), (self.f_t, self.yi, self.yT)):
            if f != 0:
                y0 = self.yi + self.tau_i / f
                if lo < y0 < hi:
                    ys.append(y0)
        return ys

    # transient -----------------------------------------------------------
    def mode_equation(self, lam):
        """Zero at a decay rate lam of the start-up transient.

        A free mode u = phi(y) exp(-lam t) of rho u_t = (mu u_y)_y vanishing
        on both walls is phi = A sin(k_b (y + H/2)) below the interface and
        B sin(k_t (H/2 - y)) above it, k = sqrt(lam/nu); continuity of phi
        and of mu phi' at yi gives
            mu_b k_b cos(k_b d_b) sin(k_t d_t) + mu_t k_t cos(k_t d_t) sin(k_b d_b) = 0.
        """
        kb = math.sqrt(lam / self.nu_b)
        kt = math.sqrt(lam / self.nu_t)
        return (self.mu_b * kb * math.cos(kb * self.d_b) * math.sin(kt * self.d_t)
                + self.mu_t * kt * math.cos(kt * self.d_t) * math.sin(kb * self.d_b))

    def decay_rate(self):
        """The smallest decay rate lam_1 [1/s] of the transient (bisection)."""
        # Bracket: the rate lies between the single-fluid rates of the two
        # fluids' properties; scan up from well below the smaller one.
        lam = 1e-3 * math.pi ** 2 * min(self.nu_b, self.nu_t) / self.H ** 2
        step = 1.01
        f0 = self.mode_equation(lam)
        while self.mode_equation(lam * step) * f0 > 0:
            lam *= step
            if lam > 1e6 * math.pi ** 2 * max(self.nu_b, self.nu_t) / self.H ** 2:
                raise RuntimeError("no decay rate found")
        a, b = lam, lam * step
        for _ in range(200):
            m = 0.5 * (a + b)
            if self.mode_equation(m) * f0 > 0:
                a = m
            else:
                b = m
        return 0.5 * (a + b)

    def mode(self, y, lam=None):
        """The slowest mode shape (unit amplitude in the bottom layer)."""
        lam = self.decay_rate() if lam is None else lam
        kb = math.sqrt(lam / self.nu_b)
        kt = math.sqrt(lam / self.nu_t)
        A = 1.0
        B = A * math.sin(kb * self.d_b) / math.sin(kt * self.d_t)
        if self.in_bottom(y):
            return A * math.sin(kb * (y - self.yB))
        return B * math.sin(kt * (self.yT - y))


def stratified(rho_bottom, nu_bottom, rho_top, nu_top, q_bottom, q_top, height, tol=1e-12):
    """The pressure-driven flow (F = 0, walls fixed) whose layers carry the
    flow rates q_bottom and q_top [m^2/s]: the interface height from their
    ratio (which grows with it: bisection), G from the bottom layer's rate
    (linear in G)."""
    if not (q_bottom > 0 and q_top > 0):
        raise ValueError("both flow rates must be positive")

    def layers(yi, G=1.0):
        return TwoLayerFlow(rho_bottom, nu_bottom, rho_top, nu_top, y_interface=yi, height=height, G=G)
    lo, hi = -0.5 * height * (1 - 1e-9), 0.5 * height * (1 - 1e-9)
    target = q_bottom / q_top
    while hi - lo > tol * height:
        mid = 0.5 * (lo + hi)
        qb, qt = layers(mid).flow_rates()
        lo, hi = (mid, hi) if qb / qt < target else (lo, mid)
    yi = 0.5 * (lo + hi)
    return layers(yi, q_bottom / layers(yi).flow_rates()[0])


def flow(case, y_interface=0.0):
    """The TwoLayerFlow of a case of CASES ('poiseuille' or 'couette')."""
    c = CASES[case]
    return TwoLayerFlow(c["bottom"]["rho"], c["bottom"]["nu"], c["top"]["rho"], c["top"]["nu"],
                        F=c["F"], U_bottom=c["U_bottom"], U_top=c["U_top"], y_interface=y_interface)


# --------------------------------------------------------------------------
# The paper's formulas, as printed

def paper_poiseuille(y):
    """Eqs. (23)-(24) with Delta P = 1.83e-7 Pa, L = 1 mm, b = 0.5 mm.

    mu^I = 0.5e-6 and mu^II = 1e-6 are Table 1's numbers as printed (m^2/s).
    As printed, eq. (23) vanishes at y = -b and eq. (24) at y = +b: fluid I
    fills -b < y < 0 of the formula's axis (the axis of Bird, Stewart and
    Lightfoot, the paper's ref. [28]). Fluid I is on top in the case, so
    the formula's coordinate is -y: eq. (23) is used for y > 0, eq. (24)
    for y < 0. The formula assumes one uniform pressure gradient
    Delta P / L and no density difference.
    """
    muI, muII = CASES["poiseuille"]["top"]["nu"], CASES["poiseuille"]["bottom"]["nu"]
    b = PAPER_B
    s = muI + muII
    eta = -y / b                                  # the formula's y/b
    if y >= 0:                                    # fluid I, eq. (23)
        return PAPER_DELTA_P * b ** 2 / (2 * muI * PAPER_L) * (2 * muI / s + (muI - muII) / s * eta - eta ** 2)
    return PAPER_DELTA_P * b ** 2 / (2 * muII * PAPER_L) * (2 * muII / s + (muI - muII) / s * eta - eta ** 2)


def paper_couette(y):
    """Eqs. (26)-(27) as printed, b1 = b2 = 0.5 mm, y measured from the bottom wall.

    mu1 = 0.5e-6 and mu2 = 1e-6 are Table 3's numbers as printed (m^2/s).
    Eq. (26) has mu1 where the continuous-stress solution has mu2, so the
    printed profile jumps at the interface.
    """
    mu1, mu2 = CASES["couette"]["bottom"]["nu"], CASES["couette"]["top"]["nu"]
    Vp = CASES["couette"]["U_top"]
    b1 = b2 = PAPER_B
    yp = y + 0.5 * H                             # the paper's y: 0 on the bottom wall
    D = mu2 * b1 + mu1 * b2
    if yp <= b1:
        return mu1 * Vp / D * yp                  # eq. (26), as printed
    return Vp / D * (mu1 * (yp - b1) + mu2 * b1)  # eq. (27)


def paper_formula(case):
    return {"poiseuille": paper_poiseuille, "couette": paper_couette}[case]


def paper_umax(case, n=20001):
    f = paper_formula(case)
    return max(abs(f(-0.5 * H + H * i / (n - 1))) for i in range(n))


# --------------------------------------------------------------------------
# Set-up numbers: time steps and end time

def time_steps(dp, c0, nu_max, hByDp=math.sqrt(2.0), maxCo=0.2):
    """(h, acoustic step 0.2 h/c0, viscous step 0.125 h^2/nu_max)."""
    h = hByDp * dp
    return h, maxCo * h / c0, 0.125 * h * h / nu_max


def _main(argv):
    cases = argv[1:] or ["poiseuille", "couette"]
    for case in cases:
        if case not in CASES:
            sys.stderr.write("exact.py: unknown case '%s'; valid: %s\n" % (case, " ".join(CASES)))
            return 1
        f = flow(case)
        lam = f.decay_rate()
        nu_min = min(f.nu_b, f.nu_t)
        print("%s (interface at y = 0):" % case)
        print("  mu_bottom = %.6g Pa s, mu_top = %.6g Pa s" % (f.mu_b, f.mu_t))
        print("  interface stress tau_i = %.6g Pa, interface velocity = %.6g m/s" % (f.tau_i, f.u_interface()))
        print("  max |u| = %.6g m/s at y = %.6g m" % (f.umax(), f.argmax()))
        print("  paper formula: max |u| = %.6g m/s, at y = 0: %.6g (from below) %.6g (from above) m/s"
              % (paper_umax(case), paper_formula(case)(-1e-12), paper_formula(case)(1e-12)))
        print("  slowest decay rate lam_1 = %.6g 1/s (time %.6g s); H^2/(pi^2 nu_min) = %.6g s"
              % (lam, 1 / lam, H * H / (math.pi ** 2 * nu_min)))
        print("  time for a unit mode to fall to 1e-4: %.4g s" % (math.log(1e4) / lam))
        for y in [-0.5e-3 + 0.05e-3 * i for i in range(21)]:
            print("    y = %+8.3e  u = %.6e  paper = %.6e" % (y, f.u(y), paper_formula(case)(y)))
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv))
