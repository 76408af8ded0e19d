"""``labkit bench NAME``: run one of the benchmarks in :mod:`labkit.bench` and print numbers.

A benchmark is a module ``labkit/bench/NAME.py`` with a ``main(quick: bool) -> None`` that
prints its measurements; its module docstring's first line is its help. Benchmarks are never
timed assertions in tests: they print, and the README quotes what they printed.
"""

from __future__ import annotations

import importlib
import pkgutil

import typer

from labkit.cli._common import handle_errors

__all__ = ["available", "register"]


def available() -> dict[str, str]:
    """Benchmark names mapped to the first line of their docstring."""
    import labkit.bench

    found = {}
    for info in pkgutil.iter_modules(labkit.bench.__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"labkit.bench.{info.name}")
        found[info.name] = (module.__doc__ or "").strip().splitlines()[0] if module.__doc__ else ""
    return found


def register(app: typer.Typer) -> None:
    @app.command("bench")
    @handle_errors
    def bench(
        name: str = typer.Argument("list", help="Benchmark to run, or 'list' to list them."),
        quick: bool = typer.Option(False, "--quick", help="A short run, for a smoke test."),
    ) -> None:
        """Run a benchmark and print its measurements (see the README for recorded numbers)."""
        from labkit.errors import LabkitError

        benches = available()
        if name == "list":
            for bench_name, summary in sorted(benches.items()):
                typer.echo(f"{bench_name:<12} {summary}")
            return
        if name not in benches:
            known = ", ".join(sorted(benches)) or "none"
            raise LabkitError(f"no benchmark named {name!r}; available: {known}")
        importlib.import_module(f"labkit.bench.{name}").main(quick=quick)
