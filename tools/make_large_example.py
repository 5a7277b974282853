#!/usr/bin/env python3
"""Writes examples/large-outline.curves: a digitised outline of 100,000 points, one closed natural
spline with chordal knots, the size of curve issue 14 measures (docs/performance.md). The points
are a wavy closed outline with a little deterministic noise, as a scanned shape has; the file is
made at build time, byte for byte the same on every machine.

    python3 tools/make_large_example.py OUT.curves [POINTS]
"""
import math
import sys


def outline(count):
    state = 20261223  # a linear congruential generator: no dependency, the same everywhere
    points = []
    for i in range(count):
        state = (state * 6364136223846793005 + 1442695040888963407) % 2**64
        noise = ((state >> 11) / 2**53 - 0.5) * 0.001  # a micrometre, as a good scan
        t = 2 * math.pi * i / count
        r = 100 + 18 * math.sin(5 * t) + 6 * math.sin(23 * t + 1) + 2 * math.sin(97 * t + 2) + noise
        points.append((round(r * math.cos(t), 6), round(r * math.sin(t), 6)))
    return points


def main():
    out = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 100_000
    lines = ",\n".join("        [%r, %r]" % p for p in outline(count))
    text = """{
  "format": "curve-designer",
  "version": 1,
  "units": "mm",
  "title": "Digitised outline (%d points)",
  "curves": [
    {
      "name": "Outline",
      "kind": "natural",
      "closed": true,
      "parameterization": "chordal",
      "tension": 0,
      "start": {"condition": "natural"},
      "end": {"condition": "natural"},
      "points": [
%s
      ],
      "style": {"color": "#1f77b4", "width": 0.25},
      "visible": true,
      "locked": false
    }
  ]
}
""" % (count, lines)
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)


if __name__ == "__main__":
    main()
