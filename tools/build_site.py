"""The course website, ``build/site/``: the student edition as a static site.

    python3 course.py build --only site --repo https://github.com/OWNER/REPO --hub HUB_URL
    python3 tools/build_site.py --student build/student --out build/site   # edition built before

Sphinx 9 with MyST-NB 1.4 renders the student edition's notebooks from their *stored* outputs
(nothing is executed: the committed outputs are what strict nbval checks) in sphinx-book-theme
1.4. Every page has the notebook's title, the course's contents in the sidebar, previous/next,
its headings on the right, the mathematics typeset, the figures and the kernel-free animations
(text/html outputs with their own script, which play from disk), and under its title a line with
the lesson's slide deck and the links that run the notebook on Binder and on the JupyterHub (also
in the header: the chalkboard and the rocket). ``index.html`` lists each notebook's title,
summary and teaching minutes (the notebook's ``metadata.course``); ``search.html`` is Sphinx's own
full-text search; the download button offers the student notebook itself (``_sources/``).

How a notebook reads differs from JupyterLab in one place: the Note and Erratum boxes are
Jupyter's ``<div class="alert ...">`` blocks with markdown and ``$maths$`` inside, which MyST
passes through as raw HTML, untypeset; ``read_notebook`` turns each into a MyST admonition of the
same colour while Sphinx reads the notebook (the file itself is not changed). And where
nbconvert takes a figure's alt text from its output's metadata (``image/png: {alt: ...}``), MyST-NB
1.4 reads it only from the cell's (``mystnb: {image: {alt: ...}}``): ``read_notebook`` copies the
one to the other, so the site's figures say what the notebook's say.

For every reader (issue 17; ``tests/test_site.py`` runs axe-core's WCAG 2.1 A/AA rules on every
page): ``<html lang="en">``, the theme's Pygments styles (pydata-sphinx-theme's high-contrast
"a11y" ones) and ``course.css`` at a contrast of at least 4.5:1, link text that says where it
leads (the index's deck links name their lesson), and every formula with its MathML for screen
readers (MathJax 3's ``a11y/assistive-mml``, from the local copy).

Opened from disk (``file://``) or from any static host it makes no network request:

* MathJax 3 is copied into ``_static/mathjax/`` from its npm tarball, fetched once with
  ``npm pack`` into ``build/npm-cache/`` by ``export_notebooks.npm_tarballs`` (the cache the
  offline decks use); Sphinx's default is MathJax 4 from a CDN. MathJax is loaded on every page,
  not only on pages with equations, because titles in the sidebar contain mathematics (08);
* the widget outputs (the sliders, which need a kernel) are rendered by their static PNG
  (``nb_mime_priority_overrides`` drops the widget view), and ``nb_ipywidgets_js = {}`` keeps
  MyST-NB's CDN loader of the widget manager out;
* the theme's own fonts and icons are local; no analytics, no version switcher;
* from ``file://`` the browser refuses the search page's ``fetch()`` of each result for its
  summary, so there ``_static/course.js`` lists the results without one (on a host they have it);
* at the end every HTML page, and every style sheet one of them loads, is searched for a URL
  that would load something (a script, style sheet, font, image or frame; links to follow are
  fine): there must be none.

The slide decks are ``export_notebooks.export(..., pages=False)`` of the student notebooks into
``slides/`` (reveal.js with everything copied next to them; no speaker notes: the student edition
has none). The launch links are written here rather than by the theme's ``launch_buttons``,
because the theme's Binder link opens ``urlpath=lab/tree/...`` and its hub link is not
nbgitpuller's percent-encoded one with ``targetpath``:

* Binder: ``https://mybinder.org/v2/gh/OWNER/REPO/BRANCH?labpath=notebooks%2FNN_name.ipynb`` for
  a github.com repository; any other public https repository goes through Binder's generic git
  provider, ``https://mybinder.org/v2/git/<the URL, percent-encoded>/BRANCH?labpath=...``;
* JupyterHub: ``tools/hub_link.py``'s nbgitpuller link to the notebook on the student branch.

The repository is ``repo`` or else this checkout's ``origin`` remote (an SSH remote becomes its
https address); a remote that is a local path or ``file://`` (what a CI clone of a local mirror
has) is no address a student can reach, so it counts as unknown. Without a repository there are
no launch links at all (not a placeholder); without a hub, only Binder's.

Deterministic: the same student edition gives a byte-identical ``build/site``. Sphinx works in a
temporary folder beside ``out`` (its doctrees, its environment pickle and MyST-NB's
``jupyter_execute/`` stay there and are removed); ``.buildinfo`` (the incremental build's
bookkeeping, nothing a reader loads) is left out; images are named by their hash; the
copyright line is the LICENSE's, not the clock's year; there is no "last updated". Bad input (no
notebooks, a notebook without title or ``metadata.course``, a local path as ``repo``, a broken
link between notebooks or any other Sphinx warning) raises :class:`editions.BuildError` with a
one-line message.
"""

