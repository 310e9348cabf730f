#!/usr/bin/env python3
"""The fluid particles near the interface line y = 0 at chosen written
times, one column per run: coloured by phase and, beside it, by pressure.
What it is for: to see where and when a particle arrangement fails (rows
of particles pairing, a disordered patch spreading) before the sampled
mode shows it (doc/validation.md, "The thin layer's stall is the start
lattice breaking").

Usage: interfaceSnapshots.py [--half-width W] [--x-range X0 X1]
           [--p-range P] --times "t1 t2 ..." --output file.png runDir...
Each run needs the named time directories (write them with a short
writeInterval); a time a run lacks is an error naming the run and time."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphFields  # noqa: E402


def nearInterface(run, time, halfWidth):
    """(x, y, phase index, p) of the fluid particles with |y| < halfWidth."""
    d = os.path.join(run, time)
    if not os.path.isdir(d):
        raise SystemExit("interfaceSnapshots: %s has no time directory %s" % (run, time))
    x = sphFields.readField(os.path.join(d, "position"))
    kind = sphFields.readField(os.path.join(d, "kind"))
    phase = sphFields.readField(os.path.join(d, "phase"))
    p = sphFields.readField(os.path.join(d, "p"))
    keep = (kind == 0) & (np.abs(x[:, 1]) < halfWidth)
    return x[keep, 0], x[keep, 1], phase[keep], p[keep]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--half-width", type=float, default=0.006, help="|y| shown [m]")
    ap.add_argument("--x-range", type=float, nargs=2, default=None)
    ap.add_argument("--p-range", type=float, default=1000.0, help="colour scale of p: +-P [Pa]")
    ap.add_argument("--times", required=True, help="written time names, e.g. \"0.014 0.018\"")
    ap.add_argument("--output", required=True)
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    times = args.times.split()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(times), 2 * len(args.runs), squeeze=False, sharex=True, sharey=True,
                             figsize=(4.2 * 2 * len(args.runs), 1.25 * len(times) + 0.6))
    for j, run in enumerate(args.runs):
        name = os.path.basename(os.path.normpath(run))
        for i, t in enumerate(times):
            x, y, phase, p = nearInterface(run, t, args.half_width)
            a, b = axes[i, 2 * j], axes[i, 2 * j + 1]
            a.scatter(x, 1e3 * y, c=plt.cm.tab10(phase % 10), s=1.6, linewidths=0)
            b.scatter(x, 1e3 * y, c=p, s=1.6, linewidths=0, cmap="RdBu_r",
                      vmin=-args.p_range, vmax=args.p_range)
            a.set_title("%s, t = %s s: phase (0 blue, 1 orange, ...)" % (name, t), fontsize=6)
            b.set_title("p, -%g (blue) to %g Pa (red)" % (args.p_range, args.p_range), fontsize=6)
            a.set_ylabel("y [mm]", fontsize=7)
    for a in axes.flat:
        a.tick_params(labelsize=6)
        if args.x_range:
            a.set_xlim(*args.x_range)
    for a in axes[-1]:
        a.set_xlabel("x [m]", fontsize=7)
    fig.tight_layout()
    sphFields.savePng(fig, args.output)
    # tens of thousands of dots make a large PNG; 64 colours keep what it shows at a fifth of the bytes
    from PIL import Image
    tmp = args.output + ".tmp.png"
    Image.open(args.output).convert("RGB").quantize(colors=64).save(tmp, optimize=True)
    os.replace(tmp, args.output)
    print("interfaceSnapshots: wrote %s" % args.output)


if __name__ == "__main__":
    main()
