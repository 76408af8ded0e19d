"""``labkit demo``: a whole simulated study, from enrolment to the report, in one command."""

from __future__ import annotations

from pathlib import Path

import typer

from labkit.cli._common import console, handle_errors

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    @app.command("demo")
    @handle_errors
    def demo(
        participants: int = typer.Option(
            10, "--participants", "-n", min=1, help="Simulated participants (the paper had 10)."
        ),
        out: Path | None = typer.Option(
            None,
            "--out",
            help="A new or empty folder for the study (default: a new "
            "labkit-demo-<time> folder here).",
        ),
        seed: int = typer.Option(0, "--seed", min=0, help="The demo's seed (recorded)."),
        quick: bool = typer.Option(
            False,
            "--quick",
            help="2 conditions, 2 short tasks (demo-quick) instead of the "
            "original study's protocol (mullen2021-original).",
        ),
        protocol: str | None = typer.Option(
            None,
            "--protocol",
            metavar="FILE|NAME",
            help="Dry-run this protocol (a YAML file, or a bundled protocol's name, such as "
            "mullen2021: the paper's equations on labkit's robot) instead of "
            "mullen2021-original.",
        ),
        workers: int | None = typer.Option(
            None, "--workers", min=1, help="Worker processes (default: one per core)."
        ),
        sim_params: Path | None = typer.Option(
            None,
            "--sim-params",
            exists=True,
            dir_okay=False,
            help="Simulated-participant parameters (`labkit fit-model`'s file; its sha256 "
            "is recorded in the provenance). Default: the protocol's committed fit "
            "(mullen2021-original's), else its own spreads.",
        ),
    ) -> None:
        """Dry-run a whole study with simulated participants, then analyse it."""
        import time

        from labkit.cli._analysis_job import analyze_and_report
        from labkit.cli._common import protocol_file
        from labkit.cli._progress import counted_progress
        from labkit.design.validation import headline, read_validation
        from labkit.protocol.model import bundled_protocol, load_protocol
        from labkit.sim import sim_params_factory
        from labkit.sim.params_file import default_sim_params
        from labkit.study.demo import DEMO_PROTOCOL, run_demo

        protocol_path = protocol_file(protocol) if protocol is not None else None
        runs = load_protocol(
            protocol_path or bundled_protocol("demo-quick" if quick else DEMO_PROTOCOL)
        )
        sim_params, drawn_from = default_sim_params(sim_params, runs)
        simulated, params_sha = sim_params_factory(sim_params)  # a bad file's error first
        console.print(drawn_from, markup=False, highlight=False, soft_wrap=True)
        if sim_params is not None:  # a fitted model: how it compared with people
            validation, source = read_validation(sim_params, runs.id)
            console.print(headline(validation, source), markup=False, soft_wrap=True)
        started = time.perf_counter()
        with counted_progress(console, "simulated trials") as on_progress:
            result = run_demo(
                out,
                simulated=simulated,
                participants=participants,
                seed=seed,
                quick=quick,
                workers=workers,
                on_progress=on_progress,
                sim_params_sha256=params_sha,
                protocol=protocol_path,
            )
        console.print(
            f"Ran {len(result.participants)} simulated participants: {result.trials} trials, "
            f"{result.ticks:,} control ticks in {result.sessions_s:.1f} s "
            f"({result.ticks / max(result.sessions_s, 1e-9):,.0f} ticks/s)."
        )
        console.print(f"Study folder: {result.folder}", markup=False, highlight=False)
        audited = _audit(result.folder)
        analyze_and_report(result.folder, None)
        console.print(
            f"Done in {time.perf_counter() - started:.1f} s. Next: "
            f"`labkit session status {result.folder}`, "
            f"`labkit audit {result.folder}`, "
            f"`labkit export {result.folder} --format csv --out exports/`.",
            markup=False,
            highlight=False,
        )
        if not audited:
            raise typer.Exit(1)


def _audit(folder: Path) -> bool:
    """Audit the demo's recordings against its ledger (as ``labkit audit`` does); print one
    line, and each error; whether there were none."""
    from labkit.record.audit import audit_study

    report = audit_study(folder)
    errors = [p for p in report.problems if p.severity == "error"] + [
        p for t in report.trials for p in t.problems if p.severity == "error"
    ]
    files = sum(t.file is not None for t in report.trials)
    if not errors:
        console.print(f"Audit: {len(report.trials)} trials, {files} files, no errors.")
        return True
    console.print(f"Audit: {len(errors)} error(s):", markup=False)
    for p in errors:
        console.print(f"  {p.code}: {p.detail}", markup=False, highlight=False, soft_wrap=True)
    return False
