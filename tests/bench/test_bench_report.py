# SPDX-License-Identifier: GPL-2.0-only
"""bench/results.md is the template bench/results.md.in filled from bench/results.json.

bench.py writes both files in one run, so the committed report must be what the committed
results and the template give; a field the template names and the report does not fill (or a
block the report needs and the template lacks) is an error, not a blank."""

import json
import os
import pathlib
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
sys.path.insert(0, str(SOURCE / "bench"))

import bench_report  # noqa: E402  (bench/ is not a package)


def committed():
    return json.loads((SOURCE / "bench" / "results.json").read_text())


def test_committed_report_is_the_template_filled_from_the_results():
    assert bench_report.render(committed()) == (SOURCE / "bench" / "results.md").read_text()


def test_every_case_has_a_block_and_the_header_comes_first():
    names = list(bench_report.blocks())
    assert names[0] == "header"
    assert set(names) == {"header", "profile_missing", *(n for n, _ in bench_report.BLOCKS)}


def test_unmeasured_cases_leave_their_blocks_out():
    res = committed()
    del res["cases"]["scaling"]
    res["cases"]["profile"] = {"available": False, "what": "no perf on this machine"}
    text = bench_report.render(res)
    assert "## Scaling with size" not in text
    assert "## Profile\n\nNot measured: no perf on this machine.\n" in text
    assert "## Parallel (MPI)" in text


def test_a_field_the_template_names_but_nobody_fills_is_an_error(tmp_path):
    template = (SOURCE / "bench" / "results.md.in").read_text()
    broken = tmp_path / "results.md.in"
    broken.write_text(template.replace("{atoms} polydisperse", "{packing} polydisperse"))
    with pytest.raises(KeyError, match="packing"):
        bench_report.render(committed(), str(broken))
