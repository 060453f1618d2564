#!/usr/bin/env python3
"""fuzz.py: mutate the dictionaries of small cpmSloshFoam cases and check how the solver ends.

This file is part of cpmSloshFoam.

Description
    Used by tests/cases/fuzz/run (python3 standard library only).

    1. Each base case (a small copy of a tutorial, set up by the run script) must run cleanly:
       exit status 0, the 3 time steps, no FOAM FATAL, no '--> cpmSloshFoam:' line, at most
       MAX_PARTICLES particles. One PASS/FAIL line per base.
    2. The entries of the dictionaries FILES of every base that ran are parsed (a small parser of
       the OpenFOAM dictionary syntax below; FoamFile headers are left alone), and every mutation
       of MUTATION KINDS below that applies to an entry is a candidate. --n candidates are picked
       deterministically (random.Random(--seed)), spread round-robin over (kind, file) and within
       those over the bases; the same change of the same entry on a second base only once all
       other candidates are used up.
    3. Each mutation is a fresh copy of its base (system/, constant/ without polyMesh) with the one
       change made in the file text, run as
           timeout -k 5 <timeout> cpmSloshFoam -case <dir>   (OMP_NUM_THREADS=1)
       with the address space limited to MEMORY_LIMIT (a runaway allocation fails instead of taking
       the machine's memory) and no core dumps, then classified (OUTCOMES below).
    4. tests/run/fuzz/mutations.txt: one line per mutation; stdout: counts per outcome and per kind,
       the failing cases, and PASS/FAIL lines. Exit status 1 if any check failed.

Mutation kinds
    remove       the entry (or sub-dictionary) deleted
    negative     a number's sign flipped (0 -> -0.001; a vector: every component, (0 0 0) -> -1 each)
    zero         a number (every number of a vector or list) set to 0
    nan          every number replaced by nan
    huge         every number replaced by 1e300
    wrongType    a word where a number or list is (fuzzWord), a list where a scalar is ((1 2 3)),
                 a scalar where a vector/list is (0.5), a number where a word/list/string is (3.7),
                 a list where a word is ((fuzzWord fuzzWord)), a number where a sub-dictionary is
    unknownWord  a word entry (model name, type, switch, keyword choice) replaced by fuzzWord
    misspelt     an entry's keyword misspelt (two letters swapped, or the last one doubled)
    brackets     in the file text: a closing '}' or ')' or a ';' deleted, or a stray '{' inserted
                 before an entry

Certainly invalid (a run that exits 0 with one of these is 'ignored', a failure)
    brackets, nan, wrongType, unknownWord: always (OpenFOAM's parser rejects every broken bracket
    of these files, see the run script's Description; no entry takes nan, and no entry takes
    values of another type or an unknown word), except the WHITELIST below;
    huge: for the entries of HUGE_INVALID only (spacing and geometry, and others with a bound).
    misspelt: in the dictionaries whose keywords cpmSloshFoam checks (cpmProperties,
    tankProperties, transportProperties, fvSolution's solvers/p, the function objects in
    controlDict, the coefficients of the project's own motion functions in dynamicMeshDict);
    elsewhere (OpenFOAM's own entries of controlDict, dynamicMeshDict, g, fvSolution) OpenFOAM
    ignores an unknown keyword, and a run that exits 0 counts as 'ran'.
    remove, negative, zero: never (an entry may be optional, a coordinate may be negative): a run
    that exits 0 counts as 'ran'.

Outcomes (first match wins)
    hang          timeout's status 124 or 137: still running after --timeout seconds
    signal        exit status >= 128 (also OpenFOAM's abort after a FOAM FATAL ERROR), or a
                  non-zero status with 'Segmentation fault', 'sigSegv', 'sigFpe', 'Aborted',
                  'terminate called', 'core dumped' or a stack trace in the log and no FOAM FATAL
                  message
    fatal-ran     exit status 0 although the log has a FOAM FATAL message or a '--> cpmSloshFoam:'
                  line (OpenFOAM caught the error, e.g. when loading a function object, printed it
                  and the run went on without that part): a failure, as in caseFunctions'
                  cpmRunSolver
    ignored       exit status 0, clean log, and the mutation is certainly invalid
    ran           exit status 0, clean log (the mutation may be legitimate)
    error         non-zero exit status with a FOAM FATAL (IO) ERROR message: accepted
    trouble-stop  non-zero exit status with a '--> cpmSloshFoam:' line (the numerical trouble
                  detector stopped the run cleanly): accepted
    other         non-zero exit status without any message
    Failures: signal, hang, other, ignored, fatal-ran.

Usage
    fuzz.py --out <dir> [--n 240] [--seed 1912] [--timeout 60] [--dry-run] <baseCase> ...
"""

