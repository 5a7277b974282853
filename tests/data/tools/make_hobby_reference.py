#!/usr/bin/python3
"""Reference Hobby splines from MetaPost itself, the algorithm's home.

Each case is written as a MetaPost path (`..` joins, per-point tensions as
`..tension a and b..`, end curls as `{curl c}`, given directions as `{dx,dy}` on both sides of a
point), drawn by `mpost -ini -numbersystem=double` (primitives only: no plain.mp needed) and
read back from the transcript's `show` of the path. The engine must reproduce the control
points (tests/engine/tst_hobby.cpp).
Run with Debian's texlive-binaries:  /usr/bin/python3 tests/data/tools/make_hobby_reference.py
It writes tests/data/golden/hobby_metapost.txt; the output is committed beside this script.

Format, one block per case:
  case NAME closed=0|1 curl=START,END numbers=double|scaled tolerance=T (of the drawing's size)
  point x y tension t [dir dx dy]   (n lines)
  piece x0 y0 x1 y1 x2 y2 x3 y3     (one per segment: the Bézier control points)
  end
"""
import pathlib
import random
import re
import subprocess
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
OUT = HERE.parent / "golden" / "hobby_metapost.txt"

# MetaPost manual's running example (z0..z4 of "Curves"), and shapes that test each feature.
MANUAL = [(0, 0), (60, 40), (40, 90), (10, 70), (30, 50)]
LONGER = MANUAL + [(45, 20), (80, 30)]

# MetaPost 2.02's double (and decimal, binary) number systems solve a curl end wrongly when a
# tension of its first segment is not 1 (the end leaves along its chord whatever the curl); its
# original scaled arithmetic, Knuth's, does not. Open cases with such tensions are therefore
# taken from the scaled system, which prints 5 decimals: they carry a looser tolerance.
DOUBLE, SCALED = "double", "scaled"
TOLERANCE = {DOUBLE: 1e-9, SCALED: 1e-4}  # of the drawing's size


def bends_a_curl_end(closed, tensions, directions, n):
    if closed or tensions is None:
        return False
    d = directions or {}
    start = 0 not in d and (tensions[0] != 1 or tensions[1] != 1)
    end = n - 1 not in d and (tensions[n - 2] != 1 or tensions[n - 1] != 1)
    return start or end


def cases():
    rng = random.Random(15)
    yield "manual-open", MANUAL, False, None, None, (1, 1)
    yield "manual-closed", MANUAL, True, None, None, (1, 1)
    yield "manual-curl-0", MANUAL, False, None, None, (0, 0)
    yield "manual-curl-2-5", MANUAL, False, None, None, (2, 5)
    yield "longer-tension", LONGER, False, [1, 1, 2, 0.75, 1.5, 1, 1], None, (1, 1)
    yield "manual-tension-at-the-ends", MANUAL, False, [1, 2, 0.75, 1.5, 1], None, (1, 1)
    yield "manual-tension-closed", MANUAL, True, [3, 1, 1, 0.8, 1.2], None, (1, 1)
    yield "manual-directions", MANUAL, False, None, {0: (1, 0), 2: (-1, 0.2), 4: (0, -1)}, (1, 1)
    yield "manual-directions-closed", MANUAL, True, None, {1: (0, 1), 3: (1, -1)}, (1, 1)
    yield "two-points", [(0, 0), (10, 5)], False, None, None, (1, 1)
    yield "two-points-directed", [(0, 0), (10, 5)], False, None, {0: (0, 1), 1: (1, -1)}, (1, 1)
    yield "square-closed", [(0, 0), (10, 0), (10, 10), (0, 10)], True, None, None, (1, 1)
    yield "hairpin", [(0, 0), (10, 0), (10, 1), (0, 1)], False, None, None, (1, 1)
    for k in range(8):
        n = rng.randint(3, 12)
        closed = k % 2 == 1
        pts = [(round(rng.uniform(-50, 50), 6), round(rng.uniform(-50, 50), 6)) for _ in range(n)]
        tensions = [round(rng.uniform(0.75, 3), 4) for _ in range(n)] if k >= 2 else None
        directions = {rng.randrange(n): (round(rng.uniform(-1, 1), 4), round(rng.uniform(-1, 1), 4))} if k >= 4 else None
        curls = (round(rng.uniform(0, 3), 4), round(rng.uniform(0, 3), 4))
        yield f"random-{k}", pts, closed, tensions, directions, curls


