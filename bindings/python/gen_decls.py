#!/usr/bin/env python3
"""Writes (or checks) bindings/python/coil/_decls.py: the declarations of the
COIL_CDEF blocks of coil/coil.h and coil/coil_experimental.h, parsed into
plain data (constants, typedefs, opaque types, structs, callbacks,
functions) from which coil/_capi.py builds the ctypes declarations.

    python3 bindings/python/gen_decls.py [INCLUDE_DIR]           rewrite _decls.py
    python3 bindings/python/gen_decls.py --check [INCLUDE_DIR]   exit 1 if stale

INCLUDE_DIR holds coil/coil.h (default: the source tree's include/).  Also a
module (the tests import it): extract, parse, from_headers, check.
"""

import os
import pprint
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DECLS = os.path.join(HERE, "coil", "_decls.py")
DEFAULT_INCLUDE = os.path.join(HERE, "..", "..", "include")


def extract(text, end_line, what="the header"):
    """The declarations after the comment that opens with /* COIL_CDEF_BEGIN,
    up to the line that is exactly end_line, with comments, COIL_API and
    blank lines removed.  Both markers are whole lines: a marker's text
    quoted inside a comment is not one."""
    lines = text.replace("\r\n", "\n").split("\n")
    first = last = None
    for i, line in enumerate(lines):
        if line.startswith("/* COIL_CDEF_BEGIN"):
            if first is not None:
                raise ValueError("%s: two lines open a COIL_CDEF_BEGIN comment" % what)
            first = i
        elif first is not None and line.rstrip() == end_line:
            last = i
            break
    if first is None:
        raise ValueError("%s: no line starts with /* COIL_CDEF_BEGIN" % what)
    if last is None:
        raise ValueError("%s: no line %s after COIL_CDEF_BEGIN" % (what, end_line))
    body = "\n".join(lines[first:last])
    body = body[body.index("*/") + 2:]
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S).replace("COIL_API ", "")
    return "".join(l.rstrip() + "\n" for l in body.split("\n") if l.strip())


def norm_type(t):
    """'const char *const *' -> 'const char* const*'."""
    t = re.sub(r"\s+", " ", t)
    t = re.sub(r"\s*\*\s*", "* ", t).strip()
    t = re.sub(r"\*\s+\*", "**", t)
    return t[:-1].rstrip() if t.endswith(" ") else t


def split_decl(decl):
    """'const double* labels' -> ['const double*', 'labels'] (arrays and
    function pointers too)."""
    decl = re.sub(r"\s+", " ", decl).strip()
    m = re.match(r"^(.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", decl)
    if m:
        inner = ", ".join(" ".join(p) for p in params(m.group(3)))
        return ["%s(*)(%s)" % (norm_type(m.group(1)), inner), m.group(2)]
    m = re.match(r"^(.*?)(\w+)\s*\[\s*(\d+)\s*\]$", decl)
    if m:
        return ["%s[%s]" % (norm_type(m.group(1)), m.group(3)), m.group(2)]
    m = re.match(r"^(.*?)(\w+)$", decl)
    if not m:
        raise ValueError("cannot read the declaration %r" % decl)
    return [norm_type(m.group(1)), m.group(2)]


def params(text):
    text = text.strip()
    if text in ("", "void"):
        return []
    return [split_decl(p) for p in text.split(",")]


def statements(block):
    out, depth, start = [], 0, 0
    for i, c in enumerate(block):
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        elif c == ";" and depth == 0:
            out.append(re.sub(r"\s+", " ", block[start:i]).strip())
            start = i + 1
    if block[start:].strip():
        raise ValueError("unterminated: %s" % block[start:].strip())
    return out


