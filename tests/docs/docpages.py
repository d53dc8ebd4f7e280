# SPDX-License-Identifier: GPL-2.0-only
"""Read the doc pages of doc/: style -> page name, section titles, Examples code blocks.

The conventions (and the ``.. doc-test:`` markers) are described in doc/README.md.
"""

import dataclasses
import re

# LAMMPS doc sections every style page has, in this order.
SECTIONS = ["Syntax", "Examples", "Description", "Restrictions", "Related commands", "Default"]

# style kind (as `plugin list` prints it) -> page name prefix, as in the LAMMPS manual.
PAGE_PREFIX = {
    "pair": "pair_",
    "bond": "bond_",
    "angle": "angle_",
    "dihedral": "dihedral_",
    "improper": "improper_",
    "kspace": "kspace_",
    "fix": "fix_",
    "compute": "compute_",
    "region": "region_",
    "dump": "dump_",
    "min": "min_",
    "run": "run_",
    "command": "",
}

# `.. index::` entry of a page, as in the LAMMPS manual.
INDEX_KIND = {
    "pair": "pair_style",
    "bond": "bond_style",
    "angle": "angle_style",
    "dihedral": "dihedral_style",
    "improper": "improper_style",
    "kspace": "kspace_style",
    "min": "min_style",
    "run": "run_style",
    "command": "",
}

# Commands that must come before the simulation box exists: an Examples block's lines
# with these commands are moved ahead of the set-up deck's create_box.
PRE_BOX = {"units", "atom_style", "dimension", "boundary", "atom_modify", "newton"}

DECKS = ("sheet", "box", "region", "none")

# Commands that create the simulation box: a block with one of them gets deck=region
# (everything of the set-up deck before create_box) unless a marker says otherwise.
CREATES_BOX = {"create_box", "read_data", "read_restart"}

_PLUGIN_LINE = re.compile(r"^\s*\d+:\s+(\S+) style plugin (\S+)\s*$")
_TITLE_UNDERLINE = re.compile(r'^(["=\-~^*+#]){3,}\s*$')
_MARKER = re.compile(r"^\.\. doc-test:\s*(.*?)\s*$")
_CODE_BLOCK = re.compile(r"^\.\. code-block::\s*LAMMPS\s*$")


def parse_plugin_list(stdout):
    """[(kind, name)] of the plugin styles in the output of the `plugin list` command."""
    return [m.groups() for m in map(_PLUGIN_LINE.match, stdout.splitlines()) if m]


# accelerator variants share the page of their style, as in the LAMMPS manual
ACCELERATOR_SUFFIXES = ("/omp",)


def base_style(name):
    """The style an accelerator variant belongs to: "membrane/beam/omp" -> "membrane/beam"."""
    for suffix in ACCELERATOR_SUFFIXES:
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def page_name(kind, name):
    """doc page (without .rst) of a style: ("bond", "membrane/beam") -> bond_membrane_beam;
    ("bond", "membrane/beam/omp") -> the same page."""
    if kind not in PAGE_PREFIX:
        raise ValueError(f"no page convention for style kind '{kind}' (see doc/README.md)")
    return PAGE_PREFIX[kind] + base_style(name).replace("/", "_")


def index_entry(kind, name):
    """The `.. index::` text of a style page: ("fix", "membrane/box") -> "fix membrane/box"."""
    word = INDEX_KIND.get(kind, kind)
    return f"{word} {name}".strip()


def section_titles(text):
    """Titles of the page's sections (a line underlined by a line of one punctuation char)."""
    lines = text.splitlines()
    titles = []
    for title, under in zip(lines, lines[1:]):
        stripped = title.strip()
        if (stripped and not stripped.startswith("..") and _TITLE_UNDERLINE.match(under)
                and len(under.strip()) >= len(stripped) and title == title.lstrip()):
            titles.append(stripped)
    return titles


def section(text, title):
    """The lines of the section `title` (up to the next section title), or None."""
    found = _section(text, title)
    return None if found is None else found[1]


def _section(text, title):
    """(0-based index of the section's first line, its lines), or None."""
    lines = text.splitlines()
    titles = set(section_titles(text))
    start = None
    for i, (line, under) in enumerate(zip(lines, lines[1:] + [""])):
        if line.strip() in titles and _TITLE_UNDERLINE.match(under):
            if start is not None:
                return start, lines[start:i]
            if line.strip() == title:
                start = i + 2
    return None if start is None else (start, lines[start:])


@dataclasses.dataclass
class Example:
    """One `.. code-block:: LAMMPS` block of a page's Examples section."""

    lines: list            # the LAMMPS lines of the block, blank lines removed
    line_number: int       # 1-based line of the `.. code-block::` in the page
    deck: str = "sheet"    # set-up deck to run it after (DECKS)
    before: list = dataclasses.field(default_factory=list)    # lines run ahead of it
    run: bool = True       # append `run 0`
    skip: str = ""         # reason not to run it, if any


def _indented_block(lines, start):
    """Lines after `start` indented relative to column 0, dedented; and the index after."""
    block, i = [], start
    while i < len(lines) and (not lines[i].strip() or lines[i].startswith((" ", "\t"))):
        block.append(lines[i])
        i += 1
    while block and not block[-1].strip():
        block.pop()
    indent = min((len(b) - len(b.lstrip()) for b in block if b.strip()), default=0)
    return [b[indent:] for b in block], i


def examples(text):
    """The Examples code blocks of a page, with the options of their `.. doc-test:` markers."""
    found_section = _section(text, "Examples")
    if found_section is None:
        return []
    offset, lines = found_section
    found, pending = [], {}
    i = 0
    while i < len(lines):
        marker = _MARKER.match(lines[i])
        if marker:
            words = marker.group(1)
            if words.startswith("skip"):
                pending["skip"] = words[4:].lstrip(" :") or "(no reason given)"
                i += 1
            elif words.startswith("deck="):
                pending["deck"] = words[5:].strip()
                if pending["deck"] not in DECKS:
                    raise ValueError(f"line {offset + i + 1}: unknown deck '{pending['deck']}', not in {DECKS}")
                i += 1
            elif words == "no-run":
                pending["run"] = False
                i += 1
            elif words == "before":
                body, i = _indented_block(lines, i + 1)
                pending["before"] = [b for b in body if b.strip()]
            else:
                raise ValueError(f"line {offset + i + 1}: unknown marker '.. doc-test: {words}'")
            continue
        if _CODE_BLOCK.match(lines[i].strip()) and lines[i] == lines[i].lstrip():
            body, after = _indented_block(lines, i + 1)
            code = [b for b in body if b.strip()]
            if "deck" not in pending and any(c.split()[0] in CREATES_BOX for c in code):
                pending["deck"] = "region"
            found.append(Example(lines=code, line_number=offset + i + 1, **pending))
            pending = {}
            i = after
            continue
        i += 1
    if pending:
        raise ValueError(f"a '.. doc-test:' marker is not followed by a LAMMPS code block: {pending}")
    return found


def split_pre_box(lines):
    """(pre-box lines, other lines) of a list of LAMMPS lines (with & continuations)."""
    pre, rest, current = [], [], []
    for line in lines:
        current.append(line)
        if line.rstrip().endswith("&"):
            continue
        words = current[0].split()
        (pre if words and words[0] in PRE_BOX else rest).extend(current)
        current = []
    rest.extend(current)
    return pre, rest
