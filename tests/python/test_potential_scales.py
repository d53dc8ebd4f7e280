# SPDX-License-Identifier: GPL-2.0-only
"""The scales that each parameter file's header quotes (issue 29): one line per file,
``# scales (membrane.workflow.calibration.set_scales, W = 40): omega_W = ..., <under|over>damped,
relax_W = ..., m/gamma_t = ..., I/gamma_r = ..., h_eff = ...``, whose numbers must be what
set_scales (sheet_scales of the file's own values) gives, to the digits they are quoted with.
A number retyped wrong, a regime that does not match, a scale left out, a second line: each
fails (checked below on edited copies of the headers)."""

import pathlib
import re

import pytest

from membrane.io import params
from membrane.workflow import calibration

POTENTIALS = pathlib.Path(__file__).resolve().parents[2] / "potentials"


def parameter_sets():
    """Every potentials/*.membrane that sets the beams (a parameter set; thermo.membrane is an
    include of thermo variables, not one)."""
    names = sorted(p.stem for p in POTENTIALS.glob("*.membrane"))
    return [n for n in names if "membrane_Yb" in params.set_values(str(POTENTIALS), n)]


def test_every_parameter_set_is_checked():
    assert {"paper", "calibrated", "thin", "paper-tethered", "calibrated-tethered"} <= \
        set(parameter_sets())


@pytest.mark.parametrize("name", parameter_sets())
def test_header_scales_are_set_scales_of_the_files_values(name):
    assert calibration.check_scales(str(POTENTIALS), name) == []


@pytest.mark.parametrize("number", [
    r"omega_W = \S+?,", r"relax_W = \S+?,", r"m/gamma_t = \S+?,", r"I/gamma_r = \S+?,",
    r"h_eff = \S+$"])
def test_a_number_retyped_wrong_fails(number):
    text = (POTENTIALS / "calibrated.membrane").read_text()
    line = next(l for l in text.splitlines() if l.startswith(calibration.SCALES_TAG))
    match = re.search(number, line)
    key, value = match.group(0).rstrip(",").split(" = ")
    digits = re.sub(r"[eE].*", "", value)
    last = digits[-1]
    wrong = value.replace(digits, digits[:-1] + str((int(last) + 1) % 10), 1)  # last digit +1
    edited = text.replace(line, line.replace(f"{key} = {value}", f"{key} = {wrong}"))
    problems = calibration.check_scales(str(POTENTIALS), "calibrated", edited)
    assert len(problems) == 1 and key in problems[0], problems


def test_wrong_regime_missing_scale_and_two_lines_fail():
    text = (POTENTIALS / "paper.membrane").read_text()
    line = next(l for l in text.splitlines() if l.startswith(calibration.SCALES_TAG))
    check = lambda t: calibration.check_scales(str(POTENTIALS), "paper", t)   # noqa: E731
    assert check(text.replace("underdamped", "overdamped")) != []
    assert check(text.replace(", I/gamma_r = 2", "")) == ["paper.membrane: no I/gamma_r in its "
                                                          "scales line"]
    assert "2 lines" in check(text.replace(line, line + "\n" + line))[0]
    assert "0 lines" in check(text.replace(line, ""))[0]


def test_the_checked_values_follow_the_files_parameters(tmp_path):
    """The numbers come from the file's values: a copy of the sets with calibrated's gamma_t
    changed fails its (unchanged) line."""
    for p in POTENTIALS.glob("*.membrane"):
        (tmp_path / p.name).write_text(p.read_text())
    cal = tmp_path / "calibrated.membrane"
    cal.write_text(cal.read_text().replace("membrane_gamma_t index 500.0",
                                           "membrane_gamma_t index 400.0"))
    problems = calibration.check_scales(str(tmp_path), "calibrated")
    assert {p.split(":")[1].split("=")[0].strip() for p in problems} == {"relax_W", "m/gamma_t"}


@pytest.mark.parametrize("text, digits", [("0.219", 3), ("1.04e4", 3), ("2e-3", 1), ("4", 1),
                                          ("0.002", 1), ("1.10", 3), ("19.9", 3)])
def test_significant_digits(text, digits):
    assert calibration._significant(text) == digits
