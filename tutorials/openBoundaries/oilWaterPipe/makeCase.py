#!/usr/bin/python3
"""Writes one SPH case of the oil-water pipe from caseParameters.

    makeCase.py [--case caseN] [--variant laminar|artificial]
                [--rows N] [--length L] [--end-time T] outDir

The geometry (README.md): a horizontal 2-D pipe of height D from the water
inlet (x = 0) to the outlet (x = L); the oil enters from above through a
branch of width D at 45 degrees (flow direction (1, -1)/sqrt(2)), whose
opening in the top wall runs from x = branchX to branchX + D sqrt(2). Both
inlets feed eq. 29, v = v_i (1 - (r/R)^4), across their section; the
outlet holds pressureLevel at the pipe's centre plus the hydrostatic
pressure, its velocity extrapolated. Writes system/{controlDict, sphSchemes, sphParticlesDict} and
constant/{phaseProperties, g, openBoundaries} into outDir.
"""

import math
import os
import re
import sys

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
|  sphFoam: multiphase SPH toolkit                                            |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "%s";
    object      %s;
}
// Written by makeCase.py from caseParameters (%s, %s variant): edit those, not this.
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""
FOOTER = "\n// ************************************************************************* //\n"


def readParameters(path):
    """The plain entries and the case sub-dictionaries of caseParameters."""
    text = re.sub(r"//[^\n]*", "", open(path).read())
    text = re.sub(r"FoamFile\s*\{[^}]*\}", "", text)
    cases = {}
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", text):
        cases[m.group(1)] = {k: v.strip('"') for k, v in re.findall(r"(\w+)\s+(\"[^\"]*\"|[^;\s]+)\s*;", m.group(2))}
    plain = re.sub(r"(\w+)\s*\{[^}]*\}", "", text)
    par = {k: float(v) for k, v in re.findall(r"(\w+)\s+([^;\s]+)\s*;", plain)}
    return par, cases


def g(x):
    return "%.10g" % x


def vec(p):
    return "(%s %s 0)" % (g(p[0]), g(p[1]))


class Geometry:
    """Every length of the case, from the parameters."""

    def __init__(self, par, rows, length):
        self.D = par["D"]
        self.L = length
        self.dp = self.D / rows
        self.wallLayers = 3
        self.wallT = self.wallLayers * self.dp
        self.layersAxis = 3                       # buffer depth 3 dp >= 2 h0 = 2.6 dp
        self.layersDiagonal = 2                   # 2 sqrt(2) dp = 2.83 dp
        self.depthAxis = self.layersAxis * self.dp
        self.depthDiagonal = self.layersDiagonal * math.sqrt(2) * self.dp
        s2 = math.sqrt(2)
        self.d = (1 / s2, -1 / s2)                # the branch's flow direction
        self.t = (1 / s2, 1 / s2)                 # across the branch
        D, Lb = self.D, par["branchLength"]
        self.A = (par["branchX"], D)              # the opening in the top wall
        self.B = (par["branchX"] + D * s2, D)
        self.M = (par["branchX"] + D / s2, D)     # its centre, on the branch axis
        self.sEnd = -(D / 2 + Lb)                 # the inlet plane, along d from M
        self.oilOrigin = self.at(self.sEnd, 0)
        self.top = D + (Lb + D) / s2              # the branch's highest fluid point

    def at(self, s, u):
        """M + s d + u t."""
        return (self.M[0] + s * self.d[0] + u * self.t[0], self.M[1] + s * self.d[1] + u * self.t[1])

    def branch(self, extra):
        """The branch polygon, extended upstream by `extra` along -d."""
        s0 = self.sEnd - extra
        return [self.A, self.B, self.at(s0, self.D / 2), self.at(s0, -self.D / 2)]

    def branchBand(self):
        """The branch with its walls: 3 layers on either side, through the buffer."""
        s0 = self.sEnd - self.depthDiagonal
        s1 = self.D / 2 + self.wallT              # far enough to meet the pipe's top wall
        w = self.D / 2 + self.wallT
        return [self.at(s1, -w), self.at(s1, w), self.at(s0, w), self.at(s0, -w)]


def polygon(points):
    return "{ type polygon; points (%s); }" % " ".join(vec(p) for p in points)


def write(path, location, obj, body, meta):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(HEADER % (location, obj, meta[0], meta[1]) + body + FOOTER)
    os.replace(tmp, path)


