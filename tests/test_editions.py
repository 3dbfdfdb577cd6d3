"""The editions (tools/editions.py): the source marks every cell's role, and the student edition,
built from it, gives nothing away and still passes strict nbval; the instructor's edition has
the answers and the notes; a second build is byte-identical.

The site's own checks are in test_site.py; the branch a hub hands out in test_release.py and
test_hub.py.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from _browser import CHROMIUM
from _editions import build, ed

ROOT = Path(__file__).resolve().parent.parent

SOURCES = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
KNOWN_TAGS = {ed.SOLUTION, ed.APPENDIX, ed.INSTRUCTOR, "nbval-ignore-output", "raises-exception"}
CHECKER = re.compile(r"\bex\.(check_\w+)\(")
WORKED = re.compile(r"worked\s+solution", re.IGNORECASE)


def cells(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def source(cell: dict) -> str:
    return "".join(cell["source"])


# --- the source: one vocabulary of roles --------------------------------------------------------


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_every_worked_solution_is_tagged_and_starts_neutral(path):
    for n, cell in enumerate(cells(path)):
        says_solution = cell["cell_type"] == "code" and WORKED.search(source(cell))
        if says_solution or ed.is_solution(cell):
            assert ed.is_solution(cell), f"cell {n} is a worked solution without the tag"
            assert cell["cell_type"] == "code", f"cell {n}: a solution is a code cell"
            first = source(cell).split("\n", 1)[0]
            assert first == ed.SOLUTION_FIRST_LINE, (
                f"cell {n}: JupyterLab shows the first line of a collapsed cell, so it must be "
                f"{ed.SOLUTION_FIRST_LINE!r}, not {first!r}"
            )
            assert cell["metadata"].get("jupyter", {}).get("source_hidden"), f"cell {n}"
            assert cell["outputs"] == [], f"cell {n}: a solution prints nothing"
            assert CHECKER.search(source(cell)), f"cell {n}: a solution asserts its checker"


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_every_exercise_has_a_solution_that_runs_its_checker(path):
    found = cells(path)
    exercises = [n for n, c in enumerate(found) if ed.is_exercise(c)]
    if path.name != "00_index.ipynb":
        assert exercises, "a lesson without an exercise"
    for n in exercises:
        (checker,) = set(CHECKER.findall(source(found[n])))
        later = [c for c in found[n + 1 :] if ed.is_solution(c)]
        assert later, f"cell {n}: exercise {checker} has no worked solution after it"
        assert checker in CHECKER.findall(source(later[0])), (
            f"cell {n}: the next solution does not check {checker}"
        )


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_cell_roles_use_the_one_vocabulary(path):
    roles = [(ed.tags(c), ed.is_appendix(c)) for c in cells(path)]
    unknown = {t for tags, _ in roles for t in tags} - KNOWN_TAGS
    assert not unknown, f"tags outside CONTRIBUTING.md's vocabulary: {unknown}"
    flags = [appendix for _, appendix in roles]
    if any(flags):  # the appendix is one block at the end: "Going further"
        start = flags.index(True)
        assert all(flags[start:]), "an appendix cell stands before the end of the main path"


def test_every_notebook_has_its_summary_and_minutes():
    for path in SOURCES:
        info = ed.course_info(json.loads(path.read_text()), path.name)
        assert isinstance(info["summary"], str) and 20 < len(info["summary"]) <= 140, path.name
        assert isinstance(info["minutes"], int) and 5 <= info["minutes"] <= 90, path.name


# --- the student notebook, on a small notebook made here ----------------------------------------


def _cell(kind, text, *, tags=(), slide="-", outputs=None, count=None):
    cell = {"cell_type": kind, "metadata": {"slideshow": {"slide_type": slide}}, "source": text}
    if tags:
        cell["metadata"]["tags"] = list(tags)
    if kind == "code":
        cell["execution_count"] = count
        cell["outputs"] = outputs or []
    return cell


def _tiny() -> dict:
    result = {"output_type": "execute_result", "execution_count": 3, "data": {}, "metadata": {}}
    return {
        "cells": [
            _cell("markdown", "# Title", slide="slide"),
            _cell("code", "x = 1", count=1),
            _cell("code", "# Worked solution (try the exercise first)", tags=["solution"], count=2),
            _cell("markdown", "Speaker notes.", slide="notes"),
            _cell("code", "x", outputs=[result], count=3),
            _cell("markdown", "the erratum table", tags=["instructor"]),
            _cell("code", "y = 2", tags=["appendix"], count=4),
        ],
        "metadata": {},
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def test_student_notebook_removes_solutions_notes_and_instructor_cells_and_renumbers():
    nb = _tiny()
    before = json.dumps(nb, sort_keys=True)
    student = ed.student_notebook(nb)
    assert json.dumps(nb, sort_keys=True) == before, "the source notebook was modified"
    assert [source(c) for c in student["cells"]] == ["# Title", "x = 1", "x", "y = 2"]
    assert [c["execution_count"] for c in student["cells"] if c["cell_type"] == "code"] == [1, 2, 3]
    assert student["cells"][2]["outputs"][0]["execution_count"] == 2
    assert ed.is_appendix(student["cells"][3])


def test_a_notebook_without_course_metadata_is_refused_in_one_line(tmp_path):
    (tmp_path / "01_x.ipynb").write_text(json.dumps(_tiny()))
    with pytest.raises(ed.BuildError, match=r"01_x\.ipynb has no metadata\.course"):
        ed.build_student(tmp_path / "out", notebooks=tmp_path, progress=lambda line: None)


def test_an_unknown_edition_is_refused_in_one_line(tmp_path, capsys):
    assert ed.main(["--out", str(tmp_path), "--only", "student,teacher"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "unknown edition 'teacher'" in err, err
    assert not (tmp_path / "student").exists(), "nothing is built when the request is wrong"


# --- the student edition, as built --------------------------------------------------------------


def student_notebooks(editions) -> list[Path]:
    return sorted((editions["student"] / "notebooks").glob("*.ipynb"))


def test_the_student_edition_has_every_notebook_and_what_it_needs_to_run(editions):
    student = editions["student"]
    assert [p.name for p in student_notebooks(editions)] == [p.name for p in SOURCES]
    for name in ("README.md", "environment.yml", "pyproject.toml", "LICENSE", "notebooks/rise.css"):
        assert (student / name).is_file(), name
    for module in (ROOT / "rotlib").rglob("*.py"):
        rel = module.relative_to(ROOT)
        assert (student / rel).read_bytes() == module.read_bytes(), rel
    assert not list(student.rglob("__pycache__")), "caches were copied"
    readme = (student / "README.md").read_text()
    assert all(p.name in readme for p in SOURCES[1:]), "the student README lists the notebooks"


def test_the_student_edition_holds_no_solution_no_speaker_note_no_worked_solution(editions):
    for path in student_notebooks(editions):
        for n, cell in enumerate(cells(path)):
            assert not ed.is_solution(cell), f"{path.name} cell {n} is a solution"
            assert not ed.is_notes(cell), f"{path.name} cell {n} is a speaker note"
            assert not ed.is_instructor_only(cell), f"{path.name} cell {n} is instructor-only"
            assert not source(cell).startswith("Speaker notes"), f"{path.name} cell {n}"
    for path in sorted(editions["student"].rglob("*")):
        if path.is_file() and path.suffix in (".ipynb", ".py", ".md", ".toml", ".yml", ".css"):
            assert not WORKED.search(path.read_text(encoding="utf-8")), path


def test_the_student_edition_keeps_every_other_cell_in_order(editions):
    for src in SOURCES:
        kept = [source(c) for c in cells(src) if ed.for_students(c)]
        student = [source(c) for c in cells(editions["student"] / "notebooks" / src.name)]
        assert student == kept, src.name


def test_every_exercise_in_the_student_edition_waits_for_an_answer(editions):
    total = 0
    for path in student_notebooks(editions):
        found = cells(path)
        counts = [c["execution_count"] for c in found if c["cell_type"] == "code"]
        assert counts == list(range(1, len(counts) + 1)), path.name
        for n, cell in enumerate(found):
            if not ed.is_exercise(cell):
                continue
            total += 1
            shown = json.dumps(cell["outputs"], ensure_ascii=False)
            assert ed.NO_ANSWER_YET in shown, f"{path.name} cell {n}: {shown[:200]}"
    source_exercises = sum(ed.is_exercise(c) for p in SOURCES for c in cells(p))
    assert total == source_exercises and total >= 27


# With Chromium, tests/test_browser.py runs each student notebook in JupyterLab and compares its
# outputs with the stored ones as strict nbval does (tests/_outputs.py); without it, this does.
@pytest.mark.skipif(
    CHROMIUM.exists(),
    reason="tests/test_browser.py runs the student edition in JupyterLab and compares its outputs "
    "as strict nbval does",
)
# each notebook a unit of work of its own: the notebooks are spread over the workers
@pytest.mark.parametrize(
    "name",
    [
        pytest.param(p.name, marks=pytest.mark.xdist_group(f"student nbval {p.name}"))
        for p in SOURCES
    ],
)
def test_the_student_edition_passes_strict_nbval(editions, name):
    notebook = editions["student"] / "notebooks" / name
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            str(notebook),
            "--nbval",
            "--nbval-sanitize-with",
            str(ROOT / "tools" / "nbval_sanitize.cfg"),
            "-p",
            "no:cacheprovider",
            "-q",
            "--rootdir",
            str(editions["student"]),
        ],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=editions["student"],
    )
    tail = run.stdout[-3000:] + run.stderr[-2000:]
    assert run.returncode == 0, tail
    cells = sum(c["cell_type"] == "code" for c in json.loads(notebook.read_text())["cells"])
    assert re.search(rf"\b{cells} passed\b", run.stdout), tail


# --- the instructor's edition -------------------------------------------------------------------


def test_the_instructors_edition_has_decks_with_notes_and_answer_keys_with_solutions(editions):
    out = editions["instructor"]
    for src in SOURCES:
        found = cells(src)
        deck = (out / f"{src.stem}.slides.html").read_text(encoding="utf-8")
        page = (out / f"{src.stem}.html").read_text(encoding="utf-8")
        notes = sum(map(ed.is_notes, found))
        assert deck.count('<aside class="notes">') == notes, src.name
        solutions = sum(map(ed.is_solution, found))
        assert page.count(ed.SOLUTION_FIRST_LINE) == solutions, src.name
    index = (out / "index.html").read_text(encoding="utf-8")
    for src in SOURCES:
        nb = json.loads(src.read_text())
        row = index.split(f'href="{src.stem}.slides.html"')[0].rsplit("<tr>", 1)[1]
        minutes = ed.course_info(nb, src.name)["minutes"]
        assert f"<td>{minutes}</td><td>{ed.slide_count(nb)}</td>" in row, src.name
        assert f'href="{src.stem}.html"' in index


def test_slide_count_counts_slides_and_subslides_only():
    nb = _tiny()
    nb["cells"][1]["metadata"]["slideshow"]["slide_type"] = "subslide"
    nb["cells"][4]["metadata"]["slideshow"]["slide_type"] = "fragment"
    assert ed.slide_count(nb) == 2


# --- a second build -----------------------------------------------------------------------------


def tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def test_a_second_build_is_byte_identical(editions, tmp_path):
    again = build(tmp_path, tuple(editions))
    for edition, folder in editions.items():
        first, second = tree(folder), tree(again[edition])
        assert first.keys() == second.keys(), edition
        differ = sorted(k for k in first if first[k] != second[k])
        assert not differ, f"{edition}: {len(differ)} files differ, e.g. {differ[:5]}"


def test_the_readme_table_gives_each_notebooks_summary_and_minutes():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    start = readme.split("## Start here", 1)[1].split("\n## ", 1)[0]
    for path in SOURCES:
        info = ed.course_info(json.loads(path.read_text()), path.name)
        (row,) = [line for line in start.splitlines() if f"(notebooks/{path.name})" in line]
        assert row.endswith(f"| {info['summary']} | {info['minutes']} |"), row


# --- one lesson per notebook (the timetable) ----------------------------------------------------

MAX_MAIN_SLIDES = 30


def main_path_slides(found: list[dict]) -> int:
    """Slides and subslides before the appendix (the first cell always opens one)."""
    main = [c for c in found if not ed.is_appendix(c)]
    kinds = [ed.slide_type(c) for c in main[1:]]
    return 1 + sum(k in ("slide", "subslide") for k in kinds)


@pytest.mark.parametrize("path", SOURCES[1:], ids=lambda p: p.name)
def test_each_lesson_fits_a_lecture_and_says_so_in_its_first_cell(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    found = nb["cells"]
    slides = main_path_slides(found)
    assert slides <= MAX_MAIN_SLIDES, f"{slides} slides before the appendix (at most 30)"
    minutes = ed.course_info(nb, path.name)["minutes"]
    first = source(found[0])
    assert re.search(rf"\b{minutes}\s*min", first), f"the first cell does not say {minutes} min"
    assert re.search(r"(?i)assumes|you need|before this", first), "no word on what it assumes"
    goals = re.findall(r"(?m)^\s*(?:[-*]|\d\.)\s+\S", first)
    assert len(goals) >= 2, "the first cell lists no learning goals"
    appendix = [c for c in found if ed.is_appendix(c)]
    if appendix:
        assert appendix[0]["cell_type"] == "markdown"
        assert source(appendix[0]).startswith("## Going further"), source(appendix[0])[:80]


def test_main_path_slides_stop_at_the_appendix():
    nb = _tiny()
    for cell in nb["cells"]:
        cell["metadata"]["slideshow"]["slide_type"] = "subslide"
    assert main_path_slides(nb["cells"]) == 6  # the appendix cell does not count


def test_the_teaching_plan_in_00_gives_each_lessons_minutes_and_slides():
    index = cells(ROOT / "notebooks" / "00_index.ipynb")
    (plan,) = [source(c) for c in index if source(c).startswith("## Teaching plan")]
    for path in SOURCES[1:]:
        nb = json.loads(path.read_text(encoding="utf-8"))
        minutes = ed.course_info(nb, path.name)["minutes"]
        (row,) = [line for line in plan.splitlines() if f"]({path.name})" in line]
        cols = [c.strip() for c in row.strip("|").split("|")]
        assert cols[2:4] == [str(minutes), str(main_path_slides(nb["cells"]))], row


def _boxes(path: Path) -> tuple[int, int]:
    """(Erratum boxes, Note boxes) of a notebook (CONTRIBUTING.md: alert-warning, alert-info)."""
    text = "".join(
        "".join(c["source"]) for c in ed.read(path)["cells"] if c["cell_type"] == "markdown"
    )
    errata = len(re.findall(r'class="alert alert-warning">\s*<b>Erratum', text))
    notes = len(re.findall(r'class="alert alert-info">\s*<b>Note', text))
    return errata, notes


def test_the_instructors_erratum_and_note_tables_in_00_count_each_notebooks_boxes():
    # 00's tables (tag `instructor`) are what an instructor reads before the course: a box added
    # to or removed from a notebook must show there
    tables = "\n".join(
        "".join(c["source"])
        for c in ed.read(ROOT / "notebooks" / "00_index.ipynb")["cells"]
        if ed.is_instructor_only(c)
    )
    rows = re.findall(r"^\| (0[1-9]) \| ([^|]+) \|", tables, re.M)
    errata_rows = [nb for nb, second in rows if not second.strip().isdigit()]
    note_rows = {nb: int(second) for nb, second in rows if second.strip().isdigit()}
    counted = {p.stem[:2]: _boxes(p) for p in sorted((ROOT / "notebooks").glob("0[1-9]_*.ipynb"))}
    assert {nb: errata_rows.count(nb) for nb in counted} == {
        nb: e for nb, (e, _) in counted.items()
    }
    assert note_rows == {nb: n for nb, (_, n) in counted.items() if n}
    total_e, total_n = (sum(x) for x in zip(*counted.values(), strict=True))
    assert f"**{total_e} errata**" in tables and f"**{total_n} notes**" in tables
