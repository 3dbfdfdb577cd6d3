"""Export every course notebook as a reveal.js deck and as an HTML page that work offline.

    python3 course.py export                      # all notebooks into build/export/
    python3 tools/export_notebooks.py --out DIR notebooks/05_quaternion_algebra.ipynb

For each notebook NN_name.ipynb this writes ``NN_name.slides.html`` (nbconvert ``--to slides``)
and ``NN_name.html`` (``--to html``), plus ``index.html`` listing them. Everything the files load
is copied next to them into ``assets/`` at export time, so a folder exported beforehand works in a
classroom without internet (open the files straight from disk):

* MathJax 3 (its TeX-to-HTML component ``tex-chtml.js``, the TeX extensions it loads on demand,
  its fonts, the menu and its accessibility tools) from the npm registry, the copy the course
  website uses (``MATHJAX``, ``MATHJAX_FILES``) and the MathJax of JupyterLab and its slideshow;
* reveal.js 4.0.2 (the version nbconvert's template is written for), require.js 2.3 and
  jQuery 3, from the npm registry (``npm pack``, kept in ``build/npm-cache/``, so that only the
  first export needs the registry);
* the course's slide theme ``notebooks/rise.css`` (the one the JupyterLab slideshow uses), last
  in the cascade of decks and pages alike: it also sets the code highlighting's and the prompts'
  colours to a contrast of at least 4.5:1 (WCAG 2.1 AA; tests/test_browser.py runs axe-core on
  every page and every slide).

Every formula carries its MathML for screen readers (MathJax 3's ``a11y/assistive-mml``), TeX
is read as nbconvert's own MathJax settings read it (``$``, ``$$``, ``\\(``, ``\\[``, AMS
environments and numbering), with the ``safe`` extension (no ``\\href`` to a script, no
``\\style``) as nbconvert's ``Safe`` config had it; no file that is not copied is ever requested.

The exporters are pointed at the copies through nbconvert's own options
(``SlidesExporter.reveal_url_prefix``, ``HTMLExporter.mathjax_url``, ``require_js_url``,
``jquery_url``); the templates' MathJax block (written for MathJax 2) is the course's
(``MATHJAX_BLOCK``), and their mermaid loader (no notebook draws diagrams) is left out. At the
end every written file is searched for a URL that would load something from the network: there
must be none.
"""

from __future__ import annotations

import argparse
import html
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
OUT = ROOT / "build" / "export"
NPM_CACHE = ROOT / "build" / "npm-cache"
NPM_PACKAGES = {"reveal.js": "4.0.2", "requirejs": "2.3", "jquery": "3"}
MATHJAX = {"mathjax": "3"}  # npm package and major version, cached in build/npm-cache/ too
# what the exports and the website need of the MathJax tarball (package/es5/...): the TeX-to-HTML
# component, the TeX extensions it loads on demand, its fonts, and the menu's accessibility tools
MATHJAX_FILES = (
    "tex-chtml.js",
    "input/tex/extensions",
    "output/chtml/fonts/woff-v2",
    "ui",
    "a11y",
    "sre",
)
DECK_SIZE = ("1280", "720")  # reveal.js scales this to the screen

# MathJax 3 in place of the templates' MathJax 2 block (nbconvert 7 writes MathJax 2's
# `MathJax.Hub.Config`): the same delimiters, escapes, environments and AMS numbering as that
# block, every formula with its MathML for screen readers, and the safe extension in place of
# MathJax 2's `Safe` config. MathJax 3 typesets a lesson's page in under half of MathJax 2's time,
# and as JupyterLab and the course website typeset it.
MATHJAX_BLOCK = r"""{% block html_head_js_mathjax %}
<script>
window.MathJax = {
  tex: {
    inlineMath: [['$', '$'], ['\\(', '\\)']],
    displayMath: [['$$', '$$'], ['\\[', '\\]']],
    processEscapes: true,
    processEnvironments: true,
    tags: 'ams',
  },
  loader: {load: ['a11y/assistive-mml', 'ui/safe']},
};
</script>
<script defer src="assets/mathjax/tex-chtml.js"></script>
{% endblock html_head_js_mathjax %}
"""

# the deck's script re-renders a slide's MathJax 2 formulas when it is shown; MathJax 3 has no
# `MathJax.Hub` (and needs no re-render: its formulas keep their size while hidden), so the call
# is guarded rather than left to throw on every slide change
DECK_RERENDER = "if(MathJax.Hub.getAllJax(Reveal.getCurrentSlide())){"
DECK_SCRIPT = (
    """{% block footer_js %}{{ super() | replace('"""
    + DECK_RERENDER
    + """', 'if(window.MathJax.Hub && MathJax.Hub.getAllJax(Reveal.getCurrentSlide())){') }}
{% endblock footer_js %}
"""
)

