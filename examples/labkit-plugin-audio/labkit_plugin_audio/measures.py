"""The plugin's trial measure: prompts delivered per minute, a ``labkit.measures`` entry point.

labkit computes it for every trial when a protocol's ``analysis.measures`` names it, from the
trial's records (:class:`labkit.record.measures.TrialRecords`): the prompt decisions labkit
recorded on ``/autonomy/prompt`` and the control ticks. In a condition whose channels include
``audio``, a delivered prompt is an earcon played, so this is the cue rate a participant heard:

.. math:: r = \\frac{N_{\\text{delivered}}}{T / 60}

with :math:`T` the trial's duration in seconds (its end, else its last tick).
"""

from __future__ import annotations

import math

from labkit.record.measures import TrialRecords

__all__ = ["CUES_PER_MINUTE", "CuesPerMinute"]


class CuesPerMinute:
    """Prompts delivered per minute of trial (a :class:`labkit.record.measures.TrialMeasure`).

    >>> import pandas as pd
    >>> records = TrialRecords(1, "P01", "audio", "sorting", 0, 30.0,
    ...     pd.DataFrame({"t_s": [0.0, 29.9]}),
    ...     pd.DataFrame({"t_s": [2.0, 9.0, 20.0], "delivered": [True, False, True]}))
    >>> CUES_PER_MINUTE.compute(records)
    4.0
    """

    name = "cues_per_minute"
    unit = "1/min"
    label = "Cues per minute (1/min)"
    definition = (
        "prompts delivered per minute of trial time (in a condition with the audio channel, "
        "the earcons played)"
    )
    missing = "the trial lasted no time"
    decimals = 2

    def compute(self, records: TrialRecords) -> float:
        """:math:`N_{delivered} / (T / 60)`; NaN for a trial of no duration."""
        ticks = records.ticks["t_s"]
        end = records.end_s if records.end_s is not None else float(ticks.iloc[-1])
        minutes = (end - float(ticks.iloc[0])) / 60.0 if len(ticks) else 0.0
        delivered = int(records.prompts["delivered"].astype(bool).sum())
        return delivered / minutes if minutes > 0 else math.nan


#: The measure the entry point ``labkit.measures: cues_per_minute`` names.
CUES_PER_MINUTE = CuesPerMinute()
