"""The course website (tools/build_site.py): the student edition as a static site that works from
disk and from any static host, with nothing from the network.

Built once per session (the ``editions`` fixture of conftest.py: every edition, with a
repository and a hub given, so that the pages have their launch links), its pages are checked
against facts taken from the notebooks themselves: a page per notebook with the notebook's title,
as many headings and code cells as the student notebook has (fewer than the source notebook,
which has the solutions), an admonition for every Note and Erratum box, the index's titles,
summaries and minutes from the notebooks' metadata, previous/next in the course's order, the
launch links Binder and the hub's nbgitpuller link would be built from, the slide decks. Nothing
of a worked solution, a speaker note or an instructor cell is in it. (That a second build is
byte-identical is checked for every edition in test_editions.py.)

For every reader (issue 17): in Chromium, axe-core's WCAG 2.1 A and AA rules find nothing on any
page (the index, every lesson, the search with its results), every formula carries its MathML for
screen readers, headings go in order without skipping a level, the figures have the alt text
their notebook gives them, and the index's deck links say which lesson they open.
"""

from __future__ import annotations

import html
import itertools
import json
import re
import shutil
import subprocess
import sys
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlsplit

import _axe
import pytest
from _editions import SITE_HUB, SITE_REPO, ed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import build_site as bs  # noqa: E402
import hub_link  # noqa: E402

SOURCES = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
NAMES = [p.name for p in SOURCES]
STEMS = [p.stem for p in SOURCES]
SHOTS = ROOT / "build" / "screenshots"
WORKED = re.compile(r"worked\s+solution", re.IGNORECASE)
HEADING = re.compile(r"^(#{1,6})\s+\S")
FENCE = re.compile(r"^\s*(```|~~~)")
SMALL = ("05_quaternion_algebra.ipynb", "07_interpolation.ipynb")  # (00_index links to all)


