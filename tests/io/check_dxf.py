#!/usr/bin/python3
"""Reads a DXF written by Curve Designer with ezdxf (an independent reader) and compares it with
the expected splines: python3 check_dxf.py FILE.dxf EXPECTED.json

EXPECTED.json: {"insunits": 4, "splines": [{"layer": "C1-Name", "control_points": [[x, y, z], ...]}]}
Prints one line per problem and exits 1 if there is any; exits 0 with "ok" otherwise.
"""
import json
import sys

import ezdxf

TOLERANCE = 1e-9


def main(path, expected_path):
    expected = json.load(open(expected_path))
    problems = []
    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    if auditor.has_errors or auditor.has_fixes:
        problems.append(f"audit: {len(auditor.errors)} errors, {len(auditor.fixes)} fixes")
    if doc.header.get("$INSUNITS") != expected["insunits"]:
        problems.append(f"$INSUNITS is {doc.header.get('$INSUNITS')}, expected {expected['insunits']}")
    splines = [e for e in doc.modelspace() if e.dxftype() == "SPLINE"]
    others = [e.dxftype() for e in doc.modelspace() if e.dxftype() != "SPLINE"]
    if others:
        problems.append(f"unexpected entities {others}")
    if len(splines) != len(expected["splines"]):
        problems.append(f"{len(splines)} splines, expected {len(expected['splines'])}")
    for got, want in zip(splines, expected["splines"]):
        if got.dxf.layer != want["layer"]:
            problems.append(f"layer {got.dxf.layer}, expected {want['layer']}")
        if got.dxf.degree != 3:
            problems.append(f"{got.dxf.layer}: degree {got.dxf.degree}")
        points = [tuple(p) for p in got.control_points]
        if len(points) != len(want["control_points"]):
            problems.append(f"{got.dxf.layer}: {len(points)} control points, expected {len(want['control_points'])}")
            continue
        for i, (p, q) in enumerate(zip(points, want["control_points"])):
            if max(abs(a - b) for a, b in zip(p, q)) > TOLERANCE:
                problems.append(f"{got.dxf.layer}: control point {i} is {p}, expected {q}")
        segments = (len(points) - 1) // 3
        knots = list(got.knots)
        want_knots = [0.0] * 4 + [float(k) for k in range(1, segments) for _ in range(3)] + [float(segments)] * 4
        if knots != want_knots:
            problems.append(f"{got.dxf.layer}: knots {knots}, expected {want_knots}")
        # the spline evaluated by ezdxf passes through every Bezier joint
        for k in range(segments + 1):
            p = got.construction_tool().point(float(k))
            q = want["control_points"][3 * k]
            if max(abs(a - b) for a, b in zip(p, q)) > 1e-7 * max(1.0, max(abs(c) for c in q)):
                problems.append(f"{got.dxf.layer}: at knot {k} ezdxf evaluates {tuple(p)}, expected {q}")
    for p in problems:
        print(p)
    if not problems:
        print("ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
