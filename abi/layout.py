#!/usr/bin/env python3
"""Which public structs only grew at the end, between two abidw corpora.

    abi/layout.py BASELINE.abi CURRENT.abi GROWABLE.txt > suppressions

For every struct named in GROWABLE.txt (one name a line, # comments), the
struct's flattened layout in BASELINE (every leaf field, nested structs
expanded, with its bit offset, size and type) must be a prefix of its
layout in CURRENT.  The structs for which that holds and that did change
are printed as libabigail [suppress_type] sections, so that abidiff is
told to accept exactly those appended fields and nothing else; a growable
struct that changed any other way is reported on stderr and left for
abidiff to fail on.  Stdlib only.
"""

import sys
import xml.etree.ElementTree as ET


class Corpus:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.by_id = {}
        self.structs = {}
        for el in root.iter():
            if "id" in el.attrib:
                self.by_id[el.attrib["id"]] = el
            if el.tag == "class-decl" and el.get("is-declaration-only") != "yes":
                self.structs.setdefault(el.get("name"), el)

    def render(self, type_id, depth=0):
        """A canonical spelling of a non-struct type."""
        el = self.by_id.get(type_id)
        if el is None:
            return "?" + type_id
        tag = el.tag
        if tag == "type-decl":
            return "%s/%s" % (el.get("name"), el.get("size-in-bits"))
        if tag == "typedef-decl":
            return self.render(el.get("type-id"), depth)
        if tag == "qualified-type-def":
            q = " ".join(k for k in ("const", "volatile") if el.get(k) == "yes")
            return "%s %s" % (q, self.render(el.get("type-id"), depth))
        if tag == "pointer-type-def":
            return "ptr(%s)" % (self.render(el.get("type-id"), depth + 1) if depth < 4 else "...")
        if tag == "array-type-def":
            return "array(%s,%s)" % (self.render(el.get("type-id"), depth), el.get("size-in-bits"))
        if tag == "function-type":
            params = [self.render(p.get("type-id"), depth + 1) for p in el if p.tag == "parameter"]
            ret = [self.render(r.get("type-id"), depth + 1) for r in el if r.tag == "return"]
            return "fn(%s)->%s" % (",".join(params), ",".join(ret))
        if tag == "class-decl":
            return "struct %s/%s" % (el.get("name"), el.get("size-in-bits"))
        if tag == "enum-decl":
            return "enum %s" % el.get("name")
        return tag

    def underlying_struct(self, type_id):
        el = self.by_id.get(type_id)
        while el is not None and el.tag in ("typedef-decl", "qualified-type-def"):
            el = self.by_id.get(el.get("type-id"))
        return el if el is not None and el.tag == "class-decl" else None

    def flatten(self, struct, base=0, prefix=""):
        out = []
        for member in struct.findall("data-member"):
            offset = base + int(member.get("layout-offset-in-bits", "0"))
            var = member.find("var-decl")
            name = prefix + var.get("name")
            nested = self.underlying_struct(var.get("type-id"))
            if nested is not None:
                out.append((name, offset, "struct %s" % nested.get("name")))
                out += self.flatten(nested, offset, name + ".")
            else:
                out.append((name, offset, self.render(var.get("type-id"))))
        return out


def main(baseline_path, current_path, growable_path):
    old, new = Corpus(baseline_path), Corpus(current_path)
    with open(growable_path) as f:
        growable = [l.split("#")[0].strip() for l in f if l.split("#")[0].strip()]
    for name in growable:
        if name not in old.structs or name not in new.structs:
            continue
        before = old.flatten(old.structs[name])
        after = new.flatten(new.structs[name])
        if before == after:
            continue
        if after[:len(before)] == before:
            added = ", ".join(n for n, _, _ in after[len(before):] if "." not in n)
            print("# %s: fields appended (%s)" % (name, added))
            print("[suppress_type]\n  type_kind = struct\n  name = %s\n" % name)
            sys.stderr.write("layout.py: %s grew at the end (%s): allowed\n" % (name, added))
        else:
            for i, (b, a) in enumerate(zip(before + [None] * len(after), after + [None] * len(before))):
                if b != a:
                    sys.stderr.write("layout.py: %s changed at field %d: %s -> %s\n" % (name, i, b, a))
                    break


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
