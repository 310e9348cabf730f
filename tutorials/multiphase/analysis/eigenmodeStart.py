#!/usr/bin/python3
"""Starts a smooth Kelvin-Helmholtz layer from its own linear eigenmode.

Usage: eigenmodeStart.py runDir

The run's start (0/U, written by sphParticles from system/sphParticlesDict)
is the layer u_x = 0.5 tanh(2 y/D) plus the paper's perturbation v_y =
A sin(-2 pi (x + 0.5)/lambda) exp(-2 pi |y|/lambda): the vortex sheet's
mode, not the layer's. Part of it is no growing mode of the layer at all
and leaves as sound or decays in the first tens of milliseconds, so the
measured growth starts late and at a finite amplitude. This script
replaces the fluid particles' velocity by the layer plus the fastest
growing mode of the layer itself (shearLayerTheory.profileEigenmode: the
Rayleigh equation with the run's two densities between its walls),
scaled so that its v_y on y = 0 is the paper's A sin(-2 pi (x + 0.5)/lambda)
(the same amplitude and phase the analysis measures). The perturbation is
divergence-free (u = dpsi/dy, v = -dpsi/dx of one streamfunction).

D comes from system/runParameters (layerThickness), lambda and the walls'
y (the domain) from system/sphParticlesDict, the densities from constant/phaseProperties (the
light phase above y = 0, as sphParticlesDict puts it), A = 0.025 m/s
(Table 6). The file keeps its format; the write is atomic. Idempotent: a
second call writes the same field."""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shearLayerTheory  # noqa: E402
import sphFields  # noqa: E402

AMPLITUDE = 0.025   # Table 6's v_y perturbation [m/s]


def phaseDensity(path, phase):
    with open(path) as fh:
        text = fh.read()
    m = re.search(r"\b%s\s*\{[^}]*?\brho0\s+(?:\[[^\]]*\]\s*)?([-+0-9.eE]+)\s*;" % re.escape(phase), text, re.S)
    if not m:
        raise KeyError("%s: no rho0 for phase '%s'" % (path, phase))
    return float(m.group(1))


def eigenmodeVelocity(x, y, D, lam, rhoLight, rhoHeavy, amplitude=AMPLITUDE, walls=(-0.25, 0.25), points=1001):
    """Velocity (N x 2) of the layer plus its fastest mode at the points
    (x, y), and the mode's growth rate [1/s]; walls: the y of the walls,
    where the mode's streamfunction vanishes."""
    k = 2 * np.pi / lam
    grid = np.linspace(walls[0], walls[1], points)
    rho = np.where(grid > 0, rhoLight, rhoHeavy).astype(float)
    rate, c, phi = shearLayerTheory.profileEigenmode(grid, 0.5 * np.tanh(2 * grid / D), rho, k)
    # v(x, 0) = Re(-i k phi(0) e^{ikx}) = A sin(-k (x + 0.5)) = Re(i A e^{ik(x + 0.5)})
    phi0 = np.interp(0.0, grid, phi.real) + 1j * np.interp(0.0, grid, phi.imag)
    phi = phi * (-amplitude * np.exp(0.5j * k) / k) / phi0
    dphi = np.gradient(phi, grid)
    at = lambda f: np.interp(y, grid, f.real) + 1j * np.interp(y, grid, f.imag)
    e = np.exp(1j * k * np.asarray(x))
    u = 0.5 * np.tanh(2 * np.asarray(y) / D) + (at(dphi) * e).real
    v = (-1j * k * at(phi) * e).real
    return np.column_stack((u, v)), rate


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "-help", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) == 2 else 1
    run = sys.argv[1]
    parameters = os.path.join(run, "system", "runParameters")
    D = sphFields.entry(parameters, "layerThickness")
    try:
        amplitude = sphFields.entry(parameters, "amplitude")
    except KeyError:
        amplitude = AMPLITUDE
    if not D > 0:
        print("eigenmodeStart: %s has no smooth layer (layerThickness %g): the eigenmode is the layer's"
              % (run, D), file=sys.stderr)
        return 1
    particlesDict = os.path.join(run, "system", "sphParticlesDict")
    lam = sphFields.entry(particlesDict, "lambda")
    lo, hi = sphFields.domainBox(particlesDict)
    walls = (lo[1], hi[1])
    props = os.path.join(run, "constant", "phaseProperties")
    rhoLight, rhoHeavy = phaseDensity(props, "light"), phaseDensity(props, "heavy")
    start = os.path.join(run, "0")
    x = sphFields.readField(os.path.join(start, "position"))
    U = sphFields.readField(os.path.join(start, "U")).copy()
    fluid = sphFields.readField(os.path.join(start, "kind")) == 0
    uv, rate = eigenmodeVelocity(x[fluid, 0], x[fluid, 1], D, lam, rhoLight, rhoHeavy, amplitude, walls=walls)
    U[fluid, 0:2] = uv
    sphFields.writeField(os.path.join(start, "U"), U)
    print("eigenmodeStart: %s: D = %g m, lambda = %g m, densities %g / %g: mode growth rate %.4f 1/s, "
          "amplitude %g m/s, largest |v_y| %.4f m/s, %d fluid particles" % (run, D, lam, rhoLight, rhoHeavy, rate, amplitude,
                                                           np.abs(uv[:, 1]).max(), int(fluid.sum())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
