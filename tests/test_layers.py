"""The import layers of docs/architecture.md, enforced on the source (runtime imports only).

An AST walk over ``labkit/`` and ``analysis/`` collects every import a module runs — at module
level or inside a function — and skips those under ``if TYPE_CHECKING:``, which never run. Each
import must point to the same package or to a layer below; ``analysis`` may use only the base,
the protocol package (:mod:`labkit.protocol`) and record's readers; and no two modules may import
each other through a chain (a circle, which a lazy import inside a function only hides).
"""

from __future__ import annotations

import ast
import itertools
from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

#: Layers from the ground up (docs/architecture.md). A module imports only its own package and
#: packages of lower layers.
LAYERS: tuple[tuple[str, ...], ...] = (
    (
        "labkit",
        "labkit.errors",
        "labkit.clock",
        "labkit.seeding",
        "labkit._lazy",
        "labkit.numeric_environment",
        "labkit.source_fingerprint",
        "labkit.bundled",
        "labkit.json_value",
        "labkit.compiled_schema",
        "labkit.plugins",
    ),
    ("labkit.autonomy",),
    ("labkit.protocol", "labkit.channels"),
    ("labkit.devices",),
    ("labkit.feedback",),
    ("labkit.record",),
    ("labkit.live",),
    ("labkit.sim",),
    ("labkit.study",),
    ("labkit.preflight",),
    ("labkit.design",),
    ("labkit.bench",),
    ("labkit.cli",),
    ("labkit.__main__",),
)
#: What ``analysis`` may import besides itself: the base and the protocol package...
ANALYSIS_MAY_USE = (*LAYERS[0], "labkit.protocol", "labkit.channels")
#: ... and record's readers (the tidy tables of a study and the per-trial measures).
RECORD_READERS = ("labkit.record.tables", "labkit.record.measures")
#: Who may import ``analysis``: the top layers (the CLI glues analysis to the study; design
#: analyses the studies it simulates with the protocol's plan).
ANALYSIS_USERS = ("labkit.design", "labkit.bench", "labkit.cli")
#: Downward imports that are still not allowed, and why.
FORBIDDEN = {
    ("labkit.study", "labkit.sim"): "the study layer drives a participant through its "
    "contract (labkit.study.participant); the caller hands the simulated one down"
}


def _module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _runtime_imports(tree: ast.AST, module: str, is_package: bool) -> Iterator[tuple[str, int]]:
    """``(imported module, line)`` for every import outside ``if TYPE_CHECKING:`` blocks."""
    stack: list[ast.AST] = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
            continue
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.split(".") if is_package else module.split(".")[:-1]
                base = base[: len(base) - node.level + 1]
                target = ".".join([*base, *([node.module] if node.module else [])])
            else:
                target = node.module or ""
            for alias in node.names:  # `from pkg import submodule` imports the submodule
                yield f"{target}.{alias.name}", node.lineno
        stack.extend(ast.iter_child_nodes(node))


def import_graph(root: Path = REPO) -> dict[str, dict[str, int]]:
    """Module → {imported labkit/analysis module: first line}, runtime imports only."""
    files = {}
    for top in ("labkit", "analysis"):
        for path in sorted((root / top).rglob("*.py")):
            if "migrations" not in path.parts:
                files[_module_name(path, root)] = path
    graph: dict[str, dict[str, int]] = {}
    for module, path in files.items():
        edges: dict[str, int] = {}
        tree = ast.parse(path.read_text("utf-8"), str(path))
        for target, line in _runtime_imports(tree, module, path.name == "__init__.py"):
            while target and target not in files:  # `from m import name` → m
                target = target.rpartition(".")[0]
            if target and target != module:
                edges.setdefault(target, line)
        graph[module] = edges
    return graph


def _owner(module: str) -> str:
    """The layer entry a module belongs to (its package; the base counts as one, ``labkit``)."""
    if module == "analysis" or module.startswith("analysis."):
        return "analysis"
    entries = [e for layer in LAYERS for e in layer]
    owner = max((e for e in entries if module == e or module.startswith(e + ".")), key=len)
    return "labkit" if owner in LAYERS[0] else owner


def _level(owner: str) -> int:
    return next(i for i, layer in enumerate(LAYERS) if owner in layer)


def _within(module: str, prefixes: tuple[str, ...]) -> bool:
    return any(module == p or module.startswith(p + ".") for p in prefixes)


def layer_violations(graph: dict[str, dict[str, int]]) -> list[str]:
    """Every runtime import that runs up a layer, sideways, or out of analysis's allowance."""
    problems = []
    for module, edges in sorted(graph.items()):
        src = _owner(module)
        for target, line in sorted(edges.items()):
            dst = _owner(target)
            if src == dst:
                continue
            where = f"{module}:{line} imports {target}"
            if src == "analysis":
                if dst not in ANALYSIS_MAY_USE and not _within(target, RECORD_READERS):
                    problems.append(
                        f"{where}: analysis uses only base, labkit.protocol and "
                        f"record's readers ({', '.join(RECORD_READERS)})"
                    )
            elif dst == "analysis":
                if not _within(module, ANALYSIS_USERS):
                    problems.append(
                        f"{where}: only {', '.join(ANALYSIS_USERS)} may import analysis"
                    )
            elif _level(dst) >= _level(src):
                problems.append(f"{where}: {dst} is not below {src}")
            elif (src, dst) in FORBIDDEN:
                problems.append(f"{where}: {FORBIDDEN[src, dst]}")
    return problems