def nb_json(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def source(cell: dict) -> str:
    src = cell["source"]
    return src if isinstance(src, str) else "".join(src)


def md_headings(nb: dict) -> list[int]:
    """The levels of the markdown headings of a notebook's markdown cells (not in code fences)."""
    levels = []
    for cell in nb["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        fenced = False
        for line in source(cell).splitlines():
            if FENCE.match(line):
                fenced = not fenced
            elif not fenced and (m := HEADING.match(line)):
                levels.append(len(m.group(1)))
    return levels


VOID = frozenset(
    {"meta", "link", "img", "br", "hr", "input", "source", "wbr", "area", "col", "embed"}
)


class Page(HTMLParser):
    """What the tests read from a page: its headings and cells inside the article, the text of
    the article (without code), links, and the attributes of <html>."""

    def __init__(self, text: str):
        super().__init__(convert_charrefs=True)
        self.stack: list[tuple[str, dict]] = []
        self.lang = None
        self.headings: list[int] = []
        self.cells = 0
        self.admonitions: list[str] = []
        self.links: list[tuple[dict, str]] = []  # (attributes, text)
        self.prose: list[str] = []
        self.rel: dict[str, str] = {}
        self._link: list = []
        self.feed(text)

    def _inside(self, tag: str, cls: str = "") -> bool:
        return any(t == tag and cls in (a.get("class") or "") for t, a in self.stack)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "html":
            self.lang = a.get("lang")
        if tag == "link" and a.get("rel") in ("prev", "next"):
            self.rel[a["rel"]] = a.get("href")
        if tag in VOID:
            return
        in_article = self._inside("article", "bd-article")
        if in_article and re.fullmatch(r"h[1-6]", tag):
            self.headings.append(int(tag[1]))
        classes = (a.get("class") or "").split()
        if in_article and tag == "div" and "cell" in classes:
            self.cells += 1
        if in_article and tag == "div" and "admonition" in classes:
            self.admonitions.append(a.get("class"))
        if tag == "a":
            self._link = [{**a, "in-nav": self._inside("nav", "bd-docs-nav")}, ""]
        self.stack.append((tag, a))

    def handle_endtag(self, tag):
        if tag == "a" and self._link:
            self.links.append((self._link[0], self._link[1].strip()))
            self._link = []
        for i in range(len(self.stack) - 1, -1, -1):
            if self.stack[i][0] == tag:
                del self.stack[i:]
                break

    def handle_data(self, data):
        if self._link:
            self._link[1] += data
        if self._inside("article", "bd-article") and not any(
            t in ("pre", "code", "script", "style") for t, _ in self.stack
        ):
            self.prose.append(data)

    def hrefs(self, cls: str) -> list[str]:
        return [a.get("href") for a, _ in self.links if cls in (a.get("class") or "").split()]

    def text(self) -> str:
        return " ".join(" ".join(self.prose).split())


def page(site: Path, name: str) -> Page:
    return Page((site / name).read_text(encoding="utf-8"))


def norm_title(text: str) -> str:
    """A title with its maths delimiters and spacing taken out (the notebook has $x$, the page
    \\(x\\) or typeset maths)."""
    return " ".join(re.sub(r"\$|\\\(|\\\)", "", text).split())


# --- the builds ---------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def site(editions) -> Path:
    return editions["site"]


def _checkout_with_local_origin(where: Path) -> Path:
    """A git checkout whose origin is a path on this machine, as a CI clone of a mirror has."""
    where.mkdir(parents=True)
    subprocess.run(["git", "init", "-q", str(where)], check=True, timeout=30)
    subprocess.run(
        ["git", "-C", str(where), "remote", "add", "origin", "/srv/git/rotations-course.git"],
        check=True,
        timeout=30,
    )
    return where


@pytest.fixture(scope="session")
def small(editions, tmp_path_factory):
    """A site of two student notebooks built with no repository (and a local-path origin): no
    launch link may be in it. Returns (site folder, progress lines)."""
    tmp = tmp_path_factory.mktemp("small")
    student = tmp / "student"
    (student / "notebooks").mkdir(parents=True)
    for name in SMALL:
        shutil.copyfile(editions["student"] / "notebooks" / name, student / "notebooks" / name)
    lines: list[str] = []
    out = bs.build_site(
        student,
        tmp / "site",
        progress=lines.append,
        checkout=_checkout_with_local_origin(tmp / "checkout"),
    )
    return out, lines


# --- every page: a notebook, its title, its headings, its cells ---------------------------------


def test_a_page_per_notebook_and_nothing_the_build_keeps_for_itself(site):
    pages = sorted(p.name for p in site.glob("*.html"))
    assert pages == sorted([f"{s}.html" for s in STEMS] + ["index.html", "search.html"])
    left = [p.relative_to(site).as_posix() for p in site.rglob("*")]
    kept = [
        p
        for p in left
        if p.endswith((".doctree", ".pickle")) or ".buildinfo" in p or "jupyter_execute" in p
    ]
    assert not kept, f"the build's own files are in the site: {kept[:5]}"
    assert not list(site.parent.glob(".site-build-*")), "the build's work folder was left behind"


@pytest.mark.parametrize("name", NAMES)
def test_page_has_the_notebooks_title_headings_and_cells(site, editions, name):
    student = nb_json(editions["student"] / "notebooks" / name)
    full = nb_json(ROOT / "notebooks" / name)
    p = page(site, name.replace(".ipynb", ".html"))
    assert p.lang == "en"
    levels = md_headings(student)
    assert p.headings == levels, "the page's headings differ from the notebook's"
    assert levels.count(1) == 1 and levels[0] == 1
    skips = [(a, b) for a, b in itertools.pairwise(levels) if b > a + 1]
    assert not skips, f"the headings skip a level (from, to): {skips}"
    h1 = re.search(
        r"<h1>(.*?)<a class=\"headerlink\"", (site / f"{Path(name).stem}.html").read_text()
    )
    assert h1 is not None
    title = html.unescape(re.sub(r"<[^>]+>", "", h1.group(1)))
    assert norm_title(title) == norm_title(ed.title(student))
    code = sum(c["cell_type"] == "code" for c in student["cells"])
    assert p.cells == code, "a code cell of the student notebook is missing, or one too many"
    if any(ed.is_solution(c) for c in full["cells"]):
        assert p.cells < sum(c["cell_type"] == "code" for c in full["cells"])


@pytest.mark.parametrize("name", NAMES)
def test_every_note_and_erratum_box_is_an_admonition(site, editions, name):
    student = nb_json(editions["student"] / "notebooks" / name)
    boxes = [
        m.group(1)
        for c in student["cells"]
        if c["cell_type"] == "markdown"
        for m in re.finditer(r'<div class="alert alert-(\w+)">', source(c))
    ]
    found = page(site, name.replace(".ipynb", ".html")).admonitions
    assert len(found) == len(boxes)
    assert [("warning" in cls) for cls in found] == [kind == "warning" for kind in boxes]


def test_alert_box_becomes_an_admonition_with_its_title():
    md = (
        'Text\n\n<div class="alert alert-warning">\n<b>Erratum (slide "X").</b> It says $R$.\n'
        "</div>\n"
    )
    out = bs.admonitions(md)
    assert ':::{admonition} Erratum (slide "X").\n:class: warning\n\nIt says $R$.\n:::' in out
    assert "<div" not in out and out.startswith("Text\n\n")


@pytest.mark.parametrize("name", NAMES)
def test_sidebar_lists_every_lesson_in_order_and_prev_next_follow_it(site, name):
    stem = Path(name).stem
    p = page(site, f"{stem}.html")
    order = ["index", *STEMS]
    i = order.index(stem)
    assert p.rel.get("prev") == f"{order[i - 1]}.html"
    assert p.rel.get("next") == (f"{order[i + 1]}.html" if i + 1 < len(order) else None)
    assert p.hrefs("left-prev") == [f"{order[i - 1]}.html"]
    assert p.hrefs("right-next") == ([f"{order[i + 1]}.html"] if i + 1 < len(order) else [])
    sidebar = [a.get("href") for a, _ in p.links if a["in-nav"]]
    assert sidebar == [f"{s}.html" if s != stem else "#" for s in STEMS]


def test_index_lists_each_notebooks_title_summary_and_minutes(site):
    text = (site / "index.html").read_text(encoding="utf-8")
    rows = re.findall(r"<tr[^>]*>(.*?)</tr>", text, re.S)
    cells = [
        [
            " ".join(html.unescape(re.sub(r"<[^>]+>", " ", td)).split())
            for td in re.findall(r"<td[^>]*>(.*?)</td>", r, re.S)
        ]
        for r in rows
    ]
    cells = [c for c in cells if c]
    assert len(cells) == len(SOURCES)
    for path, row in zip(SOURCES, cells, strict=True):
        nb = nb_json(path)
        course = nb["metadata"]["course"]
        first = source(nb["cells"][0]).splitlines()[0].removeprefix("# ")
        assert norm_title(row[0]) == norm_title(first)
        assert row[1] == " ".join(course["summary"].split())
        assert row[2] == str(course["minutes"])
        assert f'href="{path.stem}.html"' in text
        assert f'href="slides/{path.stem}.slides.html"' in text
    total = sum(nb_json(p)["metadata"]["course"]["minutes"] for p in SOURCES)
    assert f"{total} minutes" in text
    # each deck link says which lesson it opens (the visible "slides" alone does not)
    deck = r'<a class="lesson-deck" href="slides/(\w+)\.slides\.html" aria-label="([^"]+)"'
    labels = re.findall(deck, text)
    assert [stem for stem, _ in labels] == [p.stem for p in SOURCES]
    for path, (_, label) in zip(SOURCES, labels, strict=True):
        title = source(nb_json(path)["cells"][0]).splitlines()[0].removeprefix("# ")
        assert html.unescape(label) == bs.deck_label(title)
        assert "$" not in label and "\\" not in label
    assert bs.deck_label("05 · Quaternion algebra") == "slides of 05 Quaternion algebra"


def _figure_alts(nb: dict) -> list[str | None]:
    """The alt text of each figure a notebook's outputs show as a picture (None: the output gives
    none); an output that also has HTML shows that instead (the site's kernel-free animations)."""
    return [
        (o.get("metadata", {}).get("image/png") or {}).get("alt")
        for c in nb["cells"]
        for o in c.get("outputs", [])
        if "image/png" in o.get("data", {}) and "text/html" not in o["data"]
    ]


@pytest.mark.parametrize("name", NAMES)
def test_figures_have_the_notebooks_alt_text(site, editions, name):
    student = nb_json(editions["student"] / "notebooks" / name)
    text = (site / name.replace(".ipynb", ".html")).read_text(encoding="utf-8")
    shown = [
        html.unescape(m.group(1))
        for img in re.findall(r'<img\b[^>]*\bsrc="_images/[^"]+"[^>]*>', text)
        for m in [re.search(r'\balt="([^"]*)"', img)]
        if m
    ]
    wanted = _figure_alts(student)
    assert len(shown) == len(wanted), "a figure of the notebook is missing, or one too many"
    for i, (alt, want) in enumerate(zip(shown, wanted, strict=True)):
        if want is not None:
            assert alt == want, f"figure {i}: alt {alt!r}, the notebook says {want!r}"


def test_figure_alt_text_goes_where_myst_nb_reads_it():
    def cell(*alts):
        outs = [
            {
                "output_type": "display_data",
                "data": {"image/png": "iVBO"},
                "metadata": {"image/png": {"alt": a}} if a else {},
            }
            for a in alts
        ]
        return {"cell_type": "code", "metadata": {}, "outputs": outs, "source": ""}

    nb = {"cells": [cell("A rotated frame"), cell(None), cell("same", "same")]}
    content = [json.dumps(nb)]
    bs.read_notebook(None, "07_x", content, lessons={"07_x": {}})
    cells = json.loads(content[0])["cells"]
    assert cells[0]["metadata"]["mystnb"] == {"image": {"alt": "A rotated frame"}}
    assert "mystnb" not in cells[1]["metadata"]
    assert cells[2]["metadata"]["mystnb"]["image"]["alt"] == "same"
    with pytest.raises(ed.BuildError, match="different alt texts"):
        bs.read_notebook(
            None, "07_x", [json.dumps({"cells": [cell("a", "b")]})], lessons={"07_x": {}}
        )


# --- nothing for the instructor -----------------------------------------------------------------


def _site_texts(site: Path):
    for path in sorted(site.rglob("*")):
        if path.is_file() and path.suffix in (".html", ".js", ".ipynb", ".txt", ".css"):
            yield path, path.read_text(encoding="utf-8", errors="replace")


def test_no_worked_solution_anywhere_in_the_site(site):
    hits = [p.relative_to(site).as_posix() for p, t in _site_texts(site) if WORKED.search(t)]
    assert not hits, f"'worked solution' in {hits}"


def _longest_line(cell: dict) -> str:
    lines = [" ".join(line.split()) for line in source(cell).splitlines()]
    return max(lines, key=len, default="")


def _plain_text(path: Path) -> str:
    text = path.read_text(encoding="utf-8")
    return " ".join(html.unescape(re.sub(r"<[^>]+>", "", text)).split())


RUN = re.compile(r"(?:[A-Za-z]{3,}[ ,]+){6,}[A-Za-z]{3,}")  # 7+ words of prose on one line


def _runs(cell: dict) -> list[str]:
    return [" ".join(r.split()) for r in RUN.findall(source(cell))]


@pytest.mark.parametrize("name", NAMES)
def test_no_solution_note_or_instructor_cell_in_its_page(site, editions, name):
    """No removed cell's longest code line or prose is on the page; and (the control that this
    can fail) the longest line of every kept code cell and the prose of every kept markdown cell
    are there as written."""
    full = nb_json(ROOT / "notebooks" / name)
    text = _plain_text(site / name.replace(".ipynb", ".html"))
    kept = [c for c in full["cells"] if ed.for_students(c)]
    removed = [c for c in full["cells"] if not ed.for_students(c)]
    kept_lines = {" ".join(line.split()) for c in kept for line in source(c).splitlines()}
    for cell in kept:
        if cell["cell_type"] == "code":
            assert _longest_line(cell) in text, f"kept code missing: {_longest_line(cell)!r}"
        for run in _runs(cell):
            assert run in text, f"kept text missing: {run!r}"
    assert removed or name == "00_index.ipynb"
    for cell in removed:
        line = _longest_line(cell)
        if len(line) > 15 and line not in kept_lines:
            assert line not in text, f"a removed cell is on the page: {line!r}"
        for run in _runs(cell):
            assert run not in text, f"removed text is on the page: {run!r}"
    deck = (site / "slides" / name.replace(".ipynb", ".slides.html")).read_text(encoding="utf-8")
    assert '<aside class="notes">' not in deck
    if any(ed.is_notes(c) for c in full["cells"]):  # the control: the instructor's deck has them
        instructor = editions["instructor"] / name.replace(".ipynb", ".slides.html")
        assert '<aside class="notes">' in instructor.read_text(encoding="utf-8")


# --- launch links and decks ---------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_launch_links_open_the_notebook_of_the_student_branch(site, name):
    p = page(site, name.replace(".ipynb", ".html"))
    owner, repo = urlsplit(SITE_REPO).path.strip("/").split("/")
    binder = f"https://mybinder.org/v2/gh/{owner}/{repo}/student?labpath=notebooks%2F{name}"
    (hub,) = p.hrefs("lesson-launch-jupyterhub")
    assert p.hrefs("lesson-launch-binder") == [binder]
    assert p.hrefs("btn-launch-binder") == [binder]  # the header's rocket menu
    assert p.hrefs("btn-launch-jupyterhub") == [hub]
    address = hub.split("?")[0]
    query = {k: v[0] for k, v in parse_qs(urlsplit(hub).query, strict_parsing=True).items()}
    assert address == SITE_HUB + "hub/user-redirect/git-pull"
    assert query == {
        "repo": SITE_REPO,
        "branch": "student",
        "urlpath": f"lab/tree/{repo}/notebooks/{name}",
        "targetpath": repo,
    }
    assert hub == hub_link.hub_link(
        SITE_HUB, repo=SITE_REPO, branch="student", path=f"notebooks/{name}"
    )


@pytest.mark.parametrize("name", NAMES)
def test_page_links_its_deck_and_the_deck_is_there(site, name):
    stem = Path(name).stem
    p = page(site, f"{stem}.html")
    deck = f"slides/{stem}.slides.html"
    assert p.hrefs("lesson-slides") == [deck]
    assert p.hrefs("btn-lesson-slides") == [deck]
    text = (site / deck).read_text(encoding="utf-8")
    assert 'class="reveal"' in text and "assets/reveal.js" in text
    assert (site / "slides" / "assets" / "reveal.js" / "dist" / "reveal.js").is_file()


def test_no_launch_link_when_no_repository_is_known(small):
    site, lines = small
    texts = "\n".join(t for _, t in _site_texts(site))
    assert "mybinder.org" not in texts and "git-pull" not in texts
    assert "Binder" not in _plain_text(site / "index.html")
    for name in SMALL:
        p = page(site, name.replace(".ipynb", ".html"))
        assert p.hrefs("lesson-launch") == [] and p.hrefs("btn-launch-binder") == []
        assert "dropdown-launch-buttons" not in (site / name.replace(".ipynb", ".html")).read_text()
        assert p.hrefs("lesson-slides") == [f"slides/{Path(name).stem}.slides.html"]
    assert any("launch links: none" in line for line in lines)
    assert [
        line.split()[1] for line in lines if re.match(r"site\s+\d\d_\w+\.ipynb$", line)
    ] == list(SMALL)


def test_binder_links_for_github_and_for_any_other_host():
    assert bs.binder_url("https://github.com/o/r.git", "student", "notebooks/07_x.ipynb") == (
        "https://mybinder.org/v2/gh/o/r/student?labpath=notebooks%2F07_x.ipynb"
    )
    other = bs.binder_url("https://gitlab.example.org/g/r", "spring/2027", "notebooks/a.ipynb")
    assert other == (
        "https://mybinder.org/v2/git/https%3A%2F%2Fgitlab.example.org%2Fg%2Fr/spring/2027"
        "?labpath=notebooks%2Fa.ipynb"
    )


def test_repository_only_gives_binder_only():
    links = bs.launch_links(["05_quaternion_algebra.ipynb"], SITE_REPO, None, "student")
    assert [x["text"] for x in links["05_quaternion_algebra.ipynb"]] == ["Binder"]
    assert bs.launch_links(["05_quaternion_algebra.ipynb"], None, SITE_HUB, "student") == {
        "05_quaternion_algebra.ipynb": []
    }


@pytest.mark.parametrize(
    ("remote", "found"),
    [
        ("/srv/git/rotations-course.git", None),
        ("file:///srv/git/rotations-course.git", None),
        ("../rotations-course", None),
        (
            "git@github.com:jane/rotations-course.git",
            "https://github.com/jane/rotations-course.git",
        ),
        ("https://jane:tok@github.com/jane/rc", "https://github.com/jane/rc"),
    ],
)
def test_origin_is_the_repository_only_if_a_student_can_reach_it(tmp_path, remote, found):
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True, timeout=30)
    subprocess.run(
        ["git", "-C", str(tmp_path), "remote", "add", "origin", remote], check=True, timeout=30
    )
    assert bs.origin_repo(tmp_path) == found


def test_no_origin_is_no_repository(tmp_path):
    assert bs.origin_repo(tmp_path) is None  # not even a git checkout


# --- offline, deterministic, one-line errors ----------------------------------------------------


def test_nothing_loads_from_the_network(site):
    bs.check_offline(site)  # every page and every style sheet one loads
    for path in sorted(site.glob("*.html")):
        text = path.read_text(encoding="utf-8")
        assert not re.search(r"cdn\.|googleapis|unpkg|jsdelivr|require\.min\.js", text), path.name
        for src in re.findall(r'<(?:script|img)\b[^>]*\bsrc="([^"]+)"', text):
            if not src.startswith("data:"):
                assert (site / unquote(src.split("?")[0])).is_file(), f"{path.name}: {src}"
        for href in re.findall(r'<link\b[^>]*\bhref="([^"#]+)"', text):
            assert (site / unquote(href.split("?")[0])).is_file(), f"{path.name}: {href}"
    assert (site / "_static" / "mathjax" / "tex-chtml.js").is_file()
    assert list(
        (site / "_static" / "mathjax" / "output" / "chtml" / "fonts" / "woff-v2").glob("*.woff")
    )


def test_check_offline_finds_a_network_load(tmp_path):
    (tmp_path / "a.html").write_text(
        '<link rel="stylesheet" href="b.css"><a href="https://x.org">x</a>'
    )
    (tmp_path / "b.css").write_text("body { }")
    bs.check_offline(tmp_path)  # a link to follow is fine
    (tmp_path / "b.css").write_text('@import url("https://fonts.googleapis.com/css?family=Lato");')
    with pytest.raises(ed.BuildError, match=r"b\.css"):
        bs.check_offline(tmp_path)


def test_progress_names_every_notebook(small):
    _, lines = small
    assert [line for line in lines if line.startswith("site        0")] == [
        f"site        {name}" for name in SMALL
    ]


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(ROOT / "tools" / "build_site.py"), *args],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_bad_input_is_a_one_line_error(tmp_path):
    (tmp_path / "empty").mkdir()
    for args, says in [
        (["--student", str(tmp_path / "empty")], "no notebooks/ folder"),
        (["--student", str(tmp_path / "nowhere")], "no notebooks/ folder"),
    ]:
        done = _cli(*args, "--out", str(tmp_path / "site"))
        assert done.returncode == 2, done.stderr
        assert len(done.stderr.strip().splitlines()) == 1 and says in done.stderr, done.stderr
        assert "Traceback" not in done.stderr
    (tmp_path / "empty" / "notebooks").mkdir()
    with pytest.raises(ed.BuildError, match=r"no notebooks NN_name\.ipynb"):
        bs.build_site(tmp_path / "empty", tmp_path / "site")
    bare = {"cells": [{"cell_type": "markdown", "metadata": {}, "source": "# 01 · A lesson"}]}
    ed.write({**bare, "metadata": {}}, tmp_path / "empty" / "notebooks" / "01_a.ipynb")
    with pytest.raises(ed.BuildError, match=r"metadata\.course"):
        bs.build_site(tmp_path / "empty", tmp_path / "site")


