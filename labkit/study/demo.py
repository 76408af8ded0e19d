"""``labkit demo``: a whole simulated study, end to end, on embedded defaults.

It creates a study folder from a protocol (:data:`DEMO_PROTOCOL` by default, ``demo-quick``, or
any protocol file: ``labkit demo --protocol FILE|NAME`` dry-runs one's own study), enrols N
simulated participants (their condition orders from the protocol's counterbalancing), runs each
one's session through the same session runner a person's session uses — simulated robot,
simulated participant, virtual clock, no familiarisation, no window (the GUI channel's state is
still computed and recorded) — with participants in parallel worker processes across the cores.

Every tick of every stream is recorded; nothing is decimated for speed.
"""

from __future__ import annotations

import concurrent.futures as futures
import multiprocessing as mp
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from labkit.errors import StudyError
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.models import TrialState
from labkit.record.study_folder import create_study, open_study
from labkit.seeding import check_seed, component_rng
from labkit.study.enrolment import enrol, study_protocol
from labkit.study.participant import ParticipantFactory
from labkit.study.plan import plan_session
from labkit.study.session import SessionOptions, run_session

__all__ = [
    "DEMO_PROTOCOL",
    "DemoResult",
    "default_out",
    "run_demo",
    "run_sessions",
    "simulated_demographics",
]

#: The bundled protocol ``labkit demo`` dry-runs by default: the original study's, whose
#: simulated participants have a fit to its people (``docs/design/mullen2021-fit/``).
DEMO_PROTOCOL = "mullen2021-original"


@dataclass
class DemoResult:
    """What :func:`run_demo` made and how long it took."""

    folder: Path
    participants: list[str]
    trials: int
    ticks: int
    sessions_s: float


def default_out(now: datetime | None = None) -> Path:
    """A new folder name in the working directory: ``labkit-demo-YYYYmmdd-HHMMSS``."""
    stamp = (now or datetime.now(UTC)).strftime("%Y%m%d-%H%M%S")
    return Path(f"labkit-demo-{stamp}")


def simulated_demographics(seed: int, code: str) -> dict[str, object]:
    """Plausible demographics of a simulated participant (the paper's sample: 24.3 ± 3.0 years).

    Examples
    --------
    >>> d = simulated_demographics(1, "P01")
    >>> sorted(d), 18 <= d["age"] <= 40
    (['age', 'ar_experience', 'gender', 'handedness', 'robot_experience'], True)
    """
    rng = component_rng(seed, "demo", code, "demographics")
    return {
        "age": int(min(40, max(18, round(rng.normal(24.3, 3.0))))),
        "gender": str(rng.choice(["female", "male"], p=[0.4, 0.6])),
        "handedness": str(rng.choice(["right", "left"], p=[0.9, 0.1])),
        # The default protocol's choices (labkit.protocol.model.DEFAULT_DEMOGRAPHICS), which
        # enrolment validates.
        "robot_experience": str(rng.choice(["none", "some", "regular"], p=[0.5, 0.35, 0.15])),
        "ar_experience": str(rng.choice(["none", "some", "regular"], p=[0.8, 0.15, 0.05])),
    }


#: The demo's sessions skip the familiarisation (each condition's practice trial).
_FAMILIARISATION = False


def _options(
    seed: int, simulated: ParticipantFactory, sim_params_sha256: str | None = None
) -> SessionOptions:
    """The options of one simulated participant's session."""
    return SessionOptions(
        participant="sim",
        clock="virtual",
        yes=True,
        familiarisation=_FAMILIARISATION,
        seed=seed,
        simulated=simulated,
        sim_params_sha256=sim_params_sha256,
    )


def _session_worker(
    folder: str,
    code: str,
    seed: int,
    simulated: ParticipantFactory,
    sim_params_sha256: str | None = None,
) -> tuple[str, int]:
    """Run one simulated participant's session (in a worker process)."""
    outcome = run_session(folder, code, _options(seed, simulated, sim_params_sha256))
    return code, outcome.trials_run


