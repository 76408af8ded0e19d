"""Foxglove/Lichtblick layouts for a protocol's tasks: one per task, its goals by name.

The belief plot has one series per goal of the task (``/autonomy/belief.belief[i]`` in the
task's goal order, which is the order of the message's ``goal_ids``), labelled with the goal's
name, the true goal marked; a 4-goal task gets 4 series, not 8 with 4 empty. The rest of the
layout is the same for every task: the 3-D panel on ``/ar/scene`` and ``/tf`` (frames
``robot_base``, ``end_effector``, ``headset``) with a grid in ``robot_base``, criticality
against σ, the prompt log, the distractor score and the trial events.

The format is the Foxglove app's export (Layouts → Import from file): ``{configById, layout,
globalVariables, userNodes, playbackConfig}`` (``labkit live layout`` writes the files).

Examples
--------
>>> from labkit.protocol.model import bundled_protocol, load_protocol
>>> task = load_protocol(bundled_protocol("mullen2021")).task("avoiding")
>>> plot = foxglove_layout(task)["configById"][BELIEF_PANEL]
>>> [p["label"] for p in plot["paths"]]
['Through', 'Left', 'Right (true goal)', 'Above']
>>> plot["paths"][3]["value"]
'/autonomy/belief.belief[3]'
"""

from __future__ import annotations

import json
from pathlib import Path

from labkit.channels import (
    AR_SCENE,
    BELIEF,
    CRITICALITY,
    DISTRACTOR_SCORE,
    PROMPT,
    TF,
    TRIAL_EVENTS,
)
from labkit.errors import RecordError
from labkit.json_value import JsonObject, JsonValue
from labkit.protocol.model import Protocol
from labkit.protocol.tasks import Task

__all__ = [
    "BELIEF_PANEL",
    "SCENE_PANEL",
    "foxglove_layout",
    "layout_file_name",
    "write_layouts",
]

#: The panels' ids (``<type>!<id>``, as the Foxglove app names them).
SCENE_PANEL = "3D!labkit-scene"
BELIEF_PANEL = "Plot!labkit-belief"
CRITICALITY_PANEL = "Plot!labkit-criticality"
PROMPTS_PANEL = "RawMessages!labkit-prompts"
SCORE_PANEL = "RawMessages!labkit-score"
EVENTS_PANEL = "RawMessages!labkit-events"

#: Series colours (Tableau 10), in turn; a task with more goals starts over.
PALETTE = (
    "#4e79a7",
    "#f28e2b",
    "#e15759",
    "#76b7b2",
    "#59a14f",
    "#edc948",
    "#b07aa1",
    "#ff9da7",
    "#9c755f",
    "#bab0ac",
)


def layout_file_name(task: Task) -> str:
    """``labkit-<task id>.foxglove-layout.json``."""
    return f"labkit-{task.id}.foxglove-layout.json"


def _series(path: str, label: str, color: str | None = None) -> JsonObject:
    """One series of a Plot panel."""
    series: JsonObject = {
        "value": path,
        "enabled": True,
        "timestampMethod": "receiveTime",
        "label": label,
    }
    if color is not None:
        series["color"] = color
    return series


def _plot(title: str, paths: list[JsonValue], **extra: JsonValue) -> JsonObject:
    return {
        "title": title,
        "paths": paths,
        **extra,
        "showXAxisLabels": True,
        "showYAxisLabels": True,
        "showLegend": True,
        "legendDisplay": "floating",
        "showPlotValuesInLegend": True,
        "isSynced": True,
        "xAxisVal": "timestamp",
        "sidebarDimension": 200,
    }


def _raw(topic_path: str, *, expand: bool) -> JsonObject:
    panel: JsonObject = {
        "topicPath": topic_path,
        "diffEnabled": False,
        "diffMethod": "custom",
        "diffTopicPath": "",
        "showFullMessageForDiff": False,
    }
    if expand:
        panel["expansion"] = "all"
    return panel


