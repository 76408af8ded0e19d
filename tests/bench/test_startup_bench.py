"""``labkit bench startup --quick`` prints a row per command: CPU, imports, work, libraries."""

from __future__ import annotations

import re

import pytest

from labkit.bench import startup


@pytest.mark.slow
def test_bench_startup_quick_prints_each_commands_cpu(capsys: pytest.CaptureFixture[str]) -> None:
    startup.main(quick=True)
    out = capsys.readouterr().out
    rows = {}
    for line in out.splitlines():
        found = re.match(r"  (\S.*?)\s+(-?\d+\.\d\d)\s+(-?\d+\.\d\d)\s+(-?\d+\.\d\d)\s+(.+)$", line)
        if found:
            rows[found[1]] = (float(found[2]), float(found[3]), found[5])
    assert set(rows) == {"--help", "study init", "participant add"}, out
    for cpu_s, imports_s, _ in rows.values():
        assert cpu_s > 0 and imports_s > 0
    assert rows["study init"][2] == "sqlalchemy, alembic"  # the new database is migrated
    assert rows["participant add"][2] == "sqlalchemy"
    assert rows["--help"][2] == "-"
