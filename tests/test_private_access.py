"""No module reaches into another class's private members (docs/architecture.md, "public state").

An AST walk over ``labkit/`` finds every ``x._name`` whose ``x`` is not ``self`` or ``cls``. Such an
access is allowed only inside a class that itself defines ``_name`` (``other._rotation`` in
``Pose.__eq__`` compares two poses); anything else means one class depends on another's
internals, and a change to that class would have to be made twice.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _own_private_names(cls: ast.ClassDef) -> set[str]:
    """The private names a class defines: its methods and what it assigns to ``self``."""
    names = {
        node.name
        for node in cls.body
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef)
    }
    for node in ast.walk(cls):
        targets: list[ast.expr] = []
        if isinstance(node, ast.Assign):
            targets = node.targets
        elif isinstance(node, ast.AnnAssign | ast.AugAssign):
            targets = [node.target]
        for target in targets:
            if isinstance(target, ast.Name):
                names.add(target.id)
            elif (
                isinstance(target, ast.Attribute)
                and isinstance(target.value, ast.Name)
                and target.value.id in ("self", "cls")
            ):
                names.add(target.attr)
    return {name for name in names if name.startswith("_")}


def _foreign_accesses(
    tree: ast.AST, allowed: frozenset[str] = frozenset()
) -> Iterator[ast.Attribute]:
    for node in ast.iter_child_nodes(tree):
        if isinstance(node, ast.ClassDef):
            yield from _foreign_accesses(node, allowed | _own_private_names(node))
            continue
        if (
            isinstance(node, ast.Attribute)
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
            and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))
            and node.attr not in allowed
        ):
            yield node
        yield from _foreign_accesses(node, allowed)


def test_no_class_reads_or_writes_another_classes_private_members() -> None:
    found = [
        f"{path.relative_to(REPO)}:{node.lineno}: {ast.unparse(node)}"
        for path in sorted((REPO / "labkit").rglob("*.py"))
        for node in _foreign_accesses(ast.parse(path.read_text(encoding="utf-8")))
    ]
    assert not found, "private members used from outside their class:\n" + "\n".join(found)


def test_the_check_finds_a_foreign_access_and_allows_a_same_class_one() -> None:
    source = (
        "class A:\n"
        "    def __init__(self):\n"
        "        self._x = 1\n"
        "    def same(self, other):\n"
        "        return other._x\n"
        "class B:\n"
        "    def peek(self, a):\n"
        "        return a._x + a._y\n"
    )
    found = [ast.unparse(node) for node in _foreign_accesses(ast.parse(source))]
    assert found == ["a._x", "a._y"]
