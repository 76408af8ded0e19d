"""Offline analysis of labkit studies: metrics, reliability, ANOVA, figures, reports.

Pure functions from the tidy DataFrames that :mod:`labkit.record` produces; never imports the
devices or the study runner.
"""

__all__: list[str] = []
