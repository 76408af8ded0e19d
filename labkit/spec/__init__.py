"""The study's specifications: what a protocol says and what a recording may contain.

The vocabulary every other layer shares, with no behaviour beyond parsing and validating it
(it imports only :mod:`labkit.errors`):

* :mod:`~labkit.spec.protocol` — the protocol model, loaded and validated from YAML
  (:func:`load_protocol`); :mod:`~labkit.spec.protocol_schema` its JSON Schema and semantic
  checks; the bundled protocol files are data in :mod:`labkit.protocols`.
* :mod:`~labkit.spec.tasks` — the task model (goals, obstacles, prompts, forgetting).
* :mod:`~labkit.spec.questionnaire` — the Likert questionnaire and its scales.
* :mod:`~labkit.spec.channels` — every MCAP topic labkit records and its JSON Schema.

Named ``spec`` rather than ``protocol`` so that it does not sit beside the data folder
``labkit/protocols/`` under a near-identical name, and because it specifies recordings as well
as protocols.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {name: f"labkit.spec.{module}" for name, module in {
    "Protocol": "protocol", "load_protocol": "protocol", "validate_protocol": "protocol",
    "bundled_protocol": "protocol", "parse_protocol": "protocol",
    "Task": "tasks", "Goal": "tasks",
    "Questionnaire": "questionnaire",
    "CHANNELS": "channels", "Channel": "channels", "required_topics": "channels",
    "validate_message": "channels",
}.items()}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)
