"""The ctypes declarations in coil._capi agree with the real header.

Reads the COIL_CDEF block of include/coil/coil.h (or $COIL_HEADER) and
checks every struct's fields, every function's signature and every enum
value the package exposes, so that the bindings cannot drift silently.
"""

import ctypes
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import coil  # noqa: E402
from coil import _capi  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = os.environ.get("COIL_HEADER") or os.path.join(HERE, "..", "..", "..", "include", "coil",
                                                       "coil.h")
EXPERIMENTAL_HEADER = os.path.join(os.path.dirname(HEADER), "coil_experimental.h")


def cdef_block(text, end_marker="/* COIL_CDEF_END */"):
    """The declarations after the comment that opens with /* COIL_CDEF_BEGIN,
    up to the line that is exactly end_marker (whole lines: a marker's text
    quoted in a comment is not a marker)."""
    begin = re.search(r"^/\* COIL_CDEF_BEGIN", text, re.M)
    if begin is None:
        raise AssertionError("no line starts with /* COIL_CDEF_BEGIN")
    begin = text.index("*/", begin.start()) + 2
    end = re.compile(r"^%s[ \t]*$" % re.escape(end_marker), re.M).search(text, begin)
    if end is None:
        raise AssertionError("no line %s after COIL_CDEF_BEGIN" % end_marker)
    end = end.start()
    block = re.sub(r"/\*.*?\*/", " ", text[begin:end], flags=re.S)
    return block.replace("COIL_API", "")


def norm(ctype):
    """'const char *const *' -> 'const char*const*'."""
    ctype = re.sub(r"\s+", " ", ctype).strip()
    return re.sub(r"\s*\*\s*", "*", ctype)


def split_decl(decl):
    """'const double *labels' -> ('const double*', 'labels')."""
    decl = decl.strip()
    m = re.match(r"^(.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", decl, re.S)
    if m:  # function pointer
        return "fnptr(%s)(%s)" % (norm(m.group(1)), norm(m.group(3))), m.group(2)
    m = re.match(r"^(.*?)(\w+)\s*\[\s*(\d+)\s*\]$", decl, re.S)
    if m:  # an array field: 'double experimental[8]' -> ('double[8]', 'experimental')
        return "%s[%s]" % (norm(m.group(1)), m.group(3)), m.group(2)
    m = re.match(r"^(.*?)(\w+)$", decl, re.S)
    return norm(m.group(1)), m.group(2)


def structs(block):
    out = {}
    for m in re.finditer(r"typedef struct (\w+) \{(.*?)\} (\w+);", block, re.S):
        fields = [split_decl(d) for d in m.group(2).split(";") if d.strip()]
        out[m.group(1)] = fields
    return out


def functions(block):
    out = {}
    for m in re.finditer(r"^\s*([\w\s\*]+?)\s*\b(coil_\w+)\s*\(([^;]*?)\)\s*;", block, re.M | re.S):
        ret = norm(m.group(1))
        params = m.group(3).strip()
        args = [] if params in ("", "void") else [split_decl(p)[0] for p in params.split(",")]
        out[m.group(2)] = (ret, args)
    return out


def constants(block):
    out = {}
    for m in re.finditer(r"enum\s*\{(.*?)\}\s*;", block, re.S):
        for name, value in re.findall(r"(\w+)\s*=\s*(-?\d+)", m.group(1)):
            out[name] = int(value)
    return out


# C scalar -> ctypes type.  Several C names may share one ctypes type (on
# LP64 c_size_t is c_uint64), so both sides are compared as ctypes names.
C_SCALARS = {
    "uint32_t": ctypes.c_uint32, "int32_t": ctypes.c_int32, "uint64_t": ctypes.c_uint64,
    "double": ctypes.c_double, "size_t": ctypes.c_size_t, "void*": ctypes.c_void_p,
    "char*": ctypes.c_char_p,
}
SCALARS = {t: t.__name__ for t in C_SCALARS.values()}


