"""Offline analysis of labkit studies: metrics, reliability, ANOVA, figures, reports.

Pure functions from the tidy DataFrames that :mod:`labkit.record` produces; never imports the
devices or the study runner. Submodules load on first use (pingouin and matplotlib take
seconds to import), so ``import analysis.anova`` loads only what it needs.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

__all__ = [
    "AnalysisInputError",
    "DuplicatesAveragedWarning",
    "alpha_if_deleted",
    "cronbach_alpha",
    "factorial_anova",
    "factorial_posthoc",
    "friedman",
    "hypothesis_table",
    "posthoc",
    "rm_anova",
    "score_items",
]

_WHERE = {
    "AnalysisInputError": "labkit.errors",
    "DuplicatesAveragedWarning": "analysis._data",
    "alpha_if_deleted": "analysis.reliability",
    "cronbach_alpha": "analysis.reliability",
    "score_items": "analysis.reliability",
    "factorial_anova": "analysis.factorial",
    "factorial_posthoc": "analysis.factorial",
    "friedman": "analysis.anova",
    "hypothesis_table": "analysis.hypotheses",
    "posthoc": "analysis.anova",
    "rm_anova": "analysis.anova",
}


__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
