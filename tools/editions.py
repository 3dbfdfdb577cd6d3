"""The course's editions, built from the one source in ``notebooks/``.

    python3 course.py build                  # all three editions into build/
    python3 tools/editions.py --out DIR --only student

``notebooks/`` is the source: it keeps everything and is what the tests run under strict nbval.
Each cell's role is marked in its metadata, one vocabulary (CONTRIBUTING.md, "Cell roles"):

* tag ``solution``: a worked solution (the answer key);
* slide type ``notes``: speaker notes (what to say, where students stumble);
* tag ``instructor``: material for the instructor only (the erratum tables, which would spoil
  the hunt for the slides' mistakes);
* tag ``appendix``: material off the main path ("Going further"), kept in every edition.

From it this module builds:

1. ``student/``, the workbook: the notebooks with solutions, speaker notes and instructor cells
   *removed*, execution counts renumbered 1..n (what a student's *Run All* stores), plus
   ``rotlib``, ``environment.yml``, ``pyproject.toml``, the slide theme and a short README;
2. ``site/``, the course website, rendered from the student edition's stored outputs
   (``tools/build_site.py``);
3. ``instructor/``, the instructor's edition: the full notebooks as offline reveal.js decks with
   speaker notes and answer-key pages with the solutions (``tools/export_notebooks.py``), and an
   index with titles, slide counts and minutes.

Every build is deterministic: the same source gives byte-identical files.
"""

from __future__ import annotations

import argparse
import copy
import html
import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
BUILD = ROOT / "build"
EDITIONS = ("student", "site", "instructor")

# --- the vocabulary of cell roles ---------------------------------------------------------------

SOLUTION = "solution"  # tag: a worked solution
APPENDIX = "appendix"  # tag: off the main path, "Going further"
INSTRUCTOR = "instructor"  # tag: for the instructor only
NOTES = "notes"  # slide type: speaker notes
SOLUTION_FIRST_LINE = "# Worked solution (try the exercise first)"
NO_ANSWER_YET = "No answer yet"  # what a checker prints for `answer = None`

# what the student edition holds besides its notebooks (files and folders of the repository)
STUDENT_FILES = ("environment.yml", "pyproject.toml", "LICENSE")
STUDENT_TREES = ("rotlib",)
NOTEBOOK_FILES = ("rise.css",)  # beside the notebooks: the slideshow loads it from there
SKIP_NAMES = {"__pycache__", ".ipynb_checkpoints", ".pytest_cache"}


def say(line: str) -> None:
    """The progress line of one step (flushed: a build is watched as it goes)."""
    print(line, flush=True)


class BuildError(Exception):
    """A problem the maintainer can fix, said in one line."""


def tags(cell: dict) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def slide_type(cell: dict) -> str | None:
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type")


def is_solution(cell: dict) -> bool:
    return SOLUTION in tags(cell)


def is_notes(cell: dict) -> bool:
    return slide_type(cell) == NOTES


def is_instructor_only(cell: dict) -> bool:
    return INSTRUCTOR in tags(cell)


def is_appendix(cell: dict) -> bool:
    return APPENDIX in tags(cell)


def is_exercise(cell: dict) -> bool:
    """An exercise's answer cell: a code cell that starts from ``answer = None``."""
    if cell.get("cell_type") != "code":
        return False
    return any(line.startswith("answer = None") for line in _source(cell).splitlines())


def _source(cell: dict) -> str:
    src = cell.get("source", "")
    return src if isinstance(src, str) else "".join(src)


def for_students(cell: dict) -> bool:
    return not (is_solution(cell) or is_notes(cell) or is_instructor_only(cell))


# --- notebook facts (title, summary, minutes, slides) -------------------------------------------


def title(nb: dict) -> str:
    """The notebook's H1: the first line of its first cell, without the '# '."""
    for line in _source(nb["cells"][0]).splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    raise BuildError("the first cell has no '# ' title")


def course_info(nb: dict, name: str) -> dict:
    """The notebook's ``course`` metadata: its one-line summary and teaching minutes."""
    info = nb.get("metadata", {}).get("course")
    if not isinstance(info, dict) or not {"summary", "minutes"} <= info.keys():
        raise BuildError(
            f"{name} has no metadata.course with 'summary' and 'minutes' (CONTRIBUTING.md)"
        )
    return info


