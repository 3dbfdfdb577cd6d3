"""A notebook's outputs compared with its stored ones as strict nbval compares them, for a notebook
run outside pytest-nbval (the hub test runs it on a student's kernel over a websocket).

Not a copy of nbval: its own code does the work. ``nbval.plugin`` decides what to check from the
cell's tags and comment markers (``find_metadata_tags``, ``find_comment_markers``), joins the
streams (``coalesce_streams``), reads tools/nbval_sanitize.cfg (``get_sanitize_patterns``) and
compares (``IPyNbCell.compare_outputs``). That method belongs to a pytest item; :class:`Cell`
gives it the few attributes it reads. What is left here, ``SKIP_COMPARE``, repeats the one thing
nbval keeps on a running pytest collector (pyproject pins nbval to 0.11.x).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace

import nbformat
from nbval.plugin import (
    IPyNbCell,
    coalesce_streams,
    find_comment_markers,
    find_metadata_tags,
    get_sanitize_patterns,
    nocolors,
)

SANITIZE = Path(__file__).resolve().parent.parent / "tools" / "nbval_sanitize.cfg"

# IPyNbFile.__init__'s skip_compare without --nbdime: what strict nbval does not compare
SKIP_COMPARE = (
    "metadata",
    "traceback",
    "prompt_number",
    "output_type",
    "name",
    "execution_count",
    "application/vnd.jupyter.widget-view+json",  # model ids are random
    "image/png",
    "image/jpeg",
)


class Cell:
    """The parts of a pytest-nbval cell that ``IPyNbCell.compare_outputs`` reads: the skips, the
    sanitizers, the colours; a mismatch is written to ``comparison_traceback``."""

    colors = nocolors
    compare_outputs = IPyNbCell.compare_outputs
    sanitize = IPyNbCell.sanitize

    def __init__(self, sanitize_file: Path = SANITIZE):
        patterns = OrderedDict(get_sanitize_patterns(sanitize_file.read_text(encoding="utf-8")))
        self.parent = SimpleNamespace(skip_compare=SKIP_COMPARE, sanitize_patterns=patterns)
        self.comparison_traceback: list[str] = []

    def format_output_compare(self, key, left, right) -> None:
        self.comparison_traceback.append(
            f"mismatch {key!r}: stored {str(left)[:300]!r}, got {str(right)[:300]!r}"
        )

    def differences(self, got: list[dict], stored: list[dict]) -> str:
        """'' if ``got`` (outputs as a notebook stores them) matches ``stored``; else why not."""
        got, stored = ([_joined(o) for o in outs] for outs in (got, stored))
        if self.compare_outputs(coalesce_streams(got), coalesce_streams(stored)):
            return ""
        return " ".join(self.comparison_traceback)


def _joined(output: dict) -> nbformat.NotebookNode:
    """An output with its multi-line strings joined, as nbformat.read gives them to nbval."""
    out = nbformat.from_dict(output)
    if isinstance(out.get("text"), list):
        out.text = "".join(out.text)
    for mime, value in out.get("data", {}).items():
        if isinstance(value, list):
            out.data[mime] = "".join(value)
    return out


def options(cell: dict) -> dict[str, bool]:
    """nbval's options for a code cell (skip, check, check_exception), from its tags and its
    comment markers (the markers win, as in nbval); ``check`` is True unless switched off."""
    found = {"check": True, **dict(find_metadata_tags(cell.get("metadata", {})))}
    found.update(find_comment_markers(source(cell)))
    return found


def source(cell: dict) -> str:
    value = cell["source"]
    return "".join(value) if isinstance(value, list) else value


def run_notebook(execute: Callable[[str], tuple[list[dict], dict]], nb: dict) -> list[str]:
    """Run the notebook's code cells in order with ``execute(code) -> (outputs, execute_reply)``;
    the cells whose outputs differ from the stored ones, or the first that raised unexpectedly."""
    problems, compare = [], Cell()
    for n, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "code":
            continue
        opts = options(cell)
        if opts.get("skip"):
            continue
        outputs, reply = execute(source(cell))
        if reply.get("status") == "error" and not opts.get("check_exception"):
            problems.append(f"cell {n} raised {reply.get('ename')}: {reply.get('evalue')}")
            break
        # nbval compares a cell only if the stored notebook ran it
        if opts["check"] and cell.get("execution_count") is not None:
            why = compare.differences(outputs, cell.get("outputs", []))
            if why:
                problems.append(f"cell {n}: {why}")
    return problems