def _scene() -> JsonObject:
    return {
        "cameraState": {
            "distance": 2.2,
            "perspective": True,
            "phi": 55,
            "thetaOffset": 135,
            "targetOffset": [0.4, 0, 0.4],
            "target": [0, 0, 0],
            "targetOrientation": [0, 0, 0, 1],
            "fovy": 45,
            "near": 0.01,
            "far": 100,
        },
        "followMode": "follow-none",
        "followTf": "robot_base",
        "scene": {"enableStats": False, "transforms": {"showLabel": True, "axisScale": 0.5}},
        "transforms": {
            f"frame:{frame}": {"visible": True}
            for frame in ("end_effector", "robot_base", "headset")
        },
        "topics": {AR_SCENE: {"visible": True}, TF: {"visible": True}},
        "layers": {
            "grid": {
                "visible": True,
                "frameLocked": True,
                "label": "Grid",
                "instanceId": "grid",
                "layerId": "foxglove.Grid",
                "frameId": "robot_base",
                "size": 2,
                "divisions": 20,
                "lineWidth": 1,
                "color": "#248eff66",
                "position": [0, 0, 0],
                "rotation": [0, 0, 0],
            }
        },
        "imageMode": {},
    }


def foxglove_layout(task: Task) -> JsonObject:
    """The layout for trials of ``task`` (the Foxglove app's export format)."""
    beliefs: list[JsonValue] = [
        _series(
            f"{BELIEF}.belief[{index}]",
            goal.name + (" (true goal)" if goal.id == task.true_goal else ""),
            PALETTE[index % len(PALETTE)],
        )
        for index, goal in enumerate(task.goals)
    ]
    criticality: list[JsonValue] = [
        _series(f"{CRITICALITY}.C", "C"),
        _series(f"{CRITICALITY}.sigma", "σ"),
    ]
    return {
        "configById": {
            SCENE_PANEL: _scene(),
            BELIEF_PANEL: _plot(
                f"belief b(g), {task.name}: {len(task.goals)} goals",
                beliefs,
                minYValue=0,
                maxYValue=1,
            ),
            CRITICALITY_PANEL: _plot(
                "criticality C(s) and the threshold σ (m²)",
                criticality,
                minYValue=0,
            ),
            PROMPTS_PANEL: _raw(PROMPT, expand=True),
            SCORE_PANEL: _raw(f"{DISTRACTOR_SCORE}.points", expand=False),
            EVENTS_PANEL: _raw(TRIAL_EVENTS, expand=True),
        },
        "globalVariables": {},
        "userNodes": {},
        "playbackConfig": {"speed": 1},
        "layout": {
            "direction": "row",
            "splitPercentage": 55,
            "first": SCENE_PANEL,
            "second": {
                "direction": "column",
                "splitPercentage": 62,
                "first": {
                    "direction": "column",
                    "splitPercentage": 55,
                    "first": BELIEF_PANEL,
                    "second": CRITICALITY_PANEL,
                },
                "second": {
                    "direction": "row",
                    "splitPercentage": 50,
                    "first": PROMPTS_PANEL,
                    "second": {
                        "direction": "column",
                        "splitPercentage": 40,
                        "first": SCORE_PANEL,
                        "second": EVENTS_PANEL,
                    },
                },
            },
        },
    }


def write_layouts(protocol: Protocol, folder: Path, task_id: str | None = None) -> list[Path]:
    """Write one layout per task of ``protocol`` (or only ``task_id``'s) into ``folder``.

    Returns the files written, in the protocol's task order.

    Raises
    ------
    ProtocolError
        When ``task_id`` is not one of the protocol's tasks.
    RecordError
        When a file cannot be written.
    """
    tasks = protocol.tasks if task_id is None else (protocol.task(task_id),)
    written = []
    for task in tasks:
        path = folder / layout_file_name(task)
        text = json.dumps(foxglove_layout(task), indent=2, ensure_ascii=False) + "\n"
        try:
            path.write_text(text, encoding="utf-8")
        except OSError as error:
            raise RecordError(
                f"cannot write the layout {path}: {error.strerror or error}; give --out a "
                "folder you can write"
            ) from None
        written.append(path)
    return written
