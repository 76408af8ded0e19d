"""A command loads a heavy library only when it uses it (issue 23: start-up CPU).

Every ``labkit`` command is a new process, and the suite starts hundreds; each heavy library
(numba, scipy's spatial and stats, pandas, matplotlib, SQLAlchemy, Alembic, ...; see
:data:`labkit.bench.startup.HEAVY`) costs a tenth of a second or more of CPU to import. These
tests import a command's modules, and run the cheap commands, in a fresh interpreter and check
which heavy libraries ended up in ``sys.modules``: they assert on modules, never on time
(``labkit bench startup`` prints the seconds).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from labkit.bench.startup import HEAVY, Fresh, heavy_in, run_fresh

#: Module → the heavy libraries importing it may load. The command line itself and every
#: command module load none: each command imports what it needs when it runs.
MODULES: dict[str, tuple[str, ...]] = {
    "labkit.cli": (),
    "labkit.protocol.model": (),
    "labkit.autonomy": (),  # the kernel compiles, and imports numba, on its first call
    "labkit.devices.distractor.game": (),
    "labkit.study.trial_loop": (),
    "labkit.live.server": (),
    "labkit.record.study_folder": ("sqlalchemy",),
    "labkit.study.enrolment": ("sqlalchemy",),
    "labkit.study.status": ("sqlalchemy",),
    "labkit.record.audit": ("sqlalchemy",),
    "labkit.study.session": ("sqlalchemy",),
    "labkit.study.simulated_session": ("sqlalchemy",),
    "labkit.preflight.run": ("sqlalchemy",),
    "labkit.record.export": ("sqlalchemy", "pandas"),
}


def loaded_by(code: str) -> list[str]:
    """The modules in ``sys.modules`` after running ``code`` in a fresh interpreter."""
    code = f"import json, sys\n{code}\nprint(json.dumps(list(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def loaded_by_import(module: str) -> list[str]:
    """The modules in ``sys.modules`` after ``import module`` in a fresh interpreter."""
    return loaded_by(f"import {module}")


@pytest.mark.parametrize("module", sorted(MODULES))
def test_importing_a_command_module_loads_only_the_libraries_it_needs(module: str) -> None:
    unwanted = set(heavy_in(loaded_by_import(module))) - set(MODULES[module])
    assert not unwanted, f"import {module} loads {sorted(unwanted)}; import them where used"


@pytest.fixture(scope="module")
def init(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Fresh]:
    """``labkit study init`` of a demo-quick study, in a fresh process: the folder and the run."""
    folder = tmp_path_factory.mktemp("startup") / "study"
    made = run_fresh(["study", "init", str(folder), "--protocol", "demo-quick"])
    assert made.exit_code == 0, "labkit study init failed"
    return folder, made


@pytest.fixture(scope="module")
def study(init: tuple[Path, Fresh]) -> Path:
    return init[0]


def test_study_init_loads_alembic_to_migrate_the_new_database_and_nothing_heavier(
    init: tuple[Path, Fresh],
) -> None:
    assert set(heavy_in(init[1].modules)) == {"sqlalchemy", "alembic"}


#: Commands that run no trial, and the heavy libraries each may load.
NO_TRIAL: dict[str, tuple[list[str], tuple[str, ...]]] = {
    "participant add": (["participant", "add", "{study}", "P01", "--consent"], ("sqlalchemy",)),
    "session status": (["session", "status", "{study}"], ("sqlalchemy",)),
    "audit": (["audit", "{study}"], ("sqlalchemy",)),
    "protocol validate": (["protocol", "validate", "demo-quick"], ()),
}


@pytest.mark.parametrize("command", sorted(NO_TRIAL))
def test_a_command_that_runs_no_trial_loads_only_what_it_uses(study: Path, command: str) -> None:
    template, allowed = NO_TRIAL[command]
    ran = run_fresh([part.format(study=study) for part in template])
    assert ran.exit_code == 0, f"labkit {command} failed"
    unwanted = set(heavy_in(ran.modules)) - set(allowed)
    assert not unwanted, f"labkit {command} loads {sorted(unwanted)}"


def test_a_simulated_session_loads_numba_but_no_analysis_library(study: Path) -> None:
    assert run_fresh(["participant", "add", str(study), "P02", "--consent"]).exit_code == 0
    ran = run_fresh(["session", "run", str(study), "P02", "--participant", "sim", "-y"])
    assert ran.exit_code == 0 and "numba" in ran.modules  # its trials ran, compiled
    unwanted = set(heavy_in(ran.modules)) - {"sqlalchemy", "numba"}
    assert not unwanted, f"a simulated session loads {sorted(unwanted)}"


def test_the_screens_process_draws_its_game_without_numba() -> None:
    # The distractor screen's process draws the game as it starts; loading numba's compiled
    # kernels there for the path's sines cost 0.8 s of CPU in every session's screen.
    drawn = loaded_by(
        "from labkit.devices.distractor.game import DistractorGame\n"
        "DistractorGame.from_seed(7, 'P01', 'gui')"
    )
    assert "numba" not in drawn and "labkit.devices.distractor.game" in drawn


def test_heavy_names_only_real_modules() -> None:
    # A misspelt entry would let every check above pass without checking anything.
    import importlib.util

    assert [name for name in HEAVY if importlib.util.find_spec(name) is None] == []
