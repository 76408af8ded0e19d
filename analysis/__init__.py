"""Offline analysis of labkit studies: metrics, reliability, ANOVA, figures, reports.

Pure functions from the tidy DataFrames that :mod:`labkit.record` produces; never imports the
devices or the study runner.
"""

from analysis._data import AnalysisInputError, DuplicatesAveragedWarning
from analysis.anova import friedman, posthoc, rm_anova
from analysis.reliability import alpha_if_deleted, cronbach_alpha, score_items

__all__ = [
    "AnalysisInputError",
    "DuplicatesAveragedWarning",
    "alpha_if_deleted",
    "cronbach_alpha",
    "friedman",
    "posthoc",
    "rm_anova",
    "score_items",
]
