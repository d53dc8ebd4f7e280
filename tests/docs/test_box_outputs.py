# SPDX-License-Identifier: GPL-2.0-only
"""fix membrane/box's global vector: one definition (the kVec* indices of
src/MEMBRANE/fix_membrane_box.h); its doc page's list and tools/membrane's column defaults
must agree with it."""

import re

from conftest import DOC, SOURCE

HEADER = SOURCE / "src" / "MEMBRANE" / "fix_membrane_box.h"
PAGE = DOC / "fix_membrane_box.rst"
TOOLS = SOURCE / "tools" / "membrane"

# index name -> how the doc page's list item starts (the quantity's symbol)
DOC_ITEM = {
    "kVecSide": r":math:`X`",
    "kVecForce": r":math:`F`",
    "kVecWall0": r":math:`F_{xlo}`",
    "kVecEnergy": r":math:`E_{ext}`",
    "kVecWork": r":math:`W_{ext}`",
    "kVecPhi": r":math:`\phi`",
    "kVecContacts": r"the number of sphere-wall contacts",
    "kVecPressure": r":math:`p = F/(6X^2)`",
}

# every f_box[N] that tools/membrane names, as the text around it with the meant index's name
# in braces (1-based in the text: f_box[kVecSide + 1] = f_box[1]); each file's rows together
# must hold all of its f_box[N] (test_every_tool_reference_is_checked).
TOOL_USES = [
    ("workflow/calibration.py", 't, X = table["Time"], table["f_box[{kVecSide}]"]'),
    ("workflow/calibration.py", 'table["Time"], table["f_box[{kVecSide}]"])'),
    ("measures/contacts.py", 'phi (default ``f_box[{kVecPhi}]``)'),
    ("measures/contacts.py", "[--phi f_box[{kVecPhi}]]"),
    ("measures/contacts.py", 'column: str = "c_pl", phi_col: str = "f_box[{kVecPhi}]",'),
    ("measures/contacts.py", '                       phi_col: str = "f_box[{kVecPhi}]",'),
    ("measures/contacts.py", 'parser.add_argument("--phi", default="f_box[{kVecPhi}]")'),
    ("measures/stiffness.py", "X ``f_box[{kVecSide}]``, F ``f_box[{kVecForce}]``, phi ``f_box[{kVecPhi}]``"),
    ("measures/stiffness.py", 'cols: Sequence[str] = ("f_box[{kVecSide}]", "f_box[{kVecForce}]",'),
    ("measures/stiffness.py", '"f_box[{kVecPhi}]"),'),
    ("measures/stiffness.py", 'parser.add_argument("--X", default="f_box[{kVecSide}]")'),
    ("measures/stiffness.py", 'parser.add_argument("--F", default="f_box[{kVecForce}]")'),
    ("measures/stiffness.py", 'parser.add_argument("--phi", default="f_box[{kVecPhi}]")'),
    ("measures/energy.py", "E_ext ``f_box[{kVecEnergy}]``"),
    ("measures/energy.py", "W_ext ``f_box[{kVecWork}]``"),
    ("measures/energy.py", "[--Eext f_box[{kVecEnergy}]]"),
    ("measures/energy.py", "[--Wext f_box[{kVecWork}]]"),
    ("measures/energy.py", '"E_ext": ["f_box[{kVecEnergy}]"]'),
    ("measures/energy.py", 'DEFAULT_WEXT = ["f_box[{kVecWork}]"]'),
    ("measures/energy.py", "(``f_box[{kVecPhi}]``; :mod:`membrane.measures.work_split`"),
    ("measures/energy.py", "[--phi f_box[{kVecPhi}]]"),
    ("measures/energy.py", 'DEFAULT_PHI = "f_box[{kVecPhi}]"'),
    ("measures/work_split.py", "phi = N (pi/6) d^3 / X^3 (f_box[{kVecPhi}])"),
    ("measures/work_split.py", "(E_ext f_box[{kVecEnergy}], W_ext f_box[{kVecWork}], phi "
                               "f_box[{kVecPhi}])"),
    ("measures/work_split.py", '"W_ext": (("v_Wext",), ("f_box[{kVecWork}]",)),'),
    ("measures/work_split.py", '"phi": (("v_phi",), ("f_box[{kVecPhi}]",)),'),
    ("measures/work_split.py", '"E_ext": (("v_Eext",), ("f_box[{kVecEnergy}]",)),'),
    ("io/thermo.py", "--columns Step f_box[{kVecSide}]"),
    ("figures/make.py", "name; f_box[{kVecSide}], f_box[{kVecForce}], f_box[{kVecPhi}]"),
    ("figures/make.py", "(ebond evdwl f_box[{kVecEnergy}] f_damp ke c_rke"),
    ("figures/make.py", "        f_box[{kVecWork}])"),
    ("figures/make.py", "``log.lammps`` (f_box[{kVecPhi}])"),
    ("figures/make.py", "and ``log.lammps`` (f_box[{kVecSide}], if present)"),
    ("figures/make.py", '"log.W<width>* (f_box[{kVecSide}], f_box[{kVecForce}], f_box[{kVecPhi}]); '
                        'analysis.json'),
    ("figures/make.py", "log.lammps (f_box[{kVecPhi}]); "),
    ("figures/snapshots.py", "X, φ = ``f_box[{kVecPhi}]`` of the thermo row"),
    ("measures/ridge_network.py", 'BOX_COLUMN, PHI_COLUMN = "f_box[{kVecSide}]", "f_box[{kVecPhi}]"'),
    ("figures/snapshots.py", 'if "Step" in table and "f_box[{kVecPhi}]" in table:'),
    ("figures/snapshots.py", 'np.asarray(table["f_box[{kVecPhi}]"], float)'),
    ("measures/ridges.py", "the cube's side X at the snapshot's step, ``f_box[{kVecSide}]``"),
    ("measures/ridges.py", 'def side_at_step(log: str, column: str = "f_box[{kVecSide}]"):'),
    ("measures/ridges.py", 'parser.add_argument("--side-column", default="f_box[{kVecSide}]")'),
    ("workflow/ratescan.py", "phi (f_box[{kVecPhi}])"),
    ("workflow/ratescan.py", "the wall force f_box[{kVecForce}] over"),
    ("workflow/ratescan.py", "and F_inst (f_box[{kVecForce}] at the row)"),
    ("workflow/ratescan.py", "W_ext = f_box[{kVecWork}], both"),
    ("workflow/ratescan.py", '"f_favg", "f_box[{kVecForce}]", "f_box[{kVecPhi}]"'),
    ("workflow/ratescan.py", '"f_damp", "f_box[{kVecWork}]", "c_strain[4]"'),
]


