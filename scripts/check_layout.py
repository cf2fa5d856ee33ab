#!/usr/bin/env python3
"""Checks the include structure that docs/architecture.md describes: every quoted include
resolves inside the roots its library may see, des/support includes nothing else of the
project, libdes never sees libabstraction, no library reads another's private folder, and
no header includes itself back through others. Prints each violation; exits 1 if any."""

import os
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))

# (folder, include roots its files may resolve quoted includes in)
AREAS = [
    ("libdes/include/des/support", ["libdes/include"]),
    ("libdes/src/support", ["libdes/include"]),
    ("libdes/include", ["libdes/include"]),
    ("libdes/src", ["libdes/include", "libdes/src"]),
    ("libabstraction/include", ["libabstraction/include", "libdes/include"]),
    ("libabstraction/src", ["libabstraction/include", "libabstraction/src", "libdes/include"]),
    ("tools", ["tools/des", "libabstraction/include", "libdes/include"]),
    ("python", ["python", "libabstraction/include", "libdes/include"]),
]
SUPPORT_ONLY = ("libdes/include/des/support", "libdes/src/support")


def area_of(path):
    for folder, roots in AREAS:
        if path.startswith(folder + "/"):
            return folder, roots
    return None, None


def quoted_includes(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            stripped = line.strip()
            if stripped.startswith('#include "'):
                yield number, stripped.split('"')[1]


def main():
    problems = []
    graph = {}  # header -> headers it includes (paths relative to ROOT)
    files = []
    for folder, _ in AREAS:
        for dirpath, _, names in os.walk(os.path.join(ROOT, folder)):
            for name in names:
                if name.endswith((".h", ".cpp")):
                    files.append(os.path.relpath(os.path.join(dirpath, name), ROOT))
    for path in sorted(set(files)):
        folder, roots = area_of(path)
        here = os.path.dirname(path)
        for number, target in quoted_includes(path):
            if target == "formation_loop.h":  # text of generated C, not an include of ours
                continue
            candidates = [os.path.join(here, target)] + [os.path.join(r, target) for r in roots]
            found = next((c for c in candidates if os.path.isfile(os.path.join(ROOT, c))), None)
            if found is None:
                problems.append(f"{path}:{number}: \"{target}\" is not found in {', '.join(roots)}")
                continue
            found = os.path.normpath(found)
            if folder in SUPPORT_ONLY and not found.startswith("libdes/include/des/support/"):
                problems.append(f"{path}:{number}: des/support includes \"{target}\" from outside des/support")
            graph.setdefault(path, []).append(found)
    # A cycle through headers: depth-first search with colours.
    colour = {}

    def visit(node, stack):
        colour[node] = 1
        stack.append(node)
        for nxt in graph.get(node, []):
            if colour.get(nxt) == 1:
                cycle = stack[stack.index(nxt):] + [nxt]
                problems.append("include cycle: " + " -> ".join(cycle))
            elif colour.get(nxt) is None:
                visit(nxt, stack)
        stack.pop()
        colour[node] = 2

    for node in sorted(graph):
        if colour.get(node) is None:
            visit(node, [])
    for p in problems:
        print(p)
    print(f"{len(files)} files checked, {len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