import argparse
import collections
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import time

FILES = [
    "constant/cpmProperties",
    "constant/tankProperties",
    "constant/transportProperties",
    "constant/g",
    "constant/dynamicMeshDict",
    "system/fvSolution",
    "system/controlDict",
]

KINDS = ["remove", "negative", "zero", "nan", "huge", "wrongType", "unknownWord", "misspelt",
         "brackets"]

# Motion functions of the project, whose coefficients are checked for unknown keywords
OWN_MOTIONS = ("rampedOscillatingLinearMotionCoeffs", "rampedOscillatingRotatingMotionCoeffs",
               "tabulatedMotionFileCoeffs")


def keywordsChecked(fileName, path):
    """Whether cpmSloshFoam rejects an unknown keyword at this entry path."""
    if fileName in ("constant/cpmProperties", "constant/tankProperties",
                    "constant/transportProperties"):
        return True
    if fileName == "system/fvSolution":
        return len(path) == 3 and path[0] == "solvers" and path[1] == "p"
    if fileName == "system/controlDict":
        return len(path) == 3 and path[0] == "functions"
    if fileName == "constant/dynamicMeshDict":
        return len(path) == 2 and path[0] in OWN_MOTIONS
    return False


def misspell(key):
    """A misspelling of key: its 2nd and 3rd letters swapped, or (if equal or too short) the last doubled."""
    if len(key) >= 4 and key[1] != key[2]:
        return key[0] + key[2] + key[1] + key[3:]
    return key + key[-1]

# Entries for which 1e300 is certainly invalid (file -> entry paths; "*": every numeric entry)
HUGE_INVALID = {
    # the brief: spacing and geometry; r_e and the spoke radius in L0 (a neighbourhood far beyond
    # any tank), the spokes' angular steps in degrees (<= 180), fractions in [0, 1]
    # (minNeighbourFraction, restitution), and label entries (1e300 is no 32-bit label)
    "constant/cpmProperties": {
        "spacing", "influenceRadius", "dimensions", "freeSurface/radius", "freeSurface/alpha",
        "freeSurface/beta", "freeSurface/minNeighbourFraction", "collision/restitution",
        "operators/minLinearFitNeighbours",
    },
    # the tank and the liquid: every number is a length, an angle, a position or a fill ratio
    "constant/tankProperties": {"*"},
    # labels
    "system/fvSolution": {"solvers/p/maxIter", "solvers/p/nKrylov"},
    "system/controlDict": {"writePrecision", "timePrecision"},
}

# (file, entry path) -> why a certainly-invalid looking mutation of it is genuinely valid
WHITELIST = {
    ("system/controlDict", "application"):
        "OpenFOAM never reads 'application' (only scripts do, getApplication): any value and "
        "a ';' merging it with the next entry are not seen by the solver",
}

# Mutations not made at all: they are valid requests for a long run (the fuzz test runs a few
# steps only)
SKIP = {
    ("system/controlDict", "endTime", "huge"): "a huge endTime is a valid request for a long run",
}

MAX_PARTICLES = 3000
MEMORY_LIMIT = 4 << 30
FAILURES = ["signal", "hang", "other", "ignored", "fatal-ran"]
OUTCOMES = ["ran", "error", "trouble-stop"] + FAILURES

# (not 'Floating point exception': every log starts with "trapFpe: Floating point exception
# trapping enabled")
SIGNAL_MARKERS = ["Segmentation fault", "sigSegv", "sigFpe", "Aborted", "terminate called",
                  "core dumped", "Foam::error::printStack"]
SIGNAL_NAMES = {4: "SIGILL", 6: "SIGABRT", 7: "SIGBUS", 8: "SIGFPE", 9: "SIGKILL", 11: "SIGSEGV",
                15: "SIGTERM"}
