"""The course in a real browser: JupyterLab, its slideshow and the offline exports, as an
instructor and a student see them (issue 8).

A JupyterLab server (127.0.0.1, with a token, user settings of its own: no windowed rendering)
serves two temporary copies: the student edition's notebooks (tools/editions.build_student, to
run, as a student does; the page autosaves) and notebooks/ (to show as slides, as an instructor
does); Debian's headless Chromium, started here and driven through Playwright over CDP, then for
every notebook, with Run All going on while the slides and exports are checked:

* opens its student edition in JupyterLab, restarts the kernel and runs all cells, and checks that
  no cell shows an error or stderr, that the mathematics was rendered (no raw ``$$``, ``\\begin``
  or ``\\frac`` in rendered markdown, every LaTeX output typeset), that no worked solution shows
  an answer, and that every code cell's outputs equal the stored ones as strict nbval compares
  them (tests/_outputs.py; so this is the student edition's strict nbval run, in JupyterLab);
* opens its slideshow (jupyterlab-rise) at 1280x720 with all fragments shown, and checks that the
  number of slides matches the notebook's slideshow metadata, that nothing a reader would see is
  cut off at any edge of the slide (see below), that body text is at least 20 px and code at
  least 16 px, and that the speaker notes are there (on every slide that carries a derivation or
  a figure);
* opens the deck and the page that ``course.py export`` wrote, from ``file://`` with every other
  request aborted (and counted: there must be none), and checks that no file:// request fails (a
  file the exports ask for and lack), that their scripts throw no error, that the mathematics is
  rendered (MathJax 3), that the deck advances and that no slide of the deck is cut off either;
* measures accessibility (issue 17) with axe-core 4 (tests/_axe.py: the WCAG 2.1 A and AA rules)
  on the page, on every (sub)slide of the deck (all at once, each laid out as when it is shown,
  its fragments shown) and once on the deck around its slides (controls, progress, slide
  number), and on the first subslide of the slideshow's first RISE_AXE_SLIDES slides (the slide
  theme's colours in JupyterLab; but for RISE_AXE_UPSTREAM, JupyterLab's own): no violation;
  and on the page: ``<html lang="en">``, one H1 first and headings without a skipped level,
  every formula with its MathML for screen readers (MathJax's assistive MathML). The exports'
  index.html is checked the same way.

A slide fits when what a reader sees lies within it: the boxes of the text itself (the client
rects of a Range over every visible text node, not the boxes of the blocks around it, which are
cut off together with their text), of images, canvases and SVG, and of the drawn part of every
typeset formula, each reduced to what its scrolled or overflow-hidden boxes let show; all of it
within [0, 1280] x [0, 720] of the window (the deck: its scaled 1280x720 slide), to 1 px, on every
side. Speaker notes and what the slideshow hides are left out. A failure names every such slide
with its worst overflow and the text that reaches out (js.FIT).

Screenshots go to build/screenshots/ (git-ignored): JupyterLab after Run All, the first slide and
every one that cuts content off (every slide with ROTLIB_ALL_SCREENSHOTS=1), the
exported page, the deck's first two slides and every deck slide that cuts content off. The
per-notebook summary line (slides, how many cut content off, font sizes, line length, notes,
timings) is printed with `pytest -s`. The server and Chromium are stopped by the process ids this
test started, whatever happens; every wait is bounded, and the whole module has a time budget
after which the remaining checks fail at once.
"""

from __future__ import annotations

import itertools
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import _axe
import _browser_js as js
import _editions
import _outputs
import _shared
import pytest
from _browser import CHROMIUM, NOTEBOOKS, ROOT, Chromium, LabServer

pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason=f"{CHROMIUM} is missing (apt-get install chromium; .ci/run installs it)",
)

