"""The import graph of a Rust crate's modules, and its circles.

    python env/import_graph.py env/src            # edges, then circles; exit 1 if any
    python env/import_graph.py env/src --quiet    # circles only

A module is a file (``lib.rs``/``main.rs`` is the crate root, ``a/mod.rs`` and ``a.rs`` are
``a``, ``a/b.rs`` is ``a::b``); inline modules (``mod tests { ... }``) count as their file. An
edge ``a -> b`` is any path in ``a`` that names an item of ``b`` through ``crate::``,
``super::``, ``self::`` or a child module's name (in ``use`` declarations, brace groups
expanded, and in code), resolved to the deepest module it reaches; a ``pub use`` of the
module's own submodules (a facade's re-export) is the module tree, not an edge. A circle is a strongly
connected set of two or more modules: each imports, directly or through others, a module
that imports it.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def strip(src: str) -> str:
    """The source without comments, string and char literals (kept: newlines)."""
    out: list[str] = []
    i, n = 0, len(src)
    while i < n:
        c = src[i]
        if src.startswith("//", i):
            j = src.find("\n", i)
            i = n if j < 0 else j
        elif src.startswith("/*", i):
            depth, i = 1, i + 2
            while i < n and depth:
                if src.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif src.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    out.append("\n" if src[i] == "\n" else "")
                    i += 1
        elif c == "r" and re.match(r'r#*"', src[i:]) and (i == 0 or not src[i - 1].isalnum()):
            hashes = re.match(r"r(#*)\"", src[i:]).group(1)  # type: ignore[union-attr]
            end = src.find('"' + hashes, i + 2 + len(hashes))
            out.append('""')
            i = n if end < 0 else end + 1 + len(hashes)
        elif c == '"':
            i += 1
            while i < n and src[i] != '"':
                i += 2 if src[i] == "\\" else 1
            out.append('""')
            i += 1
        elif c == "'" and (src[i + 1 : i + 2] == "\\" or src[i + 2 : i + 3] == "'"):
            j = src.find("'", i + 2 if src[i + 1] == "\\" else i + 1)
            out.append("' '")
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def module_of(root: Path, f: Path) -> tuple[str, ...]:
    parts = list(f.relative_to(root).with_suffix("").parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts.pop()
    return tuple(parts)


def expand(tree: str) -> list[list[str]]:
    """The paths of a ``use`` tree: ``a::{b, c::{d, e}}`` -> a::b, a::c::d, a::c::e."""
    tree = re.sub(r"\s+", "", re.sub(r"\s+as\s+\w+", "", tree))

    def go(s: str) -> list[list[str]]:
        if "{" not in s:
            return [[p for p in s.split("::") if p]]
        k = s.index("{")
        prefix = [p for p in s[:k].split("::") if p]
        inner, depth, items, start = s[k + 1 : s.rindex("}")], 0, [], 0
        for j, ch in enumerate(inner):
            depth += ch == "{"
            depth -= ch == "}"
            if ch == "," and depth == 0:
                items.append(inner[start:j])
                start = j + 1
        items.append(inner[start:])
        return [prefix + p for it in items if it for p in go(it)] or [prefix]

    return go(tree)


def graph(root: Path) -> dict[tuple[str, ...], set[tuple[str, ...]]]:
    files = sorted(p for p in root.rglob("*.rs") if "bin" not in p.relative_to(root).parts[:1])
    modules = {module_of(root, f) for f in files}
    edges: dict[tuple[str, ...], set[tuple[str, ...]]] = {m: set() for m in modules}

    def resolve(here: tuple[str, ...], path: list[str]) -> tuple[str, ...] | None:
        if not path:
            return None
        if path[0] == "crate":
            base, rest = (), path[1:]
        elif path[0] in ("self", "super"):
            base = here
            while path and path[0] in ("self", "super"):
                if path[0] == "super":
                    base = base[:-1]
                path = path[1:]
            rest = path
        elif here + (path[0],) in modules:
            base, rest = here, path
        else:
            return None  # another crate, or a local item
        best = base
        for k in range(len(rest)):
            if base + tuple(rest[: k + 1]) in modules:
                best = base + tuple(rest[: k + 1])
            else:
                break
        return best

    for f in files:
        file_mod = module_of(root, f)
        text = strip(f.read_text(encoding="utf-8"))
        # Inline modules: `super` inside `mod x { ... }` is the file's module.
        scopes: list[tuple[int, tuple[str, ...]]] = []
        depth = 0
        inline_at: dict[int, str] = {}
        for m in re.finditer(r"\bmod\s+(\w+)\s*\{", text):
            inline_at[m.end() - 1] = m.group(1)
        pos_scope: list[tuple[int, tuple[str, ...]]] = []
        current = file_mod
        for i, ch in enumerate(text):
            if ch == "{":
                depth += 1
                if i in inline_at:
                    scopes.append((depth, current))
                    current = current + (inline_at[i],)
                    pos_scope.append((i, current))
            elif ch == "}":
                if scopes and scopes[-1][0] == depth:
                    current = scopes.pop()[1]
                    pos_scope.append((i, current))
                depth -= 1

        def scope_at(i: int) -> tuple[str, ...]:
            s = file_mod
            for p, sc in pos_scope:
                if p > i:
                    break
                s = sc
            return s

        found: list[tuple[int, list[str], bool]] = []
        for m in re.finditer(r"(\bpub(?:\([^)]*\))?\s+)?\buse\s+([^;]+);", text):
            found += [(m.start(), p, bool(m.group(1))) for p in expand(m.group(2))]
        uses = [(m.start(), m.end()) for m in re.finditer(r"\buse\s+[^;]+;", text)]
        for m in re.finditer(r"(?<![\w:])(\w+(?:::\w+)+)", text):
            if not any(a <= m.start() < b for a, b in uses):
                found.append((m.start(), m.group(1).split("::"), False))
        for i, path, reexport in found:
            here = scope_at(i)
            target = resolve(here, path)
            if target is None or target not in modules or target == file_mod:
                continue
            # A facade's `pub use` of its own submodules is the module tree, not a dependency.
            if reexport and target[: len(file_mod)] == file_mod:
                continue
            edges[file_mod].add(target)
    return edges


def circles(edges: dict[tuple[str, ...], set[tuple[str, ...]]]) -> list[list[tuple[str, ...]]]:
    """Strongly connected sets of two or more modules (Tarjan)."""
    index: dict[tuple[str, ...], int] = {}
    low: dict[tuple[str, ...], int] = {}
    stack: list[tuple[str, ...]] = []
    on: set[tuple[str, ...]] = set()
    out: list[list[tuple[str, ...]]] = []

    def visit(v: tuple[str, ...]) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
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

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def name(m: tuple[str, ...]) -> str:
    return "::".join(m) or "crate"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("src", type=Path, help="the crate's source folder (holding lib.rs)")
    p.add_argument("--quiet", action="store_true", help="print the circles only")
    a = p.parse_args()
    edges = graph(a.src)
    if not a.quiet:
        for m in sorted(edges):
            for t in sorted(edges[m]):
                print(f"{name(m)} -> {name(t)}")
    found = circles(edges)
    for c in found:
        print("circle: " + " <-> ".join(name(m) for m in c))
    if not found:
        print(f"no circles ({len(edges)} modules)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
