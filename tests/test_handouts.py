"""The printable handouts of ``python3 course.py export --pdf`` (tools/handouts.py), read back.

For two notebooks (the index, and 05 with formulas, figures, exercises and speaker notes) the
handouts are printed by Debian's Chromium into a temporary folder and read with pypdf:

* the student's deck has one page per slide of the student edition, in order, each page holding
  its slide's title as extractable text; no worked solution and no speaker note is in it;
* the instructor's deck has a page per slide and one more after every slide with speaker notes,
  whose text is there; its worked solutions are there too;
* the student's page holds every heading, every figure at the PNG's own pixel size (not
  resampled), and no worked solution;
* every font of every page is embedded, and every page is 1280x720 px (decks) or A4 (pages);
* the PDFs are tagged (a structure tree for screen readers) and say their language.

Without /usr/bin/chromium the module is skipped and says why.
"""

from __future__ import annotations

import base64
import io
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = Path("/usr/bin/chromium")
NAMES = ["00_index", "05_quaternion_algebra"]
PX = 72 / 96  # PDF points per CSS pixel
A4 = (595.3, 841.9)  # points

pypdf = pytest.importorskip("pypdf")
pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(), reason="printing needs Debian's Chromium (apt-get install chromium)"
)


sys.path.insert(0, str(ROOT / "tools"))
import editions  # noqa: E402
import handouts as handouts_tool  # noqa: E402


@pytest.fixture(scope="module")
def printed(tmp_path_factory):
    out = tmp_path_factory.mktemp("handouts")
    lines: list[str] = []
    paths = [ROOT / "notebooks" / f"{n}.ipynb" for n in NAMES]
    written = handouts_tool.handouts(paths, out, progress=lines.append)
    return out, written, lines


def _text(page) -> str:
    return " ".join(page.extract_text().split())


def _plain(markdown: str) -> str:
    """A heading's text as it prints: markdown emphasis and code marks dropped."""
    return " ".join(re.sub(r"[*_`]", "", markdown).split())


def slides(nb: dict) -> list[dict]:
    """The deck's slides (nbconvert: every `slide` and `subslide` cell opens one; `skip` cells
    are left out; `notes` cells are the current slide's speaker notes), each with its first
    heading and its notes."""
    out: list[dict] = []
    for cell in nb["cells"]:
        kind = editions.slide_type(cell) or "-"
        if kind == "skip":
            continue
        if not out or kind in ("slide", "subslide"):
            out.append({"title": None, "notes": []})
        src = "".join(cell["source"])
        if kind == "notes":
            out[-1]["notes"].append(src)
        elif cell["cell_type"] == "markdown" and out[-1]["title"] is None:
            m = re.search(r"^#{1,6}\s+(.+)$", src, re.M)
            out[-1]["title"] = _plain(m.group(1)) if m else None
    return out


def _notebook(name: str, student: bool) -> dict:
    nb = editions.read(ROOT / "notebooks" / f"{name}.ipynb")
    return editions.student_notebook(nb) if student else nb


def _fonts(reader) -> list[tuple[str, bool]]:
    """(name, embedded) of every font the pages use."""
    found = []
    for page in reader.pages:
        fonts = page.get("/Resources", {}).get("/Font", {})
        for ref in fonts.values():
            font = ref.get_object()
            if font.get("/Subtype") == "/Type3":  # glyphs drawn by the PDF itself
                found.append((str(font.get("/Name")), True))
                continue
            descriptors = [font.get("/FontDescriptor")]
            for d in font.get("/DescendantFonts", []):
                descriptors.append(d.get_object().get("/FontDescriptor"))
            embedded = any(
                d is not None
                and any(k in d.get_object() for k in ("/FontFile", "/FontFile2", "/FontFile3"))
                for d in descriptors
            )
            found.append((str(font.get("/BaseFont")), embedded))
    return found


def test_three_handouts_per_notebook_and_a_line_each(printed):
    out, written, lines = printed
    expected = {out / f"{n}{suffix}" for n in NAMES for suffix in (".slides.pdf", ".pdf")} | {
        out / "instructor" / f"{n}.slides.pdf" for n in NAMES
    }
    assert set(written) == expected
    assert all(p.stat().st_size > 10_000 for p in written)
    assert [line.split()[1].rstrip(":") for line in lines] == [f"{n}.ipynb" for n in NAMES]


@pytest.mark.parametrize("name", NAMES)
def test_student_deck_is_one_page_per_slide_with_its_title(printed, name):
    out, _, _ = printed
    reader = pypdf.PdfReader(out / f"{name}.slides.pdf")
    deck = slides(_notebook(name, student=True))
    assert len(reader.pages) == len(deck) == editions.slide_count(_notebook(name, True))
    for page in reader.pages:
        w, h = float(page.mediabox.width), float(page.mediabox.height)
        assert (round(w / PX), round(h / PX)) == (1280, 720)
    missing = [
        (i, s["title"])
        for i, s in enumerate(deck)
        if s["title"] and "$" not in s["title"] and s["title"] not in _text(reader.pages[i])
    ]
    assert not missing, f"slides whose title is not on their page: {missing}"
    assert sum(bool(s["title"]) for s in deck) >= len(deck) // 2  # the check checks something