NOTEBOOK_FILES = sorted(p.name for p in NOTEBOOKS.glob("*.ipynb"))
SHOTS = ROOT / "build" / "screenshots"
WIDTH, HEIGHT = 1280, 720
MIN_TEXT_PX, MIN_CODE_PX = 20.0, 16.0
RISE_AXE_SLIDES = 3  # axe on the first subslide of the slideshow's first few slides (the theme)
# what axe finds in the slideshow that is JupyterLab's own, not the course's: {rule: why}
RISE_AXE_UPSTREAM = {
    "aria-input-field-name": "JupyterLab's code editor (CodeMirror 6: a contenteditable "
    "role=textbox) has no accessible name; no style sheet can give it one",
}
FIT_TOL_PX = 1.0  # what reaches out of the slide by more than this is cut off
# the whole module, per process: its usual run time is printed by --durations (about 60 s per
# notebook on a quiet 2-core machine, five notebooks per worker); a host three times slower (seen
# on shared CI machines) still fits, a hang does not
BUDGET_S = float(os.environ.get("ROTLIB_BROWSER_BUDGET_S", "2400"))
RUN_ALL_S = 90.0  # one notebook's Run All, rendering included
# MathJax 3 and reveal.js on an exported page or deck: 5 s on a quiet machine; reveal starts
# after MathJax's first typeset, and 60 s was too short on a host three times slower
MATHJAX_S = 180.0
_START: list[float] = []  # when the first browser check began
# screenshots of the slideshow: the first slide and every overflowing one; all with
# ROTLIB_ALL_SCREENSHOTS=1 (each costs about 0.2 s)
ALL_SHOTS = os.environ.get("ROTLIB_ALL_SCREENSHOTS", "") not in ("", "0")

# Notebooks whose slides' fit is a known, reported failure: {notebook: reason}. Empty when every
# notebook fits.
SLIDE_FIT_XFAIL: dict[str, str] = {}


def _budget() -> None:
    if not _START:
        _START.append(time.monotonic())
    if time.monotonic() - _START[0] > BUDGET_S:
        pytest.fail(f"the browser test's time budget ({BUDGET_S:.0f} s) is used up")


