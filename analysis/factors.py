"""The one seam between a protocol's design and the analysis: its factors and their levels.

A protocol has either a flat list of conditions (one implicit within-subjects factor, whose id
is ``condition``) or a ``design:`` of one or two crossed within-subjects factors and at most
one between-subjects factor (the design contract of issue 29). The analysis functions take
plain factor ids and long DataFrames; everything they need to know about the protocol's
design is read here, and only here:

* :func:`design_factors` — the within factor ids and the optional between factor id;
* :func:`factor_levels` — each factor's level ids (in protocol order) and display names;
* :func:`add_within_columns` — the within-factor columns of a per-condition frame, from each
  condition's levels, when the frame does not carry them already.

A protocol without the design attributes (``within_factors``, ``between_factor``,
``Condition.levels``) is read as the flat one-factor design, so these work on every protocol.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol as TypingProtocol

import pandas as pd

from labkit.errors import AnalysisInputError
from labkit.record.tables import check_columns

__all__ = [
    "CONDITION",
    "FactorLevels",
    "add_within_columns",
    "condition_levels",
    "design_factors",
    "factor_levels",
    "is_one_factor",
]

#: The id of the implicit within factor of a flat protocol (its levels are the conditions).
CONDITION = "condition"


class _Named(TypingProtocol):
    @property
    def id(self) -> str: ...

    @property
    def name(self) -> str: ...


class _FactorLike(TypingProtocol):
    @property
    def id(self) -> str: ...

    @property
    def name(self) -> str: ...

    @property
    def levels(self) -> Sequence[_Named]: ...


@dataclass(frozen=True)
class FactorLevels:
    """A factor as the analysis shows it: id, display name, kind and its levels in order."""

    id: str
    name: str
    kind: str  # "within" | "between"
    levels: tuple[str, ...]
    level_names: Mapping[str, str]


def is_one_factor(within: tuple[str, ...] | list[str], between: str | None) -> bool:
    """Whether the design is the flat one-factor one (``condition`` only, no between factor)."""
    return tuple(within) == (CONDITION,) and between is None


def design_factors(protocol: object) -> tuple[tuple[str, ...], str | None]:
    """``(within factor ids, between factor id or None)`` of a protocol.

    Uses ``protocol.within_factors`` and ``protocol.between_factor`` when the protocol has
    them; a protocol without them (flat conditions) gives ``(("condition",), None)``.
    """
    within = getattr(protocol, "within_factors", None)
    between = getattr(protocol, "between_factor", None)
    within_ids = tuple(str(f.id) for f in within) if within else (CONDITION,)
    return within_ids, (str(between.id) if between is not None else None)


def _levels_of(factor: _FactorLike, kind: str) -> FactorLevels:
    levels = tuple(factor.levels)
    return FactorLevels(
        id=str(factor.id),
        name=str(factor.name),
        kind=kind,
        levels=tuple(str(level.id) for level in levels),
        level_names={str(level.id): str(level.name) for level in levels},
    )


def factor_levels(protocol: object) -> dict[str, FactorLevels]:
    """Every factor of the design by id (within factors first, in protocol order).

    A flat protocol has one factor, ``condition``, whose levels are its conditions.
    """
    within = getattr(protocol, "within_factors", None)
    if within:
        factors = {str(f.id): _levels_of(f, "within") for f in within}
    else:
        conditions: tuple[_Named, ...] = tuple(getattr(protocol, "conditions", ()))
        factors = {
            CONDITION: FactorLevels(
                id=CONDITION,
                name="Condition",
                kind="within",
                levels=tuple(c.id for c in conditions),
                level_names={c.id: c.name for c in conditions},
            )
        }
    between = getattr(protocol, "between_factor", None)
    if between is not None:
        factors[str(between.id)] = _levels_of(between, "between")
    return factors


def condition_levels(protocol: object) -> dict[str, dict[str, str]]:
    """Condition id → {within factor id: level id}: each condition's ``levels``, or
    ``{"condition": <its id>}`` for a condition without them (a flat protocol)."""
    conditions: tuple[_Named, ...] = tuple(getattr(protocol, "conditions", ()))
    return {c.id: dict(getattr(c, "levels", None) or {CONDITION: c.id}) for c in conditions}


def add_within_columns(frame: pd.DataFrame, protocol: object) -> pd.DataFrame:
    """``frame`` with one column per within factor (the condition's level id), added from
    each condition's ``levels`` when the frame lacks it; the frame itself is not changed.

    A flat protocol's factor is ``condition`` itself, so its frames get no column. A row whose
    condition the protocol does not have is an error (its levels are unknown).
    """
    check_columns(frame, [CONDITION])
    mapping = condition_levels(protocol)
    within, _ = design_factors(protocol)
    missing = [f for f in within if f not in frame.columns]
    if not missing:
        return frame
    unknown = sorted(set(frame[CONDITION].astype(str)) - set(mapping))
    if unknown:
        raise AnalysisInputError(
            f"conditions {unknown} are not in the protocol (it has {sorted(mapping)}); "
            f"analyse the study with the protocol it was recorded with"
        )
    out = frame.copy()
    for factor in missing:
        out[factor] = (
            out[CONDITION].astype(str).map({c: levels.get(factor) for c, levels in mapping.items()})
        )
        if out[factor].isna().any():
            bad = sorted(set(out.loc[out[factor].isna(), CONDITION].astype(str)))
            raise AnalysisInputError(
                f"conditions {bad} have no level of the within factor {factor!r}; each "
                f"condition of a factorial design needs one level of every within factor"
            )
    return out
