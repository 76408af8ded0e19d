"""The demo's HTML report opened in headless Chromium, as a reader opens it.

Debian's Chromium driven by Playwright's Python package (``executable_path``, no browser
download). The page must render: no literal Markdown, every figure loaded, numbers and
timestamps never broken across lines, no raw nanosecond timestamps, and the simulated data
labelled in the title, the first paragraph and every figure caption.
"""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

_ROOT = Path(__file__).resolve().parents[1] / "conftest.py"
# The root conftest's Chromium and its flags, loaded by path: another folder's conftest.py may
# hold the name ``conftest`` first. Its ``browser`` fixture is the process's one Playwright.
_spec = importlib.util.spec_from_file_location("_root_conftest", _ROOT)
assert _spec is not None and _spec.loader is not None
_root = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_root)
CHROMIUM, CHROMIUM_ARGS = _root.CHROMIUM, _root.CHROMIUM_ARGS


#: What the page exposes to the checks (run in the page).
PAGE_FACTS = """() => {
  const COUNT_HEADERS = ['n', 'k', 'df', 'df1', 'df2', 'sessions', 'trials'];
  const text = document.body.innerText;
  const images = [...document.images].map(i => ({complete: i.complete, w: i.naturalWidth}));
  const broken = [];
  for (const cell of document.querySelectorAll('td.num, td.id')) {
    const range = document.createRange();
    range.selectNodeContents(cell);
    const lines = new Set([...range.getClientRects()].map(r => Math.round(r.top)));
    if (lines.size > 1) broken.push(cell.innerText);
  }
  const captions = [...document.querySelectorAll('figcaption')].map(c => c.innerText);
  const counts = [];
  for (const table of document.querySelectorAll('table')) {
    const heads = [...table.querySelectorAll('th')].map(h => h.innerText.trim());
    for (const row of table.querySelectorAll('tbody tr')) {
      [...row.cells].forEach((cell, i) => {
        if (COUNT_HEADERS.includes(heads[i])) counts.push(cell.innerText.trim());
      });
    }
  }
  return {text, title: document.title, images, broken, captions, counts,
          strong: document.querySelectorAll('strong').length,
          code: document.querySelectorAll('code').length};
}"""


@pytest.mark.slow
def test_demo_report_renders_in_chromium(quick_demo, browser, artifacts_dir: Path) -> None:
    assert quick_demo.proc.returncode == 0, quick_demo.proc.stdout + quick_demo.proc.stderr
    report = quick_demo.folder / "reports" / "analysis" / "report.html"
    chromium = browser.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
    try:
        # a narrow window: wide tables must scroll, not break numbers
        page = chromium.new_page(viewport={"width": 900, "height": 1000})
        page.goto(report.as_uri())
        page.wait_for_load_state("load")
        facts = page.evaluate(PAGE_FACTS)
        page.screenshot(path=str(artifacts_dir / "analysis" / "demo_report.png"), full_page=True)
    finally:
        chromium.close()
    text = facts["text"]
    # Markdown left unrendered: **bold**, `code`, [links](...), _(emphasis)_ (the stars of
    # the significance key, "** p < .01", are meant)
    for pattern in (r"\*\*\w", r"\w\*\*", "`", r"\]\(", r"_\(none\)_"):
        assert not re.search(pattern, text), f"literal Markdown {pattern!r} in the page"
    assert facts["strong"] > 0 and facts["code"] > 0  # the Markdown was rendered, not dropped
    assert len(facts["images"]) == 2
    assert all(image["complete"] and image["w"] > 0 for image in facts["images"])
    assert facts["broken"] == [], "numbers or identifiers broken across lines"
    assert facts["title"].startswith("SIMULATED DATA")
    assert text.index("Simulated data.") < text.index("Analysis plan")
    assert len(facts["captions"]) == 2
    assert all(
        c.startswith("SIMULATED DATA: Fig. ") and ("(SE)" in c or "±1 SE" in c)
        for c in facts["captions"]
    )  # labelled, and the error bars defined
    assert not re.search(r"\b1\d{18}\b", text), "a raw nanosecond timestamp"
    assert facts["counts"] and all(re.fullmatch(r"\d+|< \d+", c) for c in facts["counts"]), (
        "a count printed with decimals"
    )
    assert re.search(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", text)  # ISO 8601 provenance times