@pytest.mark.parametrize(
    "repo", ["/srv/git/rotations-course.git", "file:///srv/git/r.git", "git@github.com:o/r.git"]
)
def test_repository_a_student_cannot_reach_is_refused(tmp_path, repo):
    student = tmp_path / "student" / "notebooks"
    student.mkdir(parents=True)
    shutil.copyfile(SOURCES[0], student / SOURCES[0].name)
    with pytest.raises(ed.BuildError) as err:
        bs.build_site(tmp_path / "student", tmp_path / "site", repo=repo)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "site").exists()


def test_bad_hub_is_refused(tmp_path):
    student = tmp_path / "student" / "notebooks"
    student.mkdir(parents=True)
    shutil.copyfile(SOURCES[0], student / SOURCES[0].name)
    with pytest.raises(ed.BuildError, match="scheme"):
        bs.build_site(
            tmp_path / "student", tmp_path / "site", repo=SITE_REPO, hub="hub.example.edu"
        )


# --- in a real browser, from file:// with the network cut off ------------------------------------

chromium_missing = pytest.mark.skipif(
    not Path("/usr/bin/chromium").exists(),
    reason="/usr/bin/chromium is missing (apt-get install chromium; .ci/run installs it)",
)
PAGE_S = 120.0  # one page: load and typeset (a heavily loaded 2-core machine needs ~60 s for 04)

