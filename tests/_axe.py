"""axe-core in the browser tests (issue 17): the WCAG 2.1 A and AA rules on a Playwright page.

axe-core 4 comes from npm like the exports' own assets (``export_notebooks.npm_tarballs``, cached
in build/npm-cache/, so only the first run needs the registry); its ``axe.min.js`` is injected
into the page under test (``page.add_script_tag``) and ``axe.run`` is asked for the rules tagged
``wcag2a``, ``wcag2aa``, ``wcag21a`` and ``wcag21aa``, on the whole document or on a part of it
(a CSS selector, or axe's ``{include, exclude}`` context). What it finds comes back as short dicts
a failure message can print: the rule, its impact, how many elements, the first few of them
(their selector, a snippet of their HTML, and for contrast the colours and the ratio found).
"""

from __future__ import annotations

import sys
import tarfile
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import export_notebooks  # noqa: E402

AXE_CORE = {"axe-core": "4"}  # npm package and major version
TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
SHOWN = 3  # elements shown per rule


@cache
def source() -> str:
    """axe.min.js from the cached npm tarball, wrapped so that a page's AMD loader (require.js
    in the exported decks) does not take its modules: axe sets ``window.axe`` itself."""
    tgz = export_notebooks.npm_tarballs(packages=AXE_CORE)["axe-core"]
    with tarfile.open(tgz) as tar, tar.extractfile("package/axe.min.js") as f:
        code = f.read().decode("utf-8")
    return f"(function (define, module, exports) {{\n{code}\n}}).call(window);"


def version() -> str:
    return export_notebooks.npm_tarballs(packages=AXE_CORE)["axe-core"].stem.split("-")[-1]


RUN = r"""
async ([context, tags, shown, disabled]) => {
  const result = await window.axe.run(context || document, {
    runOnly: {type: 'tag', values: tags},
    rules: Object.fromEntries(disabled.map(rule => [rule, {enabled: false}])),
    resultTypes: ['violations'],
    preload: false,  // its fetch of the style sheets fails from file:// anyway
  });
  const detail = n => {
    const d = (n.any.concat(n.all, n.none).find(c => c.data) || {}).data;
    if (!d || typeof d !== 'object') return '';
    if (d.contrastRatio !== undefined && d.fgColor)
      return `${d.contrastRatio}:1 (${d.fgColor} on ${d.bgColor}, ${d.fontSize} ` +
        `${d.fontWeight}; needs ${d.expectedContrastRatio})`;
    if (d.contrastRatio !== undefined) return `${d.contrastRatio}:1 to the text around it`;
    return JSON.stringify(d).slice(0, 120);
  };
  return result.violations.map(v => ({
    id: v.id, impact: v.impact, help: v.help, count: v.nodes.length,
    nodes: v.nodes.slice(0, shown).map(n => ({
      target: n.target.map(t => Array.isArray(t) ? t.join(' >> ') : t).join(' '),
      html: n.html.replace(/\s+/g, ' ').slice(0, 140),
      detail: detail(n),
    })),
  }));
}
"""


def run(
    page,
    context=None,
    tags: list[str] = TAGS,
    disabled: tuple[str, ...] = (),
    shown: int = SHOWN,
) -> list[dict]:
    """axe's violations of the WCAG 2.1 A/AA rules on ``page`` (or on ``context`` in it: a CSS
    selector or ``{"include": [...], "exclude": [...]}``), but for the rules ``disabled``, with
    the first ``shown`` elements of each; [] when there are none."""
    if not page.evaluate("() => !!window.axe"):
        page.add_script_tag(content=source())
    return page.evaluate(RUN, [context, tags, shown, list(disabled)])


def describe(violations: list[dict], where: str = "") -> list[str]:
    """One line per rule broken: where, rule (impact), how many elements, the first few."""
    lines = []
    for v in violations:
        nodes = "; ".join(
            f"{n['target']} {n['detail']} {n['html']!r}".replace("  ", " ") for n in v["nodes"]
        )
        at = f"{where}: " if where else ""
        lines.append(f"{at}axe {v['id']} ({v['impact']}) on {v['count']} element(s): {nodes}")
    return lines


def tally(found: dict[str, int], violations: list[dict]) -> None:
    """Add ``violations``' element counts to ``found`` ({rule: elements})."""
    for v in violations:
        found[v["id"]] = found.get(v["id"], 0) + v["count"]
