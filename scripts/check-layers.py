#!/usr/bin/env python3
"""Checks proptrade's structure (run by .ci/run; docs/architecture.md explains the layers).

- Lists the dependency edges between the modules of src/ (from `use crate::...`, inline
  `crate::...` paths, `super::...` and, in the command line, `proptrade::...`) and fails on
  an edge that points up the layer order below, on a cycle between any two files, on clap
  outside src/cli and src/main.rs, on polars outside src/report, and on any src/ file over
  500 lines.

Usage: scripts/check-layers.py [--edges]   (--edges prints the module graph)
"""

import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"
MAX_LINES = 500

# Each top-level module's layer: a module may use only modules of its own or a lower layer.
LAYERS = [
    ["units", "numerics", "names", "parallel", "error_kind"],
    ["atmosphere"],
    ["input"],
    ["propeller"],
    ["aero"],
    ["optimize"],
    ["analysis", "paper", "mission", "map"],
    ["sweep"],
    ["report"],
    ["error"],
    ["api"],
    ["cli"],
]
RANK = {m: i for i, layer in enumerate(LAYERS) for m in layer}


def module_of(path: Path) -> tuple:
    """The module path of a source file: src/aero/strip.rs -> ("aero", "strip")."""
    rel = path.relative_to(SRC).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "mod":
        parts.pop()
    if parts in (["lib"], []):
        return ()
    if parts == ["main"]:
        return ("cli",)
    return tuple(parts)


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return "\n".join(line.split("//")[0] for line in text.splitlines())


def expand_use(tree: str) -> list:
    """`a::{b, c::{d, e}}` -> ["a::b", "a::c::d", "a::c::e"]."""
    tree = tree.strip()
    depth, start = 0, None
    for i, ch in enumerate(tree):
        if ch == "{":
            if depth == 0:
                start = i
            depth += 1
        elif ch == "}":
            depth -= 1
    if start is None:
        return [tree]
    prefix, inner = tree[:start], tree[start + 1 : tree.rindex("}")]
    items, depth, cur = [], 0, ""
    for ch in inner:
        if ch == "," and depth == 0:
            items.append(cur)
            cur = ""
            continue
        depth += ch == "{"
        depth -= ch == "}"
        cur += ch
    items.append(cur)
    out = []
    for item in items:
        if item.strip():
            out += [prefix + p for p in expand_use(item)]
    return out


def resolve(path: list, modules: set) -> tuple:
    """The longest prefix of `path` that is a module."""
    for n in range(len(path), 0, -1):
        if tuple(path[:n]) in modules:
            return tuple(path[:n])
    return ()


def edges_of(path: Path, modules: set) -> set:
    me = module_of(path)
    text = strip_comments(path.read_text())
    in_cli = me[:1] == ("cli",)
    root = "proptrade" if in_cli else "crate"
    found = []
    for m in re.finditer(r"(pub(?:\([a-z]+\))?\s+)?\buse\s+([^;]+);", text):
        if m.group(1):  # a re-export is a facade, not a dependency
            continue
        found += expand_use(re.sub(r"\s+", "", m.group(2)))
    found += re.findall(r"\b(?:crate|super|proptrade)(?:::\w+)+", text)
    parent = me[:-1]
    out = set()
    for p in found:
        parts = [s for s in p.split("::") if s and s != "self"]
        if not parts:
            continue
        if parts[0] == root:
            target = resolve(parts[1:], modules)
        elif parts[0] == "super":
            base = list(parent)
            while parts and parts[0] == "super":
                parts.pop(0)
                if parts and parts[0] == "super":
                    base = base[:-1]
            target = resolve(base + parts, modules) or tuple(base)
        elif parts[0] == "crate" and in_cli:
            target = resolve(["cli"] + parts[1:], modules)
        else:
            continue
        if target and target != me:
            out.add(target)
    return out


def find_cycle(graph: dict):
    colour, stack = {}, []

    def visit(n):
        colour[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if colour.get(m) == 1:
                return stack[stack.index(m) :] + [m]
            if colour.get(m) is None:
                c = visit(m)
                if c:
                    return c
        stack.pop()
        colour[n] = 2
        return None

    for n in sorted(graph):
        if colour.get(n) is None:
            c = visit(n)
            if c:
                return c
    return None


def main() -> int:
    files = sorted(SRC.rglob("*.rs"))
    modules = {module_of(f) for f in files} - {()}
    graph = {module_of(f): edges_of(f, modules) for f in files if module_of(f)}
    problems = []
    name = lambda m: "::".join(m)
    for f in files:
        rel = f.relative_to(SRC.parent)
        text = strip_comments(f.read_text())
        lines = f.read_text().count("\n")
        if lines > MAX_LINES:
            problems.append(f"{rel}: {lines} lines (at most {MAX_LINES})")
        top = module_of(f)[:1]
        if re.search(r"\bclap::|\buse clap\b", text) and top != ("cli",):
            problems.append(f"{rel}: uses clap outside src/cli")
        if re.search(r"\bpolars(_io)?::|\buse polars", text) and top != ("report",):
            problems.append(f"{rel}: uses polars outside src/report")
    for a, targets in sorted(graph.items()):
        for b in sorted(targets):
            ra, rb = RANK.get(a[0]), RANK.get(b[0])
            if ra is None:
                problems.append(f"module {a[0]} has no layer in scripts/check-layers.py")
            elif rb is not None and a[0] != b[0] and rb > ra:
                problems.append(f"{name(a)} uses {name(b)}: layer {b[0]} is above {a[0]}")
    cycle = find_cycle(graph)
    if cycle:
        problems.append("import cycle: " + " -> ".join(name(m) for m in cycle))
    tops = {}
    for a, targets in graph.items():
        for b in targets:
            if a[0] != b[0]:
                tops.setdefault(a[0], set()).add(b[0])
    if "--edges" in sys.argv:
        for a in sorted(tops, key=lambda m: RANK.get(m, 99)):
            print(f"{a} -> {', '.join(sorted(tops[a], key=lambda m: RANK.get(m, 99)))}")
    for p in sorted(set(problems)):
        print("layers:", p, file=sys.stderr)
    if problems:
        return 1
    print(f"layers: ok ({len(files)} files, {sum(len(t) for t in graph.values())} module edges)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