STATE = r"""() => {
  const art = document.querySelector('article.bd-article');
  const c = art.cloneNode(true);
  c.querySelectorAll('mjx-container, script, style, code, pre').forEach(e => e.remove());
  const t = c.textContent;
  const math = [...art.querySelectorAll('.math'),
                ...document.querySelectorAll('.bd-sidebar-primary .math')];
  const imgs = [...art.querySelectorAll('img')];
  const a = sel => [...document.querySelectorAll(sel)].map(e => e.getAttribute('href'));
  const typeset = [...document.querySelectorAll('mjx-container')];
  return {
    raw: ['$', '\\begin', '\\frac', '\\(', '\\['].filter(r => t.includes(r)),
    math: math.length,
    untypeset: math.filter(e => !e.querySelector('mjx-container')).length,
    // formulas a screen reader cannot read: no MathML beside the drawing (assistive-mml)
    silent: typeset.filter(m => !m.querySelector('mjx-assistive-mml math')).length,
    typeset: typeset.length,
    lang: document.documentElement.getAttribute('lang'),
    errors: document.querySelectorAll('mjx-merror, [data-mjx-error]').length,
    images: imgs.length,
    broken: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src')),
    prev: a('a.left-prev'), next: a('a.right-next'),
    slides: a('a.lesson-slides'), launch: a('a.lesson-launch'),
    rocket: a('.dropdown-launch-buttons a'),
    animations: document.querySelectorAll('.rotlib-animation').length,
  };
}"""
FRAME = "i => document.querySelectorAll('.rotlib-animation')[i].querySelector('img').src"