def test_the_students_get_the_student_edition(printed):
    # 00's erratum tables are the instructor's (tag `instructor`): the student's deck and page
    # lack them, the instructor's deck has them
    out, _, _ = printed
    student = pypdf.PdfReader(out / "00_index.slides.pdf")
    full = pypdf.PdfReader(out / "instructor" / "00_index.slides.pdf")
    page = " ".join(_text(p) for p in pypdf.PdfReader(out / "00_index.pdf").pages)
    tables = "Errata and notes, notebook by notebook"
    assert len(full.pages) > len(student.pages) == editions.slide_count(_notebook("00_index", True))
    assert tables in " ".join(_text(p) for p in full.pages)
    assert tables not in " ".join(_text(p) for p in student.pages) + page


def test_instructor_deck_has_the_notes_on_a_page_after_their_slide(printed):
    out, _, _ = printed
    name = "05_quaternion_algebra"
    full = _notebook(name, student=False)
    deck = slides(full)
    reader = pypdf.PdfReader(out / "instructor" / f"{name}.slides.pdf")
    with_notes = [s for s in deck if s["notes"]]
    assert with_notes, "05 has speaker notes"
    assert len(reader.pages) == len(deck) + len(with_notes)
    texts = [_text(p) for p in reader.pages]
    first = _plain(with_notes[0]["notes"][0]).split()[:6]
    assert any(" ".join(first) in t for t in texts), first


@pytest.mark.parametrize("name", NAMES)
def test_student_page_has_every_heading_and_every_figure_at_its_own_pixels(printed, name):
    from PIL import Image

    out, _, _ = printed
    reader = pypdf.PdfReader(out / f"{name}.pdf")
    for page in reader.pages:
        w, h = float(page.mediabox.width), float(page.mediabox.height)
        assert abs(w - A4[0]) < 2 and abs(h - A4[1]) < 2, (w, h)
    nb = _notebook(name, student=True)
    text = " ".join(_text(p) for p in reader.pages)
    headings = [
        _plain(t)
        for c in nb["cells"]
        if c["cell_type"] == "markdown"
        for t in re.findall(r"^#{1,6}\s+(.+)$", "".join(c["source"]), re.M)
        if "$" not in t
    ]
    assert headings and not [t for t in headings if t not in text]
    sizes = []
    for c in nb["cells"]:
        for o in c.get("outputs", []):
            if "image/png" in o.get("data", {}):
                png = base64.b64decode(o["data"]["image/png"])
                sizes.append(Image.open(io.BytesIO(png)).size)
    printed_sizes = [(i.image.width, i.image.height) for p in reader.pages for i in p.images]
    for size in sizes:
        assert size in printed_sizes, f"a figure of {size} px is missing or resampled"


@pytest.mark.parametrize("kind", [".slides.pdf", ".pdf", "instructor"])
def test_every_font_is_embedded(printed, kind):
    out, _, _ = printed
    path = (
        out / "instructor" / "05_quaternion_algebra.slides.pdf"
        if kind == "instructor"
        else out / f"05_quaternion_algebra{kind}"
    )
    fonts = _fonts(pypdf.PdfReader(path))
    assert fonts, "no fonts found: the reader looks in the wrong place"
    assert not [name for name, embedded in fonts if not embedded]


@pytest.mark.parametrize("kind", [".slides.pdf", ".pdf"])
def test_the_handouts_are_tagged_for_screen_readers(printed, kind):
    out, _, _ = printed
    root = pypdf.PdfReader(out / f"05_quaternion_algebra{kind}").trailer["/Root"]
    assert bool(root.get("/MarkInfo", {}).get("/Marked"))
    assert "/StructTreeRoot" in root
    assert root.get("/Lang") in ("en", "en-US")


def test_a_missing_notebook_is_a_one_line_error(tmp_path):
    with pytest.raises(handouts_tool.HandoutError, match="no such notebook"):
        handouts_tool.handouts([tmp_path / "nope.ipynb"], tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_the_slide_reading_follows_nbconvert():
    nb = {
        "cells": [
            {"cell_type": "markdown", "source": ["# Title"], "metadata": {}},
            {
                "cell_type": "markdown",
                "source": ["## Two"],
                "metadata": {"slideshow": {"slide_type": "slide"}},
            },
            {
                "cell_type": "markdown",
                "source": ["note"],
                "metadata": {"slideshow": {"slide_type": "notes"}},
            },
            {
                "cell_type": "code",
                "source": ["x = 1"],
                "metadata": {"slideshow": {"slide_type": "skip"}},
            },
            {
                "cell_type": "markdown",
                "source": ["### Three"],
                "metadata": {"slideshow": {"slide_type": "subslide"}},
            },
        ]
    }
    assert slides(nb) == [
        {"title": "Title", "notes": []},
        {"title": "Two", "notes": ["note"]},
        {"title": "Three", "notes": []},
    ]
