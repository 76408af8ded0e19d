"""``labkit simulate``: power of a protocol's planned contrasts from simulated studies."""

from __future__ import annotations

from pathlib import Path

import typer

from labkit.cli._common import (
    console,
    handle_errors,
    interrupted,
    protocol_file,
    sigterm_stops,
)

__all__ = ["register"]


def _counts(text: str) -> list[int]:
    from labkit.errors import SimError

    try:
        return [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise SimError(
            f"--participants must be comma-separated whole numbers such as 8,12,16; got {text!r}"
        ) from None


#: The dry run's columns as the console shows them (dry_run.csv keeps the full names), so a
#: row fits a terminal of 80 columns.
_DRY_RUN_HEADINGS = {
    "trials": "n",
    "duration_mean_s": "mean s",
    "duration_sd_s": "sd s",
    "duration_max_s": "max s",
    "time_limit_reached": "at limit",
    "prompts_per_trial": "prompts",
    "critical_fraction": "critical",
}
_DRY_RUN_LEGEND = (
    "n: trials; mean/sd/max s: trial duration; at limit: trials that ran to the time limit; "
    "prompts: "
    "prompts delivered a trial; critical: share of control ticks in a critical state "
    "(dry_run.csv has the same columns, fully named)."
)


def register(app: typer.Typer) -> None:
    @app.command("simulate")
    @handle_errors
    def simulate(
        protocol: str = typer.Argument(
            ..., help="A protocol YAML file, or a bundled protocol's name (mullen2021, demo-quick)."
        ),
        participants: str = typer.Option(
            "8,12,16,24,32",
            "--participants",
            "-n",
            help="Study sizes N to evaluate, comma-separated.",
        ),
        replicates: int = typer.Option(
            100,
            "--replicates",
            "-r",
            min=1,
            help="Simulated studies; 1 is a dry run (trial durations, prompts, critical "
            "states per task).",
        ),
        params: Path | None = typer.Option(
            None,
            "--params",
            "--sim-params",
            exists=True,
            dir_okay=False,
            help="Fitted simulated-participant parameters (`labkit fit-model`'s file; "
            "default: the protocol's committed fit, for mullen2021-original).",
        ),
        seed: int = typer.Option(0, "--seed", min=0, help="The design's seed."),
        out: Path | None = typer.Option(
            None,
            "--out",
            help="The run's folder (default: <protocol>-power-<time>); an "
            "earlier run there with the same arguments is resumed.",
        ),
        scheduler: str | None = typer.Option(
            None,
            "--scheduler",
            help="A Dask scheduler, tcp://HOST:PORT (default: a local process pool).",
        ),
        workers: int | None = typer.Option(
            None, "--workers", min=1, help="Local worker processes (default: one per core)."
        ),
        record: int = typer.Option(
            0,
            "--record",
            min=0,
            help="Keep this many sampled participants as MCAP files under OUT/recordings/.",
        ),
    ) -> None:
        """Estimate the power of a protocol's planned contrasts by simulating whole studies."""
        from labkit.cli._progress import counted_progress
        from labkit.design.simulate import simulate as run
        from labkit.design.validation import headline, read_validation
        from labkit.protocol import load_protocol
        from labkit.sim import sim_params_factory
        from labkit.sim.params_file import default_sim_params

        loaded = load_protocol(protocol_file(protocol))
        given = params
        params, drawn_from = default_sim_params(params, loaded)
        simulated, params_sha = sim_params_factory(params)
        validation, source = read_validation(params, loaded.id)
        # The model's validation comes first: the power below is only as good as the model.
        console.print(
            headline(validation, source, power=True), markup=False, highlight=False, soft_wrap=True
        )
        if given is None and params is not None:  # the headline names the file; say why
            console.print(drawn_from, markup=False, highlight=False, soft_wrap=True)
        sizes = sorted(set(_counts(participants)))
        console.print(
            f"Each N from fresh participants: {replicates} replicate(s) × "
            f"({' + '.join(map(str, sizes))}) = {replicates * sum(sizes)} simulated "
            f"participants.",
            markup=False,
            highlight=False,
        )
        try:
            with (
                sigterm_stops(),
                counted_progress(console, "simulated participants") as on_progress,
            ):
                result = run(
                    protocol_file(protocol),
                    participants=_counts(participants),
                    replicates=replicates,
                    simulated=simulated,
                    params_sha256=params_sha,
                    seed=seed,
                    out=out,
                    scheduler=scheduler,
                    workers=workers,
                    record=record,
                    on_progress=on_progress,
                    validation=validation,
                    validation_source=source,
                )
        except KeyboardInterrupt as stop:
            raise interrupted(
                "the workers are stopped; the participants simulated so far are kept in "
                "the run's folder (participants.jsonl): the same command with the same --out "
                "resumes",
                stop,
            ) from None
        if replicates == 1:
            console.print("Dry run, per task and condition:")
            console.print(
                result.dry_run.rename(columns=_DRY_RUN_HEADINGS).to_string(
                    index=False, float_format="{:.3g}".format
                ),
                markup=False,
                highlight=False,
            )
            console.print(_DRY_RUN_LEGEND, markup=False, highlight=False, soft_wrap=True)
        else:
            console.print(
                result.power.to_string(index=False, float_format="{:.3f}".format),
                markup=False,
                highlight=False,
            )
        console.print(
            f"{result.tasks_run} participants simulated now, {result.tasks_resumed} found done; "
            f"{result.wall_s:.1f} s wall, {result.cpu_s_per_participant:.2f} s CPU per "
            f"participant.",
            markup=False,
            highlight=False,
        )
        console.print(
            f"Results: {result.folder}/power.csv, report {result.report}",
            markup=False,
            highlight=False,
        )

    @app.command("fit-model")
    @handle_errors
    def fit_model(
        study: Path = typer.Argument(
            ...,
            exists=True,
            file_okay=False,
            help="A study folder (e.g. `labkit import mullen2021`'s).",
        ),
        budget: int | None = typer.Option(
            None,
            "--budget",
            min=2,
            help="Simulated studies the main fit may run (default: 50 per fitted parameter).",
        ),
        folds: int = typer.Option(
            5,
            "--folds",
            min=0,
            help="Folds of the held-out check (0: none; at most half the participants, "
            "so each fold has 2); each fold's fit gets budget/folds simulated studies.",
        ),
        bootstrap: int = typer.Option(
            39,
            "--bootstrap",
            min=1,
            help="Studies of the observed size simulated at the estimate: J's null "
            "distribution and the paper's directions.",
        ),
        out: Path = typer.Option(
            Path("params.yaml"), "--out", help="The parameters file to write."
        ),
        report: Path | None = typer.Option(
            None, "--report", help="Folder for fit.md and fit.png (default: beside --out)."
        ),
        seed: int = typer.Option(
            0, "--seed", min=0, help="Seeds the optimiser and the simulated participants."
        ),
        participants: int | None = typer.Option(
            None,
            "--participants",
            min=2,
            help="Simulated participants per simulated study (default: as many as the study has).",
        ),
        workers: int | None = typer.Option(
            None, "--workers", min=1, help="Local worker processes."
        ),
        scheduler: str | None = typer.Option(
            None, "--scheduler", help="A Dask scheduler, tcp://HOST:PORT."
        ),
        protocol: str | None = typer.Option(
            None,
            "--protocol",
            help="The protocol to simulate, a file or a bundled name "
            "(default: the study's own, as recorded); it must have "
            "the study's conditions.",
        ),
    ) -> None:
        """Fit the simulated participant's parameters to a study's recorded trials.

        It first says what the budget costs (simulated studies by stage, simulated
        participants). Every simulated participant is kept beside --out (params.fit/ for
        params.yaml), so after Ctrl-C (exit status 130; the workers are stopped) the same
        command resumes where it stopped.
        """
        import os
        import time

        from labkit.cli._progress import counted_progress
        from labkit.design.fit import FitPlan
        from labkit.design.fit import fit_model as run
        from labkit.design.fit_cache import FitCache, cache_folder
        from labkit.design.fit_report import write_fit_report
        from labkit.protocol.model import load_protocol

        simulated = None if protocol is None else load_protocol(protocol_file(protocol))
        started = time.perf_counter()
        local = workers or os.cpu_count() or 1

        def announce(plan: FitPlan) -> None:
            console.print(
                f"--budget {plan.stages[0][1]}: {plan.describe(local)}.",
                markup=False,
                highlight=False,
                soft_wrap=True,
            )

        kept = cache_folder(out)
        try:
            # All stages: the main fit's budget, the standard errors and the held-out check.
            with sigterm_stops(), counted_progress(console, "simulated participants") as update:
                result = run(
                    study,
                    budget=budget,
                    folds=folds,
                    bootstrap=bootstrap,
                    seed=seed,
                    participants=participants,
                    workers=workers,
                    scheduler=scheduler,
                    out=out,
                    protocol=simulated,
                    on_progress=update,
                    on_plan=announce,
                )
        except KeyboardInterrupt as stop:
            saved = len(FitCache(kept).records)
            raise interrupted(
                f"the workers are stopped; {saved} simulated participants are kept in "
                f"{kept}/: the same command resumes from them",
                stop,
            ) from None
        wall = time.perf_counter() - started
        path = write_fit_report(
            result, report or out.parent, study=str(study), budget=result.budget, wall_s=wall
        )
        from labkit.design.validation import headline

        console.print(
            headline(result.validation, "the fit ran no validation"),
            markup=False,
            highlight=False,
            soft_wrap=True,
        )
        for s in result.identification:
            value = result.estimate[s.name]
            detail = f"± {s.se:.3g}" if s.identified else f"no SE: {s.status}"
            console.print(
                f"  {s.name:<28}{value:>10.4g}  {detail}",
                markup=False,
                highlight=False,
            )
        console.print(
            f"J = {result.objective:.1f} after {result.evaluations} simulated studies "
            f"in {wall:.0f} s. Parameters: {out}; report: {path}",
            markup=False,
            highlight=False,
        )