def ctypes_spelling(t):
    """The C type a ctypes type stands for, without const (C spelling)."""
    if t is None:
        return "void"
    if t in SCALARS:
        return SCALARS[t]
    if isinstance(t, type) and issubclass(t, ctypes._CFuncPtr):
        return "fnptr"
    if isinstance(t, type) and issubclass(t, ctypes._Pointer):
        return ctypes_spelling(t._type_) + "*"
    if isinstance(t, type) and issubclass(t, ctypes.Array):
        return "%s[%d]" % (ctypes_spelling(t._type_), t._length_)
    if isinstance(t, type) and issubclass(t, ctypes.Structure):
        return t.__name__
    raise AssertionError("unexpected ctypes type %r" % (t,))


TYPEDEFS = {"coil_status": "int32_t", "coil_t*": "void*", "coil_log_fn": "fnptr"}


def c_spelling(ctype):
    """The header's spelling reduced to what ctypes can tell apart."""
    if ctype.startswith("fnptr"):
        return "fnptr"
    ctype = ctype.replace("const", "").replace(" ", "")
    for k, v in TYPEDEFS.items():
        if ctype.startswith(k):
            ctype = v + ctype[len(k):]
    for k in sorted(C_SCALARS, key=len, reverse=True):
        if ctype.startswith(k):
            return C_SCALARS[k].__name__ + ctype[len(k):]
    return ctype


PY_NAMES = {"uint32_t": "_u32", "int32_t": "_i32", "uint64_t": "_u64", "double": "_dbl",
            "coil_status": "c_status", "char*": "ctypes.c_char_p", "coil_t*": "_h",
            "void*": "ctypes.c_void_p", "size_t": "ctypes.c_size_t", "void": "None"}


def py_type(ctype):
    """The coil._capi spelling of a header type (for the fix a failure asks for)."""
    t = ctype.replace("const", "").replace(" ", "")
    if t in PY_NAMES:
        return PY_NAMES[t]
    if t.endswith("*"):
        return "_P(%s)" % py_type(t[:-1])
    return t  # a struct or a callback type: its coil._capi class


def fix_for(declared, names):
    return "\n".join('    "%s": (%s, [%s]),' % (n, py_type(declared[n][0]),
                                                ", ".join(py_type(a) for a in declared[n][1]))
                     for n in names)


def what_to_do(missing, extra, declared, table):
    """The sentence of a failure: what to add to or drop from coil/_capi.py."""
    lines = ["bindings/python/coil/_capi.py's %s is not the header's." % table]
    if missing:
        lines.append("In the header, not in %s (add these lines, and the binding's wrappers "
                     "if they are public):\n%s" % (table, fix_for(declared, missing)))
    if extra:
        lines.append("In %s, not in the header (remove them): %s" % (table, ", ".join(extra)))
    lines.append("Then rerun: python3 -m unittest discover -s bindings/python/tests")
    return "\n".join(lines)