from __future__ import annotations

import argparse
import html
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import warnings
from functools import partial
from pathlib import Path
from urllib.parse import quote, urlsplit

TOOLS = Path(__file__).resolve().parent
ROOT = TOOLS.parent
sys.path.insert(0, str(TOOLS))

import editions  # noqa: E402
import export_notebooks  # noqa: E402
import hub_link  # noqa: E402
from editions import BuildError  # noqa: E402

SITE_FILES = TOOLS / "site"  # the style sheet and script (_static/), a template (_templates/)
BINDER = "https://mybinder.org"
TITLE = "Rotations and quaternions"
SLIDES = "slides"  # the decks' folder inside the site


# --- launch links -------------------------------------------------------------------------------


def reachable(url: str) -> bool:
    """An address a student's browser (or Binder, or the hub) can reach: http(s) with a host."""
    parts = urlsplit(url.strip())
    return parts.scheme.lower() in ("http", "https") and bool(parts.hostname)


def origin_repo(root: Path = ROOT) -> str | None:
    """The public URL of the checkout's ``origin`` remote, or None when there is none that a
    student can reach (no git, no remote, a local path or file:// remote)."""
    try:
        proc = subprocess.run(
            ["git", "-C", str(root), "remote", "get-url", "origin"],
            capture_output=True,
            text=True,
            timeout=30,
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    url = hub_link.public_url(proc.stdout.strip()) if proc.returncode == 0 else ""
    return url if url and reachable(url) else None


def check_repo(repo: str) -> str:
    """The repository URL given to the build, checked: a public http(s) address."""
    if not reachable(repo):
        raise BuildError(
            f"the repository for the launch links must be its public https:// address, not "
            f"{repo!r} (a local path or file:// is nothing a student can reach)"
        )
    try:
        return hub_link.repo_url(repo)
    except hub_link.HubLinkError as exc:
        raise BuildError(str(exc)) from None


def binder_url(repo: str, branch: str, path: str) -> str:
    """The mybinder.org link that opens ``path`` (in the repository) of ``branch`` in JupyterLab:
    the ``gh`` provider for github.com, Binder's generic ``git`` provider for other hosts."""
    parts = urlsplit(repo)
    owner_name = parts.path.strip("/").removesuffix(".git").split("/")
    if parts.hostname == "github.com" and len(owner_name) == 2:
        spec = f"gh/{owner_name[0]}/{owner_name[1]}/{quote(branch, safe='/')}"
    else:
        spec = f"git/{quote(repo, safe='')}/{quote(branch, safe='/')}"
    return f"{BINDER}/v2/{spec}?labpath={quote(path, safe='')}"


def launch_links(
    names: list[str], repo: str | None, hub: str | None, branch: str
) -> dict[str, list[dict[str, str]]]:
    """{notebook file name: [{"text", "url"}, ...]}: Binder's and the hub's link to each
    notebook on the student branch; empty lists without a repository."""
    links: dict[str, list[dict[str, str]]] = {name: [] for name in names}
    if repo is None:
        return links
    try:
        branch = hub_link.check_branch(branch)
        for name in names:
            path = f"notebooks/{name}"
            links[name].append({"text": "Binder", "url": binder_url(repo, branch, path)})
            if hub is not None:
                url = hub_link.hub_link(hub, repo=repo, branch=branch, path=path)
                links[name].append({"text": "JupyterHub", "url": url})
    except hub_link.HubLinkError as exc:
        raise BuildError(str(exc)) from None
    return links


# --- Jupyter's alert boxes as MyST admonitions ---------------------------------------------------

# The notebooks' Note and Erratum boxes are Jupyter's <div class="alert alert-info"> blocks, with
# markdown and $maths$ inside, which JupyterLab renders and typesets. To MyST such a block is raw
# HTML, passed through untouched ($R^T$ would stay as typed), so the site reads each one as an
# admonition of the same colour, its leading <b>title</b> as the admonition's title.
ALERT = re.compile(
    r'^<div class="alert alert-(?P<kind>\w+)">\s*(?P<body>.*?)\s*</div>[ \t]*$', re.S | re.M
)
ALERT_TITLE = re.compile(r"<b>(?P<title>.*?)</b>\s*", re.S)
ADMONITION_CLASS = {"info": "note", "warning": "warning", "danger": "danger", "success": "tip"}


def admonitions(markdown: str) -> str:
    """A markdown cell's alert boxes as MyST ``admonition`` directives."""

    def repl(m: re.Match) -> str:
        kind = ADMONITION_CLASS.get(m["kind"], "note")
        body = m["body"]
        title = ALERT_TITLE.match(body)
        if title:
            heading, body = " ".join(title["title"].split()), body[title.end() :]
        else:
            heading = kind.capitalize()
        return f"\n:::{{admonition}} {heading}\n:class: {kind}\n\n{body}\n:::\n"

    return ALERT.sub(repl, markdown)


IMAGES = ("image/png", "image/jpeg", "image/svg+xml", "image/gif")


def image_alt(cell: dict, where: str) -> str | None:
    """The alt text of a code cell's figures, from their outputs' metadata (where nbconvert reads
    it), for MyST-NB, which takes one alt text per cell; None when they have none. A cell whose
    figures say different things cannot be given one: that is a BuildError."""
    alts = {
        str(alt)
        for out in cell.get("outputs", [])
        for mime in IMAGES
        if mime in out.get("data", {})
        and (alt := (out.get("metadata", {}).get(mime) or {}).get("alt"))
    }
    if len(alts) > 1:
        raise BuildError(
            f"{where}: its figures have different alt texts {sorted(alts)}; the site (MyST-NB) "
            "gives a cell one alt text: one figure per cell"
        )
    return alts.pop() if alts else None


def read_notebook(app, docname, content, *, lessons) -> None:
    """``source-read``: a notebook as the site reads it (the notebook's file, which the download
    button offers, stays as it is): its markdown cells' alert boxes as admonitions, and each code
    cell's figures' alt text where MyST-NB looks for it (the cell's ``mystnb.image.alt``)."""
    if docname not in lessons:
        return
    try:
        nb = json.loads(content[0])
    except ValueError as exc:
        raise BuildError(f"{docname}.ipynb is not a notebook (JSON): {exc}") from None
    for i, cell in enumerate(nb.get("cells", [])):
        if cell.get("cell_type") == "markdown":
            source = editions._source(cell)
            if "alert alert-" in source:
                cell["source"] = admonitions(source)
        elif cell.get("cell_type") == "code":
            alt = image_alt(cell, f"{docname}.ipynb, cell {i}")
            if alt is not None:
                meta = cell.setdefault("metadata", {}).setdefault("mystnb", {})
                meta.setdefault("image", {})["alt"] = alt
    content[0] = json.dumps(nb, ensure_ascii=False)


# --- the pages' extras: slide deck and launch links, under the title and in the header ---------

LAUNCH_ICONS = {
    "Binder": "_static/images/logo_binder.svg",
    "JupyterHub": "_static/images/logo_jupyterhub.svg",
}


def lesson_context(app, pagename, templatename, context, doctree, *, lessons, progress):
    """``html-page-context``: on a notebook's page, ``lesson_links`` (its deck and launch
    links, for :func:`lesson_buttons`) and a line of the same links under its title."""
    lesson = lessons.get(pagename)
    if lesson is None:
        return
    slides = context["pathto"](f"{SLIDES}/{pagename}.slides.html", 1)
    static = context["pathto"]("_static", 1)
    links = {"slides": slides, "launch": lesson["launch"], "static": static}
    context["lesson_links"] = links
    title_end = context["body"].find("</h1>")
    if title_end < 0:
        raise BuildError(f"{pagename}.ipynb: its page has no title (<h1>)")
    at = title_end + len("</h1>")
    context["body"] = context["body"][:at] + lesson_bar(links) + context["body"][at:]
    progress(f"site        {pagename}.ipynb")


def lesson_bar(links: dict) -> str:
    """The line under a lesson's title: its slide deck, and where it runs."""
    items = [
        f'<a class="lesson-slides" href="{html.escape(links["slides"])}">'
        '<i class="fa-solid fa-person-chalkboard" aria-hidden="true"></i> Slide deck</a>'
    ]
    for link in links["launch"]:
        kind = link["text"]
        items.append(
            f'<a class="lesson-launch lesson-launch-{kind.lower()}" '
            f'href="{html.escape(link["url"])}">'
            f'<img src="{html.escape(links["static"])}/images/logo_{kind.lower()}.svg" alt=""> '
            f"Run on {html.escape(kind)}</a>"
        )
    return (
        '\n<nav class="lesson-links" aria-label="This lesson as slides, and where to run it">'
        + "".join(items)
        + "</nav>\n"
    )


def lesson_buttons(app, pagename, templatename, context, doctree):
    """``html-page-context``, after the theme made its header buttons (priority 501): the deck
    and the launch links as the first buttons of the page's header, in the theme's own form."""
    links = context.get("lesson_links")
    if not links:
        return
    buttons = [
        {
            "type": "link",
            "url": links["slides"],
            "tooltip": "This lesson as a slide deck",
            "icon": "fas fa-person-chalkboard",
            "label": "lesson-slides",
        }
    ]
    if links["launch"]:
        buttons.append(
            {
                "type": "group",
                "tooltip": "Run this notebook",
                "icon": "fas fa-rocket",
                "label": "launch-buttons",
                "buttons": [
                    {
                        "type": "link",
                        "url": link["url"],
                        "text": link["text"],
                        "tooltip": f"Run this notebook on {link['text']}",
                        "icon": LAUNCH_ICONS[link["text"]],
                        "label": f"launch-{link['text'].lower()}",
                    }
                    for link in links["launch"]
                ],
            }
        )
    context["header_buttons"][:0] = buttons


# --- the index page ----------------------------------------------------------------------------


def _plain(text: str) -> str:
    """Text for a MyST table cell, read literally (no markup, no maths)."""
    return re.sub(r"([\\`*_{}\[\]<>()#+!|$~])", r"\\\1", text)


def deck_label(title: str) -> str:
    """What a screen reader says for the index's "slides" link of a lesson: "slides of" and the
    lesson's title in words (its maths' TeX without backslashes, braces and dollars)."""
    words = re.sub(r"\\(?:[,;:!]|quad)", " ", title)
    words = re.sub(r"[$\\{}^_]", "", words).replace("·", "").replace("frac12", "½")
    return "slides of " + " ".join(words.split())


def index_page(rows: list[dict], launch: list[str]) -> str:
    """The site's home page (MyST): what the site is, each notebook's title (its own markdown),
    summary and minutes, and the hidden toctree that makes the sidebar and previous/next.
    ``launch``: where the lessons run ("Binder", "JupyterHub"), if anywhere."""
    total = sum(int(r["minutes"]) for r in rows)
    table = "\n".join(
        f"| [{r['title']}]({r['name']}) | {_plain(r['summary'])} | {r['minutes']} "
        f'| <a class="lesson-deck" href="{SLIDES}/{r["stem"]}.slides.html" '
        f'aria-label="{html.escape(deck_label(r["title"]))}">slides</a> |'
        for r in rows
    )
    toctree = "\n".join(r["stem"] for r in rows)
    run = f" and the links that run it on {' or '.join(launch)}" if launch else ""
    return f"""# {TITLE}

The course website of the lecture *Rotations and quaternions*: each notebook of the student
workbook, with the outputs it shows after *Run All*. Under a lesson's title are its slide
deck{run}. The exercises check your answer when you run them in Jupyter.

| Lesson | What it covers | Minutes | Deck |
|---|---|--:|---|
{table}

{len(rows)} notebooks, {total} minutes of teaching.

```{{toctree}}
:hidden:
:caption: Lessons

{toctree}
```
"""


# --- Sphinx ------------------------------------------------------------------------------------


def copyright_line(license_file: Path = ROOT / "LICENSE") -> str:
    """The LICENSE's copyright holder and year (the site's footer), not the clock's year."""
    for line in license_file.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\s*Copyright\s+(?:\(c\)|©)?\s*(.+)", line, re.IGNORECASE)
        if m:
            return m.group(1).strip()
    raise BuildError(f"{license_file} has no 'Copyright' line for the site's footer")


def sphinx_config(static: Path) -> dict:
    """Everything Sphinx, MyST-NB and the theme are told (there is no conf.py)."""
    return {
        "project": TITLE,
        "html_title": TITLE,
        "copyright": copyright_line(),
        "author": "",
        "language": "en",  # <html lang="en">
        "root_doc": "index",
        "extensions": ["myst_nb", "sphinx.ext.mathjax"],
        "exclude_patterns": ["jupyter_execute", "**.ipynb_checkpoints"],
        "html_static_path": [str(SITE_FILES / "_static"), str(static)],
        # the theme's templates the site overrides (the search button's accessible name)
        "templates_path": [str(SITE_FILES / "_templates")],
        "html_css_files": ["course.css"],
        "html_js_files": ["course.js"],
        # MyST: $...$ and $$...$$ in markdown cells, \begin{align} blocks, ::: admonitions (the
        # alert boxes, read_notebook), #anchors to headings
        "myst_enable_extensions": ["dollarmath", "amsmath", "colon_fence"],
        "myst_dmath_double_inline": True,  # $$...$$ inside a paragraph or list item, as Jupyter
        "myst_heading_anchors": 3,
        # MyST-NB: the stored outputs as they are, never a kernel
        "nb_execution_mode": "off",
        "nb_ipywidgets_js": {},
        "nb_merge_streams": True,
        # a widget output shows its static figure (image/png) instead of an empty widget view
        "nb_mime_priority_overrides": [("html", "application/vnd.jupyter.widget-view+json", None)],
        # MathJax 3 from _static/mathjax/ (Sphinx 9's default is MathJax 4 from a CDN); only the
        # delimiters Sphinx writes are maths, so a stray "$$" in an output stays visible
        "mathjax_path": "mathjax/tex-chtml.js",
        "mathjax3_config": {
            "tex": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]]},
            # every formula with its MathML for screen readers (from _static/mathjax/a11y/)
            "loader": {"load": ["a11y/assistive-mml"]},
        },
        "html_theme": "sphinx_book_theme",
        "html_theme_options": {
            "show_navbar_depth": 1,
            "show_toc_level": 2,
            "home_page_in_toc": False,  # the site's title above it links home
            "use_download_button": True,  # the student notebook (.ipynb) and print to PDF
            "use_fullscreen_button": False,
            "use_repository_button": False,
            "launch_buttons": {},  # written by lesson_buttons instead
            "navbar_persistent": [],  # the search field is in the sidebar already
            "navigation_with_keys": False,
            "search_bar_text": "Search the course…",
            "footer_content_items": ["copyright.html"],
            # code at a contrast of at least 4.5:1 (accessible-pygments; the theme's default,
            # said here so that it stays so)
            "pygments_light_style": "a11y-high-contrast-light",
            "pygments_dark_style": "a11y-high-contrast-dark",
        },
        "html_last_updated_fmt": None,
        "html_show_sphinx": False,
        "html_use_index": False,  # no genindex.html: the notebooks define no index entries
        "html_copy_source": True,  # _sources/NN.ipynb: the download button's notebook
        "html_sourcelink_suffix": "",
        "html_permalinks_icon": "#",
        "smartquotes": False,  # the text as the notebook has it (JupyterLab keeps "quotes")
    }


