"""cpmFoamDict: a small reader of OpenFOAM dictionary files for the post-processing scripts.

This file is part of cpmSloshFoam.

Description
    Reads the plain subset of the OpenFOAM dictionary syntax that the case settings of the
    figure scripts (system/cpmFiguresDict) and the entries they look up elsewhere
    (constant/cpmProperties spacing and dimensions) use: comments (// and /* */), the FoamFile
    header (skipped), sub-dictionaries 'name { ... }', entries 'key value;' whose value is a
    word, a number, a quoted string or a (nested) list '( ... )', and 'key [dimensions] value;'
    (the dimension set is dropped). Directives (#include, #calc, ...) and $macros are not
    expanded: such entries are skipped with a warning on stderr. Python standard library only,
    so that it runs under /usr/bin/python3 and under pvpython alike.

Usage
    import cpmFoamDict
    d = cpmFoamDict.read("system/cpmFiguresDict")      # {} if the file does not exist
    times = cpmFoamDict.lookup(d, "snapshot/times", [])  # a nested entry, or the default
    Values: numbers become float (int when written without '.', 'e'), words and strings str,
    lists Python lists, sub-dictionaries dict.
"""

import os
import re
import sys

_token = re.compile(r'"(?:[^"\\]|\\.)*"|[{}();\[\]]|[^\s{}();\[\]"]+')


def _strip(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _convert(tok):
    if tok.startswith('"'):
        return tok[1:-1]
    if re.match(r"^[-+]?\d+$", tok):
        return int(tok)
    try:
        return float(tok)
    except ValueError:
        return tok


def _parseList(toks, i):
    """toks[i] == '('; returns (list, index after the closing ')')."""
    out = []
    i += 1
    while i < len(toks) and toks[i] != ")":
        if toks[i] == "(":
            sub, i = _parseList(toks, i)
            out.append(sub)
        else:
            out.append(_convert(toks[i]))
            i += 1
    return out, i + 1


def _parseDict(toks, i, path, out):
    """Parse entries from toks[i] until '}' or the end; returns the index after it."""
    while i < len(toks):
        key = toks[i]
        if key == "}":
            return i + 1
        if key == ";":
            i += 1
            continue
        if key.startswith("#"):
            # '#include "file"', '#inputMode merge', ...: directive and its argument
            sys.stderr.write("cpmFoamDict: %s: '%s' is not expanded (skipped)\n" % (path, key))
            i += 2 if i + 1 < len(toks) and toks[i + 1] not in (";", "}") else 1
            continue
        i += 1
        if i < len(toks) and toks[i] == "{":
            sub = {}
            i = _parseDict(toks, i + 1, path, sub)
            out[key] = sub
            continue
        values = []
        while i < len(toks) and toks[i] not in (";", "}"):
            if toks[i] == "[":
                # dimension set [1 -3 0 0 0 0 0]: dropped
                while i < len(toks) and toks[i] != "]":
                    i += 1
                i += 1
            elif toks[i] == "(":
                lst, i = _parseList(toks, i)
                values.append(lst)
            else:
                values.append(_convert(toks[i]))
                i += 1
        if i < len(toks) and toks[i] == ";":
            i += 1
        if key == "FoamFile":
            continue
        out[key] = values[0] if len(values) == 1 else values
    return i


def parse(text, path="<string>"):
    """The dictionary of an OpenFOAM dictionary text."""
    toks = _token.findall(_strip(text))
    out = {}
    _parseDict(toks, 0, path, out)
    out.pop("FoamFile", None)
    return out


def read(path):
    """The dictionary of a file; {} when it does not exist."""
    if not os.path.isfile(path):
        return {}
    with open(path, errors="replace") as f:
        return parse(f.read(), path)


def lookup(d, key, default=None):
    """d['a']['b'] for key 'a/b'; default when any part is missing."""
    for part in key.split("/"):
        if not isinstance(d, dict) or part not in d:
            return default
        d = d[part]
    return d
