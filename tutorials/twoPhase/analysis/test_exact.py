#!/usr/bin/python3
"""Tests of exact.py and validate.py (plain asserts).

    /usr/bin/python3 tutorials/twoPhase/analysis/test_exact.py

Checks that the exact solutions satisfy the ODE, the wall and interface
conditions, agree with an independent finite-volume solution and with the
single-fluid limits; that the paper's formulas are evaluated as printed; and
that validate.py, run on synthetic runs (the exact profile plus a known
perturbation, written as sphFoam and the sets function object would), gives
the expected error figures and exit status. Uses the case dictionaries of
../poiseuilleTwoPhase and ../couetteTwoPhase, so it also checks that they
match the parameters of exact.py. Exits 0 and prints OK when all pass.
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import exact      # noqa: E402
import foamdict   # noqa: E402
import validate   # noqa: E402

CASE_DIRS = {
    "poiseuille": os.path.join(HERE, "..", "poiseuilleTwoPhase"),
    "couette": os.path.join(HERE, "..", "couetteTwoPhase"),
}


def close(a, b, rel=1e-9, abs_=0.0):
    return abs(a - b) <= max(rel * max(abs(a), abs(b)), abs_)


# --------------------------------------------------------------------------
# exact solutions

def check_flow(f):
    """ODE, boundary and interface conditions of one TwoLayerFlow."""
    U = max(f.umax(), 1e-30)
    # boundary conditions
    assert close(f.u(f.yB), f.U_b, abs_=1e-12 * U), (f.u(f.yB), f.U_b)
    assert close(f.u(f.yT), f.U_t, abs_=1e-12 * U), (f.u(f.yT), f.U_t)
    # interface: velocity and shear stress continuous (each layer's own formula)
    assert close(f.u_bottom(f.yi), f.u_top(f.yi), abs_=1e-12 * U)
    e = 1e-6 * f.H
    dub = (f.u_bottom(f.yi + e) - f.u_bottom(f.yi - e)) / (2 * e)
    dut = (f.u_top(f.yi + e) - f.u_top(f.yi - e)) / (2 * e)
    assert close(f.mu_b * dub, f.mu_t * dut, rel=1e-6, abs_=1e-9 * abs(f.mu_t * U / f.H)), (f.mu_b * dub, f.mu_t * dut)
    assert close(f.mu_b * dub, f.tau_i, rel=1e-6, abs_=1e-9 * abs(f.mu_t * U / f.H))
    # ODE mu u'' = -(rho F + G) inside each layer (second differences; u is quadratic)
    h = 1e-3 * f.H
    for k in range(1, 40):
        for lo, hi in ((f.yB, f.yi), (f.yi, f.yT)):
            y = lo + (hi - lo) * k / 40.0
            if y - h <= lo or y + h >= hi:
                continue
            d2 = (f.u(y + h) - 2 * f.u(y) + f.u(y - h)) / h ** 2
            want = -f.force(y) / f.mu(y)
            assert close(d2, want, rel=1e-4, abs_=1e-6 * U / f.H ** 2), (y, d2, want)
            # dudy and tau consistent with the profile
            d1 = (f.u(y + h) - f.u(y - h)) / (2 * h)
            assert close(d1, f.dudy(y), rel=1e-6, abs_=1e-9 * U / f.H), (y, d1, f.dudy(y))
    # umax really is the maximum
    n = 20001
    dense = max(abs(f.u(f.yB + f.H * i / (n - 1))) for i in range(n))
    assert dense <= f.umax() * (1 + 1e-12) and dense >= f.umax() * (1 - 1e-6), (dense, f.umax())


def finite_volume(f, n=2000):
    """Independent solution of (mu u')' = -(rho F + G): n cells, harmonic mean at faces."""
    dy = f.H / n
    yc = [f.yB + (i + 0.5) * dy for i in range(n)]
    mu = [f.mu(y) for y in yc]
    force = [f.force(y) for y in yc]
    # face coefficients (harmonic mean of the two half cells); walls: half cell
    kf = [2 * mu[0] / dy] + [2 * mu[i - 1] * mu[i] / (mu[i - 1] + mu[i]) / dy for i in range(1, n)] + [2 * mu[-1] / dy]
    a = [0.0] * n
    b = [0.0] * n
    c = [0.0] * n
    d = [0.0] * n
    for i in range(n):
        b[i] = kf[i] + kf[i + 1]
        a[i] = -kf[i] if i > 0 else 0.0
        c[i] = -kf[i + 1] if i < n - 1 else 0.0
        d[i] = force[i] * dy
    d[0] += kf[0] * f.U_b
    d[-1] += kf[n] * f.U_t
    for i in range(1, n):          # Thomas algorithm
        m = a[i] / b[i - 1]
        b[i] -= m * c[i - 1]
        d[i] -= m * d[i - 1]
    u = [0.0] * n
    u[-1] = d[-1] / b[-1]
    for i in range(n - 2, -1, -1):
        u[i] = (d[i] - c[i] * u[i + 1]) / b[i]
    return yc, u


def test_exact_solutions():
    for case in ("poiseuille", "couette"):
        for yi in (0.0, 2e-5, -1.5151515151515152e-05, 0.3e-3):
            check_flow(exact.flow(case, yi))
    # any properties: moving walls and a body force together
    check_flow(exact.TwoLayerFlow(800, 2e-6, 1200, 0.3e-6, F=-3e-3, U_bottom=2e-4, U_top=-1e-3, y_interface=-1e-4))

    # the numbers of the README
    p = exact.flow("poiseuille")
    assert close(p.mu_b, 1e-3) and close(p.mu_t, 2.5e-4)
    assert close(p.tau_i, 5e-6), p.tau_i
    assert close(p.u_interface(), 1.5e-5), p.u_interface()
    assert close(p.umax(), 1.6e-5) and close(p.argmax(), 1e-4), (p.umax(), p.argmax())
    c = exact.flow("couette")
    assert close(c.mu_b, 5e-4) and close(c.mu_t, 2e-3)
    assert close(c.u_interface(), 8e-4) and close(c.tau_i, 8e-4), (c.u_interface(), c.tau_i)
    assert close(c.umax(), 1e-3)
    # Couette: linear in each layer
    for y in (-4e-4, -1e-4, 2e-4, 4.5e-4):
        assert close(c.u(y), c.u(c.yi) + c.tau_i / c.mu(y) * (y - c.yi), abs_=1e-15)

    # independent finite-volume solutions (interfaces on cell faces)
    for case, yi in (("poiseuille", 0.0), ("couette", 0.0), ("poiseuille", 2.5e-4), ("couette", -2.5e-4)):
        f = exact.flow(case, yi)
        yc, u = finite_volume(f)
        err = max(abs(ui - f.u(y)) for y, ui in zip(yc, u))
        assert err < 1e-6 * f.umax(), (case, yi, err / f.umax())

    # single-fluid limits
    s = exact.TwoLayerFlow(1000, 1e-6, 1000, 1e-6, F=1e-4)
    assert close(s.umax(), 1e-4 * (1e-3) ** 2 / (8 * 1e-6)) and close(s.argmax(), 0.0, abs_=1e-15)
    sc = exact.TwoLayerFlow(1000, 1e-6, 1000, 1e-6, U_top=1e-3)
    assert close(sc.u(0.25e-3), 0.75e-3)
    assert close(s.decay_rate(), math.pi ** 2 * 1e-6 / (1e-3) ** 2, rel=1e-9)
    # a different density alone does not change a Couette flow
    assert close(exact.TwoLayerFlow(1000, 1e-6, 3000, 1e-6 / 3, U_top=1e-3).u(0.0), 0.5e-3)


def test_pressure_driven_and_stratified():
    # a pressure gradient: the same checks, and the finite-volume solution
    for f in (exact.TwoLayerFlow(998, 1e-6, 840, 1.19e-5, y_interface=-2.8e-3, height=0.02, G=45.0),
              exact.TwoLayerFlow(800, 2e-6, 1200, 0.3e-6, F=-3e-3, U_top=-1e-3, y_interface=1e-4, G=2.0)):
        check_flow(f)
        yc, u = finite_volume(f)
        assert max(abs(ui - f.u(y)) for y, ui in zip(yc, u)) < 1e-6 * f.umax()
        # flow_rates are the integrals of the profile over each layer
        n = 20000
        for lo, hi, q in ((f.yB, f.yi, f.flow_rates()[0]), (f.yi, f.yT, f.flow_rates()[1])):
            dy = (hi - lo) / n
            num = sum(f.u(lo + (k + 0.5) * dy) for k in range(n)) * dy
            assert close(num, q, rel=1e-6), (num, q)
    # G acts as rho F when both densities are rho
    a = exact.TwoLayerFlow(1000, 1e-6, 1000, 2e-6, F=1e-4, y_interface=1e-4)
    b = exact.TwoLayerFlow(1000, 1e-6, 1000, 2e-6, G=0.1, y_interface=1e-4)
    assert all(close(a.u(y), b.u(y), abs_=1e-15) for y in (-4e-4, 0.0, 2e-4, 4.9e-4))
    # the inversion: one fluid split by equal flows sits on the centre line,
    # with the parabola's G = 12 mu q / H^3; any pair of rates is carried
    s = exact.stratified(1000, 1e-6, 1000, 1e-6, 2e-3, 2e-3, 0.02)
    assert close(s.yi, 0.0, abs_=1e-12) and close(s.G, 12 * 1e-3 * 4e-3 / 0.02 ** 3, rel=1e-9), (s.yi, s.G)
    for qb, qt in ((3.2e-3, 4e-3), (2.56e-3, 1.04e-2), (1.6e-2, 1.36e-3)):
        s = exact.stratified(998, 1e-6, 840, 1.19e-5, qb, qt, 0.02)
        assert all(close(x, y, rel=1e-8) for x, y in zip(s.flow_rates(), (qb, qt))), (s.flow_rates(), qb, qt)
    # the oil-water pipe's case 2 (the figures of doc/validation.md)
    s = exact.stratified(998, 1e-6, 840, 1.19e-5, 3.2e-3, 4e-3, 0.02)
    assert abs(s.yi + 0.01 - 7.1757e-3) < 1e-7 and abs(s.G - 45.771) < 1e-3 and abs(s.umax() - 0.59692) < 1e-5
    for bad in ((0.0, 1e-3), (1e-3, -1e-3)):
        try:
            exact.stratified(998, 1e-6, 840, 1.19e-5, bad[0], bad[1], 0.02)
            raise AssertionError("stratified accepted the rates %s" % (bad,))
        except ValueError:
            pass


def test_decay_rate():
    for case in ("poiseuille", "couette"):
        f = exact.flow(case)
        lam = f.decay_rate()
        assert abs(f.mode_equation(lam)) < 1e-9 * abs(f.mode_equation(0.5 * lam))
        # the slowest mode: between the single-fluid rates of the two fluids'
        # kinematic viscosities, no zero inside, continuous with continuous stress
        lo = math.pi ** 2 * min(f.nu_b, f.nu_t) / f.H ** 2
        hi = math.pi ** 2 * max(f.nu_b, f.nu_t) / f.H ** 2
        assert lo < lam < hi, (lo, lam, hi)
        vals = [f.mode(f.yB + f.H * i / 200.0, lam) for i in range(1, 200)]
        assert all(v > 0 for v in vals)
        e = 1e-7 * f.H
        assert close(f.mode(f.yi - 1e-15, lam), f.mode(f.yi + 1e-15, lam), rel=1e-9)
        kb, kt = math.sqrt(lam / f.nu_b), math.sqrt(lam / f.nu_t)
        A = 1.0
        B = math.sin(kb * f.d_b) / math.sin(kt * f.d_t)
        sb = f.mu_b * A * kb * math.cos(kb * f.d_b)
        st = -f.mu_t * B * kt * math.cos(kt * f.d_t)
        assert close(sb, st, rel=1e-6), (sb, st)
        # both cases have the same rate: one is the other mirrored with mu scaled
        assert close(lam, 7.972721857, rel=1e-8), lam
        del e


def test_paper_formulas():
    b = exact.PAPER_B
    G = exact.PAPER_DELTA_P / exact.PAPER_L
    muI, muII = 0.5e-6, 1e-6
    # eq. (23)-(24): zero on the walls (fluid I mirrored onto the top), continuous at 0
    assert abs(exact.paper_poiseuille(0.5e-3)) < 1e-20 and abs(exact.paper_poiseuille(-0.5e-3)) < 1e-20
    assert close(exact.paper_poiseuille(0.0), G * b * b / (muI + muII))
    assert close(exact.paper_poiseuille(1e-15), exact.paper_poiseuille(-1e-15), rel=1e-9)
    # printed eq. (23) at y = 0.25 mm of its own axis (fluid I side, -b < y < 0)
    eta = -0.5
    want = G * b * b / (2 * muI) * (2 * muI / (muI + muII) + (muI - muII) / (muI + muII) * eta - eta ** 2)
    assert close(exact.paper_poiseuille(0.25e-3), want)
    # eq. (26)-(27): 0 and Vp on the walls, the printed jump at the interface
    Vp = 1e-3
    assert close(exact.paper_couette(-0.5e-3), 0.0, abs_=1e-20) and close(exact.paper_couette(0.5e-3), Vp)
    assert close(exact.paper_couette(0.0), Vp / 3) and close(exact.paper_couette(1e-15), 2 * Vp / 3, rel=1e-9)
    assert close(exact.paper_umax("couette"), Vp)


# --------------------------------------------------------------------------
# validate.py on synthetic runs

def make_run(case, root, label, dp, pert, times=(1.0, 2.0), steps=1234, threads=7, wall="12.5",
             header=True, with_domain=True):
    """A run directory as Allrun + sphParticles + sphFoam would leave it.

    pert(i, y, k): the perturbation added to the exact profile at sample i,
    written time k (0-based).
    """
    run = os.path.join(root, "runs", label)
    src = CASE_DIRS[case]
    shutil.copytree(os.path.join(src, "system"), os.path.join(run, "system"))
    shutil.copytree(os.path.join(src, "constant"), os.path.join(run, "constant"),
                    ignore=shutil.ignore_patterns("domain*"))
    n = int(round(exact.H / dp))
    yi = 0.0 if n % 2 == 0 else dp / 2
    with open(os.path.join(run, "system", "resolution"), "w") as fh:
        fh.write("dp %.17g;\nyInterface %.17g;\n" % (dp, yi))
    if with_domain:
        with open(os.path.join(run, "constant", "domain"), "w") as fh:
            fh.write("FoamFile { version 2.0; format ascii; class dictionary; object domain; }\n"
                     "dimensions 2;\ndp %.17g;\nh0 %.17g;\nmin (-0.0005 -0.0005 0);\n"
                     "max (0.0005 0.0005 0);\nperiodic (x);\nnParticles %d;\n"
                     % (dp, math.sqrt(2) * dp, n * (n + 6)))
    f = exact.flow(case, yi)
    for k, t in enumerate(times):
        d = os.path.join(run, "postProcessing", "profile", "%g" % t)
        os.makedirs(d)
        with open(os.path.join(d, "centreline_U.xy"), "w") as fh:
            if header:
                fh.write("# y  U_x  U_y  U_z\n")
            for i in range(21):
                y = -0.5e-3 + 1e-3 * i / 20.0
                fh.write("%.17g\t%.17g  0 0\n" % (y, f.u(y) + pert(i, y, k)))
        os.makedirs(os.path.join(run, "%g" % t, "uniform"))
        with open(os.path.join(run, "%g" % t, "uniform", "time"), "w") as fh:
            fh.write("FoamFile { version 2.0; format ascii; class dictionary; object time; }\n"
                     "value %g;\nname \"%g\";\nindex %d;\ndeltaT 1e-4;\n" % (t, t, steps if k == len(times) - 1 else steps // 2))
    os.makedirs(os.path.join(run, "0"), exist_ok=True)
    with open(os.path.join(run, "log.sphFoam"), "w") as fh:
        fh.write("Exec   : sphFoam\nnThreads : %d (OpenMP)\n\nTime = 0.1\n\nTime = 2\n\nEnd\n" % threads)
    if wall is not None:
        with open(os.path.join(run, "wallTime"), "w") as fh:
            fh.write(wall + "\n")
    return run, f


def run_validate(args):
    p = subprocess.run([sys.executable, "-B", os.path.join(HERE, "validate.py")] + args,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    return p.returncode, p.stdout, p.stderr


def test_validate_poiseuille():
    root = tempfile.mkdtemp(prefix="twoPhaseTest")
    try:
        case_dir = os.path.join(root, "poiseuilleTwoPhase")
        os.makedirs(case_dir)
        delta = 3e-7                                      # m/s, alternating +-delta
        alt = lambda i, y, k: (delta if i % 2 else -delta) * (k + 1) / 2.0   # last time: +-delta
        r1, f1 = make_run("poiseuille", case_dir, "dp0.04mm", 4e-5, alt)
        off = 5e-7                                        # constant offset
        r2, f2 = make_run("poiseuille", case_dir, "dp0.0303mm", 1e-3 / 33, lambda i, y, k: off,
                          header=False, wall=None, threads=1)
        r3, f3 = make_run("poiseuille", case_dir, "dp0.02mm", 2e-5, lambda i, y, k: 0.0, times=(2.0,))
        rc, out, err = run_validate(["--no-plot", case_dir, r3, r1, r2])
        assert rc == 0, (rc, out, err)
        rows = validate.read_csv(os.path.join(case_dir, "validation.csv"))
        assert [r["run"].split(os.sep)[-1] for r in rows] == ["dp0.04mm", "dp0.0303mm", "dp0.02mm"]
        assert list(rows[0].keys())[:10] == ["particles", "dp", "h0", "steps", "wall_s", "threads",
                                             "pct_rmse_eq25", "nrmse_exact", "nrmse_paper_formula",
                                             "paper_pct_rmse"]
        a, b, c = rows
        umax = 1.6e-5
        # alternating +-delta: RMSE = delta, against the interface where the particles put it
        assert close(float(a["y_interface"]), 2e-5)
        assert close(float(a["pct_rmse_eq25"]), 100 * delta, rel=1e-5), a["pct_rmse_eq25"]
        assert close(float(a["nrmse_exact"]), delta / f1.umax(), rel=1e-5)
        assert close(float(a["nrmse_exact_interior"]), delta / f1.umax(), rel=1e-5)
        assert close(float(a["steady_change"]), delta / 2 / f1.umax(), rel=1e-5), a["steady_change"]
        ys = [-0.5e-3 + 1e-3 * i / 20.0 for i in range(21)]
        paper = math.sqrt(sum((f1.u(y) + (delta if i % 2 else -delta) - exact.paper_poiseuille(y)) ** 2
                              for i, y in enumerate(ys)) / 21)
        assert close(float(a["nrmse_paper_formula"]), paper / exact.paper_umax("poiseuille"), rel=1e-5)
        assert close(float(a["pct_rmse_paper_formula"]), 100 * paper, rel=1e-5)
        f0 = exact.flow("poiseuille", 0.0)
        e0 = math.sqrt(sum((f1.u(y) + (delta if i % 2 else -delta) - f0.u(y)) ** 2 for i, y in enumerate(ys)) / 21)
        assert close(float(a["nrmse_exact_y0"]), e0 / umax, rel=1e-5)
        assert a["particles"] == str(25 * 31) and a["steps"] == "1234" and a["threads"] == "7"
        assert a["wall_s"] == "12.5" and a["ended"] == "yes" and a["n_points"] == "21"
        assert a["paper_pct_rmse"] == "8.44e-05" and a["paper_particles"] == "700"
        assert close(float(a["h0"]), math.sqrt(2) * 4e-5, rel=1e-5) and close(float(a["dp"]), 4e-5, rel=1e-5)
        # constant offset: RMSE = offset; no header line; missing wallTime -> empty
        assert close(float(b["pct_rmse_eq25"]), 100 * off, rel=1e-5)
        assert close(float(b["nrmse_exact"]), off / f2.umax(), rel=1e-5)
        assert close(float(b["steady_change"]), 0.0, abs_=1e-9)
        assert b["wall_s"] == "" and b["threads"] == "1" and b["paper_pct_rmse"] == "6.01e-05"
        assert close(float(b["y_interface"]), 1e-3 / 66, rel=1e-5)
        # exact data: zero error; one profile: no steady_change
        assert float(c["pct_rmse_eq25"]) < 1e-12 and float(c["nrmse_exact"]) < 1e-10
        assert c["steady_change"] == "" and c["y_interface"] == "0" and c["paper_pct_rmse"] == "3.55e-05"
        assert c["particles"] == str(50 * 56)

        # --max-nrmse: passes above the largest error, fails below it
        big = delta / f1.umax()
        assert run_validate(["--no-plot", "--max-nrmse", "%g" % (1.01 * big), case_dir, r1, r3])[0] == 0
        rc, out, err = run_validate(["--no-plot", "--max-nrmse", "%g" % (0.99 * big), case_dir, r1, r3])
        assert rc == 1 and "exceeds" in err, (rc, err)

        # the plot (matplotlib from Debian)
        try:
            import matplotlib  # noqa: F401
            have_mpl = True
        except ImportError:
            have_mpl = False
        if have_mpl:
            png = os.path.join(case_dir, "velocityProfiles.png")
            rc, out, err = run_validate([case_dir, r1, r2, r3])
            assert rc == 0 and os.path.getsize(png) > 10000, (rc, err)

        # a run whose set-up differs from exact.py is refused
        pp = os.path.join(r3, "constant", "phaseProperties")
        text = open(pp).read()
        open(pp, "w").write(text.replace("0.5e-6", "0.6e-6"))
        rc, out, err = run_validate(["--no-plot", case_dir, r3])
        assert rc == 1 and "phaseI.nu" in err, (rc, err)
        open(pp, "w").write(text)
        bf = os.path.join(r3, "constant", "bodyForce")
        btext = open(bf).read()
        open(bf, "w").write(btext.replace("(1e-4 0 0)", "(2e-4 0 0)"))
        rc, out, err = run_validate(["--no-plot", case_dir, r3])
        assert rc == 1 and "body force" in err, (rc, err)
        open(bf, "w").write(btext)
        # no profile: refused
        shutil.rmtree(os.path.join(r3, "postProcessing"))
        rc, out, err = run_validate(["--no-plot", case_dir, r3])
        assert rc == 1 and "centreline_U.xy" in err, (rc, err)
        # a damaged profile line: refused with the file and line
        d = os.path.join(r2, "postProcessing", "profile", "2")
        with open(os.path.join(d, "centreline_U.xy"), "a") as fh:
            fh.write("0.1 abc 0 0\n")
        rc, out, err = run_validate(["--no-plot", case_dir, r2])
        assert rc == 1 and "centreline_U.xy:22" in err, (rc, err)
        # unknown flow
        other = os.path.join(root, "someCase")
        os.makedirs(other)
        rc, out, err = run_validate(["--no-plot", other, r1])
        assert rc == 1 and "--flow" in err
        rc, out, err = run_validate(["--no-plot", "--flow", "poiseuille", other, r1])
        assert rc == 0, err
    finally:
        shutil.rmtree(root)


def test_validate_couette():
    root = tempfile.mkdtemp(prefix="twoPhaseTest")
    try:
        case_dir = os.path.join(root, "couetteTwoPhase")
        os.makedirs(case_dir)
        # a perturbation sin(pi (y + H/2)/H) * eps: RMSE over the 21 points known in closed form
        eps = 2e-6
        shape = lambda y: math.sin(math.pi * (y + 0.5e-3) / 1e-3)
        runs = [make_run("couette", case_dir, "dp%gmm" % (dp * 1e3), dp, lambda i, y, k: eps * shape(y))
                for dp in (5e-5, 4e-5, 2e-5)]
        rc, out, err = run_validate(["--no-plot", case_dir] + [r for r, _ in runs])
        assert rc == 0, (rc, out, err)
        rows = validate.read_csv(os.path.join(case_dir, "validation.csv"))
        ys = [-0.5e-3 + 1e-3 * i / 20.0 for i in range(21)]
        want = eps * math.sqrt(sum(shape(y) ** 2 for y in ys) / 21)    # = eps sqrt(10/21)
        assert close(want, eps * math.sqrt(10.0 / 21.0), rel=1e-12)
        for r, (run, f), paper_err in zip(rows, runs, (1e-6, 1.31e-6, 9.63e-7)):
            assert close(float(r["pct_rmse_eq25"]), 100 * want, rel=1e-5), r
            assert close(float(r["nrmse_exact"]), want / 1e-3, rel=1e-5)
            assert close(float(r["nrmse_exact_interior"]),
                         eps * math.sqrt(sum(shape(y) ** 2 for y in ys[1:-1]) / 19) / 1e-3, rel=1e-5)
            assert close(float(r["paper_pct_rmse"]), paper_err)
            pe = math.sqrt(sum((f.u(y) + eps * shape(y) - exact.paper_couette(y)) ** 2 for y in ys) / 21)
            assert close(float(r["nrmse_paper_formula"]), pe / 1e-3, rel=1e-5)
        assert [r["y_interface"] for r in rows] == ["0", "2e-05", "0"]
        # the moving wall is checked
        spd = os.path.join(runs[0][0], "system", "sphParticlesDict")
        text = open(spd).read()
        open(spd, "w").write(text.replace("U       (1e-3 0 0);", "U       (2e-3 0 0);"))
        rc, out, err = run_validate(["--no-plot", case_dir, runs[0][0]])
        assert rc == 1 and "walls.top.U" in err, (rc, err)
    finally:
        shutil.rmtree(root)


def test_foamdict():
    d = foamdict.read(os.path.join(CASE_DIRS["poiseuille"], "system", "sphParticlesDict"))
    assert close(foamdict.scalar(d, "dp"), 4e-5) and close(foamdict.scalar(d, "hByDp"), math.sqrt(2))
    assert foamdict.vector(d, "fluid.lowerLayer.shape.max") == (0.5e-3, 2e-5, 0.0)
    assert foamdict.word(d, "walls.top.phase") == "phaseI"
    pp = foamdict.read(os.path.join(CASE_DIRS["couette"], "constant", "phaseProperties"))
    assert foamdict.scalar(pp, "phase2.rho0") == 2000 and foamdict.scalar(pp, "phase1.c0") == 0.1


if __name__ == "__main__":
    tests = [v for k, v in sorted(globals().items()) if k.startswith("test_") and callable(v)]
    for t in tests:
        t()
        print("passed %s" % t.__name__)
    print("OK")
