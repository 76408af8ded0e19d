"""labkit's one build step beyond pyproject.toml: the wheel carries the top-level data files.

The protocols (``protocols/*.yaml``), the JSON Schemas (``data_schema/*.json``), the
wristband's pattern table (``firmware/patterns.json``) and the committed fits of the simulated
participant (``docs/design/*-fit/params.yaml``) live once, in the project's top-level folders.
``build_py`` copies each into the wheel under ``labkit/_data/`` at the same relative path,
where :func:`labkit.bundled.data_root` finds them after ``pip install .``; an editable install
copies nothing and labkit reads the top-level files themselves. Why this mechanism rather than
copies in the package, symlinks or a package-dir mapping: ``labkit/bundled.py``.

Which files, and the folder in the wheel, are declared once, in ``labkit/bundled.py``
(``SOURCES``, ``INSTALLED_DIR``); they are read from its text here, not imported, because the
build must not need labkit's dependencies. The sdist gets the same files through
``get_source_files``, so a wheel built from it carries them too.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path
from typing import TypeVar

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
LOADER = Path("labkit") / "bundled.py"
T = TypeVar("T")


def declared(name: str, kind: type[T]) -> T:
    """The literal value of the module-level constant ``name`` in ``labkit/bundled.py``."""
    tree = ast.parse((HERE / LOADER).read_text("utf-8"), str(LOADER))
    for node in tree.body:
        if isinstance(node, ast.Assign):
            targets, value = node.targets, node.value
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            targets, value = [node.target], node.value
        else:
            continue
        if any(isinstance(t, ast.Name) and t.id == name for t in targets):
            found = ast.literal_eval(value)
            if not isinstance(found, kind):
                raise RuntimeError(f"{LOADER}: {name} is not a {kind.__name__} literal")
            return found
    raise RuntimeError(f"{LOADER} declares no {name}")


def bundled_sources() -> list[str]:
    """The top-level data files to bundle, relative to the project (posix paths, sorted)."""
    patterns = declared("SOURCES", tuple)
    found = {
        path.relative_to(HERE).as_posix()
        for pattern in patterns
        for path in HERE.glob(pattern)
        if path.is_file()
    }
    if not found:
        raise RuntimeError(f"none of {patterns} exists under {HERE}; the data files are missing")
    return sorted(found)


class BuildPyWithData(build_py):
    """``build_py`` that also puts the top-level data files into the package's ``_data/``."""

    def _data_mapping(self) -> dict[str, str]:
        """Output path in the build tree → source file, for every bundled data file."""
        target = os.path.join(self.build_lib, "labkit", declared("INSTALLED_DIR", str))
        return {
            os.path.join(target, *source.split("/")): str(HERE / source)
            for source in bundled_sources()
        }

    def run(self) -> None:
        super().run()
        if self.editable_mode:  # the editable install reads the top-level files themselves
            return
        for target, source in self._data_mapping().items():
            self.mkpath(os.path.dirname(target))
            self.copy_file(source, target)

    def get_output_mapping(self) -> dict[str, str]:
        # A strict editable install links every output of this mapping to its source.
        return {**super().get_output_mapping(), **self._data_mapping()}

    def get_outputs(self, include_bytecode: bool = True) -> list[str]:
        outputs = list(super().get_outputs(include_bytecode))
        extra = [target for target in self._data_mapping() if target not in outputs]
        return [*outputs, *extra]

    def get_source_files(self) -> list[str]:
        return [*super().get_source_files(), *bundled_sources()]


if __name__ == "__main__":  # as setuptools runs it; tests read the helpers above
    setup(cmdclass={"build_py": BuildPyWithData})