# the solver binary or library being rebuilt at the moment of the start: run again
EXEC_TROUBLE = re.compile(r"error while loading shared libraries|cannot open shared object"
                          r"|undefined symbol|Text file busy|Exec format error"
                          r"|timeout: failed to run command")

NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


# ----------------------------------------------------------------------------------------------
# A small parser of the OpenFOAM dictionary syntax (enough for the tutorials' files)

class Token:
    __slots__ = ("text", "start", "end", "kind")

    def __init__(self, text, start, end, kind):
        self.text, self.start, self.end, self.kind = text, start, end, kind


def tokenize(text):
    """Tokens of a dictionary file: punctuation, "strings", numbers and words; comments skipped."""
    toks = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j + 1
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
        elif c in "{}()[];":
            toks.append(Token(c, i, i + 1, "punct"))
            i += 1
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            toks.append(Token(text[i:j + 1], i, j + 1, "string"))
            i = j + 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in '{}()[];"' \
                    and not text.startswith("//", j) and not text.startswith("/*", j):
                j += 1
            w = text[i:j]
            toks.append(Token(w, i, j, "number" if NUMBER.match(w) else "word"))
            i = j
    return toks


class Entry:
    """A dictionary entry: keyword token, path, span [start, end) and either a value or children."""

    def __init__(self, path, key, start):
        self.path, self.key, self.start = path, key, start
        self.end = None
        self.value = None       # list of value tokens (primitive entry)
        self.open = None        # '{' token (sub-dictionary)
        self.close = None       # '}' token
        self.children = []


class ParseError(Exception):
    pass


def parse(text):
    """Top-level entries of a dictionary file (a tree of Entry), and the token list."""
    toks = tokenize(text)

    def parseDict(i, prefix, entries, top):
        while i < len(toks):
            t = toks[i]
            if t.text == "}":
                if top:
                    raise ParseError("unbalanced '}' at offset %d" % t.start)
                return i
            if t.kind not in ("word", "string"):
                raise ParseError("keyword expected at offset %d, found %r" % (t.start, t.text))
            e = Entry(prefix + [t.text.strip('"')], t, t.start)
            entries.append(e)
            i += 1
            if i < len(toks) and toks[i].text == "{":
                e.open = toks[i]
                i = parseDict(i + 1, e.path, e.children, False)
                if i >= len(toks):
                    raise ParseError("missing '}' for %s" % "/".join(e.path))
                e.close = toks[i]
                e.end = toks[i].end
                i += 1
            else:
                depth, vals = 0, []
                while i < len(toks) and not (toks[i].text == ";" and depth == 0):
                    if toks[i].text in "([{":
                        depth += 1
                    elif toks[i].text in ")]}":
                        depth -= 1
                    vals.append(toks[i])
                    i += 1
                if i >= len(toks):
                    raise ParseError("missing ';' for %s" % "/".join(e.path))
                e.value = vals
                e.end = toks[i].end
                i += 1
        if not top:
            raise ParseError("missing '}'")
        return i

    entries = []
    parseDict(0, [], entries, True)
    return entries, toks


def walk(entries):
    for e in entries:
        yield e
        for c in walk(e.children):
            yield c


def valueType(vals):
    texts = [t.text for t in vals]
    if len(vals) == 1:
        return {"number": "scalar", "string": "string", "word": "word"}.get(vals[0].kind, "other")
    if len(vals) >= 2 and texts[0] == "(" and texts[-1] == ")":
        inner = vals[1:-1]
        kinds = {t.kind for t in inner if t.kind != "punct"}
        nested = any(t.text in "()" for t in inner)
        if kinds == {"number"} and all(t.text in "()" or t.kind == "number" for t in inner):
            return "numlist" if nested else "vector"
        if kinds == {"word"} and not nested:
            return "wordlist"
        if kinds == {"string"} and not nested:
            return "stringlist"
        return "other"
    if texts and texts[0] == "[":
        return "dimset"
    return "other"


def fmtNumber(x):
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def mapNumbers(text, vals, f):
    """The value's text with each number token replaced by f(token text)."""
    out, pos = [], vals[0].start
    for t in vals:
        if t.kind == "number":
            out.append(text[pos:t.start])
            out.append(f(t.text))
            pos = t.end
    out.append(text[pos:vals[-1].end])
    return "".join(out)


