"""Internal consistency of questionnaire scales: reverse-coding and Cronbach's alpha.

:func:`cronbach_alpha` is the alpha of one set of independent responses (one condition of a
within-subjects study: one response per participant); :func:`person_means` turns the repeated
responses of a within-subjects study into one independent row per participant, for the
between-person alpha that :func:`analysis.pipeline.reliability_table` reports beside them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from labkit.errors import AnalysisInputError

__all__ = [
    "PERSON_MEANS",
    "alpha_if_deleted",
    "alpha_table",
    "cronbach_alpha",
    "person_means",
    "score_items",
    "undefined_alpha",
]

#: The ``condition`` of the between-person row of :func:`alpha_table`.
PERSON_MEANS = "person means"


def score_items(
    answers: pd.DataFrame | pd.Series,
    *,
    reverse: Mapping[str, bool] | Sequence[bool] | pd.Series | bool,
    scale_max: int = 7,
    scale_min: int = 1,
) -> pd.DataFrame | pd.Series:
    """Apply reverse-coding to Likert answers.

    Parameters
    ----------
    answers : :py:class:`pandas.DataFrame` or :py:class:`pandas.Series`
        Raw answers on the integer scale ``scale_min`` … ``scale_max``. A DataFrame has one
        column per item; a Series is one item per element (the long form of a questionnaire).
    reverse : mapping, sequence of bool, Series or bool
        Which items are reverse-coded (from the protocol). For a DataFrame, a mapping from
        column name to flag (columns not named are not reversed); for a Series, one flag per
        element (or a single flag for all).
    scale_max, scale_min : int
        The ends of the answer scale (7 and 1 for a 7-point Likert item).

    Returns
    -------
    scored : same type as ``answers``
        Floats; reversed items become :math:`x_{\\min} + x_{\\max} - x`. Missing answers stay NaN.

    Notes
    -----
    Reverse-coding mirrors the answer about the scale's midpoint, so "strongly agree" (7) with a
    negatively phrased item counts as "strongly disagree" (1):

    .. math:: x' = x_{\\min} + x_{\\max} - x

    Answers outside the scale raise :class:`~analysis._data.AnalysisInputError` instead of being
    silently mirrored to impossible values.

    Examples
    --------
    >>> import pandas as pd
    >>> from analysis.reliability import score_items
    >>> raw = pd.DataFrame({"q1": [7, 5, 2], "q2": [1, 3, 6]})
    >>> score_items(raw, reverse={"q2": True})
        q1   q2
    0  7.0  7.0
    1  5.0  5.0
    2  2.0  2.0
    >>> score_items(pd.Series([1, 4, 7]), reverse=[False, True, True]).tolist()
    [1.0, 4.0, 1.0]
    """
    if scale_max <= scale_min:
        raise AnalysisInputError(f"scale_max ({scale_max}) must exceed scale_min ({scale_min})")
    values = answers.astype(float)
    bad = values.notna() & ((values < scale_min) | (values > scale_max))
    if bool(np.asarray(bad).any()):
        found = np.asarray(values)[np.asarray(bad)]
        raise AnalysisInputError(
            f"answers must lie in {scale_min}..{scale_max}; found {sorted(set(found.tolist()))}"
        )
    mirrored = scale_min + scale_max - values
    if isinstance(values, pd.DataFrame):
        if not isinstance(reverse, Mapping):
            raise AnalysisInputError(
                "for a DataFrame of items, give reverse as a mapping {column: bool}"
            )
        unknown = [name for name in reverse if name not in values.columns]
        if unknown:
            raise AnalysisInputError(f"reverse names unknown items {unknown}")
        out = values.copy()
        for name, flag in reverse.items():
            if flag:
                out[name] = mirrored[name]
        return out
    if isinstance(reverse, Mapping):
        raise AnalysisInputError("for a Series of answers, give one reverse flag per element")
    flags = np.broadcast_to(np.asarray(reverse, dtype=bool), values.shape)
    return values.where(~flags, mirrored)


def _complete_items(items: pd.DataFrame) -> pd.DataFrame:
    if not isinstance(items, pd.DataFrame):
        raise AnalysisInputError(
            f"expected a wide DataFrame (one column per item), found {type(items).__name__}"
        )
    complete = items.astype(float).dropna()
    n, k = complete.shape
    if k < 2 or n < 2:
        raise AnalysisInputError(
            f"Cronbach's alpha needs at least 2 items and 2 complete responses; "
            f"found {k} items and {n} complete responses"
        )
    return complete


def _alpha(covariance: np.ndarray) -> float:
    k = covariance.shape[0]
    total = covariance.sum()
    if total <= 0:
        return float("nan")
    return float(k / (k - 1) * (1 - np.trace(covariance) / total))


def cronbach_alpha(items: pd.DataFrame, *, ci: float = 0.95) -> dict[str, float]:
    """Cronbach's alpha of a scale, with Feldt's F-based confidence interval.

    Parameters
    ----------
    items : :py:class:`pandas.DataFrame`
        Scored items (already reverse-coded): one column per item, one row per response (here:
        one participant × condition). Rows with a missing item are dropped (listwise, as SPSS's
        RELIABILITY does).
    ci : float
        Confidence level of the interval (0.95).

    Returns
    -------
    result : dict
        * ``'alpha'``: Cronbach's alpha
        * ``'ci_low'``, ``'ci_high'``: the confidence interval (Feldt)
        * ``'alpha_standardized'``: alpha from the mean inter-item correlation
        * ``'n'``: complete responses used; ``'k'``: items

    Notes
    -----
    With :math:`k` items of variances :math:`\\sigma_i^2` and total-score variance
    :math:`\\sigma_X^2`,

    .. math:: \\alpha = \\frac{k}{k-1}\\left(1 - \\frac{\\sum_i \\sigma_i^2}{\\sigma_X^2}\\right)

    The standardized alpha uses the mean off-diagonal correlation :math:`\\bar r`:
    :math:`\\alpha_{std} = k\\bar r / (1 + (k-1)\\bar r)`.

    Feldt (1965) showed that :math:`(1-\\alpha)/(1-\\hat\\alpha)` follows an F distribution with
    :math:`n-1` and :math:`(n-1)(k-1)` degrees of freedom, so the :math:`1-\\gamma` interval is

    .. math:: \\left[1 - (1-\\hat\\alpha) F_{1-\\gamma/2},\\;
        1 - (1-\\hat\\alpha) F_{\\gamma/2}\\right]

    (this is also the interval of the consistency ICC(3,k), to which alpha is equal). Unlike
    :func:`pingouin.cronbach_alpha`, the bounds are not rounded.

    References
    ----------
    .. [1] Cronbach, L. J. (1951). Coefficient alpha and the internal structure of tests.
       Psychometrika, 16(3), 297-334.
    .. [2] Feldt, L. S. (1965). The approximate sampling distribution of Kuder-Richardson
       reliability coefficient twenty. Psychometrika, 30(3), 357-370.

    Examples
    --------
    Three items answered by five people:

    >>> import pandas as pd
    >>> from analysis.reliability import cronbach_alpha
    >>> items = pd.DataFrame({"q1": [2, 4, 5, 6, 7], "q2": [3, 4, 4, 6, 6], "q3": [1, 3, 5, 5, 7]})
    >>> result = cronbach_alpha(items)
    >>> round(result["alpha"], 3), round(result["ci_low"], 3), round(result["ci_high"], 3)
    (0.952, 0.759, 0.995)
    """
    if not 0 < ci < 1:
        raise AnalysisInputError(f"ci must lie strictly between 0 and 1; found {ci}")
    complete = _complete_items(items)
    n, k = complete.shape
    alpha = _alpha(complete.cov().to_numpy())
    correlation = complete.corr().to_numpy()
    mean_r = correlation[~np.eye(k, dtype=bool)].mean()
    standardized = float(k * mean_r / (1 + (k - 1) * mean_r))
    tail = (1 - ci) / 2
    df1, df2 = n - 1, (n - 1) * (k - 1)
    low = 1 - (1 - alpha) * stats.f.isf(tail, df1, df2)
    high = 1 - (1 - alpha) * stats.f.isf(1 - tail, df1, df2)
    return {
        "alpha": alpha,
        "ci_low": float(low),
        "ci_high": float(high),
        "alpha_standardized": standardized,
        "n": float(n),
        "k": float(k),
    }


def alpha_if_deleted(items: pd.DataFrame) -> pd.Series:
    """Cronbach's alpha of the scale with each item left out in turn.

    Parameters
    ----------
    items : :py:class:`pandas.DataFrame`
        Scored items, one column per item (at least 3, so that two remain), rows as in
        :func:`cronbach_alpha` (listwise complete over all items).

    Returns
    -------
    alphas : :py:class:`pandas.Series`
        Indexed by item: alpha of the other items. An item whose removal raises alpha above the
        full scale's is a candidate for revision.

    Notes
    -----
    .. math:: \\alpha_{(-j)} = \\frac{k-1}{k-2}\\left(1 -
       \\frac{\\sum_{i \\ne j} \\sigma_i^2}{\\sigma_{X-j}^2}\\right)

    computed on the same complete rows as the full-scale alpha (SPSS's "Cronbach's Alpha if
    Item Deleted").

    Examples
    --------
    >>> import pandas as pd
    >>> from analysis.reliability import alpha_if_deleted
    >>> items = pd.DataFrame({"q1": [2, 4, 5, 6, 7], "q2": [3, 4, 4, 6, 6], "q3": [7, 1, 5, 2, 3]})
    >>> alpha_if_deleted(items).round(3)
    q1   -2.108
    q2   -2.419
    q3    0.932
    Name: alpha_if_deleted, dtype: float64
    """
    complete = _complete_items(items)
    if complete.shape[1] < 3:
        raise AnalysisInputError(
            f"alpha if deleted needs at least 3 items; found {complete.shape[1]}"
        )
    covariance = complete.cov().to_numpy()
    values = []
    for j in range(covariance.shape[0]):
        keep = [i for i in range(covariance.shape[0]) if i != j]
        values.append(_alpha(covariance[np.ix_(keep, keep)]))
    return pd.Series(values, index=complete.columns, name="alpha_if_deleted")


def person_means(
    items: pd.DataFrame, *, person: str = "participant", condition: str = "condition"
) -> pd.DataFrame:
    """Each person's item scores averaged over their conditions, condition effects removed.

    Parameters
    ----------
    items : :py:class:`pandas.DataFrame`
        Scored items, one column per item, indexed by ``(person, condition)``: one row per
        questionnaire a person filled in (a within-subjects study's repeated responses). Rows
        with a missing item are dropped first (listwise, as in :func:`cronbach_alpha`).
    person, condition : str
        The index levels naming the person and the condition.

    Returns
    -------
    means : :py:class:`pandas.DataFrame`
        One row per person (indexed by ``person``), one column per item: the person's mean of
        the condition-centred item scores, plus the item's grand mean. These rows are
        independent, so :func:`cronbach_alpha` of them is the scale's between-person alpha.

    Notes
    -----
    With :math:`x_{pci}` person :math:`p`'s score on item :math:`i` in condition :math:`c`,
    :math:`\\bar x_{\\cdot ci}` the item's mean in condition :math:`c` and :math:`C_p` the
    conditions in which :math:`p` answered every item,

    .. math:: m_{pi} = \\bar x_{\\cdot\\cdot i} + \\frac{1}{|C_p|}
        \\sum_{c \\in C_p} \\left(x_{pci} - \\bar x_{\\cdot ci}\\right)

    When every person answered in every condition the centring only shifts each item by a
    constant and leaves alpha unchanged; it matters when someone missed a condition, whose
    effect would otherwise move that person's means.

    Examples
    --------
    Two people, two conditions; condition ``b`` raises both items by 2 for everyone:

    >>> import pandas as pd
    >>> from analysis.reliability import person_means
    >>> index = pd.MultiIndex.from_tuples(
    ...     [("p1", "a"), ("p1", "b"), ("p2", "a"), ("p2", "b")],
    ...     names=["participant", "condition"])
    >>> items = pd.DataFrame({"q1": [1, 3, 2, 4], "q2": [2, 4, 4, 6]}, index=index)
    >>> person_means(items).to_dict("index")
    {'p1': {'q1': 2.0, 'q2': 3.0}, 'p2': {'q1': 3.0, 'q2': 5.0}}
    """
    missing = [name for name in (person, condition) if name not in items.index.names]
    if missing:
        raise AnalysisInputError(
            f"person means need items indexed by ({person}, {condition}); the index has "
            f"levels {list(items.index.names)}; index the wide table by both"
        )
    complete = items.astype(float).dropna()
    by_condition = complete.groupby(level=condition, observed=True)
    centred = complete - by_condition.transform("mean")
    return centred.groupby(level=person, observed=True).mean() + complete.mean()


def undefined_alpha(items: pd.DataFrame) -> str:
    """Why :func:`cronbach_alpha` of ``items`` leaves alpha or standardized alpha undefined.

    Parameters
    ----------
    items : :py:class:`pandas.DataFrame`
        Scored items, one column per item, one row per response (as :func:`cronbach_alpha`).

    Returns
    -------
    reason : str
        ``""`` when both are defined; else one sentence for a reader of the report: too few
        items or complete responses, a total score that never varies (alpha is 0/0), or the
        items answered alike by everyone (their correlations, and so the standardized alpha,
        are 0/0 while alpha, from covariances, is defined).

    Examples
    --------
    >>> import pandas as pd
    >>> from analysis.reliability import undefined_alpha
    >>> undefined_alpha(pd.DataFrame({"q1": [7, 7, 7], "q2": [5, 6, 7]}))
    'standardized α undefined: q1 has the same answer in every response, so its correlations are 0/0 (α, from covariances, is defined)'
    >>> undefined_alpha(pd.DataFrame({"q1": [1, 2, 3], "q2": [2, 1, 3]}))
    ''
    """  # noqa: E501
    complete = items.astype(float).dropna()
    n, k = complete.shape
    if k < 2:
        return f"α undefined: a scale of {k} item (alpha needs at least 2)"
    if n < 2:
        return f"α undefined: {n} complete response (alpha needs at least 2)"
    if complete.sum(axis=1).var() <= 0:
        return "α undefined: every response has the same total score (no variance)"
    constant = [str(c) for c in complete.columns if complete[c].var() <= 0]
    if not constant:
        return ""
    names = ", ".join(constant)
    verb, pronoun = ("has", "its") if len(constant) == 1 else ("have", "their")
    return (
        f"standardized α undefined: {names} {verb} the same answer in every response, so "
        f"{pronoun} correlations are 0/0 (α, from covariances, is defined)"
    )


#: The columns of :func:`alpha_table` after its key column: one row per condition (and the
#: person means) of each group of items.
ALPHA_COLUMNS = (
    "condition",
    "alpha",
    "ci_low",
    "ci_high",
    "alpha_standardized",
    "n",
    "k",
    "reliable",
    "note",
)


def alpha_table(
    scored: pd.DataFrame, *, key: str, order: Sequence[str], minimum: float = 0.7
) -> pd.DataFrame:
    """Cronbach's alpha of each group of items (``key``: a scale, an instrument's score) per
    condition, then of each participant's means (:func:`person_means`).

    Parameters
    ----------
    scored : DataFrame
        Long item scores: ``participant, condition, <key>, item, scored``.
    key : str
        The column that groups the items into scales.
    order : sequence of str
        The condition order (the rows follow it).
    minimum : float
        Alpha at which a scale counts as reliable.

    Returns
    -------
    DataFrame
        ``<key>, condition, alpha, ci_low, ci_high, alpha_standardized, n, k, reliable,
        note`` (see :func:`analysis.pipeline.reliability_table`): a group of one item has no
        alpha (NaN, ``k = 1``) and ``note`` says why an alpha is undefined.
    """
    rows = []
    for scale, items in scored.groupby(key, sort=False):
        wide_all = items.pivot_table(
            index=["participant", "condition"], columns="item", values="scored"
        )
        answered = wide_all.index.get_level_values("condition")
        groups = [(c, wide_all.xs(c, level="condition")) for c in order if c in answered]
        groups.append((PERSON_MEANS, person_means(wide_all)))
        for condition, wide in groups:
            row: dict[str, Any] = {key: scale, "condition": condition}
            if wide.shape[1] >= 2 and len(wide.dropna()) >= 2:
                row.update(cronbach_alpha(wide))
            else:
                row.update(
                    alpha=np.nan,
                    ci_low=np.nan,
                    ci_high=np.nan,
                    alpha_standardized=np.nan,
                    n=float(len(wide.dropna())),
                    k=float(wide.shape[1]),
                )
            row["reliable"] = bool(row["alpha"] >= minimum) if np.isfinite(row["alpha"]) else None
            row["note"] = undefined_alpha(wide)
            rows.append(row)
    return pd.DataFrame(
        rows,
        columns=[key, *ALPHA_COLUMNS],
    )