# nbconvert's lab templates write no alt attribute (nbconvert then puts in its placeholder "No
# description has been provided for this image"): the figure's text alternative, which
# rotlib.plot.show stores in the output's metadata (image/png -> alt), goes into its <img>
ALT_TEXT = """{% block data_png scoped %}
{%- set alt = output | get_metadata('alt', 'image/png') -%}
{%- if alt -%}
{{ super() | replace('<img ', '<img alt="' ~ (alt | escape_html) ~ '" ', 1) }}
{%- else -%}
{{ super() }}
{%- endif -%}
{% endblock data_png %}
"""

# the stock templates with the network-only mermaid loader left out and the course's theme last
# in the cascade (after reveal's theme)
TEMPLATES = {
    "rotlib_slides.html.j2": """{%- extends 'index.html.j2' -%}
{% block html_head_js_mermaidjs %}{% endblock html_head_js_mermaidjs %}
"""
    + MATHJAX_BLOCK
    + DECK_SCRIPT
    + ALT_TEXT
    + """
{% block body_footer %}{{ super() }}
<link rel="stylesheet" href="assets/rise.css">
{% endblock body_footer %}
""",
    "rotlib_page.html.j2": """{%- extends 'index.html.j2' -%}
{% block html_head_js_mermaidjs %}{% endblock html_head_js_mermaidjs %}
"""
    + MATHJAX_BLOCK
    + ALT_TEXT
    + """
{% block body_footer %}{{ super() }}
<link rel="stylesheet" href="assets/rise.css">
{% endblock body_footer %}
""",
}

# what would load from the network: src/href attributes, CSS url()/@import, JS imports
NETWORK_URL = re.compile(
    r"""(?:\b(?:src|href)\s*=\s*["']?\s*|url\(\s*["']?|@import\s+["']|\bimport\s*\(?\s*["']|from\s+["'])"""
    r"""(?:https?:)?//""",
    re.IGNORECASE,
)


class ExportError(Exception):
    pass


def npm_tarballs(
    cache: Path = NPM_CACHE, packages: dict[str, str] | None = None
) -> dict[str, Path]:
    """The npm tarballs of ``packages`` ({name: version}; default ``NPM_PACKAGES``: reveal.js,
    require.js and jQuery): from the cache, else `npm pack`."""
    packages = NPM_PACKAGES if packages is None else packages
    cache.mkdir(parents=True, exist_ok=True)
    found: dict[str, Path] = {}
    missing = []
    for name, version in packages.items():
        hits = sorted(cache.glob(f"{name}-{version}*.tgz"))
        if hits:
            found[name] = hits[-1]
        else:
            missing.append(f"{name}@{version}")
    if missing:
        npm = shutil.which("npm")
        if npm is None:
            raise ExportError(
                f"npm is needed once to fetch {', '.join(missing)} into {cache} "
                "(install Node.js, or copy the tarballs there)"
            )
        print("+ npm pack", " ".join(missing), flush=True)
        # packed beside the cache, then moved in whole: a process reading the cache meanwhile
        # (the tests run on two) sees a tarball complete or not at all
        with tempfile.TemporaryDirectory(dir=cache, prefix=".pack-") as tmp:
            proc = subprocess.run(
                [npm, "pack", "--silent", "--pack-destination", tmp, *missing],
                capture_output=True,
                text=True,
                timeout=300,
            )
            if proc.returncode != 0:
                raise ExportError(f"npm pack failed: {proc.stderr.strip()[-500:]}")
            for tgz in Path(tmp).glob("*.tgz"):
                os.replace(tgz, cache / tgz.name)
        still = [n for n, v in packages.items() if not list(cache.glob(f"{n}-{v}*.tgz"))]
        if still:
            raise ExportError(f"npm pack did not write {', '.join(still)} into {cache}")
        return npm_tarballs(cache, packages)
    return found


def _extract(tgz: Path, members: dict[str, Path]) -> None:
    """Copy `members` (paths inside the tarball's package/ folder, files or folders) to targets."""
    with tarfile.open(tgz) as tar:
        for inner, target in members.items():
            prefix = f"package/{inner}"
            hits = [
                m for m in tar.getmembers() if m.name == prefix or m.name.startswith(prefix + "/")
            ]
            if not hits:
                raise ExportError(f"{tgz.name} has no {inner}")
            for m in hits:
                if not m.isfile():
                    continue
                rel = Path(m.name).relative_to(prefix) if m.name != prefix else Path()
                dest = target / rel if rel.parts else target
                dest.parent.mkdir(parents=True, exist_ok=True)
                with tar.extractfile(m) as src, open(dest, "wb") as out:
                    shutil.copyfileobj(src, out)


def copy_mathjax(target: Path) -> None:
    """MathJax 3's ``MATHJAX_FILES`` into ``target`` (the exports' and the website's copy), from
    its npm tarball (cached in build/npm-cache/)."""
    tgz = npm_tarballs(packages=MATHJAX)["mathjax"]
    _extract(tgz, {f"es5/{part}": target / part for part in MATHJAX_FILES})


