"""The report's tables as text: one number format per column, the same in every rendering.

:func:`format_column` decides how a column's numbers read (counts as integers, p-values in APA
style, every other number with the same decimals down the column) and formats its cells;
:func:`markdown_table`, :func:`html_table` and :func:`console_table` lay the same cells out for
``report.md``, ``report.html`` and the console of ``labkit analyze``, so a value reads alike
wherever it is shown.
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Sequence
from typing import SupportsFloat, TypeGuard

import numpy as np
import pandas as pd

from labkit.clock import utc_iso

__all__ = [
    "COUNT_COLUMNS",
    "HEADERS",
    "P_COLUMNS",
    "console_table",
    "format_cell",
    "format_column",
    "html_table",
    "markdown_table",
]

#: Columns that hold counts (printed as integers).
COUNT_COLUMNS = frozenset(
    {
        "n",
        "k",
        "n_dropped",
        "trials",
        "sessions",
        "records",
        "participants",
        "ddof1",
        "ddof2",
        "dof",
        "notes",
        "deviations",
    }
)
#: Columns that hold p-values.
P_COLUMNS = re.compile(r"^(p|p_.*|p \(.*\)|.* / (none|holm|bonferroni|fdr_bh|sidak))$")
#: Display names of the tables' columns.
HEADERS = {
    "p_unc": "p",
    "p_corr": "p (corrected)",
    "p_gg": "p (GG)",
    "p_hf": "p (HF)",
    "eps_gg": "ε (GG)",
    "eps_hf": "ε (HF)",
    "np2": "ηp²",
    "ng2": "ηG²",
    "W_mauchly": "Mauchly's W",
    "p_mauchly": "p (Mauchly)",
    "ddof1": "df1",
    "ddof2": "df2",
    "dof": "df",
    "mean_diff": "mean diff (A − B)",
    "ci_low": "95% CI low",
    "ci_high": "95% CI high",
    "hedges": "Hedges' g",
    "padjust": "correction",
    "alpha_standardized": "standardized α",
    "alpha": "α",
}

#: Decimals of a column of ordinary numbers (three, as APA reports statistics).
_DECIMALS = 3
_MINUS = "\u2212"


def _is_number(value: object) -> TypeGuard[SupportsFloat]:
    return isinstance(value, int | float | np.integer | np.floating) and not isinstance(
        value, bool | np.bool_
    )


def _decimals(numbers: Sequence[float]) -> int:
    """Three, or more when every number of the column is below 0.01 in size (then enough for
    two significant digits of the largest), so a column of small numbers is not all zeros."""
    sizes = [abs(v) for v in numbers if math.isfinite(v) and v != 0]
    if not sizes or max(sizes) >= 0.01:
        return _DECIMALS
    return min(12, 1 - math.floor(math.log10(max(sizes))))


def _p_text(p: float) -> str:
    """APA: ``< .001`` below .001, else three decimals without the leading zero."""
    return "< .001" if p < 0.001 else f"{p:.3f}".replace("0.", ".", 1)


def _signed(text: str) -> str:
    """A true minus sign (U+2212), as typeset tables use."""
    return _MINUS + text[1:] if text.startswith("-") else text


def format_column(values: Sequence[object], column: str = "") -> list[str]:
    """The cells of one table column, every number in the column in one format.

    Parameters
    ----------
    values : sequence
        The column's values (numbers, booleans, strings, None/NaN).
    column : str
        The column's name, which says what its numbers are: a count (:data:`COUNT_COLUMNS`),
        a p-value (:data:`P_COLUMNS`), a ``*_utc_ns`` timestamp or an ordinary number.

    Returns
    -------
    list of str
        One cell per value: empty for a missing value, ``yes``/``no`` for a boolean; counts
        as integers; p-values in APA style (``< .001``, else three decimals without the
        leading zero: ``.027``); other numbers with the same number of decimals down the
        column (three, more only when all of them are below 0.01), never in scientific
        notation; a true minus sign (−); ±∞ as ``∞``/``−∞``; timestamps as ISO 8601 UTC.

    Examples
    --------
    >>> format_column([0.000197, 0.027, 0.5], "p (GG)")
    ['< .001', '.027', '.500']
    >>> format_column([0.000197, 0.027, -1.5], "mean_diff")
    ['0.000', '0.027', '−1.500']
    >>> format_column([0.0012, 0.00034], "W_mauchly")
    ['0.0012', '0.0003']
    >>> format_column([40.0, 9, float("nan")], "n")
    ['40', '9', '']
    >>> format_column([float("inf"), float("-inf"), 2.0], "F")
    ['∞', '−∞', '2.000']
    """
    finite = [float(v) for v in values if _is_number(v) and math.isfinite(float(v))]
    counts = column in COUNT_COLUMNS and all(v.is_integer() for v in finite)
    decimals = _decimals(finite)
    cells = []
    for value in values:
        if value is None or value is pd.NA or value is pd.NaT:
            cells.append("")
        elif isinstance(value, bool | np.bool_):
            cells.append("yes" if value else "no")
        elif _is_number(value):
            number = float(value)
            if math.isnan(number):
                cells.append("")
            elif math.isinf(number):  # F of a scale whose error variance is 0
                cells.append("∞" if number > 0 else "−∞")
            elif column.endswith("_utc_ns"):
                cells.append(utc_iso(int(number)) or "")
            elif counts:
                cells.append(_signed(str(int(number))))
            elif P_COLUMNS.match(column):
                cells.append(_p_text(number))
            else:
                cells.append(_signed(f"{number:.{decimals}f}"))
        else:
            cells.append(str(value))
    return cells


def format_cell(value: object, column: str = "") -> str:
    """One cell as :func:`format_column` formats it in a column of its own.

    >>> format_cell(40.0, "n"), format_cell(0.00017, "p_gg"), format_cell(0.0326, "p")
    ('40', '< .001', '.033')
    >>> format_cell(2.71828), format_cell(-0.5), format_cell(float("nan"))
    ('2.718', '−0.500', '')
    """
    return format_column([value], column)[0]


def _cells(frame: pd.DataFrame) -> tuple[list[str], list[list[str]]]:
    """The display headers and the formatted rows of ``frame``."""
    headers = [HEADERS.get(str(c), str(c)) for c in frame.columns]
    columns = [format_column(frame[c].tolist(), str(c)) for c in frame.columns]
    rows = [list(row) for row in zip(*columns, strict=True)] if columns else []
    return headers, rows


def _numeric(frame: pd.DataFrame) -> list[bool]:
    return [
        pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c])
        for c in frame.columns
    ]


def markdown_table(frame: pd.DataFrame) -> str:
    """A GitHub-flavoured Markdown table of ``frame`` (cells by :func:`format_column`).

    >>> import pandas as pd
    >>> print(markdown_table(pd.DataFrame({"a": [1.23456, 10.0], "n": [40.0, 3.0]})))
    | a | n |
    |---|---|
    | 1.235 | 40 |
    | 10.000 | 3 |
    """
    if frame.empty:
        return "_(none)_"
    headers, rows = _cells(frame)
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def _unbroken(text: str) -> bool:
    """Short cells and identifiers (timestamps, hashes, platform strings) never wrap."""
    return len(text) <= 24 or (" " not in text and len(text) <= 60)


def html_table(frame: pd.DataFrame) -> str:
    """An HTML table of ``frame`` (cells by :func:`format_column`); numbers right-aligned.

    Numbers, identifiers and timestamps never break inside a cell; prose may.

    >>> import pandas as pd
    >>> html_table(pd.DataFrame({"p_gg": [0.0002]}))
    '<table><thead><tr><th>p (GG)</th></tr></thead><tbody><tr><td class="num">&lt; .001</td></tr></tbody></table>'
    """  # noqa: E501
    if frame.empty:
        return "<p><em>(none)</em></p>"
    headers, rows = _cells(frame)
    numeric = _numeric(frame)
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headers)
    body = []
    for row in rows:
        cells = "".join(
            f'<td class="{"num" if num else "id" if _unbroken(text) else "text"}">'
            f"{html.escape(text)}</td>"
            for text, num in zip(row, numeric, strict=True)
        )
        body.append(f"<tr>{cells}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def console_table(frame: pd.DataFrame) -> str:
    """``frame`` as aligned plain text for a terminal or a file: numbers right-aligned, text
    left, two spaces between columns, never wrapped (cells by :func:`format_column`).

    >>> import pandas as pd
    >>> print(console_table(pd.DataFrame({"measure": ["a", "bb"], "p_gg": [0.00004, 0.0326]})))
    measure  p (GG)
    a        < .001
    bb         .033
    """
    if frame.empty:
        return "(none)"
    headers, rows = _cells(frame)
    numeric = _numeric(frame)
    widths = [max(len(text) for text in column) for column in zip(headers, *rows, strict=True)]

    def line(texts: Sequence[str]) -> str:
        cells = [
            text.rjust(width) if num else text.ljust(width)
            for text, width, num in zip(texts, widths, numeric, strict=True)
        ]
        return "  ".join(cells).rstrip()

    return "\n".join([line(headers), *(line(row) for row in rows)])