def num(v):
    return repr(float(v))


def pair(p):
    return f"({num(p[0])},{num(p[1])})"


def metapost_path(points, closed, tensions, directions, curls):
    n = len(points)
    t = tensions or [1] * n
    d = directions or {}
    def knot(k, first, last):
        s = ""
        if k in d and not first and not (closed and k == 0):  # a cycle's z0 is arrived at before `cycle`
            s += "{" + pair(d[k]) + "}"
        s += pair(points[k])
        if k in d and not last:
            s += "{" + pair(d[k]) + "}"
        return s
    parts = []
    for k in range(n):
        s = knot(k, k == 0 and not closed, k == n - 1 and not closed)
        if k == 0 and not closed and k not in d:
            s = s + "{curl " + num(curls[0]) + "}"
        if k == n - 1 and not closed and k not in d:
            s = "{curl " + num(curls[1]) + "}" + s
        parts.append(s)
    joins = [f"..tension {num(t[k])} and {num(t[(k + 1) % n])}.." for k in range(n)]
    text = parts[0]
    for k in range(1, n):
        text += joins[k - 1] + parts[k]
    if closed:
        text += joins[n - 1] + ("{" + pair(d[0]) + "}" if 0 in d else "") + "cycle"
    return text


def run(all_cases, mode):
    source = ["delimiters ();", "path p;"]
    for _, points, closed, tensions, directions, curls in all_cases:
        source.append("p := " + metapost_path(points, closed, tensions, directions, curls) + ";")
        source.append("show p;")
    source.append("end")
    with tempfile.TemporaryDirectory() as tmp:
        mp = pathlib.Path(tmp) / "hobby.mp"
        mp.write_text("\n".join(source) + "\n")
        subprocess.run(["mpost", "-ini", "-numbersystem=" + mode, "-interaction=nonstopmode", "./hobby.mp"],
                       cwd=tmp, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, check=False)
        log = (pathlib.Path(tmp) / "hobby.log").read_text()
    if "!" in log:
        raise SystemExit("MetaPost reported an error:\n" + log)
    shown = re.findall(r">> Path at line \d+:\n(.*?)\n\n", log, re.S)
    number = r"(-?[0-9.]+(?:e-?[0-9]+)?)"
    pairs = []
    for text in shown:
        flat = text.replace("\n", "")
        pairs.append([(float(x), float(y)) for x, y in re.findall(r"\(" + number + "," + number + r"\)", flat)])
    assert len(pairs) == len(all_cases), (mode, len(pairs), len(all_cases))
    return pairs


def main():
    all_cases = list(cases())
    modes = [SCALED if bends_a_curl_end(c[2], c[3], c[4], len(c[1])) else DOUBLE for c in all_cases]
    shown = {}
    for mode in (DOUBLE, SCALED):
        chosen = [c for c, m in zip(all_cases, modes) if m == mode]
        shown.update(zip((c[0] for c in chosen), run(chosen, mode)))
    lines = ["# generated by tests/data/tools/make_hobby_reference.py (MetaPost 2.02, mpost -ini); do not edit"]
    for (name, points, closed, tensions, directions, curls), mode in zip(all_cases, modes):
        ps = shown[name]
        n = len(points)
        segments = n if closed else n - 1
        # the shown path: z0 c c z1 c c z2 ... (and c c before `cycle`)
        assert len(ps) == 1 + 3 * segments - (1 if closed else 0), (name, len(ps))
        lines.append(f"case {name} closed={int(closed)} curl={num(curls[0])},{num(curls[1])} "
                     f"numbers={mode} tolerance={TOLERANCE[mode]!r}")
        for k, p in enumerate(points):
            t = (tensions or [1] * n)[k]
            line = f"point {num(p[0])} {num(p[1])} tension {num(t)}"
            if directions and k in directions:
                line += f" dir {num(directions[k][0])} {num(directions[k][1])}"
            lines.append(line)
        for s in range(segments):
            z0 = ps[3 * s]
            c1, c2 = ps[3 * s + 1], ps[3 * s + 2]
            z1 = ps[3 * s + 3] if 3 * s + 3 < len(ps) else ps[0]
            lines.append("piece " + " ".join(num(v) for q in (z0, c1, c2, z1) for v in q))
        lines.append("end")
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT} ({len(all_cases)} cases)")


if __name__ == "__main__":
    main()
