"""A starting protocol for a new study: a bundled (or any) protocol, renamed and annotated.

``labkit protocol new FILE --from NAME`` writes :func:`starting_protocol`'s text. The new file

* names the protocol JSON Schema on its first line, in the form the YAML language server reads
  (``# yaml-language-server: $schema=<uri>``), so an editor with YAML support (VS Code's Red Hat
  YAML extension, Neovim's yamlls, JetBrains) completes and checks every key as it is typed;
* carries the new study's ``id`` and ``name`` in place of the source's;
* has, above each top-level section, the schema's description of that section as a comment, so
  the file explains itself. The source's comments are kept, except its opening block (which
  describes the source, not the new study), and a section that already has a comment right
  above it gets none added.

Only lines are added or replaced: every value is the source's, so the new protocol is as valid
as the one it started from (the command validates the written file and says so).

Examples
--------
>>> text = "# the demo\\nid: demo\\nname: Demo\\nversion: 1\\ncontrol_rate_hz: 1000\\n"
>>> print(starting_protocol(text, new_id="pilot", new_name="Pilot study",
...                         schema_uri="file:///s.json", source="demo",
...                         descriptions={"control_rate_hz": "control-loop rate"}), end="")
# yaml-language-server: $schema=file:///s.json
# A labkit study protocol, started from demo by `labkit protocol new`.
# Check it: labkit protocol validate FILE. The schema above lists every key; docs/guide/designer.md
# explains the sections.
id: pilot
name: Pilot study
version: 1
# control-loop rate
control_rate_hz: 1000
"""

from __future__ import annotations

import json
import re
import textwrap
from collections.abc import Mapping

import yaml

__all__ = ["SCHEMA_DIRECTIVE", "protocol_id_from_stem", "starting_protocol"]

#: The comment by which the YAML language server finds a file's JSON Schema.
SCHEMA_DIRECTIVE = "# yaml-language-server: $schema="
_TOP_LEVEL_KEY = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*):")
_COMMENT_WIDTH = 98


def protocol_id_from_stem(stem: str) -> str:
    """A protocol id (``^[a-z][a-z0-9_-]*$``) from a file name's stem: ``My Study`` → ``my-study``.

    Returns an empty string when nothing usable is left (the caller asks for ``--id``).
    """
    slug = re.sub(r"[^a-z0-9_-]+", "-", stem.lower()).strip("-_")
    return re.sub(r"^[^a-z]+", "", slug)


def starting_protocol(
    source_text: str,
    *,
    new_id: str,
    new_name: str,
    schema_uri: str,
    source: str,
    descriptions: Mapping[str, str],
) -> str:
    """The text of a new protocol: ``source_text`` renamed, pointed at the schema, annotated.

    Parameters
    ----------
    source_text : str
        The YAML of the protocol it starts from.
    new_id, new_name : str
        The new protocol's ``id`` and ``name`` (they replace the source's top-level lines).
    schema_uri : str
        Where the editor finds the protocol JSON Schema (a ``file://`` URI or a URL).
    source : str
        The source's name, for the header comment.
    descriptions : mapping of str to str
        Top-level key → the comment to put above it (the schema's ``description``).
    """
    out = [
        f"{SCHEMA_DIRECTIVE}{schema_uri}",
        f"# A labkit study protocol, started from {source} by `labkit protocol new`.",
        "# Check it: labkit protocol validate FILE. The schema above lists every key; "
        "docs/guide/designer.md",
        "# explains the sections.",
    ]
    lines = source_text.splitlines()
    opening = next((i for i, line in enumerate(lines) if not line.startswith("#")), len(lines))
    previous = ""
    for line in lines[opening:]:
        match = _TOP_LEVEL_KEY.match(line)
        if match:
            key = match.group(1)
            if key == "id":
                line = f"id: {new_id}"
            elif key == "name":
                line = f"name: {_yaml_scalar(new_name)}"
            if key in descriptions and not previous.lstrip().startswith("#"):
                out.extend(
                    textwrap.wrap(
                        descriptions[key],
                        _COMMENT_WIDTH,
                        initial_indent="# ",
                        subsequent_indent="# ",
                    )
                )
        out.append(line)
        previous = line
    return "\n".join(out) + "\n"


def _yaml_scalar(text: str) -> str:
    """``text`` as a YAML plain scalar when that reads back as the same string, else quoted.

    (``yes``, ``1.0`` or ``a: b`` would read back as a bool, a float or a mapping; JSON's
    double-quoted form is valid YAML.)
    """
    try:
        plain = yaml.safe_load(text) == text and "#" not in text
    except yaml.YAMLError:
        plain = False
    return text if plain else json.dumps(text, ensure_ascii=False)
