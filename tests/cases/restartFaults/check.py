"""Helpers of the restartFaults case test (tests/cases/restartFaults/run).

This file is part of cpmSloshFoam.

Usage
    check.py damage <file> <fault>
        Damage one cloud file in place. Faults:
          truncate   keep the first half of the bytes (a write cut short)
          garbage    replace a line in the middle of the list by 'garbage ###'
          fewer      drop the last 100 values, count adjusted (parses; wrong length)
          nanAscii   first value of entry 10 replaced by 'nan' (ascii file)
          kind7      entry 10 of a label list set to 7 (ascii file)
          count      the list count replaced by 999999999 (ascii file)
          empty      zero bytes
          nanBinary  first component of entry 10 set to NaN (binary vectorField, or
                     binary positions: '(' x y z celli ')' per particle)
          infBinary  the same with +inf
    check.py compare <caseA> <caseB> <timeName>
        Positions of the two clouds at <timeName>: prints the particle counts and
        max |xA - xB| relative to the largest tank dimension (constant/tankProperties
        of caseB); exit status 0 if the counts agree and the difference is <= 1e-6.
"""
import math
import os
import re
import struct
import sys

import cpmCase as cc


def _listStart(data):
    """Byte offset just after the '(' that opens the list of an OpenFOAM field file, and the count."""
    m = re.search(rb"\n(\d+)\n\(", data)
    if not m:
        raise ValueError("no 'N\\n(' list start found")
    return m.end(), int(m.group(1))


def damage(path, fault):
    with open(path, "rb") as f:
        data = f.read()
    if fault == "truncate":
        data = data[: len(data) // 2]
    elif fault == "empty":
        data = b""
    elif fault in ("garbage", "fewer", "nanAscii", "kind7", "count"):
        text = data.decode()
        lines = text.split("\n")
        m = re.search(r"\n(\d+)\n\(\n", text)
        if not m:
            raise ValueError(path + ": not an ascii list file")
        first = text[: m.start()].count("\n") + 3  # index of the first entry's line
        n = int(m.group(1))
        if fault == "garbage":
            lines[first + n // 2] = "garbage ###"
        elif fault == "fewer":
            del lines[first + n - 100 : first + n]
            lines[first - 2] = str(n - 100)
        elif fault == "nanAscii":
            lines[first + 10] = re.sub(r"^\(\s*\S+", "(nan", lines[first + 10])
        elif fault == "kind7":
            lines[first + 10] = "7"
        elif fault == "count":
            lines[first - 2] = "999999999"
        data = "\n".join(lines).encode()
    elif fault in ("nanBinary", "infBinary"):
        at, n = _listStart(data)
        end = data.rindex(b")")
        if data[at : at + 1] == b"\n" and (end - at - 1) % n == 0:
            at += 1  # positions: '(' and a newline before the blocks
        block = (end - at) // n
        if block * n != end - at or block not in (24, 31):
            raise ValueError("%s: %d bytes for %d entries: not a binary vector list" % (path, end - at, n))
        value = struct.pack("<d", float("nan") if fault == "nanBinary" else float("inf"))
        # a vectorField is raw; positions has '(' x y z celli ')' newline per particle
        off = at + 10 * block + (1 if block == 31 else 0)
        data = data[:off] + value + data[off + 8 :]
    else:
        raise ValueError("unknown fault " + fault)
    with open(path, "wb") as f:
        f.write(data)


def compare(caseA, caseB, timeName):
    a = cc.readPositions(caseA, timeName)
    b = cc.readPositions(caseB, timeName)
    tankFile = os.path.join(caseB, "constant", "tankProperties")
    tMin, tMax = cc.dictVector(tankFile, "tank/min"), cc.dictVector(tankFile, "tank/max")
    size = max(tMax[k] - tMin[k] for k in range(3))
    if len(a) != len(b):
        print("particles %d vs %d" % (len(a), len(b)))
        return False
    worst = 0.0
    for xa, xb in zip(a, b):
        d = max(abs(xa[k] - xb[k]) for k in range(3)) / size
        if not d <= worst:  # also catches nan
            worst = d if not math.isnan(d) else float("inf")
    print("%d particles, max |dx| %.3g of the tank size" % (len(a), worst))
    return worst <= 1e-6


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "damage":
        damage(sys.argv[2], sys.argv[3])
        return True
    if len(sys.argv) == 5 and sys.argv[1] == "compare":
        return compare(sys.argv[2], sys.argv[3], sys.argv[4])
    sys.stderr.write(__doc__)
    return False


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