@pytest.fixture(scope="module")
def browser():
    from _browser import Chromium
    from playwright.sync_api import sync_playwright

    chromium, pw, b = Chromium(), None, None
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


@pytest.fixture
def offline(browser):
    """A page in a fresh context where every request but file:// is aborted and recorded."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 800})
    ctx.set_default_timeout(PAGE_S * 1000)
    blocked: list[str] = []
    errors: list[str] = []

    def route(r):
        if r.request.url.startswith("file://"):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()

    ctx.route("**/*", route)
    pg = ctx.new_page()
    pg.on("pageerror", lambda e: errors.append(str(e)))
    try:
        yield pg, blocked, errors
    finally:
        ctx.close()


def open_page(pg, path: Path, query: str = "") -> dict:
    pg.goto(path.as_uri() + query, timeout=PAGE_S * 1000)
    pg.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
    pg.evaluate("() => MathJax.startup.promise")  # the first typeset of the page is done
    return pg.evaluate(STATE) if path.name != "search.html" else {}


def axe_problems(pg, where: str) -> list[str]:
    """axe-core's WCAG 2.1 A/AA violations on the whole page, one line per rule."""
    return _axe.describe(_axe.run(pg), where)


def _shot(pg, name: str, full: bool = False) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(SHOTS / name), full_page=full)


