#!/usr/bin/env python3
"""The interFoam twin of the layered channel, from the same system/runParameters.

Usage: makeInterFoam.py [--noise A] [--mode B] [--length L] [--end-time T] caseDir outDir

Water under oil between no-slip walls H apart, cyclic in x over L (default
the SPH box, 20 dp), on square cells of dp/2 (62 across H: the interface on
a cell face at the SPH's 11 water rows). Laminar interFoam (OpenFOAM v1912).
Driven by a uniform force per unit volume G = rhoWater F along x (a
vectorSemiImplicitSource): interFoam's p_rgh cannot be cyclic with a
gravity component along x in two fluids, so the SPH's force per unit mass
F becomes one per unit volume, 19 % more on the oil; the start is the exact
steady profile for G (exact.TwoLayerFlow(..., G=)), peak 0.595 m/s
against the SPH's 0.559.

What the twin tests is whether the continuum keeps that laminar state
against disturbances like the SPH's particle noise, so the start can be
disturbed:
  --noise A   each cell's u_x and u_y plus a uniform random number of RMS
              A times the peak (numpy's default_rng(12345): reproducible);
  --mode B    plus the divergence-free mode psi = a sin(2 pi x/L) sin^2(pi y/H)
              whose largest u_y is B times the peak (a wave as long as the box).
"""

import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
for d in (os.path.join(here, "..", "analysis"), os.path.join(os.environ.get("SPH_PROJECT_DIR", ""),
                                                             "tutorials", "twoPhase", "analysis")):
    if os.path.isfile(os.path.join(d, "exact.py")):
        sys.path.insert(0, d)
        break
import exact     # noqa: E402
import foamdict  # noqa: E402
import interFoamSchemes  # noqa: E402

write = interFoamSchemes.writeFoamFile  # the twins' dictionaries and fields, written atomically

WATER_ROWS, ROWS = 11, 31      # the SPH case's rows (system/sphParticlesDict)
CELLS_PER_ROW = 2


def fail(msg):
    print("makeInterFoam.py: " + msg, file=sys.stderr)
    sys.exit(1)


def parameters(case):
    """(rho and nu of water and oil, F, g, H, dp) from the SPH case's dictionaries."""
    rp = foamdict.read(os.path.join(case, "system", "runParameters"))
    spd = foamdict.read(os.path.join(case, "system", "sphParticlesDict"))
    return {k: foamdict.scalar(rp, k) for k in ("rhoWater", "nuWater", "rhoOil", "nuOil", "F", "gy")} | \
        {"H": foamdict.scalar(spd, "H"), "dp": foamdict.scalar(spd, "dp")}


def start_velocity(p, nx, ny, dx, noise, mode):
    """Cell velocities (x fastest) and the exact flow of the start."""
    H = p["H"]
    G = p["rhoWater"] * p["F"]
    flow = exact.TwoLayerFlow(p["rhoWater"], p["nuWater"], p["rhoOil"], p["nuOil"], F=0.0, G=G,
                              y_interface=WATER_ROWS * p["dp"] - 0.5 * H, height=H)
    yc = (np.arange(ny) + 0.5) * dx
    xc = (np.arange(nx) + 0.5) * dx
    ue = np.array([flow.u(y - 0.5 * H) for y in yc])
    peak = ue.max()
    U = np.zeros((ny, nx, 3))
    U[:, :, 0] = ue[:, None]
    if noise > 0:
        rng = np.random.default_rng(12345)
        U[:, :, :2] += noise * peak * math.sqrt(3) * rng.uniform(-1, 1, (ny, nx, 2))
    if mode > 0:
        L = nx * dx
        k = 2 * math.pi / L
        X, Y = np.meshgrid(xc, yc)
        a = mode * peak / k          # max |u_y| = a k
        U[:, :, 0] += a * np.sin(k * X) * (math.pi / H) * np.sin(2 * math.pi * Y / H)
        U[:, :, 1] += -a * k * np.cos(k * X) * np.sin(math.pi * Y / H) ** 2
    return U.reshape(-1, 3), flow, G


