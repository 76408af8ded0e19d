"""Text cells a spreadsheet would run as formulas, defused in the exported CSV files.

A spreadsheet program opening a CSV file treats a cell that begins with ``=``, ``+``, ``-`` or
``@`` as a formula (and some treat a leading tab or carriage return the same way), so text a
participant or an experimenter typed (``--gender '=HYPERLINK(...)'``, a note) could run in the
analyst's spreadsheet: "CSV injection". :func:`defuse_formulas` puts an apostrophe before such
a text cell, the usual remedy (OWASP), which spreadsheets show as text and never evaluate.
Numbers are not text and are never changed (``-0.5`` in a numeric column stays a number).

The data dictionary of every CSV export says so (:data:`DICTIONARY_NOTE`): to get the text as
recorded, drop the first character of a cell that starts with ``'`` and then one of these.

Examples
--------
>>> import pandas as pd
>>> frame = pd.DataFrame({"gender": ["=HYPERLINK(1)", "female", "+x", "@a", "\\tb", "'=y"],
...                       "value": [-1.5, 2.0, 3.0, 4.0, 5.0, 6.0]})
>>> defuse_formulas(frame)["gender"].tolist()
["'=HYPERLINK(1)", 'female', "'+x", "'@a", "'\\tb", "''=y"]
>>> defuse_formulas(frame)["value"].tolist()[0]
-1.5
"""

from __future__ import annotations

import pandas as pd

__all__ = ["DICTIONARY_NOTE", "FORMULA_STARTS", "defuse_formulas"]

#: First characters that make a spreadsheet read a cell as a formula.
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")

#: The sentence every CSV export's data dictionary carries.
DICTIONARY_NOTE = (
    "Text cells that begin with =, +, -, @, a tab or a carriage return (or with an apostrophe "
    "followed by one of them) are written with one apostrophe (') before them, so that a "
    "spreadsheet shows them as text instead of running them as formulas (CSV injection); drop "
    "that first apostrophe to get the text as recorded."
)


def _defused(value: object) -> object:
    if isinstance(value, str) and value.lstrip("'").startswith(FORMULA_STARTS):
        return "'" + value
    return value


def defuse_formulas(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` with an apostrophe before every text cell a spreadsheet would run.

    A cell already starting with apostrophes before such a character gets one more, so that
    dropping the first apostrophe always gives back the text as recorded.
    """
    text = [
        c
        for c in frame.columns
        if frame[c].dtype == object or pd.api.types.is_string_dtype(frame[c])
    ]
    if not text:
        return frame
    return frame.assign(**{str(c): frame[c].map(_defused) for c in text})
