"""A protocol's design: its conditions, flat or crossed from within-subjects factors.

A protocol has either a flat ``conditions:`` list (one implicit within factor, ``condition``) or
a ``design:`` section of one or two within-subjects factors and at most one between-subjects
factor. The within factors' levels are crossed, in factor order, into the conditions: a crossed
condition's id is its level ids joined by ``-`` (``gui_haptic-low``), its name their names
joined by ``", "``, its channels the union of its levels' channels, and each of its levels'
overrides (``autonomy``, ``tasks``, ``distractor``) applies to it; two of its levels setting the
same override key is an error naming both.

This module works on the parsed YAML (plain dicts), so the checking pass
(:mod:`labkit.protocol.schema`) and the building one (:mod:`labkit.protocol.model`) read the
same conditions. The limits are pingouin's (``rm_anova`` takes at most two within factors,
``mixed_anova`` one within and one between).

Examples
--------
>>> design = {"within": [
...     {"id": "f", "name": "F", "levels": [{"id": "a", "name": "A", "channels": ["gui"]},
...                                         {"id": "b", "name": "B", "channels": ["ar"]}]},
...     {"id": "g", "name": "G", "levels": [{"id": "lo", "name": "Lo", "autonomy": {"alpha": 0.2}},
...                                         {"id": "hi", "name": "Hi"}]}]}
>>> [(c.id, c.name, c.channels, dict(c.autonomy)) for c in raw_conditions({"design": design})]
... # doctest: +NORMALIZE_WHITESPACE
[('a-lo', 'A, Lo', ('gui',), {'alpha': 0.2}), ('a-hi', 'A, Hi', ('gui',), {}),
 ('b-lo', 'B, Lo', ('ar',), {'alpha': 0.2}), ('b-hi', 'B, Hi', ('ar',), {})]
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = [
    "AUTONOMY_KEYS",
    "FLAT_FACTOR",
    "MAX_WITHIN",
    "MAX_WITHIN_WITH_BETWEEN",
    "RESERVED_FACTOR_IDS",
    "RawCondition",
    "design_problems",
    "raw_conditions",
]

#: The autonomy parameters a condition or level may override.
AUTONOMY_KEYS = (
    "alpha",
    "beta",
    "horizon_s",
    "max_speed",
    "input_deadband",
    "sigma",
    "refractory_s",
)
#: The factor id of a flat protocol's conditions.
FLAT_FACTOR = "condition"
#: pingouin's limits: rm_anova takes two within factors; mixed_anova one within, one between.
MAX_WITHIN = 2
MAX_WITHIN_WITH_BETWEEN = 1
#: Column names of the exported tables that a factor id would collide with.
RESERVED_FACTOR_IDS = frozenset(
    {"condition", "participant", "task", "block", "position", "attempt", "trial", "practice"}
)

#: Where a key of the document is: the key path of :mod:`labkit.protocol.schema`.
KeyPath = tuple[str | int, ...]
#: How a problem is reported: (key path, expected, found, message).
Report = Callable[[KeyPath, str, str, str], None]


@dataclass(frozen=True)
class RawCondition:
    """One condition as the document gives it (flat) or as its levels make it (crossed).

    ``levels`` maps each within factor's id to this condition's level id; ``origin`` maps each
    override key to the key paths of the levels (or the flat condition) that set it.
    """

    id: str
    name: str
    description: str
    channels: tuple[str, ...]
    autonomy: Mapping[str, float]
    tasks: tuple[str, ...] | None
    distractor: Mapping[str, Any]
    levels: Mapping[str, str]
    origin: Mapping[str, tuple[KeyPath, ...]] = field(default_factory=dict)


def _flat(i: int, c: Mapping[str, Any]) -> RawCondition:
    path: KeyPath = ("conditions", i)
    return RawCondition(
        id=c["id"],
        name=c["name"],
        description=c.get("description", ""),
        channels=tuple(c["channels"]),
        autonomy=dict(c.get("autonomy", {})),
        tasks=tuple(c["tasks"]) if "tasks" in c else None,
        distractor=dict(c.get("distractor", {})),
        levels={FLAT_FACTOR: c["id"]},
        origin={
            key: (path,) for key in ("channels", "autonomy", "tasks", "distractor") if key in c
        },
    )


def _crossed(
    factors: list[Mapping[str, Any]], picks: tuple[tuple[int, Mapping[str, Any]], ...]
) -> RawCondition:
    channels: list[str] = []
    autonomy: dict[str, float] = {}
    distractor: dict[str, Any] = {}
    tasks: tuple[str, ...] | None = None
    origin: dict[str, tuple[KeyPath, ...]] = {}
    for f, (j, level) in enumerate(picks):
        path: KeyPath = ("design", "within", f, "levels", j)
        for channel in level.get("channels", []):
            if channel not in channels:
                channels.append(channel)
        if "tasks" in level:
            tasks = tasks if tasks is not None else tuple(level["tasks"])
        autonomy.update({k: v for k, v in level.get("autonomy", {}).items() if k not in autonomy})
        for k, v in level.get("distractor", {}).items():
            distractor.setdefault(k, v)
        for key in ("channels", "tasks"):
            if key in level:
                origin[key] = (*origin.get(key, ()), (*path, key))
        for section in ("autonomy", "distractor"):
            for k in level.get(section, {}):
                origin[f"{section}.{k}"] = (*origin.get(f"{section}.{k}", ()), (*path, section, k))
    return RawCondition(
        id="-".join(level["id"] for _, level in picks),
        name=", ".join(level["name"] for _, level in picks),
        description="",
        channels=tuple(channels),
        autonomy=autonomy,
        tasks=tasks,
        distractor=distractor,
        levels={f["id"]: level["id"] for f, (_, level) in zip(factors, picks, strict=True)},
        origin=origin,
    )


def raw_conditions(data: Mapping[str, Any]) -> list[RawCondition]:
    """The protocol's conditions, in protocol order: the flat list, or the within factors'
    levels crossed in factor order (the last factor varying fastest)."""
    design = data.get("design")
    if design is None:
        return [_flat(i, c) for i, c in enumerate(data.get("conditions", []))]
    factors = list(design["within"])
    return [
        _crossed(factors, picks)
        for picks in itertools.product(*(list(enumerate(f["levels"])) for f in factors))
    ]


def _level_name(path: KeyPath, data: Mapping[str, Any]) -> str:
    """``feedback level 'ar_haptic'`` for a level's key path (a condition's for a flat one)."""
    if path[0] == "conditions":
        return f"condition {data['conditions'][path[1]]['id']!r}"
    factor = data["design"]["within"][path[2]]
    return f"{factor['id']} level {factor['levels'][path[4]]['id']!r}"


def design_problems(data: Mapping[str, Any], report: Report) -> None:
    """Report what is wrong with the document's ``conditions`` / ``design`` choice and its
    factors: both or neither given, too many factors, repeated or reserved ids, a
    between-subjects level that sets an override, two levels of one condition setting one key."""
    has_flat, design = "conditions" in data, data.get("design")
    if has_flat == (design is not None):
        report(
            ("design",) if has_flat else (),
            "either a conditions list or a design section",
            "both" if has_flat else "neither",
            "give the conditions as a flat conditions: list or as design: factors, not "
            + (
                "both; remove one"
                if has_flat
                else "neither; add one (see protocols/gui-haptic.yaml)"
            ),
        )
        return
    if design is None:
        return
    within, between = design["within"], design.get("between")
    limit = MAX_WITHIN_WITH_BETWEEN if between is not None else MAX_WITHIN
    if len(within) > limit:
        with_between = " with a between-subjects factor" if between is not None else ""
        report(
            ("design", "within"),
            f"at most {limit} within-subjects factor(s){with_between}",
            f"{len(within)} factors",
            "labkit's analysis (pingouin's rm_anova / mixed_anova) cannot analyse this design; "
            "drop a factor or merge two into one",
        )
    factors: list[tuple[KeyPath, Mapping[str, Any]]] = [
        (("design", "within", i), f) for i, f in enumerate(within)
    ]
    if between is not None:
        factors.append((("design", "between"), between))
    seen: dict[str, KeyPath] = {}
    for path, factor in factors:
        fid = factor["id"]
        if fid in RESERVED_FACTOR_IDS:
            report(
                (*path, "id"),
                "a factor id other than " + ", ".join(sorted(RESERVED_FACTOR_IDS)),
                repr(fid),
                f"the factor id {fid!r} is a column of labkit's tables already; rename the factor",
            )
        if fid in seen:
            report(
                (*path, "id"),
                "unique factor ids",
                f"{fid!r} again",
                f"two factors are called {fid!r}; give each its own id",
            )
        seen.setdefault(fid, path)
        level_ids: set[str] = set()
        for j, level in enumerate(factor["levels"]):
            if level["id"] in level_ids:
                report(
                    (*path, "levels", j, "id"),
                    f"unique level ids within factor {fid!r}",
                    f"{level['id']!r} again",
                    "a level is listed twice; give each level its own id",
                )
            level_ids.add(level["id"])
    if between is not None:
        for j, level in enumerate(between["levels"]):
            for key in ("channels", "autonomy", "tasks", "distractor"):
                if key in level:
                    report(
                        ("design", "between", "levels", j, key),
                        "a between-subjects level with id, name and description only",
                        f"{key!r}",
                        f"a between-subjects level cannot set {key} (every group runs the same "
                        "conditions); set it on a within-subjects level",
                    )
    reported: set[tuple[KeyPath, ...]] = set()
    for condition in raw_conditions(data):
        for key, paths in condition.origin.items():
            if key == "channels" or len(paths) < 2 or paths in reported:
                continue
            reported.add(paths)
            first, second = (_level_name(p, data) for p in paths[:2])
            report(
                paths[1],
                f"{key} set by at most one level of each condition",
                f"{first} and {second} both set it",
                f"condition {condition.id!r} gets {key} from two levels; set it on one factor's "
                "levels only",
            )