def lineOf(text, offset):
    return text.count("\n", 0, offset) + 1


# ----------------------------------------------------------------------------------------------
# Candidate mutations

class Mutation:
    def __init__(self, base, fileName, entry, kind, edit, value, certain, note=""):
        self.base, self.file, self.entry, self.kind = base, fileName, entry, kind
        self.edit = edit            # (start, end, replacement) in the file text
        self.value = value          # what was done, for the report
        self.certain = certain
        self.note = note
        self.id = None
        self.outcome = self.rc = self.message = self.dir = None
        self.tail = []


def hugeInvalid(fileName, path):
    s = HUGE_INVALID.get(fileName, set())
    return "*" in s or path in s


def candidates(baseName, baseDir):
    out = []
    for fileName in FILES:
        fn = os.path.join(baseDir, fileName)
        if not os.path.isfile(fn):
            continue
        text = open(fn).read()
        entries, toks = parse(text)
        header = [e for e in entries if e.key.text == "FoamFile"]
        hdrSpan = (header[0].start, header[0].end) if header else (0, 0)

        def add(path, kind, edit, value, certain):
            p = "/".join(path)
            if (fileName, p, kind) in SKIP:
                return
            note = ""
            if certain and (fileName, p) in WHITELIST:
                certain, note = False, "whitelisted"
            out.append(Mutation(baseName, fileName, p, kind, edit, value, certain, note))

        for e in walk([x for x in entries if x.key.text != "FoamFile"]):
            p = e.path
            old = text[e.start:e.end]
            add(p, "remove", (e.start, e.end, ""), "-", False)
            bad = misspell(e.key.text)
            add(p, "misspelt", (e.key.start, e.key.end, bad), "%s -> %s" % (e.key.text, bad),
                keywordsChecked(fileName, p))
            if e.value is None:
                # a sub-dictionary: a number instead of it
                add(p, "wrongType", (e.open.start, e.close.end, "3.7;"), "{...} -> 3.7", True)
                continue
            vals = e.value
            if not vals:
                continue
            vs, ve = vals[0].start, vals[-1].end
            oldv = text[vs:ve]

            def rep(kind, new, certain):
                add(p, kind, (vs, ve, new), "%s -> %s" % (oldv, new), certain)

            vt = valueType(vals)
            nums = [float(t.text) for t in vals if t.kind == "number"]
            if vt in ("scalar", "vector", "numlist"):
                if vt == "scalar":
                    x = nums[0]
                    if x > 0:
                        rep("negative", "-" + vals[0].text.lstrip("+"), False)
                    elif x == 0:
                        rep("negative", "-0.001", False)
                else:
                    allZero = all(x == 0 for x in nums)
                    rep("negative", mapNumbers(text, vals, lambda s: "-1" if allZero else (
                        s if float(s) == 0 else fmtNumber(-float(s)))), False)
                if any(x != 0 for x in nums):
                    rep("zero", mapNumbers(text, vals, lambda s: "0"), False)
                rep("nan", mapNumbers(text, vals, lambda s: "nan"), True)
                rep("huge", mapNumbers(text, vals, lambda s: "1e300"), hugeInvalid(fileName, "/".join(p)))
                if vt == "scalar":
                    rep("wrongType", "fuzzWord", True)
                    rep("wrongType", "(1 2 3)", True)
                else:
                    rep("wrongType", "0.5", True)
                    rep("wrongType", "fuzzWord", True)
            elif vt == "word":
                rep("wrongType", "3.7", True)
                rep("wrongType", "(fuzzWord fuzzWord)", True)
                rep("unknownWord", "fuzzWord", True)
            elif vt in ("wordlist", "stringlist"):
                rep("wrongType", "3.7", True)
                rep("wrongType", "fuzzWord", True)
            elif vt == "string":
                rep("wrongType", "3.7", True)
            elif vt == "dimset":
                rep("wrongType", "fuzzWord", True)

        # broken brackets: which entry a token belongs to (the innermost one spanning it)
        allEntries = list(walk(entries))

        def owner(offset):
            best = None
            for e in allEntries:
                if e.start <= offset < e.end and (best is None or e.start >= best.start):
                    best = e
            return best

        for t in toks:
            if hdrSpan[0] <= t.start < hdrSpan[1]:
                continue
            if t.text in ("}", ")", ";"):
                e = owner(t.start)
                add(e.path if e else ["(top)"], "brackets", (t.start, t.end, ""),
                    "delete '%s' (line %d)" % (t.text, lineOf(text, t.start)), True)
        for e in allEntries:
            if e.path[0] == "FoamFile":
                continue
            add(e.path, "brackets", (e.start, e.start, "{ "),
                "insert '{' before %s (line %d)" % (e.key.text, lineOf(text, e.start)), True)
    return out


