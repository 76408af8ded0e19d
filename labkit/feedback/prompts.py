"""The prompt log: every prompt the inference decides on, recorded in every condition.

This is not a feedback channel: whether or not the condition delivers prompts, the trial
records each decision on ``/autonomy/prompt`` (``event: "decided"``) with the information gain
of every candidate, so that analysis can ask when the robot *would* have asked. ``delivered`` is
``True`` only where the condition has a channel that delivers prompts (the haptic channel),
which then also records the device's acknowledgement.

Examples
--------
>>> import numpy as np
>>> log = PromptLog(("up_down", "left_right"), ("up_down", "left_right"), delivered=False)
>>> log.decision(12, 1, np.array([0.4, 0.9]))["pattern"] is None
True
>>> log.decision(40, 0, np.array([0.7, 0.1]))["seq"], log.count
(1, 2)
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["PromptLog", "pattern_sent"]


def pattern_sent(pattern: str) -> str:
    """The wristband command for a prompt pattern: a squeeze first, then the pattern."""
    return f"squeeze+{pattern}"


class PromptLog:
    """Builds the ``decided`` messages of one trial, numbering prompts from 0.

    Parameters
    ----------
    prompt_ids : tuple of str
        Candidate prompts in the inference's order.
    patterns : tuple of str
        Wristband pattern of each candidate.
    delivered : bool
        Whether this condition delivers prompts (``FeedbackStack.delivers_prompts``).
    """

    def __init__(
        self, prompt_ids: tuple[str, ...], patterns: tuple[str, ...], *, delivered: bool
    ) -> None:
        self.prompt_ids = tuple(prompt_ids)
        self._patterns = tuple(pattern_sent(p) for p in patterns)
        self.delivered = delivered
        #: Prompts decided so far this trial.
        self.count = 0

    def decision(self, index: int, prompt: int, gain: np.ndarray | None) -> dict[str, Any]:
        """The ``/autonomy/prompt`` payload: prompt ``prompt`` decided at tick ``index``."""
        seq = self.count
        self.count += 1
        return {
            "tick": index,
            "seq": seq,
            "event": "decided",
            "prompt_id": self.prompt_ids[prompt],
            "prompt_index": prompt,
            "candidate_ids": self.prompt_ids,
            "info_gain_bits": gain if gain is not None else [],
            "pattern": self._patterns[prompt] if self.delivered else None,
            "delivered": self.delivered,
            "ack": None,
            "ack_latency_ns": None,
        }
