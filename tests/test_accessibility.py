"""Accessibility of what the notebooks hold, read from the committed notebooks (no browser).

* every figure a notebook shows (an ``image/png`` output, also a widget's static picture) carries
  a text alternative in its output metadata (``image/png`` -> ``alt``), a sentence, not a title,
  not a placeholder, and not the same sentence as another figure of the notebook;
* every kernel-free animation has a text alternative and a labelled slider;
* one H1 per notebook (its first cell), headings in order without skipping a level, and link text
  that says where it leads;
* ``rotlib.plot.show`` writes the metadata that nbconvert turns into the ``alt`` attribute.

What a browser measures (axe-core on the exported pages, every deck slide and the site) is in
tests/test_browser.py and tests/test_site.py.
"""

from __future__ import annotations

import html
import itertools
import json
import re
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import pytest

import rotlib.plot as rp
from rotlib.plot.core import alt_text_problem

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import export_notebooks  # noqa: E402

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
WIDGET = "application/vnd.jupyter.widget-view+json"
# link text that does not say where the link leads (WCAG 2.4.4)
VAGUE_LINKS = {"here", "click here", "this", "link", "slides", "deck", "page", "more", "notebook"}


def _cells(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def _source(cell: dict) -> str:
    return "".join(cell["source"])


def _headings(markdown: str) -> list[tuple[int, str]]:
    """The ATX headings of a markdown text, outside fenced code."""
    out, fenced = [], False
    for line in markdown.splitlines():
        if line.lstrip().startswith(("```", "~~~")):
            fenced = not fenced
        m = re.match(r"(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m and not fenced:
            out.append((len(m.group(1)), m.group(2)))
    return out


def figures(path: Path) -> list[tuple[int, dict]]:
    """(cell index, output) of every output that shows a PNG figure."""
    return [
        (i, out)
        for i, cell in enumerate(_cells(path))
        if cell["cell_type"] == "code"
        for out in cell.get("outputs", [])
        if "image/png" in out.get("data", {})
    ]


def animations(path: Path) -> list[tuple[int, str]]:
    """(cell index, HTML) of every kernel-free animation (rotlib.plot) a notebook shows."""
    return [
        (i, "".join(out["data"]["text/html"]))
        for i, cell in enumerate(_cells(path))
        if cell["cell_type"] == "code"
        for out in cell.get("outputs", [])
        if "rotlib-animation" in "".join(out.get("data", {}).get("text/html", ""))
    ]


def test_the_notebooks_show_figures():
    # the checks below must have something to check
    assert sum(len(figures(p)) for p in NOTEBOOKS) >= 30
    assert sum(len(animations(p)) for p in NOTEBOOKS) >= 3


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_figure_has_real_alt_text(path):
    headings = {t.lower() for c in _cells(path) for _, t in _headings(_source(c))}
    problems, seen = [], {}
    for i, out in figures(path):
        alt = out.get("metadata", {}).get("image/png", {}).get("alt")
        kind = "widget's picture" if WIDGET in out["data"] else "figure"
        if alt is None:
            problems.append(f"cell {i}: the {kind} has no alt text (rp.show(alt) shows one)")
            continue
        problem = alt_text_problem(alt)
        if problem is None and alt.strip().rstrip(".").lower() in headings:
            problem = "alt repeats a heading: say what the figure shows"
        if problem is None and alt in seen:
            problem = f"alt is the same as cell {seen[alt]}'s: say what this figure shows"
        if problem:
            problems.append(f"cell {i}: {problem}")
        seen.setdefault(alt, i)
    assert not problems, f"{path.name}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("path", [p for p in NOTEBOOKS if animations(p)], ids=lambda p: p.stem)
def test_every_animation_has_a_text_alternative_and_a_labelled_slider(path):
    problems = []
    for i, page in animations(path):
        img = re.search(r"<img\b[^>]*>", page)
        alt = re.search(r'\balt="([^"]*)"', img.group(0)) if img else None
        name = re.search(r'\baria-label="([^"]*)"', page)
        if alt is None or alt_text_problem(html.unescape(alt.group(1))):
            problems.append(f"cell {i}: the animation's picture has no real alt text")
        if name is None:
            problems.append(f"cell {i}: the animation has no accessible name (aria-label)")
        for slider in re.findall(r'<input\b[^>]*type="range"[^>]*>', page):
            if "aria-label=" not in slider and "aria-labelledby=" not in slider:
                sid = re.search(r'\bid="([^"]+)"', slider)
                if sid is None or f'for="{sid.group(1)}"' not in page:
                    problems.append(f"cell {i}: a slider without a label: {slider[:80]}")
    assert not problems, f"{path.name}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_one_h1_and_headings_in_order(path):
    levels = [
        (i, level, text)
        for i, c in enumerate(_cells(path))
        if c["cell_type"] == "markdown"
        for level, text in _headings(_source(c))
    ]
    h1 = [(i, t) for i, level, t in levels if level == 1]
    assert len(h1) == 1 and h1[0][0] == 0, f"{path.name}: one H1, in the first cell; got {h1}"
    skips = [
        f"cell {b[0]}: H{a[1]} -> H{b[1]} {b[2]!r}"
        for a, b in itertools.pairwise(levels)
        if b[1] > a[1] + 1
    ]
    assert not skips, f"{path.name}: headings skip a level:\n  " + "\n  ".join(skips)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_link_text_says_where_it_leads(path):
    vague = [
        f"cell {i}: [{text}]({target})"
        for i, c in enumerate(_cells(path))
        if c["cell_type"] == "markdown"
        for text, target in re.findall(r"(?<!!)\[([^\]]+)\]\(([^)]+)\)", _source(c))
        if text.strip().lower().strip(".:") in VAGUE_LINKS
    ]
    assert not vague, f"{path.name}: link text that does not say where it leads: {vague}"


# --- rotlib.plot.show ---------------------------------------------------------------------------

ALT = "A straight line rising from one to three over three points."


@pytest.fixture
def shown(monkeypatch):
    calls = []
    monkeypatch.setattr("IPython.display.display", lambda *a, **k: calls.append((a, k)))
    yield calls
    plt.close("all")


def test_show_displays_the_figure_with_its_alt_and_closes_it(shown):
    fig, ax = plt.subplots()
    ax.plot([1, 2, 3])
    rp.show("  A straight line rising from one\n to three over three points. ")
    ((args, kwargs),) = shown
    assert args == (fig,)
    assert kwargs["metadata"] == {"image/png": {"alt": ALT}}
    assert not plt.fignum_exists(fig.number)  # the inline backend will not show it again


def test_show_takes_a_given_figure(shown):
    mine, _ = plt.subplots()
    other, _ = plt.subplots()
    rp.show(ALT, mine)
    assert shown[0][0] == (mine,)
    assert plt.fignum_exists(other.number)


@pytest.mark.parametrize(
    "alt, error, says",
    [
        (None, TypeError, "must be a string"),
        (42, TypeError, "must be a string"),
        ("", ValueError, "at least"),
        ("Figure 3", ValueError, "at least"),
        ("<Figure size 640x480 with 1 Axes>", ValueError, "placeholder"),
        ("No description has been provided for this image", ValueError, "placeholder"),
    ],
)
def test_show_refuses_what_is_not_a_text_alternative(shown, alt, error, says):
    plt.subplots()
    with pytest.raises(error, match=says):
        rp.show(alt)
    assert not shown


def test_show_refuses_what_is_not_a_figure(shown):
    with pytest.raises(TypeError, match="matplotlib Figure"):
        rp.show(ALT, fig="figure.png")


def test_the_exported_deck_and_page_carry_the_alt_text():
    nbformat = pytest.importorskip("nbformat")
    png = next(out for p in NOTEBOOKS for _, out in figures(p))["data"]["image/png"]
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("rp.show(...)")
    cell.outputs = [
        nbformat.v4.new_output(
            "display_data", data={"image/png": png}, metadata={"image/png": {"alt": ALT}}
        )
    ]
    nb.cells = [cell]
    for exporter in export_notebooks.exporters():
        body, _ = exporter.from_notebook_node(nb)
        imgs = re.findall(r"<img\b[^>]*>", body)
        assert len(imgs) == 1 and f'alt="{ALT}"' in imgs[0], (type(exporter).__name__, imgs)