def stage_mathjax(static: Path) -> None:
    """MathJax 3 into ``static/mathjax/``, from its npm tarball (cached in build/npm-cache/)."""
    try:
        export_notebooks.copy_mathjax(static / "mathjax")  # the exports' copy too
    except export_notebooks.ExportError as exc:
        raise BuildError(f"MathJax for the site: {exc}") from None


def lesson_rows(paths: list[Path]) -> list[dict]:
    rows = []
    for path in paths:
        try:
            nb = editions.read(path)
        except (OSError, ValueError) as exc:
            raise BuildError(f"{path.name} is not a readable notebook: {exc}") from None
        if not nb.get("cells"):
            raise BuildError(f"{path.name} has no cells")
        try:
            title = editions.title(nb)
        except BuildError:
            raise BuildError(f"{path.name}: the first cell has no '# ' title") from None
        info = editions.course_info(nb, path.name)
        rows.append(
            {
                "name": path.name,
                "stem": path.stem,
                "title": title,
                "summary": str(info["summary"]).strip(),
                "minutes": info["minutes"],
            }
        )
    return rows


# Sphinx 9 deprecates APIs that the extensions still use (``SphinxTransform.app`` in
# sphinx-book-theme 1.4 and myst-parser 5.2): their RemovedInSphinx1xWarning is reported, not
# raised (the fix is theirs), while a deprecated call in this module still fails the tests
DEPENDENCIES = r"(sphinx_book_theme|pydata_sphinx_theme|myst_parser|myst_nb)(\..*)?$"


