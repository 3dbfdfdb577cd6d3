"""tests/_outputs.py, the output comparison of the hub test (strict nbval's own code run on a
notebook executed outside pytest-nbval), on stored outputs and small made-up ones: what it must
accept (the same outputs, a sanitized address, streams split differently, another image) and what
it must report (a changed digit, another stream, a missing or an unexpected output, an error)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
from _outputs import run_notebook, source

ROOT = Path(__file__).resolve().parent.parent
HEAVIEST = "notebooks/04_axis_angle.ipynb"  # the hub test's notebook


def stored(notebook: str = HEAVIEST) -> tuple[dict, dict[str, dict]]:
    nb = json.loads((ROOT / notebook).read_text(encoding="utf-8"))
    return nb, {source(c): c for c in nb["cells"] if c["cell_type"] == "code"}


def replay(cells: dict[str, dict], change=None, reply=None):
    """An ``execute`` that answers each cell with its stored outputs, ``change``d."""

    def execute(code: str) -> tuple[list[dict], dict]:
        outputs = copy.deepcopy(cells[code].get("outputs", []))
        return (change(outputs) if change else outputs), (reply or {"status": "ok"})

    return execute


def test_the_stored_outputs_match_themselves():
    nb, cells = stored()
    assert len(cells) > 20
    assert run_notebook(replay(cells), nb) == []


def test_a_changed_digit_in_a_stream_is_a_difference():
    nb, cells = stored()

    def digit(outs):
        return [
            {**o, "text": source({"source": o["text"]}).replace("0", "1")} if "text" in o else o
            for o in outs
        ]

    problems = run_notebook(replay(cells, digit), nb)
    assert problems and all("mismatch 'stdout'" in p for p in problems), problems


STREAM = {"output_type": "stream", "name": "stdout"}
FIGURE = {"output_type": "display_data", "metadata": {}}


@pytest.mark.parametrize(
    ("want", "got", "same"),
    [
        pytest.param(
            [{**STREAM, "text": ["at 0x7f0012345678\n"]}],
            [{**STREAM, "text": "at 0x55aa99\n"}],
            True,
            id="address",
        ),
        pytest.param(
            [{**STREAM, "text": "a\nb\n"}],
            [{**STREAM, "text": "a\n"}, {**STREAM, "text": "b\n"}],
            True,
            id="streams-joined",
        ),
        pytest.param(
            [{**STREAM, "text": "a\n"}],
            [{**STREAM, "name": "stderr", "text": "a\n"}],
            False,
            id="stderr",
        ),
        pytest.param(
            [{**FIGURE, "data": {"image/png": "AA", "text/plain": "F"}}],
            [{**FIGURE, "data": {"image/png": "BB", "text/plain": "F"}}],
            True,
            id="image",
        ),
        pytest.param(
            [{**FIGURE, "data": {"text/plain": "F"}}],
            [{**FIGURE, "data": {"text/plain": "G"}}],
            False,
            id="text",
        ),
        pytest.param([{**FIGURE, "data": {"text/plain": "F"}}], [], False, id="missing"),
        pytest.param([], [{**FIGURE, "data": {"text/plain": "F"}}], False, id="unexpected"),
        pytest.param(None, [{**FIGURE, "data": {"text/plain": "F"}}], True, id="unrun-stored"),
    ],
)
def test_what_strict_nbval_compares(want, got, same):
    cell = {"cell_type": "code", "execution_count": 1, "metadata": {}, "source": "x"}
    if want is None:  # a cell the stored notebook did not run: nbval does not compare it
        cell.update(execution_count=None, outputs=[])
    else:
        cell["outputs"] = want
    problems = run_notebook(lambda code: (got, {"status": "ok"}), {"cells": [cell]})
    assert (problems == []) == same, problems


def test_ignored_output_skipped_cells_and_an_unexpected_error():
    nb, cells = stored()
    tagged = copy.deepcopy(nb)
    for cell in tagged["cells"]:
        cell.setdefault("metadata", {})["tags"] = ["nbval-ignore-output"]
    assert run_notebook(replay(cells, lambda outs: []), tagged) == []
    error = {"status": "error", "ename": "ValueError", "evalue": "no"}
    problems = run_notebook(replay(cells, reply=error), nb)
    assert len(problems) == 1 and "raised ValueError: no" in problems[0], problems
    for cell in tagged["cells"]:
        cell["metadata"]["tags"] = ["raises-exception", "nbval-ignore-output"]
    assert run_notebook(replay(cells, reply=error), tagged) == []
    for cell in tagged["cells"]:
        cell["metadata"]["tags"] = ["nbval-skip"]
    assert run_notebook(replay({}, reply=error), tagged) == []
