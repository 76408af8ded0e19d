"""The bundled data files have one source each, and labkit finds them however it was installed.

The sources are the top-level ``protocols/*.yaml``, ``data_schema/*.json``,
``firmware/patterns.json`` and the committed fits, ``docs/design/*-fit/params.yaml``
(:mod:`labkit.bundled`). In this checkout (the test suite runs from an
editable install) labkit must read those very files; nothing under ``labkit/`` may be a copy of
one; and the build (``setup.py``) must put every one of them, byte for byte, into a wheel, where
an installed labkit finds them without the checkout. The ``slow`` tests build real wheels from a
copy of the checkout and install them into fresh venvs, as pip does it: ``pip wheel`` (the
wheel ``pip install .`` installs), a wheel built from the sdist (as ``python -m build`` makes it)
and ``pip install -e`` (lenient and strict). pip's build isolation fetches the build
requirements (``[build-system] requires``) from the package index, as ``pip install -e .`` does.
"""

from __future__ import annotations

import hashlib
import json
import os
import runpy
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

import labkit
from labkit import bundled
from labkit.channels import CHANNELS, schema_bytes
from labkit.devices.wristband_patterns import PatternTable
from labkit.protocol.model import bundled_protocol, bundled_protocol_names

REPO = Path(__file__).resolve().parents[1]

#: Run by the interpreter of a fresh venv: where labkit is, where its data root is, and every
#: bundled file as labkit's own readers see it (relative path → sha256 of its bytes).
CHECK_SCRIPT = """
import hashlib, json, sys
import labkit
from labkit import bundled
from labkit.devices.wristband_patterns import PatternTable
from labkit.channels import CHANNELS, schema_bytes
from labkit.protocol.model import bundled_protocol, bundled_protocol_names, load_protocol

root = bundled.data_root()
seen = {}
def note(path, data):
    seen[path.relative_to(root).as_posix()] = hashlib.sha256(data).hexdigest()
for name in bundled_protocol_names():
    path = bundled_protocol(name)
    note(path, path.read_bytes())
    load_protocol(path)  # parses and validates against data_schema/protocol.schema.json
note(bundled.schema_file("protocol.schema"), bundled.schema_file("protocol.schema").read_bytes())
for channel in CHANNELS.values():
    note(bundled.schema_file(channel.schema_name), schema_bytes(channel.schema_name))
for protocol_id in bundled.FITS:
    path = bundled.fitted_params_file(protocol_id)
    note(path, path.read_bytes())
table = PatternTable.load()
note(bundled.pattern_table_file(), bundled.pattern_table_file().read_bytes())
listed = sorted(p.relative_to(root).as_posix() for p in bundled.bundled_files())
print(json.dumps({"labkit": labkit.__file__, "root": str(root), "seen": seen,
                  "listed": listed, "crc": table.crc_hex}))
"""


def source_digests() -> dict[str, str]:
    """Relative path → sha256 of every top-level data file that :data:`bundled.SOURCES` names."""
    return {
        p.relative_to(REPO).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in bundled.bundled_files(REPO)
    }


def test_sources_are_the_four_kinds_labkit_reads() -> None:
    # Everything SOURCES bundles is read by one of the loaders, and every loader's file is
    # bundled: no stray data in the wheel, none missing from it.
    read = {f"protocols/{name}.yaml" for name in bundled_protocol_names()}
    read |= {f"data_schema/{c.schema_name}.json" for c in CHANNELS.values()}
    read |= {"data_schema/protocol.schema.json", "firmware/patterns.json"}
    read |= set(bundled.FITS.values())
    assert set(source_digests()) == read
    assert set(bundled.FITS) <= set(bundled_protocol_names())  # each fit is of a bundled one
    assert {
        "protocols/mullen2021.yaml",
        "protocols/demo-quick.yaml",
        "protocols/mullen2021-original.yaml",
    } <= read


