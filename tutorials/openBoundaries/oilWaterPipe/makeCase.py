#!/usr/bin/python3
"""Writes one SPH case of the oil-water pipe from caseParameters.

    makeCase.py [--case caseN] [--variant laminar|artificial]
                [--rows N] [--length L] [--end-time T]
                [--solver sph|interFoam] [--procs N] [--sigma] [--ramp-factor F]
                [--start rest|layered] outDir

--sigma: the oil-water surface tension of caseParameters in the case
(SPH: surfaceTension csf; interFoam: sigma); without it sigma is 0.

--start: how the pipe is filled at t = 0, at rest in both codes.
rest (the default): water in the pipe, oil in the branch only; the oil has
to displace the water along the whole pipe (case 1: some 15 s at its
speed). layered: oil above the interface height of the developed laminar
state of the case's inflows (exact.stratified, the state the analysis
compares with; snapped to the particle rows), water below, each
hydrostatic: the same equilibrium as from rest, reached a little sooner
(a 0.5 m pipe: 4.29 s against 4.72 s; README.md, doc/validation.md).

--solver interFoam writes the OpenFOAM twin of the same case (OpenFOAM
v1912 as Debian packages it): the mesh on the SPH lattice (one cell per
fluid particle, constant/polyMesh written directly), setFieldsDict, the fields with eq. 29 at both inlets
(fixedProfile), laminar interFoam, the same sampling lines.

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

# The interFoam twins' schemes are shared with the layered channel's twin
# (tutorials/twoPhase/analysis): beside this tutorial family in the source
# tree, or under $SPH_PROJECT_DIR in a copy.
for _d in (os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "twoPhase", "analysis"),
           os.path.join(os.environ.get("SPH_PROJECT_DIR", ""), "tutorials", "twoPhase", "analysis")):
    if os.path.isfile(os.path.join(_d, "interFoamSchemes.py")):
        sys.path.insert(0, _d)
        break
import interFoamSchemes  # noqa: E402
import exact  # noqa: E402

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
    par = {k: number(v) for k, v in re.findall(r"(\w+)\s+([^;\s]+)\s*;", plain)}
    return par, cases


def number(v):
    """A number where the entry is one, else the word (yes/no)."""
    try:
        return float(v)
    except ValueError:
        return v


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
        # Walls and inlet/outlet buffers as deep as the kernel support 2 h0
        # (h0 = hByDp dp): 3 layers along the axis and 2 along the diagonal
        # (2 sqrt(2) dp = 2.83 dp) at hByDp 1.3, 4 and 3 at hByDp 2.
        support = 2 * par["hByDp"]
        self.wallLayers = math.ceil(support - 1e-9)
        self.wallT = self.wallLayers * self.dp
        self.layersAxis = self.wallLayers
        self.layersDiagonal = math.ceil(support / math.sqrt(2) - 1e-9)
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
        """The branch with its walls on either side, through the buffer."""
        s0 = self.sEnd - self.depthDiagonal
        s1 = self.D / 2 + self.wallT              # far enough to meet the pipe's top wall
        w = self.D / 2 + self.wallT
        return [self.at(s1, -w), self.at(s1, w), self.at(s0, w), self.at(s0, -w)]


def sampling(endTime):
    """The sets' sampling, the same in both codes: every thousandth of the
    end time (10 ms for 10 s), so that the means over a run's last half
    (pressure drop, velocity profiles) average out the pipe's acoustic
    ringing (+-300 Pa in the SPH pipe: a mean over the ten write times of
    the last half left dp/dx several times the laminar estimate)."""
    return "writeControl    runTime;\n        writeInterval   %s;" % g(endTime / 1000)


def polygon(points):
    return "{ type polygon; points (%s); }" % " ".join(vec(p) for p in points)


def write(path, location, obj, body, meta):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(HEADER % (location, obj, meta[0], meta[1]) + body + FOOTER)
    os.replace(tmp, path)

OF_HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM v1912: the interFoam twin of an sphFoam case
   \\\\    /   O peration     | written by makeCase.py from caseParameters
    \\\\  /    A nd           | (%s): edit those, not this
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def writeOf(out, location, obj, body, meta, cls="dictionary"):
    path = os.path.join(out, location, obj)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(OF_HEADER % ("%s, %s variant" % meta, cls, location, obj) + body + FOOTER)
    os.replace(tmp, path)


def profileTable(v, direction, s0, width, n=41):
    """eq. 29 as a fixedProfile table: the velocity against the coordinate
    along the section (from its centre s0), v (1 - (r/R)^4) along `direction`."""
    R = width / 2
    rows = []
    for k in range(n):
        r = -R + 2 * R * k / (n - 1)
        m = v * (1 - (r / R) ** 4)
        rows.append("(%s (%s %s 0))" % (g(s0 + r), g(m * direction[0]), g(m * direction[1])))
    return "table\n        (\n            %s\n        )" % "\n            ".join(rows)


def insidePolygon(p, poly):
    """Even-odd test of point p against the polygon's edges."""
    inside = False
    for k in range(len(poly)):
        (x0, y0), (x1, y1) = poly[k], poly[(k + 1) % len(poly)]
        if (y0 > p[1]) != (y1 > p[1]) and p[0] < x0 + (p[1] - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def writePolyMesh(out, geo, rows, t, meta):
    """The interFoam mesh on the SPH lattice: one square cell per fluid
    particle of the SPH case (the pipe, and the branch's cells whose centre
    is inside it), so that both codes see the same staircase walls; one cell
    thick. Written directly as constant/polyMesh (internal faces in upper
    triangular order, then the patches). Returns the cell count."""
    D, L, dp = geo.D, geo.L, geo.dp
    nx = int(round(L / dp))
    ny = int(math.ceil(geo.top / dp))
    branch = geo.branch(0)
    keep = {}
    for j in range(ny):
        for i in range(nx):
            c = ((i + 0.5) * dp, (j + 0.5) * dp)
            if c[1] < D or insidePolygon(c, branch):
                keep[(i, j)] = len(keep)

    def beyondOilInlet(i, j):
        # a removed cell across the oil inlet plane, within the section
        c = ((i + 0.5) * dp - geo.M[0], (j + 0.5) * dp - geo.M[1])
        s = c[0] * geo.d[0] + c[1] * geo.d[1]
        u = c[0] * geo.t[0] + c[1] * geo.t[1]
        return s < geo.sEnd and abs(u) < D / 2

    pointIndex = {}

    def pt(i, j, k):
        key = (i, j, k)
        if key not in pointIndex:
            pointIndex[key] = len(pointIndex)
        return pointIndex[key]

    internal, owner, neighbour = [], [], []
    patches = {"waterInlet": [], "oilInlet": [], "outlet": [], "walls": [], "frontAndBack": []}
    cells = sorted(keep.items(), key=lambda kv: kv[1])
    for (i, j), c in cells:
        if (i + 1, j) in keep:
            internal.append((pt(i + 1, j, 0), pt(i + 1, j + 1, 0), pt(i + 1, j + 1, 1), pt(i + 1, j, 1)))
            owner.append(c)
            neighbour.append(keep[(i + 1, j)])
        if (i, j + 1) in keep:
            internal.append((pt(i, j + 1, 0), pt(i, j + 1, 1), pt(i + 1, j + 1, 1), pt(i + 1, j + 1, 0)))
            owner.append(c)
            neighbour.append(keep[(i, j + 1)])
    for (i, j), c in cells:
        sides = [((i - 1, j), (pt(i, j, 0), pt(i, j, 1), pt(i, j + 1, 1), pt(i, j + 1, 0)), "x-"),
                 ((i + 1, j), (pt(i + 1, j, 0), pt(i + 1, j + 1, 0), pt(i + 1, j + 1, 1), pt(i + 1, j, 1)), "x+"),
                 ((i, j - 1), (pt(i, j, 0), pt(i + 1, j, 0), pt(i + 1, j, 1), pt(i, j, 1)), "y-"),
                 ((i, j + 1), (pt(i, j + 1, 0), pt(i, j + 1, 1), pt(i + 1, j + 1, 1), pt(i + 1, j + 1, 0)), "y+")]
        for other, face, side in sides:
            if other in keep:
                continue
            if side == "x-" and i == 0 and j < rows:
                name = "waterInlet"
            elif side == "x+" and i == nx - 1 and j < rows:
                name = "outlet"
            elif j >= rows and beyondOilInlet(*other):
                name = "oilInlet"
            else:
                name = "walls"
            patches[name].append((face, c))
        patches["frontAndBack"].append(((pt(i, j, 0), pt(i, j + 1, 0), pt(i + 1, j + 1, 0), pt(i + 1, j, 0)), c))
        patches["frontAndBack"].append(((pt(i, j, 1), pt(i + 1, j, 1), pt(i + 1, j + 1, 1), pt(i, j + 1, 1)), c))
    faces = list(internal)
    order = ["waterInlet", "oilInlet", "outlet", "walls", "frontAndBack"]
    boundary = []
    for name in order:
        boundary.append((name, len(patches[name]), len(faces)))
        for face, c in patches[name]:
            faces.append(face)
            owner.append(c)
    points = [None] * len(pointIndex)
    for (i, j, k), n in pointIndex.items():
        points[n] = (i * dp, j * dp, k * t)
    note = "nPoints:%d  nCells:%d  nFaces:%d  nInternalFaces:%d" % (len(points), len(keep), len(faces), len(internal))
    mesh = os.path.join(out, "constant", "polyMesh")
    os.makedirs(mesh, exist_ok=True)

    def writeList(obj, cls, items, fmt):
        header = OF_HEADER % ("%s, %s variant" % meta, cls, "constant/polyMesh", obj)
        header = header.replace("    object      %s;" % obj, "    note        \"%s\";\n    object      %s;" % (note, obj))
        path = os.path.join(mesh, obj)
        with open(path + ".tmp", "w") as fh:
            fh.write(header + "%d\n(\n" % len(items) + "\n".join(fmt(x) for x in items) + "\n)\n")
        os.replace(path + ".tmp", path)

    writeList("points", "vectorField", points, lambda p: "(%s %s %s)" % (g(p[0]), g(p[1]), g(p[2])))
    writeList("faces", "faceList", faces, lambda f: "4(%d %d %d %d)" % f)
    writeList("owner", "labelList", owner, str)
    writeList("neighbour", "labelList", neighbour, str)
    types = {"walls": "wall", "frontAndBack": "empty"}
    body = "%d\n(\n" % len(boundary) + "".join(
        "    %s\n    {\n        type            %s;\n%s        nFaces          %d;\n        startFace       %d;\n    }\n"
        % (name, types.get(name, "patch"), "        inGroups        List<word> 1(wall);\n" if name == "walls" else "",
           n, start) for name, n, start in boundary) + ")\n"
    path = os.path.join(mesh, "boundary")
    with open(path + ".tmp", "w") as fh:
        fh.write(OF_HEADER % ("%s, %s variant" % meta, "polyBoundaryMesh", "constant/polyMesh", "boundary") + body)
    os.replace(path + ".tmp", path)
    return len(keep)


def writeInterFoam(out, par, geo, vOil, vWater, rows, endTime, procs, meta, sigma, waterTop):
    D, L, dp = geo.D, geo.L, geo.dp
    t = dp                                       # one cell thick (2-D)
    nCells = writePolyMesh(out, geo, rows, t, meta)
    # eq. 29 at both inlets, as functions of the face centre's coordinate
    # along the section (fixedProfile: profile(Cf . direction - origin))
    s2 = math.sqrt(2)
    tOil = geo.t
    sOil = tOil[0] * geo.oilOrigin[0] + tOil[1] * geo.oilOrigin[1]
    uBody = """dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);

boundaryField
{
    waterInlet
    {
        type        fixedProfile;
        profile     %s;
        direction   (0 1 0);
        origin      0;
    }
    oilInlet
    {
        type        fixedProfile;
        profile     %s;
        direction   (%s %s 0);
        origin      0;
    }
    outlet      { type pressureInletOutletVelocity; value uniform (0 0 0); }
    walls       { type noSlip; }
    frontAndBack { type empty; }
}
""" % (profileTable(vWater, (1, 0), D / 2, D), profileTable(vOil, geo.d, sOil, D), g(tOil[0]), g(tOil[1]))
    writeOf(out, "0", "U", uBody, meta, "volVectorField")
    writeOf(out, "0", "alpha.water.orig", """dimensions      [0 0 0 0 0 0 0];
internalField   uniform 1;

boundaryField
{
    waterInlet  { type fixedValue; value uniform 1; }
    oilInlet    { type fixedValue; value uniform 0; }
    outlet      { type inletOutlet; inletValue uniform 1; value uniform 1; }
    walls       { type zeroGradient; }
    frontAndBack { type empty; }
}
""", meta, "volScalarField")
    writeOf(out, "0", "p_rgh", """dimensions      [1 -1 -2 0 0 0 0];
internalField   uniform 0;

boundaryField
{
    waterInlet  { type fixedFluxPressure; value uniform 0; }
    oilInlet    { type fixedFluxPressure; value uniform 0; }
    outlet      { type fixedValue; value uniform 0; }   // hydrostatic at the outlet, as the SPH case
    walls       { type fixedFluxPressure; value uniform 0; }
    frontAndBack { type empty; }
}
""", meta, "volScalarField")
    writeOf(out, "system", "setFieldsDict", """defaultFieldValues ( volScalarFieldValue alpha.water 1 );

regions
(
    // %s starts full of oil
    boxToCell { box (-1 %s -1) (%s 1 1); fieldValues ( volScalarFieldValue alpha.water 0 ); }
);
""" % ("the branch, above the pipe's top wall," if waterTop >= geo.D else "all above the water's top (--start layered)",
       g(waterTop), g(geo.L + 1)), meta)
    writeOf(out, "constant", "transportProperties", """phases          (water oil);

water { transportModel Newtonian; nu %s; rho %s; }
oil   { transportModel Newtonian; nu %s; rho %s; }

sigma           %s;
""" % (g(par["nuWater"]), g(par["rhoWater"]), g(par["nuOil"]), g(par["rhoOil"]), g(sigma)), meta)
    writeOf(out, "constant", "turbulenceProperties", "simulationType  laminar;\n", meta)
    writeOf(out, "constant", "g", "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 %s 0);\n" % g(-par["g"]),
            meta, "uniformDimensionedVectorField")
    writeOf(out, "system", "fvSchemes", interFoamSchemes.FV_SCHEMES, meta)
    writeOf(out, "system", "fvSolution", interFoamSchemes.fvSolution("alpha.water", "GAMG"), meta)
    stations = [0.25 * L, 0.5 * L, 0.75 * L] if L < 1.5 else [0.5, 1.0, 1.5]
    lines = "\n".join("            x%s { type uniform; axis y; start (%s 0 %s); end (%s %s %s); nPoints %d; }"
                      % (g(round(x * 1000)), g(x), g(t / 2), g(x), g(D), g(t / 2), rows + 1) for x in stations)
    writeOf(out, "system", "controlDict", ("""application     interFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %s;
deltaT          1e-5;
writeControl    adjustableRunTime;
writeInterval   %s;
purgeWrite      0;
writeFormat     ascii;          // read back by ../analysis/oilWaterPipe.py
writePrecision  8;
timeFormat      general;
timePrecision   6;
runTimeModifiable yes;
adjustTimeStep  yes;
maxCo           0.5;
maxAlphaCo      0.5;
maxDeltaT       1e-3;

functions
{
    // the same lines as the SPH case
    stations
    {
        type            sets;
        libs            ("libsampling.so");
        @SAMPLING@
        interpolationScheme cellPoint;
        setFormat       raw;
        fields          (U alpha.water);
        sets
        (
%s
        );
    }
    pressure
    {
        type            sets;
        libs            ("libsampling.so");
        @SAMPLING@
        interpolationScheme cellPoint;
        setFormat       raw;
        fields          (p);
        sets
        (
            centreline { type uniform; axis x; start (0 %s %s); end (%s %s %s); nPoints 101; }
        );
    }
}
""" % (g(endTime), g(max(endTime / 20, 1e-3)), lines, g(D / 2), g(t / 2), g(L), g(D / 2), g(t / 2)))
            .replace("@SAMPLING@", sampling(endTime)), meta)
    # slabs along the pipe (Debian's OpenFOAM has no scotch)
    writeOf(out, "system", "decomposeParDict", "numberOfSubdomains %d;\nmethod          simple;\n"
            "simpleCoeffs    { n (%d 1 1); delta 0.001; }\n" % (max(1, procs), max(1, procs)), meta)
    print("makeCase.py: %s: the interFoam twin (%s, %s variant), %d cells, endTime %s s"
          % (out, meta[0], meta[1], nCells, g(endTime)))
    return 0



def main(argv):
    args = list(argv[1:])
    opts = {"--case": "case1", "--variant": "laminar", "--rows": None, "--length": None, "--end-time": "10",
            "--solver": "sph", "--procs": "1", "--ramp-factor": None, "--start": "rest"}
    withSigma = "--sigma" in args
    args = [a for a in args if a != "--sigma"]
    for k in list(opts):
        if k in args:
            i = args.index(k)
            opts[k] = args[i + 1]
            del args[i:i + 2]
    if any(a in ("-h", "-help", "--help") for a in args):
        print(__doc__)
        return 0
    if len(args) != 1 or args[0].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 1
    out = args[0]
    here = os.path.dirname(os.path.abspath(__file__))
    par, cases = readParameters(os.path.join(here, "caseParameters"))
    if opts["--case"] not in cases:
        print("makeCase.py: unknown case '%s'; valid: %s" % (opts["--case"], " ".join(sorted(cases))), file=sys.stderr)
        return 1
    if opts["--solver"] not in ("sph", "interFoam"):
        print("makeCase.py: unknown solver '%s'; valid: sph interFoam" % opts["--solver"], file=sys.stderr)
        return 1
    if opts["--variant"] not in ("laminar", "artificial"):
        print("makeCase.py: unknown variant '%s'; valid: laminar artificial" % opts["--variant"], file=sys.stderr)
        return 1
    if par.get("advection", "particle") not in ("particle", "xsph"):
        print("makeCase.py: caseParameters: unknown advection '%s'; valid: particle xsph" % par["advection"],
              file=sys.stderr)
        return 1
    if par.get("timeScheme", "symplectic") not in ("symplectic", "verlet"):
        print("makeCase.py: caseParameters: unknown timeScheme '%s'; valid: symplectic verlet" % par["timeScheme"],
              file=sys.stderr)
        return 1
    if par.get("neighbourListReuse", "no") not in ("yes", "no"):
        print("makeCase.py: caseParameters: neighbourListReuse '%s' is not yes or no" % par["neighbourListReuse"],
              file=sys.stderr)
        return 1
    if opts["--start"] not in ("rest", "layered"):
        print("makeCase.py: unknown start '%s'; valid: rest layered" % opts["--start"], file=sys.stderr)
        return 1
    c = cases[opts["--case"]]
    vOil, vWater = float(c["vOil"]), float(c["vWater"])
    # a case's own sound speed where it has one (the slow cases need less)
    c0 = number(c.get("c0", par["c0"]))
    if not isinstance(c0, float) or not c0 > 0:
        print("makeCase.py: caseParameters: %s's c0 must be a positive number, not '%s'" % (opts["--case"], c0),
              file=sys.stderr)
        return 1
    rows = int(opts["--rows"] or par["rows"])
    geo = Geometry(par, rows, float(opts["--length"] or par["L"]))
    D, L, dp = geo.D, geo.L, geo.dp
    layered = opts["--start"] == "layered"
    meta = (opts["--case"], opts["--variant"] + (", sigma %s N/m" % g(par["sigma"]) if withSigma else "")
            + (", layered start" if layered else ""))
    sigma = par["sigma"] if withSigma else 0.0
    rw, ro, grav = par["rhoWater"], par["rhoOil"], par["g"]
    R = D / 2
    waterTop = D
    if layered:
        dev = exact.stratified(rw, par["nuWater"], ro, par["nuOil"], 0.8 * vWater * D, 0.8 * vOil * D, D)
        waterTop = min(max(round((dev.yi + R) / dp), 1), rows - 1) * dp
        print("makeCase.py: layered start, water up to y = %s m (developed laminar: %s m)" % (g(waterTop),
                                                                                              g(dev.yi + R)))
    if opts["--solver"] == "interFoam":
        return writeInterFoam(out, par, geo, vOil, vWater, rows, float(opts["--end-time"]), int(opts["--procs"]), meta,
                              sigma, waterTop)

    # Hydrostatic start, continuous across the water's top (y = D at rest,
    # the branch holding the oil): the outlet's level p0 at the pipe's
    # centre, in whichever phase is there.
    p0 = par["pressureLevel"]
    rampTime = float(opts["--ramp-factor"] or par["rampFactor"]) * L / c0
    # the equilibrium monitor's earliest stop: the ramp plus one flow-through
    # time L/Ubar (Ubar = 0.8 (vOil + vWater)), at least 1 s after the ramp
    minTime = rampTime + max(1.0, L / (0.8 * (vOil + vWater)))
    if waterTop >= R:
        pWater = "%s + %s*%s*(%s - y)" % (g(p0), g(rw), g(grav), g(R))
        pOil = "%s + %s*%s*(%s - y)" % (g(p0 - rw * grav * (waterTop - R)), g(ro), g(grav), g(waterTop))
    else:
        pOil = "%s + %s*%s*(%s - y)" % (g(p0), g(ro), g(grav), g(R))
        pWater = "%s + %s*%s*(%s - y)" % (g(p0 + ro * grav * (R - waterTop)), g(rw), g(grav), g(waterTop))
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
""" % (g(rw), g(par["nuWater"]), g(c0), g(par["alphaWater"]), g(ro), g(par["nuOil"]), g(c0),
       g(par["alphaOil"])), meta)
    write(os.path.join(out, "constant", "g"), "constant", "g",
          "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 %s 0);\n" % g(-grav), meta)

    laminar = opts["--variant"] == "laminar"
    viscosity = ("{ type laminar; interfaceMean harmonic; laplacianCorrection yes; }"
                 if laminar else "{ type artificial; alpha 0.01; }   // per phase: phaseProperties")
    diffusion = ("{ type fourtakas; delta %s; }   // caseParameters: deltaLaminar" % g(par["deltaLaminar"])
                 if laminar and par["deltaLaminar"] > 0 else "{ type none; }")
    advection = par.get("advection", "particle")
    advectionVelocity = ("{ type xsph; epsilon %s; }   // caseParameters: advection, xsphEpsilon"
                         % g(par.get("xsphEpsilon", 1)) if advection == "xsph"
                         else "{ type particle; }   // caseParameters: advection")
    write(os.path.join(out, "system", "sphSchemes"), "system", "sphSchemes",
          """// The paper's multiphase model (section 2.2): eq. 12 momentum, multiphase
// Tait (phaseProperties), shifting and h_var.
kernel          wendlandC2;
timeScheme      %s;   // caseParameters
momentum        multiphase;
viscosity       %s
densityDiffusion %s
boundary        { type noSlip; }
shifting        { type fickian; coefficient 2; maxDisplacement 0.1; correctVelocity %s; }   // caseParameters
smoothingLength { type variable; k 1; epsilon 0.1; }
advectionVelocity %s
surfaceTension  %s
neighbourListSkin  %s;   // caseParameters
neighbourListReuse %s;   // caseParameters (the CUDA backend's)
""" % (par.get("timeScheme", "symplectic"), viscosity, diffusion, par.get("correctVelocity", "no"), advectionVelocity,
       "{ type csf; sigma %s; }   // water (the first phase) against oil" % g(sigma) if sigma > 0
       else "{ type none; }   // makeCase.py --sigma: the oil-water sigma of caseParameters",
       g(par.get("neighbourListSkin", 0.05)), par.get("neighbourListReuse", "no")), meta)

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
transferInterval %d;   // caseParameters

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
""" % (int(par["transferInterval"]), vec((0, D / 2)), g(D), geo.layersAxis, prof(vWater, rWater), pWater, g(rampTime),
       vec(geo.oilOrigin), g(D), geo.layersDiagonal, prof(vOil, rOil), g(s2), prof(vOil, rOil), g(s2), pOil,
       g(rampTime), vec((L, D / 2)), g(D), geo.layersAxis, g(p0), pWater), meta)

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
        // %s, at rest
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
        // %d layers around the pipe and the branch, along their buffers
        shape
        {
            type        subtraction;
            base        { type union; shapes ( { type box; min %s; max %s; } %s ); }
            subtract    ( { type box; min %s; max %s; } %s );
        }
        phase   water;
    }
}
""" % (g(dp), rows, g(par["hByDp"]), vec((L, geo.top + dp)),
       "water below y = %s m, oil above it and in the branch" % g(waterTop) if layered
       else "the pipe full of water and the branch full of oil",
       vec((L, D)), polygon(geo.branch(0)), g(waterTop), g(waterTop), pOil, pWater, geo.wallLayers, vec((-geo.depthAxis, -geo.wallT)), vec((L + geo.depthAxis, D + geo.wallT)), polygon(band),
       vec((-geo.depthAxis - 1, 0)), vec((L + geo.depthAxis + 1, D)), polygon(geo.branch(geo.depthDiagonal))), meta)

    endTime = float(opts["--end-time"])
    stations = [0.25 * L, 0.5 * L, 0.75 * L] if L < 1.5 else [0.5, 1.0, 1.5]
    lines = "\n".join("            x%s { type uniform; axis y; start (%s 0 0); end (%s %s 0); nPoints %d; }"
                      % (g(round(x * 1000)), g(x), g(x), g(D), rows + 1) for x in stations)
    write(os.path.join(out, "system", "controlDict"), "system", "controlDict",
          ("""application     sphFoam;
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
    // equilibrium (paper: "when the fluid velocities are constant"): stop once
    // outflow = inflow and the downstream water holdup have settled over 1 s,
    // not before the end of the ramp plus one flow-through time L/Ubar
    // (Ubar = 0.8 (vOil + vWater), eq. 29's mean over D; at least that 1 s):
    // a layered start holds its holdup within the tolerance long before it
    // has settled (doc/validation.md)
    equilibrium
    {
        type        steadyState;
        interval    500;
        window      1;
        tolerance   0.02;
        minTime     %s;
        massFlow    yes;
        holdup      { phase water; min %s; max %s; }
    }
    // across the pipe at three stations (x in mm in the names): velocity,
    // and the phase index (water 0, oil 1) for the interface height
    stations
    {
        type            sets;
        @SAMPLING@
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
        @SAMPLING@
        fields          (p);
        sets
        {
            centreline { type uniform; axis x; start (0 %s 0); end (%s %s 0); nPoints 101; }
        }
    }
}
""" % (g(endTime), g(max(endTime / 20, 1e-3)), g(minTime), vec((L / 2, 0)), vec((L, D)), lines, g(D / 2), g(L),
       g(D / 2))).replace("@SAMPLING@", sampling(endTime)), meta)
    print("makeCase.py: %s (%s, %s variant): D/dp = %d, dp = %s m, L = %s m, endTime %s s"
          % (out, opts["--case"], opts["--variant"], rows, g(dp), g(L), g(endTime)))
    if endTime < minTime + 1.0:
        print("makeCase.py: warning: endTime %s s leaves the equilibrium monitor no time to stop the run (its "
              "earliest stop is %s s, the ramp plus one flow-through time, and it needs a steady second after it): "
              "the run will end unsettled; give --end-time %s or more (that stop and 5 s for the flow to settle)"
              % (g(endTime), "%.2f" % minTime, g(math.ceil(minTime + 5))),
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