def run_sessions(
    folder: Path,
    codes: list[str],
    seeds: dict[str, int],
    simulated: ParticipantFactory,
    *,
    workers: int | None = None,
    on_progress: Callable[[int, int], None] | None = None,
    sim_params_sha256: str | None = None,
) -> None:
    """Run the simulated sessions of ``codes`` in parallel worker processes.

    ``simulated`` builds each session's simulated participant (it must pickle: a module-level
    function or a class's ``from_protocol``).

    ``on_progress(complete_trials, planned_trials)`` is called while they run (the ledger is
    read twice a second), so a caller can draw a progress bar. ``planned_trials`` is every
    session's plan from the start (sessions plan their trials in the ledger only as they
    begin), plus any rerun of an aborted trial.
    """
    workers = max(1, min(workers or os.cpu_count() or 1, len(codes)))
    context = mp.get_context("spawn")
    with (
        futures.ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool,
        open_study(folder) as ledger,
    ):
        protocol = study_protocol(ledger)
        # Each session is opened here, in the participants' order, before the workers race:
        # a session's number is its ledger id, so P01's first session is session 1, not
        # whichever worker reached the ledger first. The worker resumes it and plans it.
        for code in codes:
            if not ledger.sessions(code):
                options = _options(seeds[code], simulated, sim_params_sha256)
                ledger.start_session(
                    code,
                    seed=seeds[code],
                    clock_kind=options.clock_kind,
                    robot_backend=options.robot,
                    participant_kind=options.participant,
                    wristband=options.wristband,
                )
        expected = len(codes) * len(
            plan_session(protocol, list(protocol.condition_ids), familiarisation=_FAMILIARISATION)
        )
        running = {
            pool.submit(
                _session_worker, str(folder), code, seeds[code], simulated, sim_params_sha256
            ): code
            for code in codes
        }
        pending = set(running)
        while pending:
            done, pending = futures.wait(pending, timeout=0.5)
            for job in done:
                job.result()  # re-raise a worker's error here, with its message
            if on_progress is not None:
                trials = ledger.trials()
                complete = sum(t.state is TrialState.COMPLETE for t in trials)
                on_progress(complete, max(len(trials), expected, complete, 1))


def run_demo(
    out: Path | None = None,
    *,
    simulated: ParticipantFactory,
    participants: int = 10,
    seed: int = 0,
    quick: bool = False,
    workers: int | None = None,
    on_progress: Callable[[int, int], None] | None = None,
    sim_params_sha256: str | None = None,
    protocol: Path | None = None,
) -> DemoResult:
    """Create a study, run ``participants`` simulated sessions, analyze; see the module doc.

    Parameters
    ----------
    out : Path, optional
        A new or empty folder for the study; default :func:`default_out`.
    simulated : ParticipantFactory
        Builds the simulated participants (``labkit.sim.SimulatedParticipant.from_protocol``;
        handed down by the caller, as the study layer does not import :mod:`labkit.sim`).
    participants : int
        How many simulated participants (10, as in the paper).
    seed : int
        The demo's seed; each participant's session seed derives from it (recorded).
    quick : bool
        Use ``demo-quick`` (2 conditions, 2 short tasks) instead of :data:`DEMO_PROTOCOL`.
    workers : int, optional
        Worker processes; default one per core.
    on_progress : callable, optional
        See :func:`run_sessions`.
    sim_params_sha256 : str, optional
        The hash of the parameters file ``simulated`` draws from, for the provenance.
    protocol : Path, optional
        The protocol file to dry-run instead of a bundled one (``quick`` must then be false).
        It is validated before the study folder is made: a protocol with problems raises
        :class:`~labkit.protocol.model.ProtocolValidationError` and leaves nothing behind.

    The analysis is not run here (``labkit.study`` does not import ``analysis``): the
    ``labkit demo`` command runs it on :attr:`DemoResult.folder` afterwards, exactly as
    ``labkit analyze`` would.
    """
    if participants < 1:
        raise StudyError(f"--participants must be at least 1; got {participants}")
    check_seed(seed)
    if protocol is not None and quick:
        raise StudyError("--quick runs the demo-quick protocol; give --quick or --protocol")
    protocol_path = (
        Path(protocol)
        if protocol is not None
        else bundled_protocol("demo-quick" if quick else DEMO_PROTOCOL)
    )
    load_protocol(protocol_path)  # its problems, before any folder is made
    folder = Path(out) if out is not None else default_out()
    codes = [f"P{i + 1:02d}" for i in range(participants)]
    seeds = {code: int(component_rng(seed, "demo", code).integers(0, 2**31)) for code in codes}
    with create_study(folder, protocol_path) as ledger:
        for code in codes:
            enrol(ledger, code, consent=True, demographics=simulated_demographics(seed, code))
        ledger.add_note(
            f"labkit demo: {participants} simulated participants, seed {seed}, "
            f"protocol {protocol_path.name}"
        )
    started = time.perf_counter()
    run_sessions(
        folder,
        codes,
        seeds,
        simulated,
        workers=workers,
        on_progress=on_progress,
        sim_params_sha256=sim_params_sha256,
    )
    sessions_s = time.perf_counter() - started
    with open_study(folder) as ledger:
        trials = [t for t in ledger.trials() if t.state is TrialState.COMPLETE]
        ticks = sum(int((t.message_counts or {}).get("/control/tick", 0)) for t in trials)
    return DemoResult(folder, codes, len(trials), ticks, sessions_s)