def run_sphinx(src: Path, work: Path, static: Path, lessons: dict, progress) -> Path:
    """Build ``src`` into ``work/html``; any Sphinx warning or error is a BuildError."""
    try:
        from sphinx.application import Sphinx
        from sphinx.deprecation import RemovedInSphinx10Warning, RemovedInSphinx11Warning
        from sphinx.errors import SphinxError
        from sphinx.util.docutils import docutils_namespace, patch_docutils
    except ImportError:
        raise BuildError(
            "the site needs Sphinx, MyST-NB and sphinx-book-theme: "
            "python3 -m pip install -e '.[site]'"
        ) from None
    status, messages = io.StringIO(), io.StringIO()
    try:
        with patch_docutils(None), docutils_namespace(), warnings.catch_warnings():
            for category in RemovedInSphinx10Warning, RemovedInSphinx11Warning:
                warnings.filterwarnings("default", category=category, module=DEPENDENCIES)
            app = Sphinx(
                srcdir=src,
                confdir=None,
                outdir=work / "html",
                doctreedir=work / "doctrees",
                buildername="html",
                confoverrides=sphinx_config(static),
                status=status,
                warning=messages,
                freshenv=True,
            )
            app.registry.html_assets_policy = "always"  # MathJax on every page (sidebar titles)
            app.connect("source-read", partial(read_notebook, lessons=lessons))
            page_links = partial(lesson_context, lessons=lessons, progress=progress)
            app.connect("html-page-context", page_links, priority=400)
            app.connect("html-page-context", lesson_buttons, priority=502)
            app.build(force_all=True)
    except SphinxError as exc:  # an event handler's BuildError comes wrapped in one
        orig = getattr(exc, "orig_exc", None)
        if isinstance(orig, BuildError):
            raise orig from None
        raise BuildError(f"the site's Sphinx build failed: {exc}".splitlines()[0]) from None
    text = re.sub(r"\x1b\[[0-9;]*m", "", messages.getvalue()).replace(f"{src}{os.sep}", "")
    problems = [line.strip() for line in text.splitlines() if line.strip()]
    if problems or app.statuscode:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        first = problems[0] if problems else f"Sphinx exited with {app.statuscode}"
        raise BuildError(f"the site's Sphinx build warned: {first}{more}")
    return work / "html"


