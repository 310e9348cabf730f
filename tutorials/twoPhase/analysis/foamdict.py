#!/usr/bin/python3
"""A small reader for the OpenFOAM-format dictionaries of the twoPhase cases.

Enough of the syntax for validate.py to check a run's set-up against the
parameters of exact.py: // and /* */ comments, "strings", nested { }
dictionaries, ( ) lists, [ ] dimension sets (skipped), #include "file"
(relative to the including file), and $name macros of the same or an
enclosing dictionary. Values come back as lists of tokens (str), a nested
dictionary as a dict. Not a general OpenFOAM parser: no #calc, no scoped
$a.b, no #remove.
"""

import os
import re

_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[{}()\[\];]|[^\s{}()\[\];"]+')


class FoamDictError(Exception):
    pass


def _strip_comments(text):
    out, i, n = [], 0, len(text)
    while i < n:
        c2 = text[i:i + 2]
        if c2 == "//":
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif c2 == "/*":
            j = text.find("*/", i + 2)
            if j < 0:
                raise FoamDictError("unterminated /* comment")
            out.append(" ")
            i = j + 2
        elif text[i] == '"':
            m = re.compile(r'"(?:[^"\\]|\\.)*"').match(text, i)
            if not m:
                raise FoamDictError("unterminated string")
            out.append(m.group(0))
            i = m.end()
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def _tokens(path, depth=0):
    if depth > 10:
        raise FoamDictError("#include nested too deep at %s" % path)
    with open(path) as fh:
        toks = _TOKEN.findall(_strip_comments(fh.read()))
    out, i = [], 0
    while i < len(toks):
        t = toks[i]
        if t in ("#include", "#includeIfPresent"):
            if i + 1 >= len(toks):
                raise FoamDictError("%s: %s without a file name" % (path, t))
            name = toks[i + 1].strip('"')
            inc = name if os.path.isabs(name) else os.path.join(os.path.dirname(path), name)
            if os.path.isfile(inc):
                out.extend(_tokens(inc, depth + 1))
            elif t == "#include":
                raise FoamDictError("%s: cannot open included file %s" % (path, inc))
            i += 2
            continue
        out.append(t)
        i += 1
    return out


def _parse(toks, pos, scopes, path):
    """Parse entries until '}' or the end; returns (dict, pos)."""
    d = {}
    scopes = scopes + [d]
    while pos < len(toks):
        t = toks[pos]
        if t == "}":
            return d, pos + 1
        if t == ";":
            pos += 1
            continue
        key = t
        pos += 1
        if key == "FoamFile" or (pos < len(toks) and toks[pos] == "{"):
            if pos >= len(toks) or toks[pos] != "{":
                raise FoamDictError("%s: '%s' is not followed by a dictionary" % (path, key))
            sub, pos = _parse(toks, pos + 1, scopes, path)
            d[key] = sub
            continue
        value, depth = [], 0
        while pos < len(toks):
            t = toks[pos]
            if t == "[":                        # dimension set: skip it
                j = toks.index("]", pos)
                pos = j + 1
                continue
            if t == "(":
                depth += 1
            elif t == ")":
                depth -= 1
            elif t == ";" and depth == 0:
                break
            elif t.startswith("$") and len(t) > 1:
                value.extend(_expand(t[1:], scopes, path))
                pos += 1
                continue
            value.append(t)
            pos += 1
        else:
            raise FoamDictError("%s: entry '%s' is not closed by ';'" % (path, key))
        d[key] = value
        pos += 1
    return d, pos


def _expand(name, scopes, path):
    for s in reversed(scopes):
        if name in s:
            v = s[name]
            if isinstance(v, dict):
                raise FoamDictError("%s: $%s is a dictionary" % (path, name))
            return list(v)
    raise FoamDictError("%s: undefined macro $%s" % (path, name))


def read(path):
    """The dictionary in file path, as nested dicts of token lists."""
    d, _ = _parse(_tokens(path), 0, [], path)
    d.pop("FoamFile", None)
    return d


def lookup(d, keys):
    """d['a']['b'] for keys 'a.b'; KeyError names the missing key."""
    for k in keys.split("."):
        if not isinstance(d, dict) or k not in d:
            raise KeyError(keys)
        d = d[k]
    return d


def scalar(d, keys):
    v = lookup(d, keys)
    if isinstance(v, dict) or len(v) != 1:
        raise FoamDictError("%s is not a single value" % keys)
    return float(v[0])


def vector(d, keys):
    v = lookup(d, keys)
    nums = [t for t in v if t not in ("(", ")")]
    if isinstance(v, dict) or len(nums) != 3:
        raise FoamDictError("%s is not a vector" % keys)
    return tuple(float(x) for x in nums)


def word(d, keys):
    v = lookup(d, keys)
    if isinstance(v, dict) or len(v) != 1:
        raise FoamDictError("%s is not a single word" % keys)
    return v[0].strip('"')