def select(cands, n, seed):
    """n candidates, round-robin over (kind, file) groups and, within a group, over the bases."""
    rng = random.Random(seed)
    groups = collections.OrderedDict()
    for m in cands:
        groups.setdefault((m.kind, m.file), collections.OrderedDict()) \
              .setdefault(m.base, []).append(m)
    queues = []
    for key in sorted(groups):
        perBase = groups[key]
        bases = sorted(perBase)
        rng.shuffle(bases)
        for b in bases:
            rng.shuffle(perBase[b])
        # interleave the bases
        q, k = [], 0
        while any(perBase[b] for b in bases):
            b = bases[k % len(bases)]
            if perBase[b]:
                q.append(perBase[b].pop())
            k += 1
        queues.append(q)
    rng.shuffle(queues)
    # the same change of the same entry on another base only once the new ones are used up
    sig = lambda m: (m.file, m.entry, m.kind,
                     m.value.split(" (")[0] if m.kind == "brackets" else m.edit[2])
    chosen, seen, repeats = [], set(), False
    while len(chosen) < n and any(queues):
        took = False
        for q in queues:
            if len(chosen) >= n:
                break
            for i, m in enumerate(q):
                if repeats or sig(m) not in seen:
                    chosen.append(q.pop(i))
                    seen.add(sig(m))
                    took = True
                    break
        repeats = repeats or not took
    return chosen


# ----------------------------------------------------------------------------------------------
# Running and classifying

