#!/usr/bin/python3
"""Our fits against SciPy's FITPACK (splprep) on the same points, at the same largest deviation.

    bench/fitpack_compare.py [BUILD_DIR] [N]      (defaults: build/release, 100000)

Runs curvedesigner_fit_compare, which writes the fitting benchmark's noisy outline and prints the
control points our Bézier and B-spline fits need for the tolerance (0.05 % of the extent); then
finds, by bisection on splprep's smoothing factor s, the smoothest periodic cubic FITPACK spline
whose largest distance from the points (at their own parameters, as ours is measured) is within
the same tolerance, and prints its count of B-spline coefficients. docs/performance.md records the
figures. Needs Debian's python3-scipy.
"""
import subprocess
import sys
import tempfile

import numpy as np
from scipy import interpolate


def deviation(tck, u, points):
    x, y = interpolate.splev(u, tck)
    return float(np.max(np.hypot(x - points[:, 0], y - points[:, 1])))


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    n = sys.argv[2] if len(sys.argv) > 2 else "100000"
    with tempfile.NamedTemporaryFile(suffix=".csv") as f:
        ours = subprocess.run([f"{build}/bin/curvedesigner_fit_compare", f.name, n], check=True, capture_output=True, text=True).stdout
        points = np.loadtxt(f.name, delimiter=",")
    print(ours, end="")
    tolerance = float(ours.split()[1])
    closed = np.vstack([points, points[:1]])
    low, high = 0.0, len(points) * tolerance**2  # s: the sum of squared residuals allowed
    best = None
    for _ in range(40):
        s = (low + high) / 2
        tck, u = interpolate.splprep([closed[:, 0], closed[:, 1]], s=s, per=1, k=3, quiet=2)
        if deviation(tck, u, closed) <= tolerance:
            best, low = (tck, u), s
        else:
            high = s
    if best is None:
        print("fitpack: no smoothing factor meets the tolerance")
        return 1
    tck, u = best
    coefficients = len(tck[0]) - 3 - 1 - 3  # periodic: the last k coefficients repeat the first
    print(f"fitpack splprep: {coefficients} control points, deviation {deviation(tck, u, closed):.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
