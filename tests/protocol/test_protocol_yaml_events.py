"""A protocol is read from libyaml's events (C) where PyYAML has libyaml, and what is read —
the values and each value's line — is what PyYAML's own Python loader reads."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from labkit.protocol import schema

REPO = Path(__file__).resolve().parents[2]
BUNDLED = sorted((REPO / "protocols").glob("*.yaml"))


def _python_lines(node: yaml.Node, path: tuple = (), out: dict | None = None) -> dict:
    """Each path's line (1-based) as :class:`schema._Marked` records it, from PyYAML's Python
    composer: a mapping key's own line for its path, an item's line for a list item."""
    out = {} if out is None else out
    out[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            _python_lines(value_node, (*path, key_node.value), out)
            out[(*path, key_node.value)] = key_node.start_mark.line + 1
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _python_lines(item, (*path, i), out)
    return out


def test_libyaml_parses_where_pyyaml_has_it() -> None:
    if not yaml.__with_libyaml__:
        pytest.skip("this PyYAML was built without libyaml: protocols are read in Python")
    from yaml.cyaml import CParser

    assert issubclass(schema._BoundedLoader, CParser)
    # PyYAML's Python composer, whose depth and alias bounds labkit adds, composes the nodes
    assert schema._BoundedLoader.compose_node is not CParser.__dict__.get("compose_node")
    assert schema._BoundedLoader.__mro__[1] is yaml.composer.Composer


@pytest.mark.parametrize("protocol", BUNDLED, ids=lambda p: p.stem)
def test_every_bundled_protocol_reads_as_pyyamls_python_loader_reads_it(protocol: Path) -> None:
    text = protocol.read_text(encoding="utf-8")
    data, marked = schema._parse(text, protocol.name)
    assert marked.problems == []
    assert data == yaml.load(text, Loader=yaml.SafeLoader)
    assert marked.lines == _python_lines(yaml.compose(text, Loader=yaml.SafeLoader))


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ("id: x\nconditions: [a, b\n", 3),  # an unclosed flow list: found at the end
        ("id: x\n  nested: 1\n", 2),  # a mapping value where none may start
        ("id: x\n\tgoals: 1\n", 2),  # a tab where indentation is expected
    ],
)
def test_a_syntax_error_names_the_line_pyyamls_python_parser_names(text: str, line: int) -> None:
    with pytest.raises(yaml.YAMLError) as python_error:
        yaml.load(text, Loader=yaml.SafeLoader)
    assert python_error.value.problem_mark.line + 1 == line  # type: ignore[attr-defined]
    _, marked = schema._parse(text, "p.yaml")
    [problem] = marked.problems
    assert (problem.line, problem.expected) == (line, "valid YAML")
    assert "not valid YAML" in problem.message


def test_nesting_past_libyamls_own_bound_is_refused_as_too_deep() -> None:
    # 2,000 levels: libyaml's scanner stops at 1,000 before the composer reaches 32
    _, marked = schema._parse("id: " + "[" * 2000 + "]" * 2000 + "\n", "deep.yaml")
    [problem] = marked.problems
    assert problem.found == f"nesting deeper than {schema.MAX_YAML_DEPTH} levels"
    assert "refused before it is read" in problem.message