def circles(graph: dict[str, dict[str, int]]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    groups: list[list[str]] = []
    counter = itertools.count()

    def visit(v: str) -> None:
        index[v] = low[v] = next(counter)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return groups


def package_circles(graph: dict[str, dict[str, int]]) -> list[list[str]]:
    """Circles between layer entries (packages), e.g. record → analysis → record."""
    packages: dict[str, dict[str, int]] = {}
    for module, edges in graph.items():
        src = _owner(module)
        for target in edges:
            dst = _owner(target)
            if dst != src:
                packages.setdefault(src, {})[dst] = 0
    return circles(packages)


@pytest.mark.slow
def test_no_import_runs_up_a_layer() -> None:
    problems = layer_violations(import_graph())
    assert not problems, "imports against docs/architecture.md:\n" + "\n".join(problems)


@pytest.mark.slow
def test_no_circles_between_packages_or_modules() -> None:
    graph = import_graph()
    found = package_circles(graph) + circles(graph)
    assert not found, "import circles:\n" + "\n".join(" ↔ ".join(g) for g in found)


@pytest.mark.slow
def test_every_package_has_a_layer() -> None:
    graph = import_graph()
    owners = {_owner(m) for m in graph}
    assert "labkit" in owners and "analysis" in owners
    base_modules = LAYERS[0][1:]
    unplaced = sorted(
        m for m in graph if _owner(m) == "labkit" and m != "labkit" and not _within(m, base_modules)
    )
    assert not unplaced, f"add these to LAYERS in tests/test_layers.py and docs: {unplaced}"


# ------------------------------------------------------------------ the checker checks itself
def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    for directory in {p.parent for p in tmp_path.rglob("*.py")}:
        (directory / "__init__.py").touch()
    return tmp_path


def test_an_upward_import_is_caught_and_type_checking_is_exempt(tmp_path: Path) -> None:
    root = _tree(
        tmp_path,
        {
            "labkit/record/db.py": "from labkit.study.protocol import load\n",
            "labkit/devices/screen.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
            "    from labkit.feedback.views import GuiView\n",
            "labkit/study/protocol.py": "def load():\n    from labkit.sim import x\n",
            "labkit/sim/__init__.py": "x = 1\n",
            "analysis/metrics.py": "import labkit.study.protocol\n",
        },
    )
    problems = layer_violations(import_graph(root))
    assert any(p.startswith("labkit.record.db:1 imports labkit.study.protocol") for p in problems)
    assert any(
        p.startswith("labkit.study.protocol:2 imports labkit.sim: the study layer")
        for p in problems
    )  # below, but forbidden
    assert any(p.startswith("analysis.metrics:1") for p in problems)
    assert not any("labkit.devices.screen" in p for p in problems)


def test_preflight_sits_above_study_and_below_the_cli(tmp_path: Path) -> None:
    root = _tree(
        tmp_path,
        {
            "labkit/study/session.py": "def run():\n    from labkit.preflight.run import run\n",
            "labkit/study/clearance.py": "class PreflightError(Exception): ...\n",
            "labkit/preflight/run.py": "from labkit.study.clearance import PreflightError\n"
            "def run(): ...\n",
            "labkit/cli/session.py": "from labkit.preflight.run import run\n",
            "labkit/bench/loop.py": "from labkit.preflight.run import run\n",
        },
    )
    problems = layer_violations(import_graph(root))
    assert problems == [
        "labkit.study.session:2 imports labkit.preflight.run: labkit.preflight "
        "is not below labkit.study"
    ], problems


def test_a_lazy_circle_is_caught(tmp_path: Path) -> None:
    root = _tree(
        tmp_path,
        {
            "labkit/feedback/channel.py": "def ensure():\n    import labkit.feedback.ar\n",
            "labkit/feedback/ar.py": "from labkit.feedback.channel import ensure\n",
            "labkit/record/export.py": "def f():\n    from analysis.metrics import m\n",
            "analysis/metrics.py": "m = 1\n",
            "analysis/pipeline.py": "from labkit.record.tables import t\n",
            "labkit/record/tables.py": "from labkit.record.export import f\n",
        },
    )
    graph = import_graph(root)
    assert ["labkit.feedback.ar", "labkit.feedback.channel"] in circles(graph)
    assert ["analysis", "labkit.record"] in package_circles(graph)
    assert any(
        "only labkit.design, labkit.bench, labkit.cli may import analysis" in p
        for p in layer_violations(graph)
    )


@pytest.mark.parametrize(
    "text, expected",
    [
        ("from . import sibling\n", "labkit.devices.sibling"),
        ("from .robot import base\n", "labkit.devices.robot.base"),
        ("from ..errors import X\n", "labkit.errors"),
    ],
)
def test_relative_imports_resolve(tmp_path: Path, text: str, expected: str) -> None:
    root = _tree(
        tmp_path,
        {
            "labkit/devices/mod.py": text,
            "labkit/devices/sibling.py": "",
            "labkit/devices/robot/base.py": "",
            "labkit/errors.py": "X = 1\n",
        },
    )
    assert expected in import_graph(root)["labkit.devices.mod"]
