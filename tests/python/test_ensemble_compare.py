# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.stats.ensemble_compare: two ensembles of one figure side by side."""

import json

import pytest
from scipy import stats

from membrane.stats.ensemble_compare import compare, main, welch_p


def ensemble(members, numbers):
    """An ensemble JSON as membrane.stats.ensemble writes it: per number the members' values."""
    return {"ensemble": {"n": len(members), "members": members},
            "numbers": {k: {"values": v} for k, v in numbers.items()}}


REF = ensemble(["seed-1", "seed-2", "seed-3", "seed-4"],
               {"x": [1.0, 1.2, 0.9, 1.1], "y": [5.0, 5.1, 4.9, 5.0], "only_ref": [1, 2, 3, 4]})


@pytest.mark.parametrize("test_values, inside, consistent", [
    ([1.05, 1.1, 0.95], True, True),      # the same distribution
    ([2.0, 2.1, 1.9], False, False),      # shifted by 10 sd
])
def test_shift_is_seen(test_values, inside, consistent):
    test = ensemble(["seed-1", "seed-2", "seed-9"], {"x": test_values, "y": [5.0, 5.0, 5.1]})
    rows = {r["number"]: r for r in compare(REF, test)}
    assert set(rows) == {"x", "y"}              # numbers both have
    assert rows["x"]["inside"] is inside
    assert rows["x"]["consistent"] is consistent
    assert rows["y"]["consistent"]


def test_welch_p_is_scipys_unequal_variance_test():
    a, b = [1.0, 1.2, 0.9, 1.1], [1.5, 1.7, 1.4]
    assert welch_p(a, b) == pytest.approx(stats.ttest_ind(a, b, equal_var=False).pvalue)
    assert welch_p([1.0], b) is None


def test_paired_differences_match_seeds_by_name():
    # seed-2 and seed-1 in another order: the differences pair them by name (0.1 each)
    test = ensemble(["seed-2", "seed-1"], {"x": [1.3, 1.1]})
    d = compare(REF, test)[0]["paired"]
    assert d["members"] == ["seed-2", "seed-1"]
    assert d["value"] == pytest.approx(0.1)
    assert d["n"] == 2


def test_paired_shift_with_no_spread_is_inconsistent():
    # every seed moved by the same 0.05: Welch cannot tell, the pairs can
    shifted = [v + 0.05 for v in REF["numbers"]["x"]["values"][:3]]
    test = ensemble(["seed-1", "seed-2", "seed-3"], {"x": shifted})
    row = compare(REF, test)[0]
    assert row["welch_p"] > 0.05
    assert not row["consistent"]


def test_command_line(tmp_path, capsys):
    (tmp_path / "a.json").write_text(json.dumps(REF))
    (tmp_path / "b.json").write_text(json.dumps(ensemble(["seed-1", "seed-2"], {"x": [1, 1.1]})))
    assert main([str(tmp_path / "a.json"), str(tmp_path / "b.json"), "--json",
                 str(tmp_path / "c.json")]) == 0
    assert "| x |" in capsys.readouterr().out
    assert json.loads((tmp_path / "c.json").read_text())["rows"][0]["number"] == "x"