@pytest.mark.skipif(
    Path(labkit.__file__).resolve().parents[1] != REPO,
    reason="labkit is not imported from this checkout",
)
def test_a_checkout_reads_the_top_level_files_themselves() -> None:
    assert bundled.data_root() == REPO
    assert bundled.protocols_dir() == REPO / "protocols"
    assert bundled_protocol("mullen2021") == REPO / "protocols" / "mullen2021.yaml"
    for c in CHANNELS.values():
        path = REPO / "data_schema" / f"{c.schema_name}.json"
        assert bundled.schema_file(c.schema_name) == path
        assert schema_bytes(c.schema_name) == path.read_bytes()
    assert bundled.pattern_table_file() == REPO / "firmware" / "patterns.json"
    fit = REPO / "docs" / "design" / "mullen2021-fit" / "params.yaml"
    assert bundled.fitted_params_file("mullen2021-original") == fit
    assert bundled.fitted_params_file("mullen2021") is None  # no fit of labkit's robot
    assert PatternTable.load().source == str(REPO / "firmware" / "patterns.json")
    assert [p.relative_to(REPO).as_posix() for p in bundled.bundled_files()] == sorted(
        source_digests()
    )


def test_no_copy_of_a_data_file_inside_the_packages() -> None:
    digests = set(source_digests().values())
    names = {Path(rel).name for rel in source_digests()} | {"wristband_patterns.json"}
    copies = [
        p.relative_to(REPO).as_posix()
        for top in ("labkit", "analysis")
        for p in (REPO / top).rglob("*")
        if p.is_file()
        and "__pycache__" not in p.parts
        and (p.name in names or hashlib.sha256(p.read_bytes()).hexdigest() in digests)
    ]
    assert copies == [], "the one source of these is the top-level folder (labkit/bundled.py)"


def test_data_files_are_real_files_with_lf_line_ends() -> None:
    # A symlink is a text file holding a path on a Windows checkout; CRLF would change the
    # hashed bytes. .gitattributes pins LF for these paths.
    for path in bundled.bundled_files(REPO):
        assert not path.is_symlink(), path
        assert b"\r\n" not in path.read_bytes(), path
    attributes = subprocess.run(
        ["git", "-C", str(REPO), "check-attr", "eol", "--", *source_digests()],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.splitlines()
    assert attributes and all(line.endswith(": eol: lf") for line in attributes), attributes


def test_setup_bundles_what_the_loader_declares() -> None:
    setup = runpy.run_path(str(REPO / "setup.py"), run_name="labkit_setup")
    assert setup["bundled_sources"]() == sorted(source_digests())
    assert setup["declared"]("SOURCES", tuple) == bundled.SOURCES
    assert setup["declared"]("INSTALLED_DIR", str) == bundled.INSTALLED_DIR


def test_an_installation_without_its_data_is_one_clear_error(tmp_path: Path) -> None:
    package = tmp_path / "labkit"
    package.mkdir()
    for name in ("__init__.py", "errors.py", "bundled.py"):
        shutil.copy(REPO / "labkit" / name, package / name)
    script = (
        "from labkit import bundled\n"
        "try:\n    bundled.schema_file('labkit.Belief')\n"
        "except bundled.BundledDataError as e:\n    print(e)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", script],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "PYTHONPATH": str(tmp_path)},
    )
    assert "labkit's data files" in out.stdout and "reinstall labkit" in out.stdout, out


# --------------------------------------------------------------------------- real builds
def copy_checkout(dest: Path) -> Path:
    """The checkout's tracked and new (not ignored) files, copied to ``dest``."""
    listed = subprocess.run(
        ["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        capture_output=True,
        check=True,
    ).stdout
    for rel in sorted(set(listed.decode().split("\0")) - {""}):
        source = REPO / rel
        if source.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, dest / rel)
    return dest


