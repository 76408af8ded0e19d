"""A Griffe extension for the API reference: labkit's docstrings are NumPy style with reST roles.

mkdocstrings parses the NumPy sections but not reST's inline roles and directives, which would
show as literal ``:func:`x``` text. Before a docstring is parsed this rewrites

* ``:func:`x```, ``:class:`~a.b.C``` and the other Python roles to a code span (``~`` keeps
  the last name, as Sphinx does);
* ``:math:`x``` to inline arithmatex ``\\(x\\)``, and a ``.. math::`` block to ``\\[ … \\]``;
* a doctest (``>>>`` lines and their output) outside an ``Examples`` section to a fenced
  ``pycon`` block, so its brackets are not read as Markdown links (inside ``Examples`` the
  NumPy parser already does this);
* a reST simple table (columns marked by ``===`` borders) to a Markdown table;
* a paragraph of prose after a ``Parameters`` section's last entry (a line that is no
  parameter name, after a blank line) to a ``Notes`` section, which NumPy style has for it:
  the parser would read its first word as a parameter.

For a package it also lists the package's public names (its ``__all__``) with the module that
documents each one, and drops the re-exports from the package's own members, since each
submodule is rendered in full below it (``show_submodules``): one entry per object, and a page
that names only the package keeps building when a module is renamed or split. labkit's
packages export lazily (``labkit._lazy``), so their names' sources are read from the imported
package's ``_SOURCES`` (or ``_WHERE``) mapping when Griffe sees no import.

It is loaded by ``mkdocs.yml`` (``extensions: [docs/griffe_rst.py]``) and changes nothing in
the package.
"""

from __future__ import annotations

import importlib
import re
from typing import Any

import griffe

_ROLE = re.compile(r":(?:py:)?(?:func|class|meth|attr|mod|data|exc|obj|const):`([^`]+)`")
_MATH_ROLE = re.compile(r":math:`([^`]+)`")


def _role(match: re.Match[str]) -> str:
    target = match.group(1).strip()
    if target.startswith("~"):
        target = target[1:].rsplit(".", 1)[-1]
    return f"`{target}`"


def _math_blocks(text: str) -> str:
    """``.. math::`` and its indented body become a display-math block."""
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        stripped = line.lstrip()
        if stripped.startswith(".. math::"):
            indent = line[: len(line) - len(stripped)]
            body: list[str] = []
            first = stripped[len(".. math::") :].strip()
            if first:
                body.append(first)
            i += 1
            while i < len(lines) and (
                not lines[i].strip() or len(lines[i]) - len(lines[i].lstrip()) > len(indent)
            ):
                body.append(lines[i].strip())
                i += 1
            while body and not body[-1]:
                body.pop()
            out.append(f"{indent}\\[")
            out.extend(f"{indent}{b}" for b in body if b)
            out.append(f"{indent}\\]")
            out.append("")
            continue
        out.append(line)
        i += 1
    return "\n".join(out)


def _is_heading(lines: list[str], i: int) -> bool:
    """Line ``i`` is a NumPy section title (underlined by dashes on the next line)."""
    return (
        i + 1 < len(lines)
        and bool(lines[i].strip())
        and re.fullmatch(r"\s*-{3,}\s*", lines[i + 1]) is not None
    )