def main(argv):
    opts = {"--noise": "0", "--mode": "0", "--length": "", "--end-time": "1.5"}
    args = []
    i = 0
    while i < len(argv):
        if argv[i] in opts and i + 1 < len(argv):
            opts[argv[i]] = argv[i + 1]
            i += 2
        elif argv[i].startswith("-"):
            fail("unknown option '%s'; valid: %s" % (argv[i], " ".join(opts)))
        else:
            args.append(argv[i])
            i += 1
    if len(args) != 2:
        fail("usage: makeInterFoam.py [--noise A] [--mode B] [--length L] [--end-time T] caseDir outDir")
    case, out = args
    try:
        noise, mode, endTime = float(opts["--noise"]), float(opts["--mode"]), float(opts["--end-time"])
    except ValueError:
        fail("--noise, --mode and --end-time take numbers")
    if noise < 0 or mode < 0 or not endTime > 0:
        fail("--noise and --mode must be >= 0, --end-time > 0")
    p = parameters(case)
    dx = p["dp"] / CELLS_PER_ROW
    ny = ROWS * CELLS_PER_ROW
    L = float(opts["--length"]) if opts["--length"] else 20 * p["dp"]
    nx = max(1, round(L / dx))
    L = nx * dx
    U, flow, G = start_velocity(p, nx, ny, dx, noise, mode)
    yc = (np.arange(ny) + 0.5) * dx
    alpha = np.repeat((yc < WATER_ROWS * p["dp"]).astype(float), nx)
    H, t = p["H"], dx

    write(out, "system", "blockMeshDict", """convertToMeters 1;
vertices ( (0 0 0) (%(L)r 0 0) (%(L)r %(H)r 0) (0 %(H)r 0) (0 0 %(t)r) (%(L)r 0 %(t)r) (%(L)r %(H)r %(t)r) (0 %(H)r %(t)r) );
blocks ( hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d 1) simpleGrading (1 1 1) );
boundary
(
    left  { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }
    right { type cyclic; neighbourPatch left;  faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
""" % {"L": L, "H": H, "t": t, "nx": nx, "ny": ny})
    bf = ("boundaryField\n{\n    left { type cyclic; }\n    right { type cyclic; }\n    walls { %s }\n"
          "    frontAndBack { type empty; }\n}\n")
    write(out, "0", "U", "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> %d\n(\n%s\n);\n"
          % (len(U), "\n".join("(%.9g %.9g 0)" % (a, b) for a, b, _ in U)) + bf % "type noSlip;",
          "volVectorField")
    write(out, "0", "alpha.water", "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> %d\n(\n%s\n);\n"
          % (len(alpha), "\n".join("%g" % a for a in alpha)) + bf % "type zeroGradient;", "volScalarField")
    write(out, "0", "p_rgh", "dimensions [1 -1 -2 0 0 0 0];\ninternalField uniform 0;\n"
          + bf % "type fixedFluxPressure; value uniform 0;", "volScalarField")
    write(out, "constant", "transportProperties", """phases (water oil);
water { transportModel Newtonian; nu %r; rho %r; }
oil   { transportModel Newtonian; nu %r; rho %r; }
sigma 0;
""" % (p["nuWater"], p["rhoWater"], p["nuOil"], p["rhoOil"]))
    write(out, "constant", "turbulenceProperties", "simulationType laminar;\n")
    write(out, "constant", "g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 %r 0);\n" % p["gy"],
          "uniformDimensionedVectorField")
    write(out, "constant", "fvOptions", """// G = rhoWater F per unit volume along x (makeInterFoam.py: why not F per unit mass)
drive
{
    type            vectorSemiImplicitSource;
    active          yes;
    selectionMode   all;
    volumeMode      specific;
    injectionRateSuSp { U ((%r 0 0) 0); }
}
""" % G)
    write(out, "system", "fvSchemes", interFoamSchemes.FV_SCHEMES)  # the pipe twin's
    write(out, "system", "fvSolution",
          interFoamSchemes.fvSolution("alpha.water", "PCG", momentumPredictor=True, closed=True))
    write(out, "system", "controlDict", """application     interFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %r;
deltaT          1e-5;
writeControl    adjustableRunTime;
writeInterval   0.25;
writeFormat     ascii;          // read back by ../analysis/layeredChannelTwin.py
writePrecision  8;
timeFormat      general;
timePrecision   6;
runTimeModifiable yes;
adjustTimeStep  yes;
maxCo           0.5;
maxAlphaCo      0.5;
maxDeltaT       1e-3;
""" % endTime)
    with open(os.path.join(out, "twinParameters"), "w") as f:
        f.write("G %r\nnoise %r\nmode %r\nlength %r\nnx %d\nny %d\ndx %r\nwaterCells %d\n"
                % (G, noise, mode, L, nx, ny, dx, WATER_ROWS * CELLS_PER_ROW))
    print("makeInterFoam.py: %s: %d x %d cells, L %.2f mm, G %.4g N/m^3, exact peak %.4f m/s, noise %g, mode %g"
          % (out, nx, ny, L * 1e3, G, max(flow.u(y - 0.5 * H) for y in yc), noise, mode))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
