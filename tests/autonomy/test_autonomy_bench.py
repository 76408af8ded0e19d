"""The autonomy benchmark runs, checks step against its inline tick, and prints its table."""

from __future__ import annotations

import pytest

from labkit.bench import autonomy as bench


@pytest.mark.slow
def test_bench_autonomy_quick_prints_every_shape(capsys):
    bench.main(quick=True)
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line[:4].strip("| ").isdigit()]
    assert [tuple(int(x) for x in row.split("|")[1:3]) for row in rows] == bench.SHAPES
    for row in rows:
        cells = [c.strip() for c in row.split("|")[3:-1]]
        assert len(cells) == 5 and all(float(c.replace(",", "")) > 0 for c in cells)


def test_the_check_against_the_inline_tick_catches_a_difference(monkeypatch):
    goals, prompts, ticks = bench._scenario(4, 3, 20, seed=1)
    bench._check_same(goals, prompts, ticks)
    inline = bench._inline_tick

    def off_by_a_little(*args):
        b, a_r, a, crit, prompt, gain = inline(*args)
        return b, a_r, a, crit * (1 + 1e-5), prompt, gain

    monkeypatch.setattr(bench, "_inline_tick", off_by_a_little)
    with pytest.raises(RuntimeError, match=r"differ at t = 0\.0"):
        bench._check_same(goals, prompts, ticks)
