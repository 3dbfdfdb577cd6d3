"""Printable handouts: every deck and page of the course as PDF, printed by Chromium.

    python3 course.py export --pdf                 # into build/export/handouts/
    python3 course.py export --pdf --out DIR NOTEBOOK ...

For each notebook NN_name.ipynb this writes into ``DIR/handouts/``:

* ``NN_name.slides.pdf``: the student's deck, one slide per page (1280x720 px), every fragment
  shown, without worked solutions and speaker notes (the student edition's notebook);
* ``NN_name.pdf``: the student's page (A4), the notebook as the student workbook has it, with
  its figures and outputs;
* ``instructor/NN_name.slides.pdf``: the full deck with the worked solutions, and each slide's
  speaker notes on a page of their own after it.

The decks and pages are nbconvert's exports (tools/export_notebooks.py, offline: MathJax and
reveal.js from local copies), opened from disk in Debian's Chromium, driven by Playwright through
``executable_path``, and printed with ``page.pdf`` once MathJax has typeset everything: fonts are
embedded, formulas stay text (MathJax's fonts), figures keep the PNG's own pixels, the text can
be extracted, and the PDF is tagged (its structure tree carries the headings, the figures' alt
text and the reading order, for screen readers) with an outline of its headings. Students
upload nothing: instructors put the PDFs in their learning-management system.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT / "tools") not in sys.path:  # loaded by file name from course.py or a test
    sys.path.insert(0, str(ROOT / "tools"))
import editions  # noqa: E402
import export_notebooks  # noqa: E402

NOTEBOOKS = ROOT / "notebooks"
OUT = ROOT / "build" / "export"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--hide-scrollbars"]
DECK_PX = tuple(map(int, export_notebooks.DECK_SIZE))  # one slide per page of this size
TYPESET_S = 180.0  # MathJax 3 on a long page on a loaded machine (5 s on a quiet one)
# reveal.js's print layout (reveal 4 reads its options from the query string too): every
# fragment shown on its slide's page, one page per slide (reveal would give a slide whose box,
# margins included, is a few px taller than 720 a second page; CUT checks that no content is
# lost by it), the instructor's notes on a page after their slide
DECK_QUERY = "?print-pdf&pdfSeparateFragments=false&pdfMaxPagesPerSlide=1&margin=0"
NOTES_QUERY = DECK_QUERY + "&showNotes=separate-page"

# true once MathJax has typeset the page (MathJax 3's startup promise, which the first call
# follows) and every image has loaded
READY = """() => {
  const startup = window.MathJax && window.MathJax.startup;
  if (startup && startup.promise && !window.__rotlibTypeset)
    startup.promise.then(() => { window.__rotlibTypeset = true; });
  const images = [...document.images].every(i => i.complete);
  const deck = !document.querySelector('.reveal') || !!document.querySelector('.pdf-page');
  return !!window.__rotlibTypeset && images && deck;
}"""


# the printed slides whose content (text, formulas, pictures) reaches below their page: the
# slide's number (1-based) and by how many px
CUT = """() => [...document.querySelectorAll('.pdf-page')].map((page, i) => {
  const top = page.getBoundingClientRect().top, height = page.clientHeight;
  let bottom = 0;
  for (const e of page.querySelectorAll('section *')) {
    if (e.closest('aside.notes, .speaker-notes, .slide-number')) continue;
    if (e.closest('mjx-assistive-mml, .visually-hidden')) continue;  // for screen readers
    const leaf = !e.children.length || ['IMG', 'CANVAS', 'svg'].includes(e.tagName);
    const r = e.getBoundingClientRect();
    if (leaf && r.height > 0 && getComputedStyle(e).visibility !== 'hidden')
      bottom = Math.max(bottom, r.bottom - top);
  }
  return [i + 1, Math.round(bottom - height)];
}).filter(([, over]) => over > 1)"""


# a printed slide shows every fragment at once, and so may be taller than its page where the
# slideshow, one fragment at a time, is not: such a slide is scaled down to fit its page
SHRINK = """(cut) => { const pages = document.querySelectorAll('.pdf-page');
  for (const [n, over] of cut) {
    const section = pages[n - 1].querySelector('section');
    const h = pages[n - 1].clientHeight, s = h / (h + over + 4);
    section.style.transformOrigin = 'top center';
    section.style.setProperty('transform', `scale(${s})`, 'important');
  } }"""

# reveal.js breaks the page after every slide, the last one too: Chromium would print a blank
# page at the end
LAST_PAGE = """() => { const pages = document.querySelectorAll('.pdf-page, .speaker-notes-pdf');
  if (pages.length) pages[pages.length - 1].style.breakAfter = 'auto'; }"""


class HandoutError(Exception):
    """A handout could not be printed; the message says why and what to do."""


def student_copies(paths: list[Path], folder: Path) -> list[Path]:
    """The student edition of each notebook (tools/editions.student_notebook), in `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for path in paths:
        target = folder / path.name
        editions.write(editions.student_notebook(editions.read(path)), target)
        out.append(target)
    return out


def _browser(playwright):
    if not CHROMIUM.exists():
        raise HandoutError(
            f"printing needs Chromium at {CHROMIUM}: install it with "
            "`sudo apt-get install chromium` (Debian/Ubuntu) and run the command again"
        )
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)


def print_pdf(page, html: Path, pdf: Path, *, deck: bool, notes: bool = False) -> Path:
    """Open `html` from disk in `page`, wait until it is typeset, print it to `pdf`."""
    query = (NOTES_QUERY if notes else DECK_QUERY) if deck else ""
    page.goto(html.as_uri() + query, wait_until="load")
    try:
        page.wait_for_function(READY, timeout=TYPESET_S * 1000, polling=250)
    except Exception as exc:  # playwright's TimeoutError
        raise HandoutError(f"{html.name}: still typesetting after {TYPESET_S:.0f} s") from exc
    page.emulate_media(media="print")
    if deck:
        page.evaluate(LAST_PAGE)
        shrunk = page.evaluate(CUT)
        page.evaluate(SHRINK, shrunk)
        cut = page.evaluate(CUT)
        if cut:
            raise HandoutError(
                f"{html.name}: printed slides cut off at the bottom (slide, px): {cut}"
            )
        w, h = DECK_PX
        page.pdf(
            path=str(pdf),
            width=f"{w}px",
            height=f"{h}px",
            print_background=True,
            margin={"top": "0", "right": "0", "bottom": "0", "left": "0"},
            prefer_css_page_size=True,
            tagged=True,
            outline=True,
        )
    else:
        page.pdf(
            path=str(pdf),
            format="A4",
            print_background=True,
            margin={"top": "15mm", "right": "12mm", "bottom": "15mm", "left": "12mm"},
            tagged=True,
            outline=True,
        )
    page.emulate_media(media="screen")
    return pdf


def _quiet(line: str) -> None:
    """The exports' progress lines (one per notebook is printed after its PDFs instead)."""


def handouts(paths: list[Path], out: Path, *, progress=print) -> list[Path]:
    """Print the handouts of `paths` into `out` (see the module docstring); the PDFs written."""
    from playwright.sync_api import sync_playwright

    missing = [p for p in paths if not p.is_file()]
    if missing:
        raise HandoutError(f"no such notebook: {missing[0]}")
    (out / "instructor").mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    with tempfile.TemporaryDirectory(prefix="rotlib-handouts-") as tmp:
        work = Path(tmp)
        students = student_copies(paths, work / "notebooks")
        export_notebooks.export(students, work / "student", index=False, progress=_quiet)
        export_notebooks.export(paths, work / "full", pages=False, index=False, progress=_quiet)
        with sync_playwright() as pw:
            browser = _browser(pw)
            try:
                page = browser.new_page(viewport={"width": DECK_PX[0], "height": DECK_PX[1]})
                for path in paths:
                    stem = path.stem
                    jobs = [
                        (
                            work / "student" / f"{stem}.slides.html",
                            out / f"{stem}.slides.pdf",
                            True,
                            False,
                        ),
                        (work / "student" / f"{stem}.html", out / f"{stem}.pdf", False, False),
                        (
                            work / "full" / f"{stem}.slides.html",
                            out / "instructor" / f"{stem}.slides.pdf",
                            True,
                            True,
                        ),
                    ]
                    for html, pdf, deck, notes in jobs:
                        written.append(print_pdf(page, html, pdf, deck=deck, notes=notes))
                    progress(
                        f"printed     {path.name}: {stem}.slides.pdf, {stem}.pdf, "
                        f"instructor/{stem}.slides.pdf"
                    )
            finally:
                browser.close()
    return written


def main(argv: list[str] | None = None) -> int:
    cli = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    cli.add_argument("notebooks", nargs="*", type=Path, help="default: every notebook")
    cli.add_argument(
        "--out", type=Path, default=OUT / "handouts", help="default: build/export/handouts"
    )
    args = cli.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or sorted(NOTEBOOKS.glob("*.ipynb"))
    try:
        written = handouts(paths, args.out.resolve())
    except HandoutError as exc:
        print(f"export --pdf: {exc}", file=sys.stderr)
        return 2
    print(f"{len(written)} PDF handouts in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
