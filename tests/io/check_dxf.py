#!/usr/bin/python3
"""Reads a DXF written by Curve Designer with ezdxf (an independent reader) and compares it with
the expected splines: python3 check_dxf.py FILE.dxf EXPECTED.json

EXPECTED.json: {"insunits": 4, "splines": [{"layer": "C1-Name", "control_points": [[x, y, z], ...],
                "true_color": 0xRRGGBB, "lineweight": 35}],
                "polylines": [{"layer": ..., "closed": bool, "pieces": [[p0, c1, c2, p3], ...], "true_color", "lineweight"}],
                "tolerance": 0.01}
Splines are checked point by point; a polyline's vertices must lie on the curve and the curve within
the tolerance of the polyline. Prints one line per problem and exits 1 if there is any; exits 0
with "ok" otherwise.
"""
import json
import sys

import ezdxf

TOLERANCE = 1e-9


def bezier(piece, t):
    s = 1 - t
    return [s**3 * a + 3 * s * s * t * b + 3 * s * t * t * c + t**3 * d for a, b, c, d in zip(*piece)]


def distance_to_polyline(p, vertices):
    best = float("inf")
    for a, b in zip(vertices, vertices[1:]):
        d = [y - x for x, y in zip(a, b)]
        length2 = sum(v * v for v in d)
        t = 0 if length2 == 0 else max(0, min(1, sum((pi - ai) * di for pi, ai, di in zip(p, a, d)) / length2))
        q = [ai + t * di for ai, di in zip(a, d)]
        best = min(best, sum((pi - qi) ** 2 for pi, qi in zip(p, q)) ** 0.5)
    return best


def check_polyline(got, want, tolerance, problems):
    layer = got.dxf.layer
    if got.dxftype() == "LWPOLYLINE":
        vertices = [(x, y, 0.0) for x, y in got.get_points("xy")]
        closed = got.closed
    else:
        vertices = [tuple(v.dxf.location) for v in got.vertices]
        closed = got.is_closed
    if closed != want["closed"]:
        problems.append(f"{layer}: closed is {closed}, expected {want['closed']}")
    if closed:
        vertices.append(vertices[0])
    curve = [bezier(piece, i / 200) for piece in want["pieces"] for i in range(201)]
    worst = max(distance_to_polyline(p, vertices) for p in curve)
    if worst > tolerance * 1.000001:
        problems.append(f"{layer}: the curve is {worst} from the polyline, more than {tolerance}")
    off = max(distance_to_polyline(v, curve) for v in vertices)  # chords of the dense samples: ~1e-4 from the curve
    if off > tolerance:
        problems.append(f"{layer}: a vertex is {off} from the curve")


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
    polylines = [e for e in doc.modelspace() if e.dxftype() in ("LWPOLYLINE", "POLYLINE")]
    others = [e.dxftype() for e in doc.modelspace() if e.dxftype() not in ("SPLINE", "LWPOLYLINE", "POLYLINE")]
    if others:
        problems.append(f"unexpected entities {others}")
    expected.setdefault("splines", [])
    for got, want in zip(splines + polylines, expected["splines"] + expected.get("polylines", [])):
        if "true_color" in want and got.dxf.get("true_color") != want["true_color"]:
            problems.append(f"{got.dxf.layer}: true colour {got.dxf.get('true_color')}, expected {want['true_color']}")
        if "lineweight" in want and got.dxf.get("lineweight") != want["lineweight"]:
            problems.append(f"{got.dxf.layer}: lineweight {got.dxf.get('lineweight')}, expected {want['lineweight']}")
    if len(polylines) != len(expected.get("polylines", [])):
        problems.append(f"{len(polylines)} polylines, expected {len(expected.get('polylines', []))}")
    for got, want in zip(polylines, expected.get("polylines", [])):
        check_polyline(got, want, expected["tolerance"], problems)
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