def expected_slides(path: Path) -> tuple[int, list[int]]:
    """The slides RISE makes of a notebook, from its cells' slideshow metadata, the way
    jupyterlab-rise 0.43 builds them: cells before the first shown cell belong to the first
    slide; afterwards every `slide` starts a new slide and every `subslide` a new subslide.
    Returns the number of (sub)slides and the count of subslides per slide."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    per_slide: list[int] = []
    started = False
    for cell in nb["cells"]:
        kind = cell.get("metadata", {}).get("slideshow", {}).get("slide_type", "-")
        if not started:
            if kind not in ("notes", "skip"):
                started = True
                per_slide.append(1)
            continue
        if kind == "slide":
            per_slide.append(1)
        elif kind == "subslide":
            per_slide[-1] += 1
    return sum(per_slide), per_slide


def notes_cells(path: Path) -> int:
    nb = json.loads(path.read_text(encoding="utf-8"))
    return sum(
        c.get("metadata", {}).get("slideshow", {}).get("slide_type") == "notes" for c in nb["cells"]
    )


# --- fixtures: every process started here is stopped here ------------------------------------


@pytest.fixture(scope="module")
def exports(tmp_path_factory) -> Path:
    """The folder `tools/export_notebooks.py` wrote, run once for the whole run however many
    workers ask (tests/_shared.py). The command's own output folder, build/export/, is left to
    the user."""

    def export(out: Path) -> None:
        try:
            proc = subprocess.run(
                [sys.executable, str(ROOT / "tools" / "export_notebooks.py"), "--out", str(out)],
                capture_output=True,
                text=True,
                stdin=subprocess.DEVNULL,
                cwd=ROOT,
                timeout=300,
            )
        except subprocess.TimeoutExpired:
            pytest.fail("the export took more than 300 s")
        assert proc.returncode == 0, f"export failed: {(proc.stdout + proc.stderr)[-3000:]}"

    return _shared.once(tmp_path_factory, "export", export)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    # the student edition to run (what a student opens; `course.py build`'s student part, a
    # second or so), the full notebooks to show as slides (what an instructor presents)
    student = tmp_path_factory.mktemp("student")
    _editions.ed.build_student(student, progress=lambda line: None)
    copies = {"student": student / "notebooks", "slides": NOTEBOOKS}
    server = LabServer(python=sys.executable, copies=copies)
    try:
        server.start()
        server.trust("slides")  # the slideshow copy, as an instructor's trusted notebooks
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    chromium = Chromium()
    pw = None
    b = None
    try:
        chromium.start()
        pw = sync_playwright().start()
        b = pw.chromium.connect_over_cdp(chromium.ws_url, timeout=30_000)
        yield b
    finally:
        try:
            if b is not None:
                b.close()
        finally:
            try:
                if pw is not None:
                    pw.stop()
            finally:
                chromium.stop()


@pytest.fixture(scope="module")
def shared_context(browser):
    ctx, _ = _context(browser)
    try:
        yield ctx
    finally:
        ctx.close()


def _context(browser, offline: bool = False, missing: list[str] | None = None):
    """A browser context; ``offline``: every request but file:// is aborted and recorded in the
    list returned; ``missing``: where to record the file:// requests that fail (a file the
    exports ask for and do not have), other than those cut short by leaving the page."""
    ctx = browser.new_context(viewport={"width": WIDTH, "height": HEIGHT})
    ctx.set_default_timeout(60_000)  # JupyterLab on a loaded machine
    blocked: list[str] = []
    if offline:

        def route(r):
            if r.request.url.startswith("file://"):
                r.continue_()
            else:
                blocked.append(r.request.url)
                r.abort()

        ctx.route("**/*", route)
    if missing is not None:

        def failed(request):
            if request.url.startswith("file://") and request.failure != "net::ERR_ABORTED":
                missing.append(f"{request.url.split('/')[-1]} ({request.failure})")

        ctx.on("requestfailed", failed)
    return ctx, blocked


def _shot(page, name: str) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / name), type="jpeg", quality=80)


class Timeout(Exception):
    pass


def _wait(page, fn: str, ok, timeout_s: float, what: str, arg=None):
    deadline = time.monotonic() + timeout_s
    state = None
    while time.monotonic() < deadline:
        state = page.evaluate(fn, arg) if arg is not None else page.evaluate(fn)
        if ok(state):
            return state
        page.wait_for_timeout(100)
    raise Timeout(f"timed out after {timeout_s:.0f} s waiting for {what}; last state: {state}")


# --- 1. JupyterLab: Run All from a restarted kernel ---------------------------------------------


def start_run_all(lab, page, name: str) -> None:
    page.goto(f"{lab.url}/lab/tree/student/{name}?reset&token={lab.token}")
    _wait(
        page,
        js.NOTEBOOK_STATE,
        lambda s: s and s["path"].endswith(name) and s["cells"] > 0,
        60,
        f"{name} to open",
    )
    page.evaluate(js.RESTART_RUN_ALL)  # returns at once; the kernel restarts and runs meanwhile


def finish_run_all(lab, page, name: str) -> list[str]:
    page.bring_to_front()
    _wait(
        page,
        js.NOTEBOOK_STATE,
        lambda s: (
            s["runAll"] != "running"
            and s["status"] == "idle"
            and s["running"] == 0
            and s["unrun"] == 0
        ),
        RUN_ALL_S,
        f"Run All of {name} to finish",
    )
    state = page.evaluate(js.NOTEBOOK_STATE)
    if state["runAll"] != "done":
        return [f"Run All did not complete: {state['runAll']}"]
    # MathJax typesets asynchronously: let it finish (bounded), then judge
    deadline = time.monotonic() + 20
    result = page.evaluate(js.NOTEBOOK_PROBLEMS)
    while result["problems"] and time.monotonic() < deadline:
        page.wait_for_timeout(300)
        result = page.evaluate(js.NOTEBOOK_PROBLEMS)
    _shot(page, f"lab-{Path(name).stem}.jpg")
    return result["problems"] + output_problems(lab.root / "student" / name, page)


def output_problems(stored: Path, page) -> list[str]:
    """The code cells whose outputs after Run All (JupyterLab's notebook model) differ from those
    stored in the notebook, compared as strict nbval compares them (tests/_outputs.py: its skips,
    sanitizers and markers; images are not compared, so they are left out of the transfer)."""
    nb = json.loads(stored.read_text(encoding="utf-8"))
    cells = [c for c in nb["cells"] if c["cell_type"] == "code"]
    got = page.evaluate(js.CODE_OUTPUTS, list(_outputs.SKIP_COMPARE))
    if len(got) != len(cells):
        return [f"JupyterLab shows {len(got)} code cells, the notebook has {len(cells)}"]
    problems, compare = [], _outputs.Cell()
    for n, (cell, outputs) in enumerate(zip(cells, got, strict=True)):
        opts = _outputs.options(cell)
        if opts.get("skip") or not opts["check"] or cell.get("execution_count") is None:
            continue
        why = compare.differences(outputs, cell.get("outputs", []))
        if why:
            problems.append(f"code cell {n + 1}: outputs differ from the stored ones: {why}")
        compare.comparison_traceback.clear()
    return problems


# --- 2. the slideshow ---------------------------------------------------------------------------


def open_slideshow(lab, page, name: str) -> None:
    """Start loading the slideshow (it boots while the exports are checked)."""
    page.goto(f"{lab.url}/rise/slides/{name}?token={lab.token}", wait_until="commit")


def describe_cut(h: int, v: int, fit: dict) -> str:
    """One slide that cuts content off, for an author: where, by how much, and what text."""
    what = "; ".join(f"{i['side']} +{i['px']} px {i['text']!r}" for i in fit["items"][:3])
    return f"{h}/{v} +{fit['over']:.0f} px: {what}"


def check_slideshow(lab, page, name: str) -> tuple[list[str], list[str], str]:
    """Problems, slides that cut content off (describe_cut), and a one-line summary of the
    slideshow of `name` (opened by open_slideshow)."""
    served = lab.root / "slides" / name  # the copy this page shows (others may edit ours)
    total, per_slide = expected_slides(served)
    page.wait_for_selector(".reveal .slides section.present", timeout=60_000)
    structure = _wait(
        page,
        js.SLIDESHOW_STRUCTURE,
        lambda s: s and sum(len(h) for h in s) >= total,
        30,
        f"the slideshow of {name}",
    )
    _wait(page, js.SLIDESHOW_SETTLED, bool, 60, f"the mathematics and figures of {name}")
    page.wait_for_timeout(300)
    structure = page.evaluate(js.SLIDESHOW_STRUCTURE)
    problems: list[str] = []
    if [len(h) for h in structure] != per_slide:
        problems.append(
            f"slides {[len(h) for h in structure]} differ from the metadata's {per_slide}"
        )
    overflow: list[str] = []
    rise_axe: dict[str, list[tuple[str, dict]]] = {}
    texts, codes, chars = [], [], [0]
    for h, subs in enumerate(structure):
        for v in range(len(subs)):
            page.evaluate(f"location.hash = '#/{h}/{v}'")
            m = _wait(page, js.MEASURE_SLIDE, lambda s: s is not None, 10, f"slide {h}/{v}", [h, v])
            over = m["fit"]["over"] > FIT_TOL_PX
            if over:
                overflow.append(describe_cut(h, v, m["fit"]))
            if over or (h, v) == (0, 0) or ALL_SHOTS:
                _shot(page, f"slides-{Path(name).stem}-{h:02d}-{v:02d}.jpg")
            if v == 0 and h < RISE_AXE_SLIDES:
                for violation in _axe.run(page, js.PRESENT, disabled=tuple(RISE_AXE_UPSTREAM)):
                    rise_axe.setdefault(violation["id"], []).append((f"{h}/{v}", violation))
            if m["text"] is not None:
                texts.append(m["text"])
            if m["code"] is not None:
                codes.append(m["code"])
            chars.append(m["chars"])
    # speaker notes: every notes cell is in the deck, and every slide that carries a derivation
    # (fragments or a typeset result) or a figure has notes with something in them
    notes = sum(len(v["notes"]) for h in structure for v in h)
    if notes != notes_cells(served):
        problems.append(f"{notes} speaker notes in the deck, {notes_cells(served)} notes cells")
    for h, subs in enumerate(structure):
        carries = any(v["figures"] or v["fragments"] or v["latex"] for v in subs)
        has_notes = any(n > 0 for v in subs for n in v["notes"])
        if carries and not has_notes:
            problems.append(f"slide {h} has a derivation or a figure but no speaker notes")
    for rule, hits in rise_axe.items():
        first = _axe.describe([hits[0][1]])[0].split(": ", 1)[1]
        where = ", ".join(w for w, _ in hits)
        problems.append(f"axe {rule} on slides {where} of the slideshow; first: {first}")
    min_text = min(texts) if texts else None
    min_code = min(codes) if codes else None
    if min_text is not None and min_text < MIN_TEXT_PX:
        problems.append(f"body text {min_text} px < {MIN_TEXT_PX} px")
    if min_code is not None and min_code < MIN_CODE_PX:
        problems.append(f"code {min_code} px < {MIN_CODE_PX} px")
    summary = (
        f"{name}: {total} slides, {len(overflow)} cut off, "
        f"text >= {min_text} px, code >= {min_code} px, lines <= ~{max(chars)} characters, "
        f"{notes} notes"
    )
    return problems, overflow, summary


# --- 3. the offline exports ---------------------------------------------------------------------


# --- 2b. the demonstrations: a slider in JupyterLab, the kernel-free form in the slideshow ------

DEMOS = "[...document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) .rotlib-demo')]"
DEMO_IMAGE = f"i => ({DEMOS}[i].querySelector('img') || {{}}).src || null"
ANIMATIONS = r"""() => [...document.querySelectorAll('.reveal .slides > section')].flatMap(
    (s, h) => [...s.querySelectorAll(':scope > section')].map(
        (sub, v) => (sub.querySelector('.rotlib-animation') ? [h, v] : null))).filter(Boolean)"""
FRAME = r"""() => { const a = document.querySelector(
    '.reveal .slides > section.present > section.present .rotlib-animation img');
    return a ? a.src : null; }"""


def check_demos_lab(page) -> list[str]:
    """Move one slider of every demonstration after Run All: its figure must change."""
    problems = []
    for i in range(page.evaluate(f"() => {DEMOS}.length")):
        demo = page.query_selector_all(".jp-NotebookPanel:not(.lm-mod-hidden) .rotlib-demo")[i]
        kind = demo.get_attribute("class")
        demo.scroll_into_view_if_needed()
        before = page.evaluate(DEMO_IMAGE, i)
        handle = demo.query_selector(".noUi-handle")
        if before is None or handle is None:
            problems.append(f"demonstration {i} ({kind}) has no figure or no slider")
            continue
        handle.focus()
        changed = False
        for key in ("ArrowRight", "ArrowLeft"):  # a slider at its maximum moves the other way
            for _ in range(3):
                page.keyboard.press(key)
            deadline = time.monotonic() + 20
            while time.monotonic() < deadline and not changed:
                page.wait_for_timeout(300)
                changed = page.evaluate(DEMO_IMAGE, i) not in (before, None)
            if changed:
                break
        if not changed:
            problems.append(f"moving the slider of demonstration {i} ({kind}) left its figure")
    print(f"\n  {page.evaluate(f'() => {DEMOS}.length')} demonstration(s): slider moved", end="")
    return problems


def check_animations_slideshow(page) -> list[str]:
    """Every kernel-free animation in the deck plays: "Next frame" changes its picture."""
    problems = []
    for h, v in page.evaluate(ANIMATIONS):
        page.evaluate(f"location.hash = '#/{h}/{v}'")
        page.wait_for_timeout(500)
        before = page.evaluate(FRAME)
        button = page.query_selector(
            ".reveal .slides > section.present > section.present .rotlib-animation "
            "button[title='Next frame']"
        )
        if before is None or button is None:
            problems.append(f"the animation on slide {h}/{v} shows no picture or no controls")
            continue
        button.click()
        button.click()
        page.wait_for_timeout(500)
        if page.evaluate(FRAME) in (before, None):
            problems.append(f"the animation on slide {h}/{v} does not play")
    print(f"\n  {len(page.evaluate(ANIMATIONS))} kernel-free animation(s) played", end="")
    return problems


def _math_settled(s) -> bool:
    return s["mathjax"] and not s["raw"]


def structure_problems(where: str, a11y: dict) -> list[str]:
    """A page for a screen reader (js.PAGE_A11Y): its language, one H1 and headings in order
    without skipping a level, every formula with its MathML for assistive technology."""
    problems = []
    if a11y["lang"] != "en":
        problems.append(f"{where}: <html lang> is {a11y['lang']!r}, not 'en'")
    levels = [level for level, _ in a11y["headings"]]
    if levels.count(1) != 1 or (levels and levels[0] != 1):
        h1 = [t for level, t in a11y["headings"] if level == 1]
        problems.append(f"{where}: {len(h1)} H1 headings {h1[:3]}, not one H1 first")
    for (a, _), (b, text) in itertools.pairwise(a11y["headings"]):
        if b > a + 1:
            problems.append(f"{where}: the headings skip from h{a} to h{b} at {text!r}")
    if a11y["silent"]:
        problems.append(
            f"{where}: {a11y['silent']} of {a11y['math']} formulas have no assistive MathML "
            f"(a screen reader reads nothing): {a11y['silentTex']}"
        )
    return problems


AXE_SLIDES_SHOWN = 4  # slides named per rule in a failure message


def axe_deck(pg, stem: str) -> tuple[list[str], int]:
    """axe (WCAG 2.1 A/AA) on an exported deck: once on the document around the slides
    (controls, progress) on its first slide, and once on all its (sub)slides at once, each laid
    out as when it is shown, with its fragments (js.DECK_UNROLL): one line per rule broken,
    with the slides where and the first elements; and the number of slides. Leaves the deck
    unrolled."""
    found: dict[str, list[tuple[str, dict]]] = {}
    counts = pg.evaluate(js.DECK_SLIDES)
    # (ids repeated across slides are the page's: axe sees the whole notebook there)
    if not pg.evaluate(js.DECK_SHOW, [0, 0]):
        found.setdefault("(navigation)", []).append(("0/0", {}))
    for violation in _axe.run(pg, {"exclude": [".reveal .slides"]}):
        found.setdefault(violation["id"], []).append(("around the slides", violation))
    pg.evaluate(js.DECK_RESTORE)
    if pg.evaluate(js.DECK_SLIDES) != counts:
        found.setdefault("(navigation)", []).append(("the slides were not all put back", {}))
    shown = pg.evaluate(js.DECK_UNROLL)
    if shown < sum(counts):
        found.setdefault("(navigation)", []).append((f"{shown} of {sum(counts)} shown", {}))
    for violation in _axe.run(pg, ".reveal .slides", shown=10_000):
        slides = pg.evaluate(js.DECK_WHERE, [n["target"] for n in violation["nodes"]])
        for where in dict.fromkeys(slides):  # each slide once, in the deck's order
            on = [n for n, w in zip(violation["nodes"], slides, strict=True) if w == where]
            hit = violation | {"count": len(on), "nodes": on[: _axe.SHOWN]}
            found.setdefault(violation["id"], []).append((f"slide {where}", hit))
    lines = []
    for rule, hits in found.items():
        if rule == "(navigation)":
            lines.append(f"{stem}.slides.html: axe's walk of the deck: {[w for w, _ in hits]}")
            continue
        where = ", ".join(w for w, _ in hits[:AXE_SLIDES_SHOWN])
        more = f" and {len(hits) - AXE_SLIDES_SHOWN} more" if len(hits) > AXE_SLIDES_SHOWN else ""
        elements = sum(v["count"] for _, v in hits)
        first = _axe.describe([hits[0][1]])[0].split(": ", 1)[1]
        lines.append(
            f"{stem}.slides.html: axe {rule} ({hits[0][1]['impact']}) on {elements} element(s) "
            f"of {len(hits)} slide(s) ({where}{more}); first: {first}"
        )
    return lines, sum(counts)


def check_exports(browser, out: Path, name: str) -> tuple[list[str], list[str]]:
    """Problems of the exported page and deck of `name`, and the deck's slides that cut content
    off (describe_cut)."""
    stem = Path(name).stem
    has_math = "$" in (NOTEBOOKS / name).read_text(encoding="utf-8")
    problems: list[str] = []
    cut: list[str] = []
    missing: list[str] = []
    errors: list[str] = []  # what the page's own scripts throw (a reader's console)
    ctx, blocked = _offline_context(browser, missing)
    try:
        pg = ctx.new_page()
        pg.on("pageerror", lambda exc: errors.append(f"{pg.url.split('/')[-1]}: {exc}"))
        pg.goto((out / f"{stem}.html").as_uri())
        state = _wait(pg, js.EXPORT_STATE, _math_settled, MATHJAX_S, f"MathJax in {stem}.html")
        if has_math and not state["rendered"]:
            problems.append(f"{stem}.html: no mathematics was typeset")
        _shot(pg, f"export-{stem}-page.jpg")
        t_axe = time.monotonic()
        problems += structure_problems(f"{stem}.html", pg.evaluate(js.PAGE_A11Y))
        page_axe = _axe.run(pg)
        problems += _axe.describe(page_axe, f"{stem}.html")
        t_axe = time.monotonic() - t_axe
        pg.goto((out / f"{stem}.slides.html").as_uri())
        state = _wait(
            pg,
            js.EXPORT_STATE,
            lambda s: _math_settled(s) and s["reveal"],
            MATHJAX_S,
            f"{stem} deck",
        )
        if has_math and not state["rendered"]:
            problems.append(f"{stem}.slides.html: no mathematics was typeset")
        _shot(pg, f"export-{stem}-deck-0.jpg")
        first = state["present"], state["hash"]
        pg.keyboard.press("ArrowRight")
        pg.wait_for_timeout(400)
        state = pg.evaluate(js.EXPORT_STATE)
        if (state["present"], state["hash"]) == first:
            problems.append(f"{stem}.slides.html: the deck does not advance")
        _shot(pg, f"export-{stem}-deck-1.jpg")
        # every slide of the deck, as the slideshow's (the deck scales its 1280x720 to the window)
        cut_at = [
            (h, v, fit) for h, v, fit in pg.evaluate(js.MEASURE_DECK) if fit["over"] > FIT_TOL_PX
        ]
        cut = [f"deck {describe_cut(h, v, fit)}" for h, v, fit in cut_at]
        for h, v, _ in cut_at[:5]:
            pg.evaluate(f"location.hash = '#/{h}/{v}'")
            pg.wait_for_timeout(500)
            _shot(pg, f"export-{stem}-deck-{h:02d}-{v:02d}.jpg")
        t0 = time.monotonic()
        deck_axe, slides = axe_deck(pg, stem)
        problems += deck_axe
        print(
            f"\n  axe {_axe.version()}: {stem}.html {len(page_axe)} rule(s) broken ({t_axe:.1f} s);"
            f" deck {len(deck_axe)} on {slides} slides and the controls "
            f"({time.monotonic() - t0:.1f} s)",
            end="",
        )
    finally:
        ctx.close()
    if blocked:
        problems.append(f"the exports asked the network for {blocked[:5]}")
    if missing:
        problems.append(f"the exports asked for files they do not have: {sorted(set(missing))}")
    if errors:
        problems.append(f"the exports' scripts threw: {sorted(set(errors))[:5]}")
    return problems, cut


def _offline_context(browser, missing: list[str] | None = None):
    return _context(browser, offline=True, missing=missing)


# --- the test: per notebook, the three interleaved (Run All runs while the slides are measured) --


# each notebook a unit of work of its own: the notebooks are spread over the workers
@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=pytest.mark.xdist_group(f"browser {n}")) for n in NOTEBOOK_FILES]
)
def test_notebook_in_a_real_browser(lab, browser, shared_context, exports, name):
    _budget()
    report: dict[str, list[str]] = {}
    t0 = time.monotonic()
    times: dict[str, float] = {}
    ctx = shared_context  # one context for all notebooks: JupyterLab's files come from its cache
    try:
        lab_page = ctx.new_page()
        slides_page = ctx.new_page()
        try:
            start_run_all(lab, lab_page, name)
            started = True
        except Timeout as exc:
            report["JupyterLab"] = [str(exc)]
            started = False
        times["open"] = time.monotonic() - t0
        open_slideshow(lab, slides_page, name)
        deck_cut: list[str] = []
        try:
            report["exports"], deck_cut = check_exports(browser, exports, name)
        except Timeout as exc:
            report["exports"] = [str(exc)]
        times["exports"] = time.monotonic() - t0
        try:
            problems, overflow, summary = check_slideshow(lab, slides_page, name)
        except Timeout as exc:
            problems, overflow, summary = [str(exc)], [], f"{name}: slideshow not measured"
        try:
            problems += check_animations_slideshow(slides_page)
        except Timeout as exc:
            problems.append(str(exc))
        report["slideshow"] = problems
        slides_page.close()
        times["slides"] = time.monotonic() - t0
        if started:
            try:
                report["JupyterLab"] = finish_run_all(lab, lab_page, name)
                if not report["JupyterLab"]:
                    report["JupyterLab"] = check_demos_lab(lab_page)
            except Timeout as exc:
                report["JupyterLab"] = [str(exc)]
        times["run all"] = time.monotonic() - t0
        print(f"\n{summary}; " + ", ".join(f"{k} at {v:.0f} s" for k, v in times.items()))
    finally:
        for pg in ctx.pages:
            pg.close()
        lab.shutdown_kernels()
    failures = [f"{part}: {p}" for part, ps in report.items() for p in ps]
    overflow += deck_cut  # the exported deck's slides, measured the same way
    total = expected_slides(lab.root / "slides" / name)[0]
    cut = (
        f"{len(overflow) - len(deck_cut)} of {total} slides of the slideshow and {len(deck_cut)} "
        f"of the exported deck cut content off at the edge of the {WIDTH}x{HEIGHT} slide (the "
        "text's own boxes, pictures and formulas; slide h/v, worst overflow, what reaches out):\n  "
        + "\n  ".join(overflow)
    )
    assert not failures, "\n".join(failures + ([cut] if overflow else []))
    if overflow and name in SLIDE_FIT_XFAIL:
        pytest.xfail(f"{SLIDE_FIT_XFAIL[name]}; measured: {', '.join(overflow)}")
    assert not overflow, cut


def test_export_index_in_a_browser(browser, exports):
    """The exports' index.html: axe finds nothing, and each link says what it opens."""
    out = exports
    missing: list[str] = []
    ctx, blocked = _offline_context(browser, missing)
    try:
        pg = ctx.new_page()
        pg.goto((out / "index.html").as_uri())
        problems = structure_problems("index.html", pg.evaluate(js.PAGE_A11Y))
        problems += _axe.describe(_axe.run(pg), "index.html")
        links = pg.evaluate("() => [...document.querySelectorAll('a')].map(a => a.textContent)")
    finally:
        ctx.close()
    assert not problems, "\n".join(problems)
    stems = [Path(n).stem for n in NOTEBOOK_FILES]
    assert links == [t for s in stems for t in (f"slide deck: {s}", f"page: {s}")]
    assert blocked == [] and missing == []


# The fit measure on slides made for it: what it must see as cut off, and what it must leave out.
FIT_CASES = {
    "fits": ("<p>A short line.</p><aside class='notes'>notes</aside>", None),
    "long line": (f"<p style='white-space: nowrap'>{'word ' * 300}END</p>", "right"),
    # the block is as wide as the slide, its text is cut off by it: the block's box fits
    "clipped by its box": (
        f"<div style='overflow: hidden; white-space: nowrap; width: 1200px'>{'word ' * 300}</div>",
        "right",
    ),
    "scrolled output": (
        f"<pre style='overflow-x: auto; white-space: pre; width: 600px'>{'x' * 400}</pre>",
        "right",
    ),
    "left edge": ("<p style='margin-left: -40px'>starts before the slide</p>", "left"),
    "below": ("<div style='height: 700px'></div><p>the last line</p>", "bottom"),
    "picture": ("<canvas width='200' height='100' style='margin-left: 1200px'></canvas>", "right"),
    "hidden text": (
        f"<p style='display: none'>{'hidden ' * 300}</p>"
        f"<p style='visibility: hidden; white-space: nowrap'>{'hidden ' * 300}</p>"
        f"<aside class='notes' style='white-space: nowrap'>{'notes ' * 300}</aside>",
        None,
    ),
    "for screen readers only": (
        "<p style='position: absolute; width: 1px; height: 1px; margin: -1px; padding: 0; "
        f"overflow: hidden; clip: rect(0, 0, 0, 0); white-space: nowrap'>{'alt ' * 300}</p>",
        None,
    ),
    "spaces only run over": ("<pre style='white-space: pre-wrap'>" + " " * 3000 + "x</pre>", None),
}


def test_fit_measure_sees_what_a_reader_sees(browser):
    ctx, _ = _context(browser)
    try:
        page = ctx.new_page()
        page.set_content(
            "<body style='margin: 0; font: 20px sans-serif'>"
            + "".join(
                f"<section data-case='{k}' style='width: {WIDTH}px; height: {HEIGHT}px; "
                f"display: none'>{html}</section>"
                for k, (html, _) in FIT_CASES.items()
            )
            + "</body>"
        )
        for case, (_, side) in FIT_CASES.items():
            fit = page.evaluate(
                "([fit, k, w, h]) => { const s = document.querySelector(`[data-case='${k}']`);"
                " s.style.display = 'block'; const r = eval(fit)(s, {left: 0, top: 0, right: w,"
                " bottom: h}); s.style.display = 'none'; return r; }",
                [js.FIT, case, WIDTH, HEIGHT],
            )
            if side is None:
                assert fit["over"] <= FIT_TOL_PX, (case, fit)
            else:
                assert fit[side] > 10, (case, fit)
                assert fit["items"] and fit["items"][0]["side"] == side, (case, fit)
    finally:
        ctx.close()


def test_screenshots_are_git_ignored():
    proc = subprocess.run(
        ["git", "check-ignore", "-q", str(SHOTS / "x.jpg")], cwd=ROOT, capture_output=True
    )
    if proc.returncode == 128 and not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    assert proc.returncode == 0, "build/screenshots/ is not ignored by git"


def test_expected_slides_follows_rise(tmp_path):
    cells = [
        {"cell_type": "code", "metadata": {"slideshow": {"slide_type": "skip"}}},
        {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "slide"}}},
        {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "fragment"}}},
        {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "subslide"}}},
        {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "notes"}}},
        {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "slide"}}},
        {"cell_type": "markdown", "metadata": {}},
    ]
    path = tmp_path / "n.ipynb"
    path.write_text(json.dumps({"cells": cells}), encoding="utf-8")
    assert expected_slides(path) == (3, [2, 1])
    assert notes_cells(path) == 1
