#!/usr/bin/env python3
"""Import graph of a Rust crate's modules: cycles and imports that run back up a layer.

Usage: python3 fmu/check_layers.py [-v] [SRC_DIR]   (default: fmu/src next to this script;
-v lists every module's imports)

Every `crate::`, `super::` and `self::` path in the code (not in comments or strings) of a
module file is an edge to the deepest module that path names; `src/bin/` holds other crates
and is skipped. A path to an item of the crate root (`crate::Model`, a re-export) is an edge to
`lib.rs`, which imports every module: inside the crate, name the defining module instead.
An inline `mod tests { use super::*; }` refers to its own file and adds no edge.

Exit status 1 (and a report) when a module imports, directly or through others, a module that
imports it, or when an import runs from a lower layer to a higher one (LAYERS, bottom first).
"""

import re
import sys
from pathlib import Path

# Bottom first. A module belongs to the first layer with a prefix of its path ("" = crate root).
LAYERS = [
    ("fmi2: the standard's C types, call-order table and logger", ["fmi2"]),
    (
        "generic machinery: variable table, model description, saved states, instance, packaging",
        ["units", "variables", "serialize", "error", "model_description", "documentation",
         "model", "instance", "package"],
    ),
    ("models: the aircraft flight, the autopilot controller, the system model", ["models"]),
    ("the C ABI: the 34 exported functions", ["export"]),
    ("the crate root", [""]),
]


def module_of(path: Path, src: Path) -> str:
    rel = path.relative_to(src).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("mod", "lib"):
        parts = parts[:-1]
    return "::".join(parts)


def strip(text: str) -> str:
    """The code without comments, string and char literals (kept as blanks)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    if text[i] == "\n":
                        out.append("\n")
                    i += 1
        elif (m := re.match(r'b?r(#*)"', text[i:])) and (i == 0 or not text[i - 1].isalnum()):
            end = '"' + m.group(1)
            j = text.find(end, i + len(m.group(0)))
            j = n if j < 0 else j + len(end)
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j + 1
        elif c == "'" and (m := re.match(r"'(\\.|[^\\'])'", text[i:])):
            out.append("' '")
            i += len(m.group(0))
        else:
            out.append(c)
            i += 1
    return "".join(out)


def expand(tree: str):
    """Paths of a use tree: `a::{b, c::{d, e}}` -> a::b, a::c::d, a::c::e."""
    tree = re.sub(r"\s+", "", tree)
    depth, start = 0, None
    for i, ch in enumerate(tree):
        if ch == "{" and depth == 0:
            start = i
        depth += ch == "{"
        depth -= ch == "}"
        if ch == "}" and depth == 0:
            prefix, inner = tree[:start], tree[start + 1 : i]
            parts, d, s = [], 0, 0
            for k, c2 in enumerate(inner + ","):
                d += c2 == "{"
                d -= c2 == "}"
                if c2 == "," and d == 0:
                    if inner[s:k]:
                        parts.append(inner[s:k])
                    s = k + 1
            for p in parts:
                for q in expand(p):
                    yield prefix + q if q != "self" else prefix.rstrip(":")
            return
    yield tree.split(" as ")[0]


def paths_in(code: str):
    """(path, top_level) for every crate/super/self path in the code."""
    for m in re.finditer(r"^([ \t]*)(?:pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", code, re.M):
        for p in expand(m.group(2)):
            yield p.removeprefix("::"), m.group(1) == ""
    rest = re.sub(r"^[ \t]*(?:pub(?:\([^)]*\))?\s+)?use\s+[^;]+;", "", code, flags=re.M)
    for m in re.finditer(r"(?<![\w:])((?:crate|super|self)(?:::\w+)+)", rest):
        line_start = rest.rfind("\n", 0, m.start()) + 1
        yield m.group(1), not rest[line_start : m.start()].startswith((" ", "\t"))


def resolve(path: str, here: str, modules: set, top_level: bool):
    parts = path.split("::")
    base = here.split("::") if here else []
    if parts[0] == "crate":
        parts, cur = parts[1:], []
    elif parts[0] == "super":
        if not top_level:  # inside an inline `mod tests`: its parent is this file
            return None
        cur = base[:]
        while parts and parts[0] == "super":
            cur, parts = cur[:-1], parts[1:]
    elif parts[0] == "self":
        cur, parts = base[:], parts[1:]
    elif "::".join(base + parts[:1]) in modules:  # `use child::X` (a path relative to here)
        cur = base[:]
    else:
        return None
    best = "::".join(cur)
    for k in range(1, len(parts) + 1):
        cand = "::".join(cur + parts[:k])
        if cand in modules:
            best = cand
    return best


def layer_of(mod: str) -> int:
    for i, (_, prefixes) in enumerate(LAYERS):
        for p in prefixes:
            if mod == p or (p and mod.startswith(p + "::")) or (p == "" and mod == ""):
                return i
    return len(LAYERS)


def cycles(graph: dict):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10_000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def main() -> int:
    args = [a for a in sys.argv[1:] if not a.startswith("-")]
    src = Path(args[0]) if args else Path(__file__).resolve().parent / "src"
    files = [p for p in sorted(src.rglob("*.rs")) if "bin" not in p.relative_to(src).parts]
    modules = {module_of(p, src): p for p in files}
    graph = {m: set() for m in modules}
    for m, p in modules.items():
        for path, top in paths_in(strip(p.read_text())):
            t = resolve(path, m, set(modules), top)
            if t is not None and t != m:
                graph[m].add(t)
    name = lambda m: str(modules[m].relative_to(src.parent))
    edges = sum(len(v) for v in graph.values())
    print(f"{len(modules)} modules, {edges} import edges in {src}")
    bad = 0
    for comp in cycles(graph):
        bad += 1
        print("cycle: " + " <-> ".join(name(m) for m in comp))
    for m in sorted(graph):
        for t in sorted(graph[m]):
            if layer_of(t) > layer_of(m):
                bad += 1
                print(f"back up a layer: {name(m)} (layer {layer_of(m)}) imports {name(t)} "
                      f"(layer {layer_of(t)})")
    if "-v" in sys.argv or "--verbose" in sys.argv:
        for m in sorted(graph):
            print(f"  {name(m)} -> {', '.join(name(t) for t in sorted(graph[m])) or '-'}")
    print("no cycle, no import back up a layer" if not bad else f"{bad} problem(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
