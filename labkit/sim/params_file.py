"""A file of simulated-participant parameters (``labkit fit-model`` writes it).

The file replaces some or all of a protocol's ``simulated_participant`` spreads (population
mean, between-participant SD, and the clip range of each parameter)::

    format: labkit-sim-params/1
    protocol: mullen2021            # the protocol it was fitted to (informative)
    simulated_participant:
      rationality: {mean: 9.5, sd: 2.1, min: 4.0, max: 25.0}
      ...
    fit: {...}                      # how it was fitted (informative; never read back)

:func:`sim_params_factory` turns it into the factory that ``session run --participant sim``,
``labkit demo`` and ``labkit simulate`` hand to the study layer, and the file's sha256 that
they record.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from labkit.errors import SimError
from labkit.protocol.model import SpreadParam
from labkit.protocol.sim_domains import spread_problem
from labkit.sim.params import ParticipantParams
from labkit.sim.participant import SimulatedParticipant

if TYPE_CHECKING:
    from labkit.protocol.model import Protocol

__all__ = [
    "FORMAT",
    "FittedParticipants",
    "committed_fit",
    "default_sim_params",
    "fit_record",
    "load_sim_params",
    "sim_params_factory",
    "write_sim_params",
]

FORMAT = "labkit-sim-params/1"
_NAMES = tuple(f.name for f in dataclasses.fields(ParticipantParams))


@dataclasses.dataclass(frozen=True)
class FittedParticipants:
    """A participant factory whose parameters are drawn from ``spread`` (picklable).

    ``spread`` replaces the protocol's entries of the same name; the others stay.
    """

    spread: dict[str, SpreadParam]

    def __call__(
        self, protocol: Protocol, participant_index: int, seed: int
    ) -> SimulatedParticipant:
        """Participant ``participant_index`` under session seed ``seed``."""
        merged = {**protocol.simulated_participant, **self.spread}
        return SimulatedParticipant.from_protocol(
            dataclasses.replace(protocol, simulated_participant=merged), participant_index, seed
        )


def _spread(name: str, entry: Any, where: str) -> SpreadParam:
    if not isinstance(entry, Mapping) or set(entry) != {"mean", "sd", "min", "max"}:
        raise SimError(
            f"{where}: simulated_participant.{name} must be {{mean, sd, min, max}}; found {entry!r}"
        )
    problem = spread_problem(name, entry)
    if problem is not None:
        raise SimError(f"{where}: {problem.message(name)}")
    return SpreadParam(*(float(entry[k]) for k in ("mean", "sd", "min", "max")))


def load_sim_params(path: str | Path) -> tuple[dict[str, SpreadParam], str]:
    """The spreads of a parameters file and the file's sha256.

    Raises
    ------
    SimError
        A file that is not a parameters file, or names a parameter the model does not have.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
        data = yaml.safe_load(raw)
    except (OSError, yaml.YAMLError) as error:
        raise SimError(f"{path}: cannot read the parameters file: {error}") from None
    if not isinstance(data, Mapping) or data.get("format") != FORMAT:
        raise SimError(
            f"{path}: not a simulated-participant parameters file (expected "
            f"'format: {FORMAT}'); write one with `labkit fit-model`"
        )
    section = data.get("simulated_participant")
    if not isinstance(section, Mapping) or not section:
        raise SimError(
            f"{path}: simulated_participant must map parameter names to {{mean, sd, min, max}}"
        )
    unknown = sorted(set(section) - set(_NAMES))
    if unknown:
        raise SimError(f"{path}: unknown parameters {unknown}; the model has {list(_NAMES)}")
    spread = {name: _spread(name, entry, str(path)) for name, entry in section.items()}
    return spread, hashlib.sha256(raw).hexdigest()


def committed_fit(protocol: Protocol) -> Path | None:
    """The committed fit to draw ``protocol``'s simulated participants from by default: the
    bundled fit for its id (:func:`labkit.bundled.fitted_params_file`), when the file records
    that it was fitted on exactly this protocol text (its ``fit.protocol_sha256`` is the
    protocol's sha256). An edited copy of the protocol, or one the fit predates, gets None
    and keeps its own spreads: a fit judged against people on one robot and set of tasks says
    nothing of another."""
    from labkit.bundled import fitted_params_file

    path = fitted_params_file(protocol.id)
    if path is None:
        return None
    _, fit = fit_record(path)
    return path if fit.get("protocol_sha256") == protocol.sha256 else None


def fit_record(path: str | Path) -> tuple[Mapping[str, Any], Mapping[str, Any]]:
    """A parameters file's top level and its ``fit`` section, as written by ``labkit
    fit-model`` (informative: how, and on what, it was fitted); empty mappings for a file
    that is missing, unreadable, or has no such section."""
    try:
        data = yaml.safe_load(Path(path).read_bytes())
    except (OSError, yaml.YAMLError):
        return {}, {}
    if not isinstance(data, Mapping):
        return {}, {}
    fit = data.get("fit")
    return data, fit if isinstance(fit, Mapping) else {}


def default_sim_params(path: Path | None, protocol: Protocol) -> tuple[Path | None, str]:
    """The parameters file a command draws ``protocol``'s simulated participants from, and
    one line that says which: ``path`` when given, else the protocol's committed fit
    (:func:`committed_fit`), else None (the protocol's own spreads)."""
    if path is not None:
        return path, f"Simulated participants: drawn from {path}."
    fit = committed_fit(protocol)
    if fit is None:
        return None, "Simulated participants: the protocol's own simulated_participant spreads."
    from labkit.bundled import FITS

    return fit, (
        f"Simulated participants: {protocol.id}'s committed fit to the original study's people "
        f"({FITS[protocol.id]}); --sim-params FILE draws them from another."
    )


def sim_params_factory(path: str | Path | None) -> tuple[Any, str | None]:
    """``(factory, sha256)`` of a parameters file; the protocol's own spreads for ``None``."""
    if path is None:
        return SimulatedParticipant.from_protocol, None
    spread, digest = load_sim_params(path)
    return FittedParticipants(spread), digest


def write_sim_params(
    path: str | Path,
    spread: Mapping[str, SpreadParam],
    *,
    protocol_id: str,
    fit: Mapping[str, Any] | None = None,
) -> str:
    """Write a parameters file; its sha256."""
    data = {
        "format": FORMAT,
        "protocol": protocol_id,
        "simulated_participant": {
            name: {
                "mean": float(p.mean),
                "sd": float(p.sd),
                "min": float(p.min),
                "max": float(p.max),
            }
            for name, p in spread.items()
        },
        "fit": dict(fit or {}),
    }
    text = yaml.safe_dump(data, sort_keys=False)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(text, "utf-8")
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