def _fence_doctests(text: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    section = ""
    i = 0
    while i < len(lines):
        if _is_heading(lines, i):
            section = lines[i].strip()
        stripped = lines[i].lstrip()
        if stripped.startswith(">>>") and section != "Examples":
            indent = lines[i][: len(lines[i]) - len(stripped)]
            out.append(f"{indent}```pycon")
            while i < len(lines) and lines[i].strip():
                out.append(lines[i])
                i += 1
            out.append(f"{indent}```")
            continue
        out.append(lines[i])
        i += 1
    return "\n".join(out)


_BORDER = re.compile(r"\s*=+( +=+)+\s*")


def _cells(line: str, starts: list[int]) -> list[str]:
    """``line`` cut at the columns' starts; a cut inside a word moves to the next space."""
    cells: list[str] = []
    pos = 0
    for start in starts[1:]:
        cut = max(start, pos)
        if 0 < cut < len(line) and line[cut - 1] != " " and line[cut] != " ":
            space = re.search(r" +", line[cut:])
            cut = cut + space.start() if space else len(line)
        cells.append(line[pos:cut].strip())
        pos = cut
    cells.append(line[pos:].strip())
    return cells


def _table(rows: list[list[str]], header: list[str] | None, indent: str) -> list[str]:
    width = len(rows[0]) if rows else len(header or [])
    head = header or [""] * width

    def row(cells: list[str]) -> str:
        return indent + "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

    return ["", row(head), indent + "|" + "---|" * width, *(row(r) for r in rows), ""]


def _simple_tables(text: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        if not _BORDER.fullmatch(lines[i]):
            out.append(lines[i])
            i += 1
            continue
        border = lines[i]
        indent = border[: len(border) - len(border.lstrip())]
        starts = [m.start() for m in re.finditer(r"=+", border)]
        # The table runs to the last border before a blank line (or the end).
        end = i + 1
        borders = [i]
        while end < len(lines) and lines[end].strip():
            if _BORDER.fullmatch(lines[end]):
                borders.append(end)
            end += 1
        if len(borders) < 2:
            out.append(lines[i])
            i += 1
            continue
        header: list[str] | None = None
        body_from = borders[0] + 1
        if len(borders) >= 3:
            header = _cells(" ".join(lines[borders[0] + 1 : borders[1]]), starts)
            body_from = borders[1] + 1
        rows: list[list[str]] = []
        for line in lines[body_from : borders[-1]]:
            if _BORDER.fullmatch(line):
                continue
            cells = _cells(line, starts)
            if rows and not cells[0]:
                rows[-1] = [f"{a} {b}".strip() for a, b in zip(rows[-1], cells, strict=True)]
            else:
                rows.append(cells)
        out.extend(_table(rows, header, indent))
        i = borders[-1] + 1
    return "\n".join(out)


_PARAM_LINE = re.compile(r"\*{0,2}\w+(\s*,\s*\*{0,2}\w+)*\s*(:.*)?")
_PARAM_SECTIONS = ("Parameters", "Other Parameters", "Attributes")


def _prose_after_parameters(text: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    section = ""
    for i, line in enumerate(lines):
        if _is_heading(lines, i):
            section = line.strip()
        elif (
            section in _PARAM_SECTIONS
            and i > 0
            and not lines[i - 1].strip()
            and line.strip()
            and line == line.lstrip()
            and not _PARAM_LINE.fullmatch(line.strip())
            and not re.fullmatch(r"-{3,}", line.strip())
        ):
            out.extend(["Notes", "-----"])
            section = "Notes"
        out.append(line)
    return "\n".join(out)


_TYPED_SECTIONS = (*_PARAM_SECTIONS, "Returns", "Yields", "Receives", "Raises", "Warns")


def _bare_roles_in_types(text: str) -> str:
    """In a section's entry lines (``name : type``) a role becomes its bare target.

    mkdocstrings shows a type as code already; a code span inside it would show its backticks.
    """
    lines = text.split("\n")
    section = ""
    for i, line in enumerate(lines):
        if _is_heading(lines, i):
            section = line.strip()
        elif section in _TYPED_SECTIONS and line.strip() and line == line.lstrip():
            lines[i] = _ROLE.sub(lambda m: _role(m).strip("`"), line)
    return "\n".join(lines)


def rewrite(text: str) -> str:
    """The docstring ``text`` with its reST roles and math in mkdocstrings' Markdown."""
    text = _prose_after_parameters(_fence_doctests(_simple_tables(_math_blocks(text))))
    text = _bare_roles_in_types(text)
    text = _MATH_ROLE.sub(lambda m: f"\\({m.group(1)}\\)", text)
    return _ROLE.sub(_role, text)


class RestRoles(griffe.Extension):
    """Rewrite every docstring as it is loaded (before mkdocstrings parses it)."""

    def on_instance(self, *, obj: griffe.Object, **kwargs: Any) -> None:
        if obj.docstring is not None:
            obj.docstring.value = rewrite(obj.docstring.value)


def _private(path: str) -> bool:
    return any(part.startswith("_") for part in path.split("."))


def _public_sources(pkg: griffe.Module) -> dict[str, str]:
    """Each name of the package's ``__all__`` → the module that defines it."""
    try:
        live = importlib.import_module(pkg.path)
    except Exception:  # a package that cannot be imported here is documented from its source
        live = None
    names = [str(n) for n in (pkg.exports or getattr(live, "__all__", None) or [])]
    lazy: dict[str, str] = {}
    for attr in ("_SOURCES", "_WHERE"):
        mapping = getattr(live, attr, None)
        if isinstance(mapping, dict):
            lazy = {str(k): str(v) for k, v in mapping.items()}
            break
    sources: dict[str, str] = {}
    for name in names:
        member = pkg.members.get(name)
        if member is not None and member.is_alias:
            sources[name] = member.target_path.rsplit(".", 1)[0]
        elif name in lazy:
            sources[name] = lazy[name]
        elif member is not None:
            sources[name] = pkg.path
    return sources


class PublicNames(griffe.Extension):
    """A package's public names in its docstring; its re-exports not repeated as members."""

    def on_module(self, *, mod: griffe.Module, **kwargs: Any) -> None:
        if mod.is_init_module:
            self._list_names(mod)

    def _list_names(self, pkg: griffe.Module) -> None:
        sources = _public_sources(pkg)
        if not sources:
            return
        shown: dict[str, str] = {}
        for name, source in sources.items():
            member = pkg.members.get(name)
            inside = source.startswith(pkg.path + ".") and not _private(source)
            if inside:
                # Rendered with its own module below; one entry per object.
                if member is not None and member.is_alias:
                    pkg.del_member(name)
                shown[name] = source
            else:
                # Defined in the package itself, a private module or another package:
                # rendered here, as a member of the package.
                if member is None:
                    pkg.set_member(name, griffe.Alias(name, f"{source}.{name}", parent=pkg))
                shown[name] = pkg.path
        rows = "\n".join(f"| `{name}` | `{where}` |" for name, where in sorted(shown.items()))
        table = (
            f"**Public names** (`from {pkg.path} import NAME`):\n\n"
            f"| name | documented in |\n|---|---|\n{rows}\n"
        )
        if pkg.docstring is None:
            pkg.docstring = griffe.Docstring(table, parent=pkg)
        else:
            pkg.docstring.value = pkg.docstring.value.rstrip() + "\n\n" + table
