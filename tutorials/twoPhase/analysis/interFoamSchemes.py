"""The discretisation schemes of the interFoam twins (system/fvSchemes).

One place for both twins, the oil-water pipe's (tutorials/openBoundaries/
oilWaterPipe/makeCase.py) and the layered channel's (tutorials/twoPhase/
layeredChannel/makeInterFoam.py), so that the channel tests the numerics
the pipe comparison runs: first-order implicit time, linearUpwind momentum,
vanLeer and MULES compression for alpha, linear elsewhere.
"""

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