class HeaderAgreement(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(HEADER, encoding="utf-8") as f:
            cls.block = cdef_block(f.read())
        with open(EXPERIMENTAL_HEADER, encoding="utf-8") as f:
            cls.experimental = cdef_block(f.read(), "/* COIL_CDEF_END (experimental) */")

    def test_begin_marker(self):
        # LuaJIT's reader looks for the end marker's text: the begin comment
        # must not contain it.
        with open(HEADER, encoding="utf-8") as f:
            text = f.read()
        begin = text.index("COIL_CDEF_BEGIN")
        self.assertNotIn("COIL_CDEF_END", text[begin:text.index("*/", begin)])

    def test_structs(self):
        declared = structs(self.block)
        mine = {name: getattr(_capi, name) for name in declared if hasattr(_capi, name)}
        missing = sorted(set(declared) - set(mine))
        self.assertEqual(missing, [], "header structs with no ctypes.Structure in "
                         "bindings/python/coil/_capi.py (add one per struct, its fields in the "
                         "header's order): " + ", ".join(missing))
        for name, fields in declared.items():
            ours = [(n, ctypes_spelling(t)) for n, t in mine[name]._fields_]
            theirs = [(n, c_spelling(t)) for t, n in fields]
            self.assertEqual(theirs, ours, "fields of %s differ" % name)

    def test_functions(self):
        declared = functions(self.block)
        self.assertGreater(len(declared), 20)
        missing = sorted(set(declared) - set(_capi.FUNCTIONS))
        extra = sorted(set(_capi.FUNCTIONS) - set(declared))
        if missing or extra:
            self.fail(what_to_do(missing, extra, declared, "FUNCTIONS"))
        for name, (ret, args) in declared.items():
            restype, argtypes = _capi.FUNCTIONS[name]
            self.assertEqual(c_spelling(ret), ctypes_spelling(restype), name + " return type")
            self.assertEqual([c_spelling(a) for a in args],
                             [ctypes_spelling(a) for a in argtypes], name + " parameters")

    def test_experimental_functions(self):
        declared = functions(self.experimental)
        missing = sorted(set(declared) - set(_capi.EXPERIMENTAL_FUNCTIONS))
        extra = sorted(set(_capi.EXPERIMENTAL_FUNCTIONS) - set(declared))
        if missing or extra:
            self.fail(what_to_do(missing, extra, declared, "EXPERIMENTAL_FUNCTIONS"))
        for name, (ret, args) in declared.items():
            restype, argtypes = _capi.EXPERIMENTAL_FUNCTIONS[name]
            self.assertEqual(c_spelling(ret), ctypes_spelling(restype), name + " return type")
            self.assertEqual([c_spelling(a) for a in args],
                             [ctypes_spelling(a) for a in argtypes], name + " parameters")

    def test_experimental_enums(self):
        values = constants(self.experimental)
        groups = [(coil.Experimental, "COIL_EXPERIMENTAL_"), (coil.Smoothing, "COIL_SMOOTHING_"),
                  (coil.Prototype, "COIL_PROTOTYPE_")]
        seen = set()
        for cls, prefix in groups:
            theirs = {k[len(prefix):]: v for k, v in values.items() if k.startswith(prefix)}
            seen.update(prefix + k for k in theirs)
            self.assertEqual(theirs, {m.name: int(m) for m in cls}, cls.__name__)
        self.assertEqual(sorted(set(values) - seen), [], "constants with no Python enum")
        self.assertEqual(sorted(k.name.lower() for k in coil.Experimental),
                         sorted(coil.Config.EXPERIMENTAL))

    def test_function_pointers(self):
        # The callback types, compared on their full signature.
        fields = dict((n, t) for t, n in structs(self.block)["coil_allocator"])
        self.assertEqual(fields["alloc"], "fnptr(void*)(void*user, size_t size, size_t align)")
        # Compared with the spaces around '*' taken out, whatever the header's style.
        def squeeze(text):
            return re.sub(r"\s*\*\s*", "*", re.sub(r"\s+", " ", text))
        self.assertIn(squeeze("typedef void (*coil_log_fn)(void *user, int32_t level, "
                              "const char *message)"), squeeze(self.block))

    def test_enums(self):
        values = constants(self.block)
        groups = [
            (coil.Status, "COIL_ERR_"), (coil.Kind, "COIL_KIND_"), (coil.Role, "COIL_ROLE_"),
            (coil.Scale, "COIL_SCALE_"), (coil.Mode, "COIL_MODE_"),
            (coil.NoMatch, "COIL_NO_MATCH_"),
            (coil.MiMeasure, "COIL_MI_"), (coil.ConflictRule, "COIL_CONFLICT_"),
            (coil.ItemKind, "COIL_ITEM_"), (coil.Limit, "COIL_MAX_"), (coil.Outcome, "COIL_OUTCOME_"),
            (coil.LogLevel, "COIL_LOG_"), (coil.Bearing, "COIL_BEARING_"),
        ]
        seen = {"COIL_OK", "COIL_NO_ITEM"}
        self.assertEqual(values["COIL_OK"], coil.Status.OK)
        self.assertEqual(values["COIL_NO_ITEM"], coil.NO_ITEM)
        for cls, prefix in groups:
            theirs = {k[len(prefix):]: v for k, v in values.items() if k.startswith(prefix)}
            seen.update(prefix + k for k in theirs)
            ours = {name: int(m) for name, m in cls.__members__.items()
                    if not (cls is coil.Status and name == "OK")}
            self.assertEqual(theirs, ours, cls.__name__)
        self.assertEqual(sorted(set(values) - seen), [], "header constants with no Python enum "
                         "(add them to their enum.IntEnum in bindings/python/coil/__init__.py)")


if __name__ == "__main__":
    unittest.main()