# what would load from the network: the URL of a script, style sheet, image, frame or media
# element, or of a CSS url()/@import (a link to follow, <a href>, loads nothing by itself)
LOADS = re.compile(
    r"""<(?:script|img|iframe|embed|source|audio|video|track|input)\b[^>]*?\bsrc\s*=\s*["']?\s*"""
    r"""(?:https?:)?//|<link\b[^>]*?\bhref\s*=\s*["']?\s*(?:https?:)?//|"""
    r"""url\(\s*["']?\s*(?:https?:)?//|@import\s+(?:url\()?\s*["']\s*(?:https?:)?//""",
    re.IGNORECASE,
)


def network_loads(text: str) -> list[str]:
    return [text[m.start() : m.end() + 60].split("\n")[0] for m in LOADS.finditer(text)]


STYLESHEET = re.compile(
    r"""<link\b[^>]*?\bhref\s*=\s*["']([^"'#?]+\.css)|@import\s+(?:url\()?\s*["']?([^"')#?]+\.css)""",
    re.IGNORECASE,
)


def check_offline(site: Path) -> None:
    """No HTML page of the site, and no style sheet one of them loads (reveal.js's unused
    themes import Google fonts), loads anything from the network."""
    bad = {}
    todo = sorted(site.rglob("*.html"))
    seen = set(todo)
    while todo:
        path = todo.pop()
        text = path.read_text(encoding="utf-8")
        urls = network_loads(text)
        if urls:
            bad[path.relative_to(site).as_posix()] = urls[:3]
        for m in STYLESHEET.finditer(text):
            css = (path.parent / (m.group(1) or m.group(2))).resolve()
            if css.is_file() and css not in seen:
                seen.add(css)
                todo.append(css)
    if bad:
        raise BuildError(f"site files would load from the network: {json.dumps(bad)[:500]}")


