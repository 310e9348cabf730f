"""The discretisation schemes and solver settings of the interFoam twins
(system/fvSchemes and system/fvSolution), and the writer of their
dictionaries and fields.

One place for the project's three twins, the oil-water pipe's (tutorials/
openBoundaries/oilWaterPipe/makeCase.py), the layered channel's (tutorials/
twoPhase/layeredChannel/makeInterFoam.py) and the Rayleigh-Taylor tank's
(tutorials/multiphase/rayleighTaylor/makeInterFoam.py), so that the channel
tests the numerics the pipe comparison runs: first-order implicit time,
linearUpwind momentum, vanLeer and MULES compression for alpha, linear
elsewhere; PIMPLE with three pressure correctors.
"""

import os


def writeFoamFile(out, location, obj, body, cls="dictionary"):
    """out/location/obj with an OpenFOAM header (ascii), written
    atomically (temporary file, then rename)."""
    path = os.path.join(out, location, obj)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n"
                "    location    \"%s\";\n    object      %s;\n}\n\n" % (cls, location, obj) + body)
    os.replace(tmp, path)


FV_SCHEMES = """ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U)   Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
"""

# The pressure solvers: GAMG where the mesh is large (on the full-size pipe,
# 3,100 x 31 cells, PCG took up to 1,000 iterations a solve, 5 s a step on
# one core; GAMG a few), PCG with tighter tolerances on the small channel.
PRESSURE_SOLVERS = {
    "GAMG": ('"pcorr.*"   { solver GAMG; smoother DIC; tolerance 1e-5; relTol 0; }\n'
             '    p_rgh       { solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.05; }', "1e-6"),
    "PCG": ('"pcorr.*"   { solver PCG; preconditioner DIC; tolerance 1e-6; relTol 0; }\n'
            '    p_rgh       { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0.01; }', "1e-7"),
}


def fvSolution(alpha, pressureSolver="GAMG", momentumPredictor=False, closed=False):
    """system/fvSolution for the volume fraction field `alpha` (e.g.
    "alpha.water"); `closed`: no boundary fixes the pressure level (a
    periodic channel, a closed tank), so p_rgh gets a reference cell."""
    if pressureSolver not in PRESSURE_SOLVERS:
        raise ValueError("unknown pressure solver '%s' (valid: %s)" % (pressureSolver, " ".join(PRESSURE_SOLVERS)))
    pressure, uTolerance = PRESSURE_SOLVERS[pressureSolver]
    reference = " pRefCell 0; pRefValue 0;" if closed else ""
    return """solvers
{
    "%s.*" { nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; MULESCorr yes; nLimiterIter 3;
                      solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
    %s
    p_rghFinal  { $p_rgh; relTol 0; }
    "U.*"       { solver smoothSolver; smoother symGaussSeidel; tolerance %s; relTol 0; }
}
PIMPLE { momentumPredictor %s; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0;%s }
relaxationFactors { equations { ".*" 1; } }
""" % (alpha, pressure, uTolerance, "yes" if momentumPredictor else "no", reference)
