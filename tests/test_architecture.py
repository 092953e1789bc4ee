"""The layers of the package, read from its import statements.

Every ``import`` and ``from ... import`` of every module is read with :mod:`ast`,
wherever it stands: at the top, inside a function (a lazy import that closes a
circle is still a circle, only a later one) or under ``if TYPE_CHECKING``.
``from package import name`` depends on the package itself (it reads the
package's namespace) and, when ``name`` is a submodule, on that submodule too.
A submodule's implicit import of its parent package is not counted: every
module has it.

The layers, lowest first: ``case`` (data only) -- ``lines``, ``hydro``,
``system``, ``analysis`` (procedures that return numbers and Datasets) --
``report`` (draws and writes them) -- ``jobs`` (what ``moorsim run`` does) --
``cli``.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

import moorsim

ROOT = Path(moorsim.__file__).resolve().parent

#: Circles known and not yet broken, each with the reason. Do not add to this list: break the circle.
KNOWN_CYCLES: dict[frozenset[str], str] = {}


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    line: int

    def __str__(self) -> str:
        return f"{self.source} (line {self.line}) -> {self.target}"


def _modules() -> dict[str, tuple[Path, bool]]:
    """Dotted name -> (file, is a package), for every module of moorsim."""
    out = {}
    for path in ROOT.rglob("*.py"):
        parts = ["moorsim", *path.relative_to(ROOT).with_suffix("").parts]
        is_package = parts[-1] == "__init__"
        if is_package:
            parts = parts[:-1]
        out[".".join(parts)] = (path, is_package)
    return out


MODULES = _modules()


def _owner(name: str) -> str | None:
    """The moorsim module that ``name`` lives in (its longest prefix that is a module)."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def _imports(module: str) -> list[tuple[str, int]]:
    """(imported name, line) of every import statement of ``module``; moorsim names resolved to modules."""
    path, is_package = MODULES[module]
    found: list[tuple[str, int]] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                package = module.split(".") if is_package else module.split(".")[:-1]
                base = package[: len(package) - (node.level - 1)]
                full = ".".join(base + ([node.module] if node.module else []))
            else:
                full = node.module or ""
            found.append((full, node.lineno))
            found += [(f"{full}.{alias.name}", node.lineno) for alias in node.names
                      if f"{full}.{alias.name}" in MODULES]
    out = []
    for name, line in found:
        if name == "moorsim" or name.startswith("moorsim."):
            target = _owner(name)
            if target is not None and target != module:
                out.append((target, line))
        else:
            out.append((name, line))
    return out


EDGES = [Edge(m, target, line) for m in sorted(MODULES) for target, line in _imports(m)]


def _cycles(nodes: list[str], edges: list[Edge]) -> list[frozenset[str]]:
    """Strongly connected components of more than one node (Tarjan, iterative): the import circles."""
    graph: dict[str, set[str]] = {m: set() for m in nodes}
    for e in edges:
        if e.target in graph:
            graph[e.source].add(e.target)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[frozenset[str]] = []
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            v, children = work[-1]
            w = next(children, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                component = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.add(w)
                    if w == v:
                        break
                if len(component) > 1:
                    found.append(frozenset(component))
    return found


def _in(name: str, *packages: str) -> bool:
    return any(name == p or name.startswith(p + ".") for p in packages)


def _violations(sources: tuple[str, ...], targets: tuple[str, ...]) -> list[str]:
    return [str(e) for e in EDGES if _in(e.source, *sources) and _in(e.target, *targets)]


def test_the_scan_sees_top_level_lazy_and_relative_imports():
    # known facts of the tree, so that an empty answer below is not a blind scan
    assert len(MODULES) > 100
    edges = {(e.source, e.target) for e in EDGES}
    assert ("moorsim.case.schema", "moorsim.case.overrides") in edges  # top level
    assert ("moorsim.cli", "moorsim.jobs.run") in edges  # inside a function, relative
    assert ("moorsim.report.figures", "matplotlib") in edges or ("moorsim.report.figures", "matplotlib.pyplot") in edges


def test_a_circle_is_found():
    # the search itself: a -> b -> c -> a is one circle, d hangs off it, e -> e is no circle
    edges = [Edge("a", "b", 1), Edge("b", "c", 2), Edge("c", "a", 40), Edge("d", "a", 1), Edge("e", "e", 1),
             Edge("d", "numpy", 1)]
    assert _cycles(list("abcde"), edges) == [frozenset("abc")]
    assert _cycles(list("abcde"), edges[:2] + edges[3:]) == []


def test_no_import_circles():
    new = [sorted(c) for c in _cycles(sorted(MODULES), EDGES) if c not in KNOWN_CYCLES]
    assert not new, "import circles among moorsim modules (break them by moving the shared piece lower):\n" + \
        "\n".join(" <-> ".join(c) for c in new)


def test_the_case_package_holds_data_only():
    bad = _violations(("moorsim.case",), ("moorsim.system", "moorsim.analysis", "moorsim.report", "moorsim.jobs",
                                          "moorsim.batch", "moorsim.results", "moorsim.verdict", "moorsim.cli",
                                          "moorsim.cli_common", "moorsim.cli_check", "moorsim.cli_frequency",
                                          "moorsim.cli_report"))
    assert not bad, "moorsim.case imports from a layer above it:\n" + "\n".join(bad)


@pytest.mark.parametrize("layer", ["moorsim.analysis", "moorsim.system", "moorsim.lines", "moorsim.hydro"])
def test_the_numerical_layers_draw_nothing(layer):
    bad = _violations((layer,), ("matplotlib", "moorsim.report"))
    assert not bad, f"{layer} imports plotting (return a Dataset; the report layer draws it):\n" + "\n".join(bad)


@pytest.mark.parametrize("layer", ["moorsim.lines", "moorsim.hydro", "moorsim.system"])
def test_the_models_below_the_analysis_do_not_use_it(layer):
    bad = _violations((layer,), ("moorsim.analysis",))
    assert not bad, f"{layer} imports moorsim.analysis, which builds on it:\n" + "\n".join(bad)


@pytest.mark.parametrize("layer", ["moorsim.case", "moorsim.lines", "moorsim.hydro", "moorsim.system",
                                   "moorsim.analysis", "moorsim.report", "moorsim.batch"])
def test_only_the_command_line_uses_the_job_layer(layer):
    bad = _violations((layer,), ("moorsim.jobs",))
    assert not bad, f"{layer} imports the job layer (moorsim.jobs), which is above it:\n" + "\n".join(bad)


@pytest.mark.parametrize("layer", ["moorsim.case", "moorsim.lines", "moorsim.hydro", "moorsim.system",
                                   "moorsim.analysis", "moorsim.report", "moorsim.batch", "moorsim.jobs"])
def test_only_the_command_line_uses_the_command_line_modules(layer):
    bad = _violations((layer,), ("moorsim.cli", "moorsim.cli_common", "moorsim.cli_check", "moorsim.cli_frequency",
                                 "moorsim.cli_report"))
    assert not bad, f"{layer} imports the command line, which is above it (moorsim.consoles has the consoles):\n" + \
        "\n".join(bad)
