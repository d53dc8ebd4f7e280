# SPDX-License-Identifier: GPL-2.0-only
"""membrane.stats.ensemble: the mean and 95% CI of a figure's numbers over runs (seeds)."""

import json
import math

import pytest

from membrane.stats.ensemble import aggregate, label, main, mean_ci


@pytest.mark.parametrize("values, half", [
    # one degree of freedom: t is Cauchy, t(0.975, 1) = tan(0.475 pi); s = sqrt(2), n = 2
    ([1.0, 3.0], math.tan(0.475 * math.pi) * math.sqrt(2.0) / math.sqrt(2.0)),
    ([2.0, 2.0, 2.0], 0.0),
    ([0.0, 1.0, 2.0, 3.0], 3.182446305284263 * math.sqrt(5.0 / 3.0) / 2.0),  # t(0.975, 3)
])
def test_mean_ci_is_the_student_t_interval(values, half):
    got = mean_ci(values)
    mean = sum(values) / len(values)
    assert got["value"] == pytest.approx(mean)
    # scipy's t quantile is a numerical inverse, good to ~1e-11 relative
    assert got["ci"] == pytest.approx([mean - half, mean + half], rel=1e-9, abs=1e-12)
    assert got["n"] == len(values)


def test_one_run_has_no_interval():
    assert mean_ci([5.0]) == {"value": 5.0, "sd": None, "ci": None, "n": 1}


@pytest.mark.parametrize("name, expect", [
    ("<x²> at φ = 0.05 (target 0.04)", "<x²> at φ ≈ 0.04"),
    ("<x²> at φ = 0.77 (target 0.76)", "<x²> at φ ≈ 0.76"),
    ("W=8: exponent p of (X-X_c)", "W=8: exponent p of (X-X_c)"),
])
def test_labels_with_a_measured_value_match_by_target(name, expect):
    assert label(name) == expect


def member(values):
    return {"figure": "figX",
            "numbers": {k: {"value": v, "ci": None, "paper": 2.0, "unit": "", "note": ""}
                        for k, v in values.items()}}


def test_aggregate_takes_the_numbers_all_runs_have():
    members = [member({"a": 1.0, "<x²> at φ = 0.05 (target 0.04)": 2.0, "only1": 9.0}),
               member({"a": 3.0, "<x²> at φ = 0.03 (target 0.04)": 4.0}),
               member({"a": None, "<x²> at φ = 0.04 (target 0.04)": 3.0})]
    data = aggregate(members, ["s1", "s2", "s3"])
    assert data["ensemble"] == {"n": 3, "members": ["s1", "s2", "s3"]}
    assert list(data["numbers"]) == ["<x²> at φ ≈ 0.04"]
    assert data["numbers"]["<x²> at φ ≈ 0.04"]["values"] == [2.0, 4.0, 3.0]
    assert data["numbers"]["<x²> at φ ≈ 0.04"]["value"] == pytest.approx(3.0)
    assert data["numbers"]["<x²> at φ ≈ 0.04"]["paper"] == 2.0
    assert sorted(data["missing"]) == ["a", "only1"]         # a failed on s3


def test_command_line_writes_json_and_plot(tmp_path):
    paths = []
    for k, v in enumerate([1.0, 2.0, 4.0]):
        d = tmp_path / "seeds" / f"seed-{k}" / "figX"
        d.mkdir(parents=True)
        (d / "figX.json").write_text(json.dumps(member({"a": v})))
        paths.append(str(d / "figX.json"))
    assert main(["figX", *paths, "--out", str(tmp_path / "out")]) == 0
    data = json.loads((tmp_path / "out" / "figX.json").read_text())
    assert data["ensemble"]["members"] == ["seed-0", "seed-1", "seed-2"]
    assert data["numbers"]["a"]["value"] == pytest.approx(7.0 / 3.0)
    assert (tmp_path / "out" / "figX.png").is_file()
