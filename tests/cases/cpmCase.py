"""cpmCase: read cpmSloshFoam case output for the case tests (python3 standard library only).

This file is part of cpmSloshFoam.

What it reads (see .dev/caseFormat.md):
    <case>/<time>/lagrangian/cpmCloud/positions   legacy v1706 Cloud format, "(x y z) celli" per particle
    <case>/<time>/lagrangian/cpmCloud/{U,p,rho,kind,freeSurface,a}
                                                 OpenFOAM ascii fields: "N ( ... )" or the uniform "N{v}"
Every field of a cloud lists the particles in the same order, and the solver keeps that order over time,
so particle i of one time is particle i of every other time.

Only writeFormat ascii is supported (the tests set it).

Functions
    timeDirs(case)                  [(t, name)] of the time folders, sorted by t
    cloudTimes(case, cloud)         the same, only those holding <cloud>/positions
    readPositions(case, name)       [(x, y, z)]
    readField(case, name, field)    list of float / int / (x, y, z)
    readCloud(case, name, fields)   dict field -> list (positions under 'positions')
    dictValue(file, entry)          value of a dictionary entry (via foamDictionary), as a string
    dictVector(file, entry)         the same, parsed as a tuple of floats
    dictScalar(file, entry)         the same, as a float
    foamDict(file, entry, *args)    run foamDictionary -entry <entry> <args> <file>
    neighbourCounts(pts, r, sel)    per point, how many points of the selection lie within r (grid hash)
    logTimes(logFile)               the values of the "Time = " lines of a solver log
    rewriteCloudForTime0(dir, f)    a cloud folder copied from another time made the state at time 0,
                                    U replaced by f(U, kind) per particle
    check(ok, what, figures)        print 'PASS: what (figures)' or 'FAIL: ...', return ok
    figure(name, value)             append 'name value' to the file $CPM_FIGURES if set (the figures of an
                                    accuracy check for tests/benchmarks/speedVsError)
"""

import math
import os
import re
import subprocess

CLOUD = "cpmCloud"

_number = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def timeDirs(case):
    """Time folders of a case as [(time, name)], sorted by time."""
    out = []
    for name in os.listdir(case):
        if _number.match(name) and os.path.isdir(os.path.join(case, name)):
            out.append((float(name), name))
    out.sort()
    return out


def cloudTimes(case, cloud=CLOUD):
    """Time folders that hold a written cloud."""
    return [
        (t, n)
        for (t, n) in timeDirs(case)
        if os.path.isfile(os.path.join(case, n, "lagrangian", cloud, "positions"))
    ]


def _stripComments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _header(text):
    """(header dictionary as {key: value}, body after the FoamFile block)."""
    m = re.search(r"\bFoamFile\s*\{(.*?)\}", text, flags=re.S)
    if not m:
        return {}, text
    hdr = {}
    for entry in m.group(1).split(";"):
        parts = entry.split(None, 1)
        if len(parts) == 2:
            hdr[parts[0]] = parts[1].strip().strip('"')
    return hdr, text[m.end():]


def _parseValue(s):
    s = s.strip()
    if s.startswith("("):
        return tuple(float(v) for v in s.strip("()").split())
    if re.match(r"^[-+]?\d+$", s):
        return int(s)
    return float(s)


def readList(path):
    """An OpenFOAM ascii list file: returns (header, list of values).

    Handles 'N ( v v ... )', 'N{v}' (uniform), vector entries '(x y z)' and the legacy
    positions format '(x y z) celli' (the trailing cell label is dropped).
    """
    with open(path, "r", errors="replace") as f:
        text = f.read()
    if "\0" in text[:4096]:
        raise ValueError(path + ": binary file; the tests need writeFormat ascii")
    hdr, body = _header(_stripComments(text))
    if hdr.get("format", "ascii") != "ascii":
        raise ValueError(path + ": format " + hdr.get("format") + "; the tests need writeFormat ascii")
    m = re.match(r"\s*(\d+)\s*([({])", body)
    if not m:
        raise ValueError(path + ": no list found")
    n = int(m.group(1))
    if m.group(2) == "{":
        end = body.index("}", m.end())
        return hdr, [_parseValue(body[m.end():end])] * n
    inner = body[m.end():body.rindex(")")]
    if "(" in inner:
        values = [tuple(float(v) for v in g.split()) for g in re.findall(r"\(([^()]*)\)", inner)]
    else:
        values = [_parseValue(v) for v in inner.split()]
    if len(values) != n:
        raise ValueError("%s: list size %d but %d entries read" % (path, n, len(values)))
    return hdr, values


def rewriteCloudForTime0(cloudPath, newU):
    """Make the cloud folder cloudPath (copied from another time's lagrangian/<cloud>) the state at
    time 0: every file's header location names time 0, and U is rewritten in ascii with
    U_i = newU(U_i, kind_i)."""
    _, kinds = readList(os.path.join(cloudPath, "kind"))
    _, Us = readList(os.path.join(cloudPath, "U"))
    if len(kinds) != len(Us):
        raise ValueError("%s: %d kinds but %d velocities" % (cloudPath, len(kinds), len(Us)))
    for name in sorted(os.listdir(cloudPath)):
        path = os.path.join(cloudPath, name)
        with open(path, "r", errors="replace") as f:
            text = f.read()
        text = re.sub(r'(location\s+")[^"/]*(/lagrangian)', r"\g<1>0\g<2>", text, count=1)
        if name == "U":
            head = text[:re.search(r"\n\s*\d+\s*\(", text).start()]
            rows = ["(%.17g %.17g %.17g)" % tuple(newU(u, k)) for u, k in zip(Us, kinds)]
            text = head + "\n%d\n(\n%s\n)\n" % (len(rows), "\n".join(rows))
        with open(path, "w") as f:
            f.write(text)


