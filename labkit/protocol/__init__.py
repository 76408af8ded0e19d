"""The protocol: what a study says it runs, loaded and validated from YAML.

The vocabulary every layer above it shares, with no behaviour beyond parsing and validating it
(it imports only the base and :mod:`labkit.autonomy`'s kernel, for the tasks' geometry):

* :mod:`~labkit.protocol.model` — the protocol model, loaded and validated from YAML
  (:func:`load_protocol`); :mod:`~labkit.protocol.schema` its JSON Schema and semantic checks.
  The bundled protocol files are the YAML files in the top-level ``protocols/`` folder, read
  through :mod:`labkit.bundled`.
* :mod:`~labkit.protocol.tasks` — the task model (goals, obstacles, prompts, forgetting).
* :mod:`~labkit.protocol.questionnaire` — the Likert questionnaire and its scales.

What a recording may contain (every MCAP topic and its JSON Schema) is :mod:`labkit.channels`.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {
    name: f"labkit.protocol.{module}"
    for name, module in {
        "Protocol": "model",
        "load_protocol": "model",
        "validate_protocol": "model",
        "bundled_protocol": "model",
        "parse_protocol": "model",
        "Task": "tasks",
        "Goal": "tasks",
        "Questionnaire": "questionnaire",
    }.items()
}

__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)
__all__ = sorted(_SOURCES)
