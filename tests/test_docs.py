"""The documentation: the generated CLI page is current, the site builds strictly, the README.

* ``docs/reference/cli.md`` is generated from ``labkit ... --help`` by ``docs/gen_cli.py``;
  a changed command, option or help text fails here until the page is regenerated.
* ``mkdocs build --strict`` (any warning, a broken link or anchor among them, is an error) runs
  when the ``docs`` extra is installed (``pip install -e ".[docs]"``) and skips otherwise; in
  ``.ci/run``, which builds the site strictly before the suite, the test checks that build.
* The README keeps its two set-up commands word for word, the fast subset's command, and links
  only to files that exist.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
#: A site .ci/run built from this tree with ``mkdocs build --strict`` before the suite (only
#: set when that build passed); without it the site test builds one itself.
DOCS_SITE_VAR = "LABKIT_DOCS_SITE"


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return env


def test_cli_reference_is_current() -> None:
    check = subprocess.run(
        [sys.executable, "docs/gen_cli.py", "--check"],
        cwd=ROOT,
        env=_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert check.returncode == 0, (
        "docs/reference/cli.md differs from what `labkit ... --help` prints now: run "
        "`python docs/gen_cli.py` and commit the page.\n"
        + check.stdout[-4000:]
        + check.stderr[-2000:]
    )


def test_cli_reference_covers_every_command() -> None:
    page = (ROOT / "docs" / "reference" / "cli.md").read_text(encoding="utf-8")
    for command in (
        "labkit session run",
        "labkit participant withdraw",
        "labkit bench",
        "labkit import mullen2021",
        "labkit live replay",
        "labkit wristband ping",
    ):
        assert f"`{command}`" in page, command
    # Deterministic: no colour escapes, no trailing spaces, no rich panels.
    assert "\x1b[" not in page
    assert not any(line != line.rstrip() for line in page.splitlines())
    assert "╭" not in page


def test_readme_keeps_its_commands() -> None:
    text = README.read_text(encoding="utf-8")
    for command in (
        "python3 -m venv .venv && . .venv/bin/activate && pip install -e . && labkit demo",
        'python3 -m venv .venv && . .venv/bin/activate && pip install -e ".[test]" '
        "&& python -m pytest",
        'python -m pytest -m "not slow"',
    ):
        assert command in text, command


def test_readme_links_exist() -> None:
    text = README.read_text(encoding="utf-8")
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [link for link in links if "://" not in link]
    assert local, "the README links to the documentation pages"
    missing = [link for link in local if not (ROOT / link).exists()]
    assert not missing, f"README links to files that do not exist: {missing}"


def _have(*modules: str) -> bool:
    return all(importlib.util.find_spec(m) is not None for m in modules)


def _build_strictly(site: Path) -> None:
    """``mkdocs build --strict`` of this tree into ``site``; fails the test on any warning."""
    env = _env()
    env["NO_MKDOCS_2_WARNING"] = "1"
    build = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(site)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert build.returncode == 0, (
        "`mkdocs build --strict` failed (a warning is an error):\n" + build.stderr[-6000:]
    )


@pytest.mark.slow
@pytest.mark.skipif(
    not _have("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers"),
    reason='the docs extra is not installed: pip install -e ".[docs]"',
)
def test_site_builds_strictly(tmp_path: Path) -> None:
    built = os.environ.get(DOCS_SITE_VAR)
    if built:
        # .ci/run built this tree's site with `mkdocs build --strict` just before the suite
        # and names it here only if the build passed: its pages are checked, not built again.
        site = Path(built)
        assert (site / "index.html").is_file(), f"{DOCS_SITE_VAR}={built} holds no site"
    else:
        site = tmp_path / "site"
        _build_strictly(site)
    for page in (
        "index.html",
        "guide/experimenter/index.html",
        "reference/cli/index.html",
        "reference/api/record/index.html",
        "measurements/index.html",
    ):
        assert (site / page).is_file(), page
    api = (site / "reference/api/autonomy/index.html").read_text(encoding="utf-8")
    # Rendered from its module, whatever the module is called.
    assert re.search(r'id="labkit\.autonomy\.[\w.]*SharedAutonomy"', api)
    assert ":class:`" not in api and ":math:`" not in api


DOCS_EXTRA = 'the docs extra is not installed: pip install -e ".[docs]"'


def _griffe_rst():  # docs/griffe_rst.py, which imports griffe (the docs extra)
    pytest.importorskip("griffe", reason=DOCS_EXTRA)
    spec = importlib.util.spec_from_file_location("griffe_rst", ROOT / "docs" / "griffe_rst.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_docstring_rest_becomes_markdown() -> None:
    rewrite = _griffe_rst().rewrite
    text = rewrite(
        "See :class:`~labkit.autonomy.SharedAutonomy` and :func:`labkit.record.open_study`;\n"
        ":math:`\\beta \\ge 0`.\n"
        "\n"
        ".. math::\n"
        "\n"
        "    b'(g) \\propto b(g)\n"
        "\n"
        "===== =========\n"
        "key   meaning\n"
        "===== =========\n"
        "a     the first\n"
        "      continued\n"
        "b|c   the second\n"
        "===== =========\n"
        "\n"
        ">>> [1, 2]\n"
        "[1, 2]\n"
        "\n"
        "Parameters\n"
        "----------\n"
        "x : :class:`numpy.ndarray`\n"
        "    The input.\n"
        "\n"
        "The prose after the parameters.\n"
    )
    assert "`SharedAutonomy`" in text and "`labkit.record.open_study`" in text
    assert "\\(\\beta \\ge 0\\)" in text
    assert "\\[\nb'(g) \\propto b(g)\n\\]" in text
    assert "| key | meaning |" in text and "| a | the first continued |" in text
    assert "| b\\|c | the second |" in text
    assert "```pycon\n>>> [1, 2]\n[1, 2]\n```" in text
    assert "x : numpy.ndarray\n" in text
    assert "Notes\n-----\nThe prose after the parameters." in text
    assert ":class:" not in text and ":math:" not in text and ".. math::" not in text


def test_doctests_inside_examples_are_left_to_the_parser() -> None:
    rewrite = _griffe_rst().rewrite
    text = "Examples\n--------\n>>> 1 + 1\n2\n"
    assert rewrite(text) == text