def cloudDir(case, timeName, cloud=CLOUD):
    return os.path.join(case, timeName, "lagrangian", cloud)


def readPositions(case, timeName, cloud=CLOUD):
    return readList(os.path.join(cloudDir(case, timeName, cloud), "positions"))[1]


def readField(case, timeName, field, cloud=CLOUD):
    return readList(os.path.join(cloudDir(case, timeName, cloud), field))[1]


def readCloud(case, timeName, fields=("U", "p", "rho", "kind", "freeSurface"), cloud=CLOUD):
    out = {"positions": readPositions(case, timeName, cloud)}
    for f in fields:
        out[f] = readField(case, timeName, f, cloud)
        if len(out[f]) != len(out["positions"]):
            raise ValueError(
                "%s/%s: %d values for %d particles"
                % (cloudDir(case, timeName, cloud), f, len(out[f]), len(out["positions"]))
            )
    return out


def foamDict(path, entry, *args):
    """Run foamDictionary on a file; returns its stdout (raises on failure)."""
    cmd = ["foamDictionary", "-entry", entry] + list(args) + [path]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if r.returncode != 0:
        raise RuntimeError("%s failed:\n%s" % (" ".join(cmd), r.stdout))
    return r.stdout


def dictValue(path, entry):
    return foamDict(path, entry, "-value").strip()


def dictVector(path, entry):
    return tuple(float(v) for v in dictValue(path, entry).strip("()").split())


def dictScalar(path, entry):
    v = dictValue(path, entry).split()
    # 'rho [1 -3 0 0 0 0 0] 1000' or 'rho 1000'
    return float(v[-1])


def gravity(case):
    """The vector of constant/g."""
    return dictVector(os.path.join(case, "constant", "g"), "value")


def neighbourCounts(points, radius, select=None):
    """For each point, the number of other selected points within radius (3D distance).

    select: list of bools (which points count as neighbours); default all.
    O(N) with a grid hash of cell size radius.
    """
    if select is None:
        select = [True] * len(points)
    h = float(radius)
    r2 = h * h
    grid = {}
    for i, p in enumerate(points):
        if select[i]:
            key = (int(math.floor(p[0] / h)), int(math.floor(p[1] / h)), int(math.floor(p[2] / h)))
            grid.setdefault(key, []).append(i)
    counts = [0] * len(points)
    for i, p in enumerate(points):
        cx, cy, cz = (int(math.floor(p[0] / h)), int(math.floor(p[1] / h)), int(math.floor(p[2] / h)))
        c = 0
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in grid.get((cx + dx, cy + dy, cz + dz), ()):
                        if j != i:
                            q = points[j]
                            d2 = (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2
                            if d2 <= r2:
                                c += 1
        counts[i] = c
    return counts


def logTimes(logFile):
    """The values of the 'Time = X' lines of a solver log, in order."""
    out = []
    with open(logFile, errors="replace") as f:
        for line in f:
            m = re.match(r"^Time = (\S+)\s*$", line)
            if m:
                try:
                    out.append(float(m.group(1)))
                except ValueError:
                    pass
    return out


def interp(xs, ys, x):
    """Linear interpolation of the table (xs increasing) at x; None outside the table."""
    if not xs or x < xs[0] or x > xs[-1]:
        return None
    for k in range(1, len(xs)):
        if x <= xs[k]:
            x0, x1, y0, y1 = xs[k - 1], xs[k], ys[k - 1], ys[k]
            return y0 if x1 == x0 else y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return ys[-1]


def solveLinear(M, v):
    """Solution of the small dense system M c = v (Gaussian elimination, partial pivoting); None if singular."""
    n = len(v)
    A = [row[:] + [v[i]] for i, row in enumerate(M)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(A[r][c]))
        if abs(A[piv][c]) < 1e-300:
            return None
        A[c], A[piv] = A[piv], A[c]
        for r in range(c + 1, n):
            f = A[r][c] / A[c][c]
            for k in range(c, n + 1):
                A[r][k] -= f * A[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (A[r][n] - sum(A[r][k] * x[k] for k in range(r + 1, n))) / A[r][r]
    return x


def readTable(path):
    """Whitespace separated numeric table; '#' starts a comment. Returns list of rows."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                rows.append([float(v) for v in line.split()])
    return rows


def readColumns(path):
    """Table of a function object with a '#' header: (column names from the last '#' line with tabs, rows of floats; 'nan' parsed as NaN)."""
    names, rows = [], []
    for line in open(path):
        if line.startswith("#"):
            body = line[1:].strip()
            if "\t" in line:
                names = [re.sub(r"\s*\[.*\]$", "", c.strip()) for c in line[1:].split("\t") if c.strip()]
            elif body.startswith("Time"):
                names = body.split()
            continue
        parts = line.split()
        if parts:
            rows.append([float(v) for v in parts])
    return names, rows


def check(ok, what, figures=""):
    """Print one PASS/FAIL line; returns ok."""
    print("%s: %s%s" % ("PASS" if ok else "FAIL", what, " (%s)" % figures if figures else ""), flush=True)
    return ok


def figure(name, value):
    """Append 'name value' to the file named by $CPM_FIGURES (nothing when it is unset)."""
    path = os.environ.get("CPM_FIGURES")
    if path:
        with open(path, "a") as f:
            f.write("%s %.10g\n" % (name, value))