def header_indices():
    text = HEADER.read_text()
    found = dict(re.findall(r"static constexpr int (kVec\w+) = (\d+);", text))
    return {name: int(value) for name, value in found.items()}


def doc_items():
    text = PAGE.read_text()
    start = text.index("global\nvector of length")
    items = re.findall(r"^#\. (.*)$", text[start:], re.M)
    return text[start:], items


def test_header_defines_the_vector():
    idx = header_indices()
    assert set(DOC_ITEM) | {"kVecSize"} == set(idx)
    order = sorted((v, k) for k, v in idx.items() if k != "kVecSize")
    # contiguous from 0, the six walls from kVecWall0
    assert idx["kVecSide"] == 0
    assert idx["kVecEnergy"] == idx["kVecWall0"] + 6
    assert idx["kVecSize"] == max(v for v, _ in order) + 1


def test_doc_page_lists_the_header_order():
    idx = header_indices()
    text, items = doc_items()
    assert f"vector of length {idx['kVecSize']}" in text
    assert f"f\\_ID[{idx['kVecSize']}]" in text
    assert len(items) == idx["kVecSize"], items
    for name, start in DOC_ITEM.items():
        assert items[idx[name]].startswith(start), (name, items[idx[name]])
    walls = ["xlo", "xhi", "ylo", "yhi", "zlo", "zhi"]
    for w, wall in enumerate(walls):
        assert items[idx["kVecWall0"] + w].startswith(f":math:`F_{{{wall}}}`")


def test_tools_column_defaults_use_the_header_indices():
    one_based = {name: value + 1 for name, value in header_indices().items()}
    for file, context in TOOL_USES:
        want = context.format(**one_based)
        assert want in (TOOLS / file).read_text(), (file, want)


def test_every_tool_reference_is_checked():
    """A new f_box[N] in tools/membrane needs a row in TOOL_USES."""
    rows = {}
    for file, context in TOOL_USES:
        rows[file] = rows.get(file, 0) + context.count("f_box[")
    for path in sorted(TOOLS.rglob("*.py")):
        n = len(re.findall(r"f_box\[\d+\]", path.read_text()))
        name = path.relative_to(TOOLS).as_posix()
        assert n == rows.get(name, 0), (name, n, rows.get(name, 0))