def main(argv):
    args = list(argv[1:])
    opts = {"--case": "case1", "--variant": "laminar", "--rows": None, "--length": None, "--end-time": "10"}
    for k in list(opts):
        if k in args:
            i = args.index(k)
            opts[k] = args[i + 1]
            del args[i:i + 2]
    if len(args) != 1 or any(a.startswith("--") for a in args):
        print(__doc__)
        return 1
    out = args[0]
    here = os.path.dirname(os.path.abspath(__file__))
    par, cases = readParameters(os.path.join(here, "caseParameters"))
    if opts["--case"] not in cases:
        print("makeCase.py: unknown case '%s'; valid: %s" % (opts["--case"], " ".join(sorted(cases))), file=sys.stderr)
        return 1
    if opts["--variant"] not in ("laminar", "artificial"):
        print("makeCase.py: unknown variant '%s'; valid: laminar artificial" % opts["--variant"], file=sys.stderr)
        return 1
    c = cases[opts["--case"]]
    vOil, vWater = float(c["vOil"]), float(c["vWater"])
    rows = int(opts["--rows"] or par["rows"])
    geo = Geometry(par, rows, float(opts["--length"] or par["L"]))
    D, L, dp = geo.D, geo.L, geo.dp
    meta = (opts["--case"], opts["--variant"])
    rw, ro, grav = par["rhoWater"], par["rhoOil"], par["g"]
    R = D / 2

    # Hydrostatic start, continuous across y = D: water below, oil in the
    # branch, on the positive level of the outlet pressure.
    p0 = par["pressureLevel"]
    pWater = "%s + %s*%s*(%s - y)" % (g(p0), g(rw), g(grav), g(D / 2))
    pOil = "%s + %s*%s*(%s - y)" % (g(p0 - rw * grav * D / 2), g(ro), g(grav), g(D))
    write(os.path.join(out, "constant", "phaseProperties"), "constant", "phaseProperties",
          """// Table 7: oil 840, water 998 kg/m^3; the laminar variant takes the
// physical viscosities, the artificial one the paper's alpha per phase.
phases          (water oil);
equationOfState multiphaseTait;     // eq. 13: B of the heavier phase for both

water
{
    rho0        [1 -3 0 0 0 0 0] %s;
    nu          [0 2 -1 0 0 0 0] %s;
    c0          [0 1 -1 0 0 0 0] %s;
    gamma       7;
    alpha       %s;
}

oil
{
    rho0        [1 -3 0 0 0 0 0] %s;
    nu          [0 2 -1 0 0 0 0] %s;
    c0          [0 1 -1 0 0 0 0] %s;
    gamma       7;
    alpha       %s;
}
""" % (g(rw), g(par["nuWater"]), g(par["c0"]), g(par["alphaWater"]), g(ro), g(par["nuOil"]), g(par["c0"]),
       g(par["alphaOil"])), meta)
    write(os.path.join(out, "constant", "g"), "constant", "g",
          "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 %s 0);\n" % g(-grav), meta)

    viscosity = ("{ type laminar; interfaceMean harmonic; laplacianCorrection yes; }"
                 if opts["--variant"] == "laminar" else "{ type artificial; alpha 0.01; }   // per phase: phaseProperties")
    write(os.path.join(out, "system", "sphSchemes"), "system", "sphSchemes",
          """// The paper's multiphase model (section 2.2): eq. 12 momentum, multiphase
// Tait (phaseProperties), shifting and h_var.
kernel          wendlandC2;
timeScheme      symplectic;
momentum        multiphase;
viscosity       %s
densityDiffusion { type none; }
boundary        { type noSlip; }
shifting        { type fickian; coefficient 2; maxDisplacement 0.1; }
smoothingLength { type variable; k 1; epsilon 0.1; }
""" % viscosity, meta)

    # eq. 29 across each inlet: r from the inlet's centre line
    rWater = "(y - %s)" % g(D / 2)
    ox, oy = geo.oilOrigin
    rOil = "((x - %s) + (y - %s))/sqrt(2)" % (g(ox), g(oy))
    prof = lambda v, r: "%s*(1 - (%s/%s)^4)" % (g(v), r, g(R))
    s2 = math.sqrt(2)
    write(os.path.join(out, "constant", "openBoundaries"), "constant", "openBoundaries",
          """// Water through the left end of the pipe, oil through the 45-degree
// branch from above, both with eq. 29; the outlet (x = L) holds the
// pressure level at the pipe's centre plus each phase's hydrostatic
// pressure, its velocity extrapolated from the fluid.
water
{
    type        inlet;
    origin      %s;
    normal      (-1 0 0);
    width       %s;
    layers      %d;
    phase       water;
    U           ("%s" 0 0);
    p           "%s";
    rampTime    %s;
}

oil
{
    type        inlet;
    origin      %s;
    normal      (-1 1 0);       // outward: up and upstream along the branch
    width       %s;
    layers      %d;             // 2 sqrt(2) dp along the diagonal
    phase       oil;
    U           ("%s/%s" "-%s/%s" 0);
    p           "%s";
    rampTime    %s;
}

outlet
{
    type        outlet;
    origin      %s;
    normal      (1 0 0);
    width       %s;
    layers      %d;
    phase       water;
    pressure    %s;           // at the origin, plus hydrostatic: README.md
    hydrostatic yes;
    p           "%s";
}
""" % (vec((0, D / 2)), g(D), geo.layersAxis, prof(vWater, rWater), pWater, g(par["rampTime"]),
       vec(geo.oilOrigin), g(D), geo.layersDiagonal, prof(vOil, rOil), g(s2), prof(vOil, rOil), g(s2), pOil,
       g(par["rampTime"]), vec((L, D / 2)), g(D), geo.layersAxis, g(p0), pWater), meta)

    band = geo.branchBand()
    write(os.path.join(out, "system", "sphParticlesDict"), "system", "sphParticlesDict",
          """dimensions  2;
dp          %s;         // D/%d
hByDp       %s;

domain
{
    min     (0 0 0);
    max     %s;
}

fluid
{
    pipe
    {
        // the pipe full of water and the branch full of oil, at rest
        shape
        {
            type    union;
            shapes  ( { type box; min (0 0 0); max %s; } %s );
        }
        phase   { oil "y > %s"; water "1"; }
        U       (0 0 0);
        p       "y > %s ? %s : %s";
    }
}

walls
{
    walls
    {
        // 3 layers around the pipe and the branch, along their buffers
        shape
        {
            type        subtraction;
            base        { type union; shapes ( { type box; min %s; max %s; } %s ); }
            subtract    ( { type box; min %s; max %s; } %s );
        }
        phase   water;
    }
}
""" % (g(dp), rows, g(par["hByDp"]), vec((L, geo.top + dp)), vec((L, D)), polygon(geo.branch(0)), g(D), g(D), pOil,
       pWater, vec((-geo.depthAxis, -geo.wallT)), vec((L + geo.depthAxis, D + geo.wallT)), polygon(band),
       vec((-geo.depthAxis - 1, 0)), vec((L + geo.depthAxis + 1, D)), polygon(geo.branch(geo.depthDiagonal))), meta)

    endTime = float(opts["--end-time"])
    stations = [0.25 * L, 0.5 * L, 0.75 * L] if L < 1.5 else [0.5, 1.0, 1.5]
    lines = "\n".join("            x%s { type uniform; axis y; start (%s 0 0); end (%s %s 0); nPoints %d; }"
                      % (g(round(x * 1000)), g(x), g(x), g(D), rows + 1) for x in stations)
    write(os.path.join(out, "system", "controlDict"), "system", "controlDict",
          """application     sphFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %s;
deltaT          1e-6;
writeControl    adjustableRunTime;
writeInterval   %s;
writeFormat     binary;
writePrecision  0;
timePrecision   6;
adjustTimeStep  yes;
maxCo           0.2;
logInterval     200;

functions
{
    // across the pipe at three stations (x in mm in the names): velocity,
    // and the phase index (water 0, oil 1) for the interface height
    stations
    {
        type            sets;
        writeControl    writeTime;
        fields          (U phase);
        sets
        {
%s
        }
    }
    // the pressure along the pipe's centre line, for the pressure drop
    pressure
    {
        type            sets;
        writeControl    writeTime;
        fields          (p);
        sets
        {
            centreline { type uniform; axis x; start (0 %s 0); end (%s %s 0); nPoints 101; }
        }
    }
}
""" % (g(endTime), g(max(endTime / 20, 1e-3)), lines, g(D / 2), g(L), g(D / 2)), meta)
    print("makeCase.py: %s (%s, %s variant): D/dp = %d, dp = %s m, L = %s m, endTime %s s"
          % (out, opts["--case"], opts["--variant"], rows, g(dp), g(L), g(endTime)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
