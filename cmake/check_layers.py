#!/usr/bin/env python3
"""Holds every #include of the sources to the layer table the build makes.

The table (stipple_layers.txt, written by cmake/stipple_layers.cmake) names each
layer, its folder, and the layers it links PUBLIC and PRIVATE. A source in a layer's
folder may include its own folder's headers, those of the layers it names, and
those those layers pass on PUBLIC. A layer marked standard-only (the core, the
model) includes no library's header but the standard library's. Fails, naming file
and line, on any other include, and on a cycle in the table.

usage: check_layers.py TABLE SOURCE_ROOT
"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def read_table(path):
    layers = {}
    for line in Path(path).read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        words = line.split()
        name, folder = words[0], words[1]
        flags = words[2:words.index("public:")]
        public = words[words.index("public:") + 1:words.index("private:")]
        private = words[words.index("private:") + 1:]
        layers[name] = {"folder": folder, "public": public, "private": private,
                        "standard_only": "standard-only" in flags}
    return layers


def find_cycle(layers):
    state = {}

    def visit(name, path):
        state[name] = "open"
        for dep in layers[name]["public"] + layers[name]["private"]:
            if dep not in layers:
                raise SystemExit(f"layer table: {name} names an unknown layer '{dep}'")
            if state.get(dep) == "open":
                return path + [name, dep]
            if dep not in state:
                cycle = visit(dep, path + [name])
                if cycle:
                    return cycle
        state[name] = "done"
        return None

    for name in layers:
        if name not in state:
            cycle = visit(name, [])
            if cycle:
                return cycle[cycle.index(cycle[-1]):]
    return None


def public_closure(layers, name, seen=None):
    seen = set() if seen is None else seen
    for dep in layers[name]["public"]:
        if dep not in seen:
            seen.add(dep)
            public_closure(layers, dep, seen)
    return seen


def allowed_layers(layers, name):
    allowed = {name}
    for dep in layers[name]["public"] + layers[name]["private"]:
        allowed.add(dep)
        allowed |= public_closure(layers, dep)
    return allowed


# POSIX headers a standard-only layer may use: memory advice for fresh buffers
# (core/fresh_memory.cpp), a system call, not a library.
CORE_SYSTEM_HEADERS = {"sys/mman.h"}


def is_standard_header(header):
    # <vector>, <cstdint>: no directory, no extension.
    return ("/" not in header and "." not in header) or header in CORE_SYSTEM_HEADERS


def check(layers, root):
    by_folder_name = {Path(l["folder"]).name: n for n, l in layers.items()}
    problems = []
    for name, layer in sorted(layers.items()):
        allowed = allowed_layers(layers, name)
        for source in sorted((root / layer["folder"]).glob("*.[ch]pp")):
            for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                kind, header = match.groups()
                where = f"{source.relative_to(root)}:{number}"
                if kind == "<":
                    if layer["standard_only"] and not is_standard_header(header):
                        problems.append(f"{where}: the {name} includes <{header}>: the standard library only")
                    continue
                target = by_folder_name.get(header.split("/")[0]) if "/" in header else name
                if target is None:
                    if layer["standard_only"]:
                        problems.append(f"{where}: the {name} includes \"{header}\", no layer's header: "
                                        "the standard library and its layers only")
                    continue  # not a layer's header (tests/, a generated .inc)
                if target not in allowed:
                    problems.append(f"{where}: {name} includes \"{header}\" of layer {target}, "
                                    f"which it does not name (it may use: {', '.join(sorted(allowed))})")
    return problems


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    layers = read_table(argv[1])
    cycle = find_cycle(layers)
    if cycle:
        print("layer table: a cycle: " + " -> ".join(cycle), file=sys.stderr)
        return 1
    problems = check(layers, Path(argv[2]))
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        return 1
    print(f"layers: {len(layers)} layers, every include within the table")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
