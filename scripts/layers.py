#!/usr/bin/env python3
"""proptrade's structure (run by .ci/run; docs/architecture.md explains the crates).

The crates of the workspace are the layers, and the compiler keeps them one-way. This script
checks what the compiler does not:

- the dependencies that only one crate may have: polars and plotters only in
  `proptrade-report`, clap only in the `proptrade` binary (and as the optional `cli`
  feature of `proptrade-api`, which derives the flags from the requests), pyo3 only in `python/`
  (read from every Cargo.toml's normal dependencies);
- inside a crate, the order of its modules (below) and no import cycle between its files
  (from `use crate::...`, inline `crate::...` paths and `super::...`).

It fails only on those. It also reports, without failing, the long files and functions, so
that a split follows a concept rather than a counter.

Usage: scripts/layers.py [--edges]   (--edges prints each crate's module graph)
"""

import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Each crate's source folder, and the order of its top-level modules: a module may use only
# modules of its own or an earlier layer of its crate (the crates below it are the
# compiler's).
CRATES = {
    "crates/aero/src": [
        ["units", "numerics", "memo", "names", "parallel", "error_kind"],
        ["atmosphere"],
        ["input"],
        ["propeller"],
        ["aero"],
    ],
    "crates/optimize/src": [["optimize"]],
    "crates/mission/src": [["analysis", "paper", "map"], ["mission"], ["sweep"]],
    "crates/report/src": [["report"]],
    "crates/api/src": [["error"], ["api"]],
    "src": [["cli"]],
}
# Who may depend on what (normal dependencies; Cargo.toml folder -> allowed).
CONFINED = {
    "polars": {"crates/report"},
    "polars-io": {"crates/report"},
    "polars-parquet": {"crates/report"},
    "plotters": {"crates/report"},
    # and proptrade-api's optional `cli` feature, which only the binary turns on
    "clap": {".", "crates/api?"},
    "pyo3": {"python"},
}
# Reported (never failed) above these lengths.
LONG_FILE = 500
LONG_FUNCTION = 100


def module_of(path: Path, src: Path) -> tuple:
    """The module path of a source file: src/aero/strip.rs -> ("aero", "strip")."""
    rel = path.relative_to(src).with_suffix("")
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


def edges_of(path: Path, src: Path, modules: set) -> set:
    me = module_of(path, src)
    text = strip_comments(path.read_text())
    in_cli = me[:1] == ("cli",)
    root = "crate"
    found = []
    for m in re.finditer(r"(pub(?:\([a-z]+\))?\s+)?\buse\s+([^;]+);", text):
        if m.group(1):  # a re-export is a facade, not a dependency
            continue
        found += expand_use(re.sub(r"\s+", "", m.group(2)))
    found += re.findall(r"\b(?:crate|super)(?:::\w+)+", text)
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


def confined_dependencies() -> list:
    problems = []
    for manifest in [ROOT / "Cargo.toml", *ROOT.glob("crates/*/Cargo.toml"), ROOT / "python/Cargo.toml", ROOT / "benches/Cargo.toml"]:
        folder = str(manifest.parent.relative_to(ROOT))
        deps = tomllib.loads(manifest.read_text()).get("dependencies", {})
        for name, spec in deps.items():
            allowed = CONFINED.get(name)
            optional = isinstance(spec, dict) and spec.get("optional", False)
            if allowed is not None and folder not in allowed and not (optional and folder + "?" in allowed):
                problems.append(f"{folder}/Cargo.toml depends on {name} (only {', '.join(sorted(allowed))} may)")
    return problems


def long_functions(text: str) -> list:
    """(name, first line, lines) of each `fn` whose body is long, by brace counting."""
    out = []
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"\s*(?:pub(?:\([a-z]+\))?\s+)?(?:const\s+)?fn\s+(\w+)", line)
        if not m:
            continue
        depth, opened = 0, False
        for j in range(i, len(lines)):
            code = re.sub(r'"(?:\\.|[^"\\])*"', '""', lines[j].split("//")[0])
            if not opened and ";" in code and "{" not in code:
                break
            depth += code.count("{") - code.count("}")
            opened = opened or "{" in code
            if opened and depth <= 0:
                if j - i + 1 > LONG_FUNCTION:
                    out.append((m.group(1), i + 1, j - i + 1))
                break
    return out


def main() -> int:
    problems = confined_dependencies()
    long = []
    nfiles = nedges = 0
    name = lambda m: "::".join(m)
    for folder, layers in CRATES.items():
        src = ROOT / folder
        rank = {m: i for i, layer in enumerate(layers) for m in layer}
        files = sorted(src.rglob("*.rs"))
        nfiles += len(files)
        modules = {module_of(f, src) for f in files} - {()}
        graph = {module_of(f, src): edges_of(f, src, modules) for f in files if module_of(f, src)}
        for f in files:
            rel = f.relative_to(ROOT)
            text = f.read_text()
            n = text.count("\n")
            if n > LONG_FILE:
                long.append(f"{rel}: {n} lines")
            for fn, line, length in long_functions(strip_comments(text)):
                long.append(f"{rel}:{line}: fn {fn}, {length} lines")
        for a, targets in sorted(graph.items()):
            for b in sorted(targets):
                ra, rb = rank.get(a[0]), rank.get(b[0])
                if ra is None:
                    problems.append(f"{folder}: module {a[0]} has no layer in scripts/layers.py")
                elif rb is not None and a[0] != b[0] and rb > ra:
                    problems.append(f"{folder}: {name(a)} uses {name(b)}: layer {b[0]} is above {a[0]}")
        cycle = find_cycle(graph)
        if cycle:
            problems.append(f"{folder}: import cycle: " + " -> ".join(name(m) for m in cycle))
        nedges += sum(len(t) for t in graph.values())
        if "--edges" in sys.argv:
            tops = {}
            for a, targets in graph.items():
                for b in targets:
                    if a[0] != b[0]:
                        tops.setdefault(a[0], set()).add(b[0])
            print(f"[{folder}]")
            for a in sorted(tops, key=lambda m: rank.get(m, 99)):
                print(f"  {a} -> {', '.join(sorted(tops[a], key=lambda m: rank.get(m, 99)))}")
    if long:
        print(f"long files (over {LONG_FILE} lines) and functions (over {LONG_FUNCTION} lines), for review:")
        for item in long:
            print("  " + item)
    for p in sorted(set(problems)):
        print("layers:", p, file=sys.stderr)
    if problems:
        return 1
    print(f"layers: ok ({nfiles} files, {nedges} module edges in {len(CRATES)} crates)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