def limits():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def runSolver(caseDir, timeoutSec, log="log.cpmSloshFoam"):
    """Exit status (128 + signal for a signal) and the log's text; reruns on exec trouble."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    env.pop("FOAM_ABORT", None)
    logFile = os.path.join(caseDir, log)
    for attempt in range(10):
        with open(logFile, "w") as f:
            p = subprocess.run(["timeout", "-k", "5", str(timeoutSec), "cpmSloshFoam",
                                "-case", caseDir], stdout=f, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, env=env, preexec_fn=limits)
        rc = p.returncode if p.returncode >= 0 else 128 - p.returncode
        text = open(logFile, errors="replace").read()
        if (rc in (126, 127) or (rc != 0 and EXEC_TROUBLE.search(text))) \
                and "Create time" not in text:
            time.sleep(15)
            continue
        return rc, text
    return rc, text


def firstMessage(text, rc=0):
    lines = text.splitlines()
    if rc != 0 and not any(s in text for s in ["FOAM FATAL", "--> cpmSloshFoam:"] + SIGNAL_MARKERS):
        last = [l.strip() for l in lines if l.strip()]
        return ("last line: " + last[-1])[:200] if last else "(empty log)"
    for i, l in enumerate(lines):
        if "FOAM FATAL" in l:
            for m in lines[i + 1:i + 6]:
                if m.strip():
                    return ("%s %s" % (l.strip().rstrip(":"), m.strip()))[:200]
            return l.strip()[:200]
    for l in lines:
        if l.startswith("--> cpmSloshFoam:"):
            return l.strip()[:200]
    # a stack trace: the handler and the first frame below libc's (where it happened)
    for i, l in enumerate(lines):
        m = re.search(r"Foam::(sig\w+)::sigHandler", l)
        if m:
            where = ""
            for f in lines[i + 1:i + 4]:
                if "libc.so" not in f and re.match(r"\s*#\d+", f):
                    where = re.sub(r"^\s*#\d+\s+", "", f).strip()
                    break
            return ("%s in %s" % (m.group(1), where) if where else m.group(1))[:200]
    for l in lines:
        if any(s in l for s in SIGNAL_MARKERS):
            return l.strip()[:200]
    return ""


def classify(rc, text, certain):
    fatal = "FOAM FATAL" in text
    trouble = re.search(r"^--> cpmSloshFoam:", text, re.M) is not None
    marker = any(s in text for s in SIGNAL_MARKERS)
    if rc in (124, 137):
        return "hang"
    if rc >= 128 or (rc != 0 and marker and not fatal):
        return "signal"
    if rc == 0:
        if fatal or trouble:
            return "fatal-ran"
        return "ignored" if certain else "ran"
    if fatal:
        return "error"
    if trouble:
        return "trouble-stop"
    return "other"


def copyCase(src, dst):
    if os.path.exists(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(dst, d),
                        ignore=lambda where, names: ["polyMesh"] if where.endswith("constant")
                        else [])


def cleanTimes(caseDir):
    """Free the disk of a case whose outcome is accepted: keep the dictionaries and the log."""
    for name in os.listdir(caseDir):
        path = os.path.join(caseDir, name)
        if os.path.isdir(path) and (NUMBER.match(name) or name == "postProcessing"):
            shutil.rmtree(path)
    shutil.rmtree(os.path.join(caseDir, "constant", "polyMesh"), ignore_errors=True)


def checkBase(baseDir, timeoutSec):
    name = os.path.basename(baseDir)
    t0 = time.time()
    rc, text = runSolver(baseDir, timeoutSec)
    wall = time.time() - t0
    steps = len(re.findall(r"^Time = ", text, re.M))
    m = re.search(r"particles: (\d+) fluid, (\d+) wall", text)
    nFluid, nWall = (int(m.group(1)), int(m.group(2))) if m else (0, 0)
    clean = "FOAM FATAL" not in text and not re.search(r"^--> cpmSloshFoam:", text, re.M)
    ok = rc == 0 and clean and steps == 3 and 0 < nFluid + nWall <= MAX_PARTICLES
    figures = "exit status %d, %d steps, %d fluid + %d wall particles (<= %d), %.1f s" % (
        rc, steps, nFluid, nWall, MAX_PARTICLES, wall)
    if ok:
        print("PASS: fuzz base %s runs cleanly (%s)" % (name, figures))
    else:
        print("\n".join("    " + l for l in text.splitlines()[-20:]))
        print("FAIL: fuzz base %s does not run cleanly (%s%s)" % (
            name, figures, "" if clean else ", the log reports trouble"))
    sys.stdout.flush()
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--n", type=int, default=240)
    ap.add_argument("--seed", type=int, default=1912)
    ap.add_argument("--timeout", type=int, default=60)
    ap.add_argument("--dry-run", action="store_true",
                    help="list the chosen mutations without running anything")
    ap.add_argument("bases", nargs="+")
    args = ap.parse_args()

    failed = False
    tStart = time.time()
    good = []
    for b in args.bases:
        if args.dry_run or checkBase(b, args.timeout):
            good.append(b)
        else:
            failed = True
    if not good:
        print("FAIL: fuzz: no base case runs, nothing to mutate")
        return 1

    cands = []
    for b in good:
        try:
            cands += candidates(os.path.basename(b), b)
        except ParseError as err:
            print("FAIL: fuzz: cannot parse the dictionaries of %s: %s" % (b, err))
            failed = True
    chosen = select(cands, args.n, args.seed)
    print("fuzz: %d candidate mutations of %d bases, %d chosen (seed %d)" % (
        len(cands), len(good), len(chosen), args.seed))
    sys.stdout.flush()
    if args.dry_run:
        for m in chosen:
            print(" | ".join([m.base, m.file, m.entry, m.kind, m.value, str(m.certain)]))
        return 0

    lib = os.path.join(os.environ.get("CPM_LIBBIN", ""), "libcpmParticles.so")
    exe = shutil.which("cpmSloshFoam") or ""
    stamp = lambda: [os.path.getmtime(f) if os.path.exists(f) else 0 for f in (lib, exe)]
    stamps0 = stamp()

    baseDirs = {os.path.basename(b): b for b in good}
    tMut = time.time()
    for k, m in enumerate(chosen):
        m.id = "m%03d" % k
        m.dir = os.path.join(args.out, "%s_%s" % (m.id, m.base))
        copyCase(baseDirs[m.base], m.dir)
        fn = os.path.join(m.dir, m.file)
        text = open(fn).read()
        s, e, r = m.edit
        open(fn, "w").write(text[:s] + r + text[e:])
        m.rc, log = runSolver(m.dir, args.timeout)
        m.outcome = classify(m.rc, log, m.certain)
        m.message = firstMessage(log, m.rc)
        m.tail = log.splitlines()[-12:]
        if m.outcome not in FAILURES:
            cleanTimes(m.dir)
        if (k + 1) % 20 == 0:
            print("fuzz: %d of %d run (%.0f s)" % (k + 1, len(chosen), time.time() - tMut))
            sys.stdout.flush()
    tEnd = time.time()
    changed = stamp() != stamps0

    with open(os.path.join(args.out, "mutations.txt"), "w") as f:
        f.write("# id | base | file | entry | kind | value | certainlyInvalid | outcome | "
                "exit status | first FATAL (or trouble/signal) line\n")
        for m in chosen:
            f.write(" | ".join([m.id, m.base, m.file, m.entry, m.kind, m.value,
                                ("yes" if m.certain else ("no (whitelisted)" if m.note else "no")),
                                m.outcome, str(m.rc), m.message]) + "\n")

    counts = collections.Counter(m.outcome for m in chosen)
    n = len(chosen)
    print("\nfuzz: %d mutations in %.0f s (%.2f s per run; bases and all: %.0f s wall)" % (
        n, tEnd - tMut, (tEnd - tMut) / max(n, 1), tEnd - tStart))
    if changed:
        print("NOTE: cpmSloshFoam or libcpmParticles.so changed during the fuzz run (rebuilt):"
              " the outcomes mix two builds")
    print("fuzz: outcomes: " + ", ".join("%s %d" % (o, counts[o]) for o in OUTCOMES))
    print("fuzz: mutations per kind and outcome:")
    print("    %-12s %5s " % ("kind", "total") + " ".join("%12s" % o for o in OUTCOMES))
    for kind in KINDS:
        ms = [m for m in chosen if m.kind == kind]
        c = collections.Counter(m.outcome for m in ms)
        print("    %-12s %5d " % (kind, len(ms)) + " ".join("%12d" % c[o] for o in OUTCOMES))
    perBase = collections.Counter(m.base for m in chosen)
    perFile = collections.Counter(m.file for m in chosen)
    print("fuzz: per base: " + ", ".join("%s %d" % kv for kv in sorted(perBase.items())))
    print("fuzz: per file: " + ", ".join("%s %d" % kv for kv in sorted(perFile.items())))
    print("fuzz: one line per mutation in %s" % os.path.join(args.out, "mutations.txt"))

    what = {
        "signal": "ended in a signal",
        "hang": "hung (still running after %d s)" % args.timeout,
        "ignored": "ignored a certainly-invalid value",
        "other": "exited non-zero without a message",
        "fatal-ran": "reported FOAM FATAL or trouble but exited with status 0",
    }
    for o in ["signal", "hang", "ignored", "other", "fatal-ran"]:
        bad = [m for m in chosen if m.outcome == o]
        if not bad:
            print("PASS: fuzz: %d mutations, none %s" % (n, what[o]))
            continue
        failed = True
        print("\nfuzz: %d %s:" % (len(bad), o))
        for m in bad:
            print("    %s %s %s %s %s: %s (exit status %d%s)%s" % (
                m.id, m.base, m.file, m.entry, m.kind, m.value, m.rc,
                (", " + SIGNAL_NAMES.get(m.rc - 128, "signal %d" % (m.rc - 128)))
                if m.rc > 128 and o == "signal" else "",
                ("; " + m.message) if m.message else ""))
            if o in ("signal", "hang", "other"):
                print("\n".join("        | " + l for l in m.tail))
        examples = "; ".join("%s/%s/%s/%s -> %s" % (m.base, m.file, m.entry, m.kind, m.outcome)
                             for m in bad[:10])
        print("FAIL: fuzz: %d of %d mutations %s: %s%s" % (
            len(bad), n, what[o], examples, "; ..." if len(bad) > 10 else ""))
    if n < 200:
        failed = True
        print("FAIL: fuzz: only %d mutations (at least 200 wanted)" % n)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