def fresh_venv(path: Path) -> Path:
    """A venv without pip; returns its interpreter."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(path)], check=True)
    return path / "bin" / "python"


def pip_install(python: Path, *what: str) -> None:
    """This environment's pip installs ``what`` (no dependencies) into ``python``'s venv."""
    subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps", *what],
        check=True,
    )


def check_installed(python: Path, cwd: Path) -> dict:
    """Run :data:`CHECK_SCRIPT` in ``python``'s venv, whose labkit is its own, with this
    environment's third-party packages added after it (a .pth line, so that none of this
    environment's own .pth files, among them its editable labkit's finder, is run)."""
    purelib = Path(
        subprocess.run(
            [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    )
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (purelib / "zz_test_dependencies.pth").write_text("\n".join(sorted(ours)) + "\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run(
        [str(python), "-c", CHECK_SCRIPT], cwd=cwd, env=env, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.splitlines()[-1])


def build_wheel(source: Path, out: Path) -> Path:
    """``pip wheel SOURCE``: the wheel that ``pip install SOURCE`` builds and installs."""
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(out), str(source)],
        check=True,
    )
    [wheel] = out.glob("labkit-*.whl")
    return wheel


def assert_wheel_carries_the_sources(wheel: Path) -> None:
    prefix = f"labkit/{bundled.INSTALLED_DIR}/"
    with zipfile.ZipFile(wheel) as z:
        carried = {
            name.removeprefix(prefix): hashlib.sha256(z.read(name)).hexdigest()
            for name in z.namelist()
            if name.startswith(prefix)
        }
        names = z.namelist()
    assert carried == source_digests()
    assert not [
        n
        for n in names
        if n.startswith(("labkit/protocols/", "labkit/protocol/schemas/"))
        or n.endswith("wristband_patterns.json")
    ]


@pytest.mark.slow
@pytest.mark.parametrize("route", ["tree", "sdist"])
def test_a_wheel_carries_every_data_file_and_its_labkit_finds_them(
    tmp_path: Path, route: str
) -> None:
    source = copy_checkout(tmp_path / "src")
    if route == "sdist":  # as `python -m build` does: the sdist, then the wheel from it
        out = subprocess.run(
            [
                sys.executable,
                "-c",
                "import sys; from setuptools import build_meta as b; "
                "print(b.build_sdist(sys.argv[1]))",
                str(tmp_path / "sdist"),
            ],
            cwd=source,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.splitlines()[-1]
        with tarfile.open(tmp_path / "sdist" / out) as tar:
            top = out.removesuffix(".tar.gz")
            members = {m.name.removeprefix(f"{top}/") for m in tar.getmembers()}
            assert set(source_digests()) | {"setup.py"} <= members
            tar.extractall(tmp_path / "unpacked", filter="data")
        source = tmp_path / "unpacked" / top
    wheel = build_wheel(source, tmp_path / "wheel")
    assert_wheel_carries_the_sources(wheel)

    python = fresh_venv(tmp_path / "venv")
    pip_install(python, str(wheel))
    shutil.rmtree(tmp_path / "src")  # the installed labkit needs no checkout
    found = check_installed(python, tmp_path)
    site = Path(found["labkit"]).parent
    assert site.parent.name == "site-packages" and str(tmp_path / "venv") in found["labkit"]
    assert found["root"] == str(site / bundled.INSTALLED_DIR)
    assert found["seen"] == source_digests() and found["listed"] == sorted(source_digests())
    assert found["crc"] == PatternTable.load().crc_hex


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["lenient", "strict"])
def test_an_editable_install_reads_the_checkouts_top_level_files(tmp_path: Path, mode: str) -> None:
    source = copy_checkout(tmp_path / "src")
    python = fresh_venv(tmp_path / "venv")
    pip_install(python, "--config-settings", f"editable_mode={mode}", "-e", str(source))
    site = python.parents[1] / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
    assert not [
        p
        for p in (site / "site-packages").rglob("*")  # no copy of the data
        if p.name.endswith((".yaml", "patterns.json")) or p.name in {"data_schema"}
    ]

    found = check_installed(python, tmp_path)
    assert found["seen"] == source_digests() and found["listed"] == sorted(source_digests())
    if mode == "lenient":
        assert found["labkit"] == str(source / "labkit" / "__init__.py")
        assert found["root"] == str(source)
    else:  # a link tree in the checkout's build/ (symlinks, or hard links in _data/)
        assert found["labkit"].startswith(str(source / "build"))
    for rel in found["seen"]:  # the files read are the checkout's own
        assert (Path(found["root"]) / rel).resolve().samefile(source / rel)

    # One source: an edit of the top-level file is what the installed labkit reads next.
    edited = source / "protocols" / "demo-quick.yaml"
    edited.write_bytes(edited.read_bytes() + b"# edited\n")
    again = check_installed(python, tmp_path)
    assert (
        again["seen"]["protocols/demo-quick.yaml"]
        == hashlib.sha256(edited.read_bytes()).hexdigest()
    )
