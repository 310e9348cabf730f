#!/usr/bin/env python3
"""The interFoam twin of the Rayleigh-Taylor tank (a reference run of another
solver for the bubble and spike tips; OpenFOAM v1912, Debian's `openfoam`).

The tank of system/sphParticlesDict: 1 m x 2 m, walls all round (no-slip),
g = -1 m/s^2, the heavy fluid (1800 kg/m^3) above y = 1 - A sin(2 pi x)
(A = 0.15 m, the paper's), the light one (1000 kg/m^3) below, at rest;
laminar, both phases with one kinematic viscosity nu (the SPH runs'
artificial viscosity acts as nu = alpha h c0 / 8 in 2-D: 4.8e-4 m^2/s at
alpha 0.05, h = 1.3 x 2.94 mm, c0 = 20 m/s), no surface tension. The
initial alpha.heavy is each cell's covered fraction (8 x 8 samples).

    makeInterFoam.py NX NY NU OUT      (then: cd OUT && blockMesh && interFoam)
    makeInterFoam.py --tips OUT        (spike and bubble tips per written time)

The tips: the lowest cell centre with alpha.heavy > 0.5 (spike) and the
highest with alpha.heavy < 0.5 (bubble), as ../analysis/interFoamTips.py
reads them (also for ../analysis/rayleighTaylor.py --reference). `Allrun
-interFoam` makes and runs one twin per SPH resolution, at the viscosity
of that resolution's artificial viscosity.
"""
import math
import os
import sys

# beside this tutorial family in the source tree, or under $SPH_PROJECT_DIR in a copy
for _top in (os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."),
             os.path.join(os.environ.get("SPH_PROJECT_DIR", ""), "tutorials")):
    if os.path.isfile(os.path.join(_top, "multiphase", "analysis", "interFoamTips.py")):
        sys.path[:0] = [os.path.join(_top, "twoPhase", "analysis"), os.path.join(_top, "multiphase", "analysis")]
        break
else:
    sys.exit("makeInterFoam.py: tutorials/twoPhase/analysis and tutorials/multiphase/analysis not found beside "
             "this tutorial nor under $SPH_PROJECT_DIR (source etc/bashrc first)")
import interFoamSchemes  # noqa: E402  (the schemes of the project's other interFoam twins)
import interFoamTips  # noqa: E402

write = interFoamSchemes.writeFoamFile  # the twins' dictionaries and fields, written atomically

L, H, A = 1.0, 2.0, 0.15
RHO_HEAVY, RHO_LIGHT, G = 1800, 1000, 1.0


def coveredFraction(i, j, nx, ny, samples=8):
    inside = 0
    for a in range(samples):
        for b in range(samples):
            x = (i + (a + 0.5) / samples) * L / nx
            y = (j + (b + 0.5) / samples) * H / ny
            inside += y > 1 - A * math.sin(2 * math.pi * x)
    return inside / samples ** 2


def makeCase(nx, ny, nu, out):
    t = L / nx
    write(out, "system", "blockMeshDict", """convertToMeters 1;
vertices ( (0 0 0) (%g 0 0) (%g %g 0) (0 %g 0) (0 0 %g) (%g 0 %g) (%g %g %g) (0 %g %g) );
blocks ( hex (0 1 2 3 4 5 6 7) (%d %d 1) simpleGrading (1 1 1) );
boundary
(
    walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); }
    frontAndBack { type empty; faces ( (0 3 2 1) (4 5 6 7) ); }
);
""" % (L, L, H, H, t, L, t, L, H, t, H, t, nx, ny))
    alpha = [coveredFraction(i, j, nx, ny) for j in range(ny) for i in range(nx)]
    write(out, "0", "alpha.heavy",
          "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> %d\n(\n%s\n);\n"
          "boundaryField { walls { type zeroGradient; } frontAndBack { type empty; } }\n"
          % (len(alpha), "\n".join("%g" % a for a in alpha)), "volScalarField")
    write(out, "0", "U", "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
          "boundaryField { walls { type noSlip; } frontAndBack { type empty; } }\n", "volVectorField")
    write(out, "0", "p_rgh", "dimensions [1 -1 -2 0 0 0 0];\ninternalField uniform 0;\n"
          "boundaryField { walls { type fixedFluxPressure; value uniform 0; } frontAndBack { type empty; } }\n",
          "volScalarField")
    write(out, "constant", "transportProperties", "phases (heavy light);\nheavy { transportModel Newtonian; nu %g; rho %g; }\n"
          "light { transportModel Newtonian; nu %g; rho %g; }\nsigma 0;\n" % (nu, RHO_HEAVY, nu, RHO_LIGHT))
    write(out, "constant", "turbulenceProperties", "simulationType laminar;\n")
    write(out, "constant", "g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 %g 0);\n" % -G, "uniformDimensionedVectorField")
    write(out, "system", "fvSchemes", interFoamSchemes.FV_SCHEMES)
    # a closed tank: p_rgh needs a reference
    write(out, "system", "fvSolution", interFoamSchemes.fvSolution("alpha.heavy", "GAMG", closed=True))
    write(out, "system", "controlDict", """application interFoam;
startFrom latestTime; startTime 0; stopAt endTime; endTime 5; deltaT 1e-3;
writeControl adjustableRunTime; writeInterval 0.25; purgeWrite 0; writeFormat ascii; writePrecision 6;
timeFormat general; timePrecision 6; runTimeModifiable yes;
adjustTimeStep yes; maxCo 0.5; maxAlphaCo 0.5; maxDeltaT 0.01;
""")
    print("makeInterFoam.py: %s: %d x %d cells, nu %g m^2/s, to t = 5 s" % (out, nx, ny, nu))


def main(argv):
    if len(argv) == 2 and argv[0] == "--tips":
        try:
            ts, spikes, bubbles = interFoamTips.tipSeries(argv[1])
        except (OSError, ValueError) as e:
            print("makeInterFoam.py: %s" % e, file=sys.stderr)
            return 1
        print("t [s]  spike [m]  bubble [m]")
        for t, s, b in zip(ts, spikes, bubbles):
            print("%g  %.4f  %.4f" % (t, s, b))
        return 0
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 1
    try:
        nx, ny, nu = int(argv[0]), int(argv[1]), float(argv[2])
    except ValueError:
        nx = ny = nu = 0
    if nx < 1 or ny < 1 or nu <= 0:
        print("makeInterFoam.py: NX and NY must be positive integers and NU positive", file=sys.stderr)
        return 1
    makeCase(nx, ny, nu, argv[3])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