def parse(block):
    d = {"constants": {}, "typedefs": {}, "opaque": [], "structs": {}, "callbacks": {},
         "functions": {}}
    for s in statements(block):
        m = re.match(r"^enum \{(.*)\}$", s)
        if m:
            for item in m.group(1).split(","):
                name, value = (x.strip() for x in item.split("="))
                d["constants"][name] = int(value)
            continue
        m = re.match(r"^typedef struct (\w+) \{(.*)\} (\w+)$", s)
        if m:
            d["structs"][m.group(1)] = [split_decl(f) for f in m.group(2).split(";") if f.strip()]
            continue
        m = re.match(r"^typedef struct (\w+) (\w+)$", s)
        if m:
            d["opaque"].append(m.group(1))
            continue
        m = re.match(r"^typedef (.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", s)
        if m:
            d["callbacks"][m.group(2)] = {"result": norm_type(m.group(1)),
                                          "params": params(m.group(3))}
            continue
        m = re.match(r"^typedef (.*?)(\w+)$", s)
        if m:
            d["typedefs"][m.group(2)] = norm_type(m.group(1))
            continue
        m = re.match(r"^(.*?)\b(coil_\w+)\s*\((.*)\)$", s)
        if m:
            d["functions"][m.group(2)] = {"result": norm_type(m.group(1)),
                                          "params": params(m.group(3))}
            continue
        raise ValueError("cannot read the statement %r" % s)
    return d


def from_headers(include):
    def read(name, end):
        path = os.path.join(include, "coil", name)
        with open(path, encoding="utf-8") as f:
            return parse(extract(f.read(), end, path))
    return {"stable": read("coil.h", "/* COIL_CDEF_END */"),
            "experimental": read("coil_experimental.h", "/* COIL_CDEF_END (experimental) */")}


def render(decls):
    return ('"""Generated by `python3 bindings/python/gen_decls.py` from the COIL_CDEF blocks of\n'
            "include/coil/coil.h and coil_experimental.h: do not edit by hand (the tests check\n"
            'it against the headers)."""\n\nDECLS = ' +
            pprint.pformat(decls, indent=1, width=100, sort_dicts=False) + "\n")


def _names(d):
    return set(d["constants"]) | set(d["typedefs"]) | set(d["opaque"]) | set(d["structs"]) | \
        set(d["callbacks"]) | set(d["functions"])


def check(shipped, wanted, command):
    """None when `shipped` is the headers' declarations, else what to do."""
    problems = []
    for part, header in (("stable", "coil.h"), ("experimental", "coil_experimental.h")):
        a, b = shipped[part], wanted[part]
        if a == b:
            continue
        have, want = _names(a), _names(b)
        changed = sorted(n for n in want & have if any(
            n in b[k] and (n not in a[k] or a[k][n] != b[k][n])
            for k in ("constants", "typedefs", "structs", "callbacks", "functions")))
        what = []
        if want - have:
            what.append("in the header only: " + ", ".join(sorted(want - have)))
        if have - want:
            what.append("in the binding only: " + ", ".join(sorted(have - want)))
        if changed:
            what.append("declared otherwise: " + ", ".join(changed))
        problems.append("bindings/python/coil/_decls.py's declarations of %s differ from the "
                        "header's (%s)" % (header, "; ".join(what) or "order"))
    if not problems:
        return None
    return "\n".join(problems) + (
        "\nRegenerate them from the repository's root: %s (then commit "
        "bindings/python/coil/_decls.py and rerun python3 -m unittest discover -s "
        "bindings/python/tests)" % command)


def main(argv):
    is_check = argv[:1] == ["--check"]
    rest = argv[1:] if is_check else argv
    given = rest[0] if rest else None
    include = given or DEFAULT_INCLUDE
    wanted = from_headers(include)
    command = "python3 bindings/python/gen_decls.py" + (" " + given if given else "")
    if is_check:
        namespace = {}
        with open(DECLS, encoding="utf-8") as f:
            exec(compile(f.read(), DECLS, "exec"), namespace)
        problem = check(namespace["DECLS"], wanted, command)
        if problem:
            sys.stderr.write(problem + "\n")
            return 1
        print("gen_decls: bindings/python/coil/_decls.py's declarations are %s's" % include)
        return 0
    with open(DECLS, "w", encoding="utf-8") as f:
        f.write(render(wanted))
    print("gen_decls: wrote the declarations of %s/coil into %s" % (include, DECLS))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