def slide_count(nb: dict) -> int:
    """Slides and subslides of a deck (the first cell always opens one)."""
    kinds = [slide_type(c) for c in nb["cells"] if slide_type(c) not in (None, "skip", NOTES)]
    return sum(k in ("slide", "subslide") for k in kinds)


def read(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def write(nb: dict, path: Path) -> None:
    """As nbformat writes notebooks (indent 1, keys sorted, UTF-8, final newline)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(nb, indent=1, sort_keys=True, ensure_ascii=False) + "\n"
    path.write_text(text, encoding="utf-8")


# --- the student edition ------------------------------------------------------------------------


def student_notebook(nb: dict) -> dict:
    """The notebook as a student gets it: solutions, speaker notes and instructor cells removed,
    execution counts renumbered 1..n (as a student's Run All stores them). The input is not
    changed."""
    out = copy.deepcopy(nb)
    out["cells"] = [c for c in out["cells"] if for_students(c)]
    count = 0
    for cell in out["cells"]:
        if cell["cell_type"] != "code":
            continue
        count += 1
        cell["execution_count"] = count
        for output in cell.get("outputs", []):
            if "execution_count" in output:
                output["execution_count"] = count
    return out


STUDENT_README = """\
# Rotations and quaternions: the student workbook

The notebooks of the course "Rotations and quaternions" (PA199), one lesson each, with the
library `rotlib` they compute with. Every exercise checks your answer when you run its cell and
says what is wrong with it. Try each exercise before the tutorial, where the answers are discussed.

| notebook | lesson | minutes |
|---|---|---|
{rows}

## Run it on your own machine

With Python 3.11 or newer, in this folder:

```bash
python3 -m venv .venv && . .venv/bin/activate     # Windows: .venv\\Scripts\\activate
python3 -m pip install -e ".[course]"
jupyter lab notebooks/00_index.ipynb
```

or with conda: `conda env create -f environment.yml && conda activate rotations-quaternions`,
then `jupyter lab notebooks/00_index.ipynb`.

In JupyterLab, *Run → Run All Cells* runs a notebook top to bottom; then replace each
`answer = None` with your answer and run that cell again. <kbd>Alt</kbd>+<kbd>R</kbd> shows a
notebook as slides.

On a JupyterHub, the link your instructor gives you puts this folder in your home and opens the
first notebook; a later click brings the instructor's updates and keeps your answers.
"""


def copy_tree(src: Path, dest: Path) -> None:
    """Copy a source folder, without caches, in a fixed order."""
    for path in sorted(src.rglob("*")):
        rel = path.relative_to(src)
        if any(part in SKIP_NAMES or part.endswith(".egg-info") for part in rel.parts):
            continue
        target = dest / rel
        if path.is_dir():
            target.mkdir(parents=True, exist_ok=True)
        elif path.suffix not in (".pyc", ".pyo"):
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, target)


def fresh(folder: Path) -> Path:
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    return folder


def notebook_paths(notebooks: Path = NOTEBOOKS) -> list[Path]:
    paths = sorted(notebooks.glob("[0-9][0-9]_*.ipynb"))
    if not paths:
        raise BuildError(f"no notebooks NN_name.ipynb in {notebooks}")
    return paths


def build_student(out: Path, notebooks: Path = NOTEBOOKS, progress=say) -> list[Path]:
    """Write the student edition into ``out`` (emptied first); return its notebooks."""
    fresh(out)
    written, rows = [], []
    for path in notebook_paths(notebooks):
        nb = read(path)
        student = student_notebook(nb)
        target = out / "notebooks" / path.name
        write(student, target)
        written.append(target)
        info = course_info(nb, path.name)
        link = f"[{path.stem[:2]}](notebooks/{path.name})"
        rows.append(f"| {link} | {title(nb)} | {info['minutes']} |")
        removed = len(nb["cells"]) - len(student["cells"])
        progress(f"student     {path.name}: {len(student['cells'])} cells ({removed} removed)")
    for name in NOTEBOOK_FILES:
        shutil.copyfile(notebooks / name, out / "notebooks" / name)
    for name in STUDENT_FILES:
        shutil.copyfile(ROOT / name, out / name)
    for name in STUDENT_TREES:
        copy_tree(ROOT / name, out / name)
    (out / "README.md").write_text(STUDENT_README.format(rows="\n".join(rows)), encoding="utf-8")
    return written


# --- the instructor's edition -------------------------------------------------------------------


def build_instructor(out: Path, notebooks: Path = NOTEBOOKS, progress=say) -> list[Path]:
    """The full notebooks as decks (with speaker notes) and answer-key pages, and an index."""
    sys.path.insert(0, str(ROOT / "tools"))
    import export_notebooks

    fresh(out)
    paths = notebook_paths(notebooks)
    written = export_notebooks.export(paths, out, progress=progress, index=False)
    rows = []
    for path in paths:
        nb = read(path)
        info = course_info(nb, path.name)
        solutions = sum(map(is_solution, nb["cells"]))
        notes = sum(map(is_notes, nb["cells"]))
        rows.append(
            "<tr>"
            f"<td>{html.escape(path.stem[:2])}</td><td>{html.escape(title(nb))}</td>"
            f"<td>{info['minutes']}</td><td>{slide_count(nb)}</td>"
            f"<td>{solutions}</td><td>{notes}</td>"
            f'<td><a href="{path.stem}.slides.html">deck: {html.escape(title(nb))}</a></td>'
            f'<td><a href="{path.stem}.html">answer key: {html.escape(title(nb))}</a></td>'
            "</tr>"
        )
    index = out / "index.html"
    index.write_text(INSTRUCTOR_INDEX.format(rows="\n".join(rows)), encoding="utf-8")
    return [*written, index]


INSTRUCTOR_INDEX = """\
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>Rotations and quaternions: the instructor's edition</title>
<style>
body {{ font-family: system-ui, sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem;
       color: #1a1a1a; line-height: 1.5; }}
table {{ border-collapse: collapse; width: 100%; }}
th, td {{ border-bottom: 1px solid #ccc; padding: .4rem .6rem; text-align: left; }}
a {{ color: #0645ad; }}
</style>
</head>
<body>
<main>
<h1>Rotations and quaternions: the instructor's edition</h1>
<p>Each notebook as a reveal.js slide deck with speaker notes (press <kbd>S</kbd> for the
speaker view) and as a page with the worked solutions shown: the answer key. Everything here
works offline, opened from disk. Not for students: the student workbook and the course website
leave the solutions and the notes out.</p>
<table>
<thead><tr><th>#</th><th>notebook</th><th>minutes</th><th>slides</th><th>solutions</th>
<th>speaker notes</th><th>deck</th><th>answer key</th></tr></thead>
<tbody>
{rows}
</tbody>
</table>
</main>
</body>
</html>
"""


# --- all of it ----------------------------------------------------------------------------------


def build(
    out: Path = BUILD,
    only: tuple[str, ...] = EDITIONS,
    repo: str | None = None,
    hub: str | None = None,
    branch: str = "student",
    progress=say,
) -> dict[str, Path]:
    """Build the editions named in ``only`` into ``out``/<edition>; return their folders."""
    unknown = [e for e in only if e not in EDITIONS]
    if unknown:
        raise BuildError(f"unknown edition {unknown[0]!r}; the editions are {', '.join(EDITIONS)}")
    done = {}
    student = out / "student"
    if "student" in only or "site" in only:
        build_student(student, progress=progress)
        done["student"] = student
    if "site" in only:
        sys.path.insert(0, str(ROOT / "tools"))
        import build_site

        build_site.build_site(
            student, out / "site", repo=repo, hub=hub, branch=branch, progress=progress
        )
        done["site"] = out / "site"
    if "instructor" in only:
        build_instructor(out / "instructor", progress=progress)
        done["instructor"] = out / "instructor"
    return done


def main(argv: list[str] | None = None) -> int:
    cli = argparse.ArgumentParser(
        prog="course.py build", description=__doc__.split("\n\n")[0].strip()
    )
    cli.add_argument("--out", type=Path, default=BUILD, help="output folder (default: build/)")
    cli.add_argument(
        "--only",
        default=",".join(EDITIONS),
        help="comma-separated editions to build (student, site, instructor; default: all)",
    )
    cli.add_argument("--repo", help="the repository URL for the site's launch buttons")
    cli.add_argument("--hub", help="the JupyterHub URL for the site's launch buttons")
    cli.add_argument("--branch", default="student", help="the student branch (default: student)")
    args = cli.parse_args(argv)
    only = tuple(e.strip() for e in args.only.split(",") if e.strip())
    try:
        done = build(args.out.resolve(), only, args.repo, args.hub, args.branch)
    except BuildError as exc:
        print(f"course.py build: {exc}", file=sys.stderr)
        return 2
    for edition, folder in done.items():
        print(f"{edition:<11} {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
