"""Packs the fluid particles of some time directories of runs made on
another host into <run>/<time>/fluid.npz (x, y and volume as float32,
phase as uint8: about 13 bytes a particle), which sphFields.fluidState
reads where the full fields are absent: enough for the pictures, small
enough to bring back.
    packParticles.py run... --times 2.5 5"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphFields  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--times", type=float, nargs="+", required=True)
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    for run in args.runs:
        times = sphFields.timeDirs(run)
        for want in args.times:
            t, name = min(times, key=lambda tn: abs(tn[0] - want))
            x, phase, vol = sphFields.fluidState(run, name)
            np.savez_compressed(os.path.join(run, name, "fluid.npz"), xy=x[:, :2].astype(np.float32),
                                phase=phase.astype(np.uint8), vol=vol.astype(np.float32))
            print("%s: t = %g packed (%d fluid particles)" % (run, t, len(phase)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