@chromium_missing
@pytest.mark.parametrize("name", ["index.html", *(f"{s}.html" for s in STEMS)])
def test_page_in_a_browser_from_disk(site, offline, name):
    pg, blocked, errors = offline
    t0 = time.monotonic()
    s = open_page(pg, site / name)
    stem = name.removesuffix(".html")
    assert blocked == [], f"requests to the network: {blocked[:5]}"
    assert errors == [], f"script errors: {errors[:3]}"
    assert s["raw"] == [], f"untypeset maths left in the text: {s['raw']}"
    assert s["untypeset"] == 0 and s["errors"] == 0, s
    assert s["broken"] == [], f"figures that did not load: {s['broken'][:3]}"
    assert s["lang"] == "en"
    assert s["silent"] == 0, f"{s['silent']} of {s['typeset']} formulas have no assistive MathML"
    t_axe = time.monotonic()
    violations = axe_problems(pg, name)
    t_axe = time.monotonic() - t_axe
    assert not violations, "\n".join(violations)
    if stem in STEMS:
        nb = nb_json(site / "_sources" / f"{stem}.ipynb")
        has_math = any("$" in source(c) for c in nb["cells"] if c["cell_type"] == "markdown")
        assert s["math"] > 0 or not has_math
        images = sum(
            "image/png" in o.get("data", {}) for c in nb["cells"] for o in c.get("outputs", [])
        )
        assert s["images"] >= images
        order = ["index", *STEMS]
        i = order.index(stem)
        assert s["prev"] == [f"{order[i - 1]}.html"]
        assert s["next"] == ([f"{order[i + 1]}.html"] if i + 1 < len(order) else [])
        assert s["slides"] == [f"slides/{stem}.slides.html"]
        assert len(s["launch"]) == 2 and len(s["rocket"]) == 2
        assert all(h.startswith(("https://mybinder.org/", SITE_HUB)) for h in s["launch"])
        shown = [
            o
            for c in nb["cells"]
            for o in c.get("outputs", [])
            if "rotlib-animation" in "".join(o.get("data", {}).get("text/html", ""))
        ]
        assert s["animations"] == len(shown)
        for i in range(s["animations"]):
            pg.locator(".rotlib-animation").nth(i).scroll_into_view_if_needed()
            before = pg.evaluate(FRAME, i)
            button = pg.locator(".rotlib-animation").nth(i).locator("button[title='Next frame']")
            button.click()
            button.click()
            pg.wait_for_timeout(300)
            assert pg.evaluate(FRAME, i) != before, f"animation {i} does not play"
    if name in ("index.html", "07_interpolation.html"):
        pg.evaluate("window.scrollTo(0, 0)")
        _shot(pg, f"site-{stem}.png")
    print(
        f"\n  {name}: {s['math']} formulas, {s['images']} images in {time.monotonic() - t0:.0f} s"
        f" (axe {t_axe:.1f} s: no violation)",
        end="",
    )


