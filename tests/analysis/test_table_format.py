"""The report's tables read alike in Markdown, HTML and on the console: one format per column."""

from __future__ import annotations

import re
from html.parser import HTMLParser

import numpy as np
import pandas as pd
import pytest

from analysis.pipeline import analyze
from analysis.report import main_table
from analysis.table_format import console_table, format_column, html_table, markdown_table


class _Cells(HTMLParser):
    """The text of every <th> and <td>, row by row."""

    def __init__(self) -> None:
        super().__init__()
        self.rows: list[list[str]] = []
        self._cell: list[str] | None = None

    def handle_starttag(self, tag: str, attrs) -> None:
        if tag == "tr":
            self.rows.append([])
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag: str) -> None:
        if tag in ("td", "th") and self._cell is not None:
            self.rows[-1].append("".join(self._cell))
            self._cell = None

    def handle_data(self, data: str) -> None:
        if self._cell is not None:
            self._cell.append(data)


def _html_rows(frame: pd.DataFrame) -> list[list[str]]:
    parser = _Cells()
    parser.feed(html_table(frame))
    return parser.rows


def _markdown_rows(frame: pd.DataFrame) -> list[list[str]]:
    lines = markdown_table(frame).splitlines()
    return [
        [c.strip() for c in line.strip("|").split(" | ")] for i, line in enumerate(lines) if i != 1
    ]


def _console_rows(frame: pd.DataFrame) -> list[list[str]]:
    # columns are two spaces apart and no cell here holds two spaces in a row
    return [re.split(r" {2,}", line.strip()) for line in console_table(frame).splitlines()]


RENDERINGS = {"markdown": _markdown_rows, "html": _html_rows, "console": _console_rows}

#: The mixture of the issue: a p of 1.97e-4 among ordinary ones, a statistic as small.
MIXED = pd.DataFrame(
    {
        "measure": ["interaction_time_s", "distractor_score", "teaching_efficiency"],
        "mean_diff": [0.000197, -0.027, 12.5],
        "p_gg": [0.000197, 0.027, 0.5],
        "n": [10.0, 10.0, 9.0],
    }
)


@pytest.mark.parametrize("rendering", sorted(RENDERINGS))
def test_one_number_format_per_column_in_every_rendering(rendering: str) -> None:
    rows = RENDERINGS[rendering](MIXED)
    assert rows[0] == ["measure", "mean diff (A − B)", "p (GG)", "n"]
    columns = list(zip(*rows[1:], strict=True))
    assert list(columns[2]) == ["< .001", ".027", ".500"]  # APA p, never 1.97×10⁻⁴
    assert list(columns[1]) == ["0.000", "−0.027", "12.500"]  # three decimals down the column
    assert list(columns[3]) == ["10", "10", "9"]
    assert not any("×10" in cell or "e-" in cell for row in rows for cell in row)


def test_the_three_renderings_show_the_same_cells() -> None:
    frame = MIXED.assign(ci_low=[-1.5, float("nan"), float("-inf")], reliable=[True, False, None])
    markdown, page, console = (RENDERINGS[r](frame) for r in ("markdown", "html", "console"))
    assert markdown == page
    # the console leaves an empty cell blank, so its rows are the others without the blanks
    assert console == [[c for c in row if c] for row in page]
    assert page[1][-2:] == ["−1.500", "yes"] and page[3][-2:] == ["−∞", ""]


def test_a_column_of_small_numbers_keeps_two_significant_digits() -> None:
    assert format_column([0.0012, 0.00034, 0.0], "W_mauchly") == ["0.0012", "0.0003", "0.0000"]
    assert format_column([0.0012, 0.5], "W_mauchly") == ["0.001", "0.500"]


def _strong_effect(seed: int = 2) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    shift = {"gui": 0.0, "haptic": -1.0, "ar": -2.0}
    rows = [
        (p, c, t, f"{p}-{c}-{t}", "interaction_time_s", 10 + shift[c] + rng.normal(0, 0.1))
        for p in range(8)
        for c in shift
        for t in ("a", "b")
    ]
    return pd.DataFrame(
        rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )


def test_console_main_table_reads_like_the_html() -> None:
    result = analyze(
        _strong_effect(), order=["gui", "haptic", "ar"], measures=["interaction_time_s"]
    )
    table = main_table(result)
    assert float(table["p (GG)"].iloc[0]) < 0.001  # where the console used to print 0.0000
    console, page = _console_rows(table), _html_rows(table)
    assert (
        console[0] == page[0] == ["measure", "gui", "haptic", "ar", "F", "df", "p (GG)", "ηp²", "n"]
    )
    assert console[1] == page[1]
    assert page[1][page[0].index("p (GG)")] == "< .001"
    assert page[1][page[0].index("df")] == "2, 14"
