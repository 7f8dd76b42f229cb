"""ctypes declarations of the C API in include/coil/coil.h.

Built at import from coil/_decls.py, which bindings/python/gen_decls.py
generates from the headers' COIL_CDEF blocks (and tests/test_header.py
checks against them): one ctypes.Structure per header struct, one CFUNCTYPE
per callback type, and FUNCTIONS / EXPERIMENTAL_FUNCTIONS, name ->
(restype, argtypes), in header order.

The shared library is the path given to coil.load(), else the one named by
the environment variable COIL_LIBRARY (a path), else the one the dynamic
loader finds as libcoil.so.<ABI major> (or what ctypes.util.find_library("coil")
finds).
"""

import ctypes
import ctypes.util
import os
import re

from ._decls import DECLS

ABI_MAJOR = 1

_SCALARS = {
    "uint8_t": ctypes.c_uint8, "int8_t": ctypes.c_int8, "uint16_t": ctypes.c_uint16,
    "int16_t": ctypes.c_int16, "uint32_t": ctypes.c_uint32, "int32_t": ctypes.c_int32,
    "uint64_t": ctypes.c_uint64, "int64_t": ctypes.c_int64, "double": ctypes.c_double,
    "float": ctypes.c_float, "size_t": ctypes.c_size_t, "char": ctypes.c_char,
}
_types = {}  # header name -> ctypes type (structs, callbacks, typedefs)
_opaque = set()
_typedefs = {}


def _param_types(text):
    """'void* user, size_t size' -> the ctypes types."""
    text = text.strip()
    if text in ("", "void"):
        return []
    return [ctype(re.sub(r"\s*\b\w+$", "", p.strip()) if re.search(r"[\w*]\s+\w+$", p.strip())
                  else p.strip()) for p in text.split(",")]


def ctype(spelling):
    """The ctypes type of a header type spelling (from _decls)."""
    t = re.sub(r"\bconst\b", "", spelling)
    t = re.sub(r"\s+", " ", t).replace(" *", "*").strip()
    m = re.match(r"^(.*)\(\*\)\((.*)\)$", t)
    if m:  # a function pointer field
        return ctypes.CFUNCTYPE(ctype(m.group(1)), *_param_types(m.group(2)))
    m = re.match(r"^(.*)\[(\d+)\]$", t)
    if m:
        return ctype(m.group(1)) * int(m.group(2))
    if t == "void":
        return None
    if t.endswith("*"):
        base = t[:-1].strip()
        if base == "char":
            return ctypes.c_char_p
        if base == "void" or base in _opaque:
            return ctypes.c_void_p
        return ctypes.POINTER(ctype(base))
    if t in _SCALARS:
        return _SCALARS[t]
    if t in _typedefs:
        return ctype(_typedefs[t])
    if t in _types:
        return _types[t]
    raise TypeError("coil._capi: no ctypes type for %r" % spelling)


def _declare(part):
    functions = {}
    _opaque.update(part["opaque"])
    _typedefs.update(part["typedefs"])
    for name, cb in part["callbacks"].items():
        _types[name] = ctypes.CFUNCTYPE(ctype(cb["result"]), *[ctype(t) for t, _ in cb["params"]])
    for name, fields in part["structs"].items():
        _types[name] = type(name, (ctypes.Structure,), {
            "_fields_": [(field, ctype(t)) for t, field in fields], "__module__": __name__})
    for name, f in part["functions"].items():
        functions[name] = (ctype(f["result"]), [ctype(t) for t, _ in f["params"]])
    return functions


FUNCTIONS = _declare(DECLS["stable"])
# coil/coil_experimental.h: research knobs outside the ABI promise (may
# change in any release).
EXPERIMENTAL_FUNCTIONS = _declare(DECLS["experimental"])
CONSTANTS = {**DECLS["stable"]["constants"], **DECLS["experimental"]["constants"]}
c_status = ctype("coil_status")
globals().update(_types)  # coil_config, coil_decision, ..., coil_log_fn


def library_candidates(path=None):
    """Where the shared library is looked for, in order: `path`, else
    $COIL_LIBRARY, else libcoil.so.<ABI major> and what find_library finds."""
    if path:
        return [path]
    named = os.environ.get("COIL_LIBRARY")
    if named:
        return [named]
    found = ctypes.util.find_library("coil")
    names = ["libcoil.so.%d" % ABI_MAJOR]
    if found and found not in names:
        names.append(found)
    return names


def load(path=None):
    errors = []
    for name in library_candidates(path):
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError as e:
            errors.append(str(e))
    else:
        raise ImportError("coil: cannot load the libcoil shared library (pass its path to "
                          "coil.load, or set COIL_LIBRARY): " + "; ".join(errors))
    for fname, (restype, argtypes) in list(FUNCTIONS.items()) + list(
            EXPERIMENTAL_FUNCTIONS.items()):
        try:
            fn = getattr(lib, fname)
        except AttributeError:  # a library older than the declarations: fails when called
            continue
        fn.restype = restype
        fn.argtypes = argtypes
    major = lib.coil_version_get() // 10000
    if major != ABI_MAJOR:
        raise ImportError("coil: %s is libcoil %s (ABI %d); this package needs ABI %d" %
                          (lib._name, lib.coil_version_get_string().decode(), major, ABI_MAJOR))
    return lib