@chromium_missing
def test_search_finds_slerp_from_disk(site, offline):
    pg, blocked, errors = offline
    open_page(pg, site / "search.html", "?q=slerp")
    pg.wait_for_function(
        "() => document.querySelectorAll('#search-results li').length > 0"
        " || /did not match/.test(document.body.innerText)"
    )
    found = pg.evaluate(
        "() => [...document.querySelectorAll('#search-results li > a')]"
        ".map(a => a.getAttribute('href'))"
    )
    pages = {h.split("#")[0].removesuffix(".html") for h in found}
    assert {"04_axis_angle", "07_interpolation"} <= pages, found
    for stem in pages:  # every page found says slerp
        assert "slerp" in (site / f"{stem}.html").read_text(encoding="utf-8").lower()
    assert blocked == [] and errors == []
    violations = axe_problems(pg, "search.html?q=slerp")
    assert not violations, "\n".join(violations)
    _shot(pg, "site-search.png")


@chromium_missing
def test_small_site_has_no_launch_link_in_a_browser(small, offline):
    site, _ = small
    pg, blocked, errors = offline
    for name in SMALL:
        s = open_page(pg, site / name.replace(".ipynb", ".html"))
        assert s["launch"] == [] and s["rocket"] == []
        assert s["slides"] == [f"slides/{Path(name).stem}.slides.html"]
        assert s["raw"] == [] and s["untypeset"] == 0
    assert blocked == [] and errors == []