def build_site(
    student: Path,
    out: Path,
    *,
    repo: str | None = None,
    hub: str | None = None,
    branch: str = "student",
    progress=print,
    checkout: Path = ROOT,
) -> Path:
    """Write the course website for the student edition in ``student`` (its ``notebooks/``) into
    ``out`` (emptied first) and return ``out``. ``repo``: the repository's public URL for the
    launch links (default: the checkout's origin remote, if a student can reach it); ``hub``: the
    JupyterHub for its nbgitpuller link; ``branch``: the student branch; ``checkout``: the git
    checkout whose origin is the default repository."""
    student, out = Path(student).resolve(), Path(out).resolve()
    if not (student / "notebooks").is_dir():
        raise BuildError(f"{student} is not a student edition: it has no notebooks/ folder")
    paths = editions.notebook_paths(student / "notebooks")
    rows = lesson_rows(paths)
    repo = check_repo(repo) if repo is not None else origin_repo(checkout)
    if hub is not None:
        try:
            hub = hub_link.hub_base(hub)
        except hub_link.HubLinkError as exc:
            raise BuildError(str(exc)) from None
    links = launch_links([p.name for p in paths], repo, hub, branch)
    kinds = [link["text"] for link in links[paths[0].name]]
    progress(
        f"site        launch links: {', '.join(kinds)} ({repo}, branch {branch})"
        if kinds
        else "site        launch links: none (no repository URL a student can reach; give --repo)"
    )
    lessons = {p.stem: {"launch": links[p.name]} for p in paths}
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".site-build-", dir=out.parent) as tmp:
        work = Path(tmp)
        src = work / "src"
        src.mkdir()
        for path in paths:
            shutil.copyfile(path, src / path.name)
        (src / "index.md").write_text(index_page(rows, kinds), encoding="utf-8")
        static = work / "static"
        stage_mathjax(static)
        html_dir = run_sphinx(src, work, static, lessons, progress)
        for name in (".buildinfo", ".buildinfo.bak"):
            (html_dir / name).unlink(missing_ok=True)
        try:
            export_notebooks.export(
                paths, html_dir / SLIDES, pages=False, index=False, progress=progress
            )
        except export_notebooks.ExportError as exc:
            raise BuildError(f"the site's slide decks: {exc}") from None
        check_offline(html_dir)
        editions.fresh(out)
        out.rmdir()
        shutil.move(str(html_dir), str(out))
    return out


def main(argv: list[str] | None = None) -> int:
    cli = argparse.ArgumentParser(description=__doc__.split("\n\n")[0].strip())
    cli.add_argument("--student", type=Path, default=editions.BUILD / "student")
    cli.add_argument("--out", type=Path, default=editions.BUILD / "site")
    cli.add_argument("--repo", help="the repository's public URL for the launch links")
    cli.add_argument("--hub", help="the JupyterHub URL for its launch link")
    cli.add_argument("--branch", default="student", help="the student branch (default: student)")
    args = cli.parse_args(argv)
    try:
        out = build_site(args.student, args.out, repo=args.repo, hub=args.hub, branch=args.branch)
    except BuildError as exc:
        print(f"build_site: {exc}", file=sys.stderr)
        return 2
    print(f"open {out / 'index.html'} (works offline)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
