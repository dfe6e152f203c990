#!/usr/bin/env python3
"""Fraction of pixels that differ between two PNGs of the same size (any channel by more than
8 of 255). Usage: png_diff.py A.png B.png -> prints the fraction."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_ink import decode  # noqa: E402


def main():
    wa, ha, ba, ra = decode(sys.argv[1])
    wb, hb, bb, rb = decode(sys.argv[2])
    if (wa, ha) != (wb, hb):
        raise SystemExit("sizes differ: %dx%d and %dx%d" % (wa, ha, wb, hb))
    diff = 0
    for la, lb in zip(ra, rb):
        for x in range(wa):
            pa, pb = x * ba, x * bb
            if abs(la[pa] - lb[pb]) > 8 or abs(la[pa + 1] - lb[pb + 1]) > 8 or abs(la[pa + 2] - lb[pb + 2]) > 8:
                diff += 1
    print("%.6f" % (diff / (wa * ha)))


if __name__ == "__main__":
    main()