def copy_assets(out: Path) -> Path:
    """Everything the exported files load, into out/assets/."""
    assets = out / "assets"
    if assets.exists():
        shutil.rmtree(assets)
    assets.mkdir(parents=True)
    copy_mathjax(assets / "mathjax")
    tgz = npm_tarballs()
    _extract(
        tgz["reveal.js"],
        {"dist": assets / "reveal.js" / "dist", "plugin": assets / "reveal.js" / "plugin"},
    )
    _extract(tgz["requirejs"], {"require.js": assets / "require.js"})
    _extract(tgz["jquery"], {"dist/jquery.min.js": assets / "jquery.min.js"})
    shutil.copy2(NOTEBOOKS / "rise.css", assets / "rise.css")
    return assets


def exporters():
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter, SlidesExporter
    from traitlets.config import Config

    c = Config()
    for cls in ("HTMLExporter", "SlidesExporter"):
        c[cls].mathjax_url = "assets/mathjax/tex-chtml.js"  # (the block above loads it)
        c[cls].require_js_url = "assets/require.js"
        c[cls].jquery_url = "assets/jquery.min.js"
        c[cls].exclude_input_prompt = True
        c[cls].exclude_output_prompt = True
    c.SlidesExporter.reveal_url_prefix = "assets/reveal.js"
    c.SlidesExporter.reveal_theme = "white"
    c.SlidesExporter.reveal_transition = "none"
    c.SlidesExporter.reveal_number = "c/t"
    c.SlidesExporter.reveal_width, c.SlidesExporter.reveal_height = DECK_SIZE
    loaders = [DictLoader(TEMPLATES)]
    slides = SlidesExporter(config=c, extra_loaders=loaders)
    slides.template_file = "rotlib_slides.html.j2"
    page = HTMLExporter(config=c, extra_loaders=loaders)
    page.template_file = "rotlib_page.html.j2"
    return slides, page


def link_exports(body: str, exported: set[str], suffix: str) -> str:
    """Links between notebooks (href="05_x.ipynb") point to the exported files instead."""

    def repl(m: re.Match) -> str:
        name = m.group(2)
        if name not in exported:
            return m.group(0)
        return f"{m.group(1)}{name[: -len('.ipynb')]}{suffix}{m.group(3)}"

    return re.sub(r"""(href=["'])([\w.-]+\.ipynb)((?:#[^"']*)?["'])""", repl, body)


def network_urls(text: str) -> list[str]:
    return [text[m.start() : m.end() + 60].split()[0] for m in NETWORK_URL.finditer(text)]


def export(
    paths: list[Path],
    out: Path = OUT,
    *,
    pages: bool = True,
    index: bool = True,
    progress=print,
) -> list[Path]:
    """Write a deck (and, with ``pages``, a page) for each notebook, their assets and (with
    ``index``) an index.html listing them; return the files written."""
    import nbformat

    out.mkdir(parents=True, exist_ok=True)
    copy_assets(out)
    slides, page = exporters()
    kinds = [(slides, ".slides.html"), (page, ".html")] if pages else [(slides, ".slides.html")]
    written = []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        resources = {"metadata": {"name": path.stem, "path": str(path.parent)}}
        for exporter, suffix in kinds:
            body, _ = exporter.from_notebook_node(nb, resources=dict(resources))
            body = link_exports(body, {p.name for p in paths}, suffix)
            target = out / f"{path.stem}{suffix}"
            target.write_text(body, encoding="utf-8")
            written.append(target)
        names = ", ".join(f"{path.stem}{suffix}" for _, suffix in kinds)
        progress(f"exported    {path.name}: {names}")
    if index:
        written.append(write_index(paths, out))
    bad = {str(p): network_urls(p.read_text(encoding="utf-8")) for p in written}
    bad = {k: v for k, v in bad.items() if v}
    if bad:
        raise ExportError(f"exported files still load from the network: {bad}")
    return written


def write_index(paths: list[Path], out: Path) -> Path:
    index = out / "index.html"
    rows = "\n".join(
        f'<li><a href="{p.stem}.slides.html">slide deck: {html.escape(p.stem)}</a> · '
        f'<a href="{p.stem}.html">page: {html.escape(p.stem)}</a></li>'
        for p in paths
    )
    index.write_text(
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        "<title>Rotations and quaternions: exported notebooks</title></head><body>"
        f"<h1>Rotations and quaternions</h1><ul>\n{rows}\n</ul></body></html>\n",
        encoding="utf-8",
    )
    return index


def main(argv: list[str] | None = None) -> int:
    cli = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    cli.add_argument("notebooks", nargs="*", type=Path, help="default: every notebook")
    cli.add_argument("--out", type=Path, default=OUT, help=f"default: {OUT.relative_to(ROOT)}")
    args = cli.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or sorted(NOTEBOOKS.glob("*.ipynb"))
    try:
        written = export(paths, args.out.resolve())
    except ExportError as exc:
        print(f"export: {exc}", file=sys.stderr)
        return 2
    print(f"{len(written)} files in {args.out}; open {args.out / 'index.html'} (works offline)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
