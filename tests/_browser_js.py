"""The JavaScript that tests/test_browser.py evaluates in the page (kept apart to be readable)."""
# ruff: noqa: E501  (the JavaScript keeps its own line lengths)

# The visible notebook panel of JupyterLab (window.jupyterapp: --expose-app-in-browser).
NOTEBOOK_STATE = r"""
() => {
  const app = window.jupyterapp;
  const panel = app && app.shell.currentWidget;
  if (!panel || !panel.content || !panel.sessionContext) return null;
  const kernel = panel.sessionContext.session && panel.sessionContext.session.kernel;
  const cells = panel.content.widgets;
  let running = 0, unrun = 0;
  for (const w of cells) {
    if (w.model.type !== 'code' || !w.model.sharedModel.getSource().trim()) continue;
    const n = w.model.executionCount;
    if (w.promptNode && w.promptNode.textContent.includes('*')) running += 1;
    else if (n === null || n === undefined) unrun += 1;
  }
  return {
    runAll: window.__runAll || 'not started',
    status: kernel ? kernel.status : 'none',
    cells: cells.length, running, unrun,
    path: panel.context.path,
  };
}
"""

# Restart the kernel and run all cells, in the background: window.__runAll says how it went.
RESTART_RUN_ALL = r"""
() => {
  const app = window.jupyterapp;
  const panel = app.shell.currentWidget;
  window.__runAll = 'running';
  (async () => {
    await panel.sessionContext.ready;
    const kernel = panel.sessionContext.session.kernel;
    await kernel.info;  // started and answering
    await kernel.restart();
    await app.commands.execute('notebook:run-all-cells');
  })().then(() => { window.__runAll = 'done'; }, e => { window.__runAll = 'error: ' + e; });
  return true;
}
"""

# After Run All: errors/stderr, raw TeX left in rendered markdown, LaTeX outputs without their
# rendered element, and whether a worked solution (source hidden) shows an output.
NOTEBOOK_PROBLEMS = r"""
() => {
  const panel = window.jupyterapp.shell.currentWidget;
  const problems = [];
  const text = el => {
    const c = el.cloneNode(true);
    c.querySelectorAll('mjx-container, script, code, pre, style').forEach(e => e.remove());
    return c.textContent;
  };
  let solutions = 0, latex = 0, mathRendered = 0;
  panel.content.widgets.forEach((w, i) => {
    const node = w.node;
    const md = w.model.metadata || {};
    node.querySelectorAll('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')
      .forEach(o => problems.push(`cell ${i}: error or stderr: ${o.textContent.trim().slice(0, 200)}`));
    if (w.model.type === 'markdown') {
      w.rendered = true;
      node.querySelectorAll('.jp-RenderedMarkdown').forEach(r => {
        const t = text(r);
        for (const raw of ['$$', '\\begin', '\\frac', '\\[', '\\(']) {
          if (t.includes(raw)) problems.push(`cell ${i}: raw ${raw} in rendered markdown: ${t.trim().slice(0, 120)}`);
        }
        if (/\$[^$\s][^$]*\$/.test(t)) problems.push(`cell ${i}: raw $...$ in rendered markdown: ${t.trim().slice(0, 120)}`);
        mathRendered += r.querySelectorAll('mjx-container').length;
      });
    }
    node.querySelectorAll('.jp-OutputArea-output[data-mime-type="text/latex"]').forEach(o => {
      latex += 1;
      if (!o.querySelector('mjx-container')) problems.push(`cell ${i}: LaTeX output not rendered: ${o.textContent.trim().slice(0, 120)}`);
    });
    // a worked solution: its source is hidden, or it says what it is ("# Worked solution: ...")
    const hidden = md.jupyter && md.jupyter.source_hidden;
    const solution = hidden || /^#\s*worked solution/i.test(w.model.sharedModel.getSource());
    if (solution && w.model.type === 'code') {
      solutions += 1;
      if (!w.inputHidden) problems.push(`cell ${i}: worked solution's source is visible`);
      const outs = Array.from(node.querySelectorAll('.jp-OutputArea-child'))
        .filter(o => o.getBoundingClientRect().height > 0 && o.textContent.trim() + o.querySelectorAll('img, svg').length);
      if (outs.length) problems.push(`cell ${i}: worked solution shows output: ${outs.map(o => o.textContent.trim().slice(0, 80)).join(' | ')}`);
    }
  });
  return {problems, solutions, latex, mathRendered};
}
"""

# After Run All: the outputs of every code cell as the notebook would store them (JupyterLab's
# model), without the data nbval does not compare (images: megabytes of base64).
CODE_OUTPUTS = r"""
(skip) => window.jupyterapp.shell.currentWidget.content.widgets
  .filter(w => w.model.type === 'code')
  .map(w => (w.model.toJSON().outputs || []).map(o => {
    const out = JSON.parse(JSON.stringify(o));
    for (const mime of skip) if (out.data && mime in out.data) out.data[mime] = '';
    return out;
  }))
"""

# RISE: the slide sections, and the notes attached to them.
SLIDESHOW_STRUCTURE = r"""
() => {
  const hs = Array.from(document.querySelectorAll('.reveal .slides > section'));
  return hs.map(h => Array.from(h.querySelectorAll(':scope > section')).map(v => ({
    notes: Array.from(v.querySelectorAll('aside.notes')).map(a => a.textContent.trim().length),
    figures: v.querySelectorAll('.jp-OutputArea-output img, .jp-OutputArea-output svg').length,
    fragments: v.querySelectorAll('.fragment').length,
    latex: v.querySelectorAll('.jp-OutputArea-output[data-mime-type="text/latex"]').length,
  })));
}
"""

# Whether the slideshow has typeset all its mathematics and loaded all its images.
SLIDESHOW_SETTLED = r"""
() => {
  const raw = /\$|\\begin|\\frac/;
  for (const r of document.querySelectorAll('.reveal .jp-RenderedMarkdown')) {
    const c = r.cloneNode(true);
    c.querySelectorAll('mjx-container, script, code, pre, style').forEach(e => e.remove());
    if (raw.test(c.textContent)) return false;
  }
  for (const o of document.querySelectorAll('.reveal .jp-OutputArea-output[data-mime-type="text/latex"]')) {
    if (!o.querySelector('mjx-container')) return false;
  }
  for (const img of document.querySelectorAll('.reveal img')) {
    if (!img.complete) return false;
  }
  return true;
}
"""

# What a reader sees of one slide, and where it lies: the boxes of the text itself (the client
# rects of a Range over every visible text node, word by word where a node reaches out), of
# images, canvases and SVG, and of typeset mathematics (the drawn math inside mjx-container,
# not the full-width display block around it), each cut to what its overflow
# boxes (scrolled outputs, editors, overflow: hidden) let show, compared with `frame` (the slide
# in the viewport). Text the slideshow hides (display: none, visibility: hidden, speaker notes)
# and text for screen readers only (visually hidden: clipped to nothing, or a 1 px box hiding its
# overflow) are left out; text scrolled or clipped out of sight otherwise counts as cut off, on
# the side where it went.
# Returns the worst overflow in px on each side and the worst few items (px, side, the text).
FIT = r"""
(sec, frame) => {
  const MATH = 'mjx-container, script';  // its assistive MathML lies inside mjx-container
  const clips = new Map();
  // the part of the frame in which el's content can be seen: the frame cut by el and its
  // ancestors' padding boxes wherever overflow is not visible (per axis)
  const clipOf = el => {
    if (!el || el === document.documentElement || el === document.body) return frame;
    if (clips.has(el)) return clips.get(el);
    const up = clipOf(el.parentElement);
    const s = getComputedStyle(el);
    let c = up;
    if (s.overflowX !== 'visible' || s.overflowY !== 'visible') {
      const r = el.getBoundingClientRect();
      const sx = el.offsetWidth ? r.width / el.offsetWidth : 1;  // a scaled deck (reveal.js)
      const sy = el.offsetHeight ? r.height / el.offsetHeight : 1;
      const left = r.left + el.clientLeft * sx, top = r.top + el.clientTop * sy;
      c = {...up};
      if (s.overflowX !== 'visible') {
        c.left = Math.max(up.left, left); c.right = Math.min(up.right, left + el.clientWidth * sx);
      }
      if (s.overflowY !== 'visible') {
        c.top = Math.max(up.top, top); c.bottom = Math.min(up.bottom, top + el.clientHeight * sy);
      }
    }
    clips.set(el, c);
    return c;
  };
  // text for screen readers only (a figure's text alternative): clipped to nothing, or a box
  // of at most 1 px that hides its overflow ("visually hidden"); nothing of it shows
  const unseen = new Map();
  const srOnly = el => {
    if (!el || el === document.body) return false;
    if (unseen.has(el)) return unseen.get(el);
    const s = getComputedStyle(el);
    const v = /^rect\(0(px)?,? 0(px)?,? 0(px)?,? 0(px)?\)$/.test(s.clip) ||
      /^inset\((50|100)%\)$/.test(s.clipPath) ||
      (s.overflowX !== 'visible' && s.overflowY !== 'visible' && el.offsetWidth <= 1 && el.offsetHeight <= 1) ||
      srOnly(el.parentElement);
    unseen.set(el, v);
    return v;
  };
  const hidden = el => !el || el.closest('aside.notes') ||
    !el.checkVisibility({visibilityProperty: true, contentVisibilityAuto: true}) || srOnly(el);
  // how far a rect reaches out of what can be seen, and on which side
  const out = (r, c) => {
    const sides = [['left', c.left - r.left], ['right', r.right - c.right],
                   ['top', c.top - r.top], ['bottom', r.bottom - c.bottom]];
    return sides.reduce((a, b) => (b[1] > a[1] ? b : a));
  };
  const worst = {left: 0, right: 0, top: 0, bottom: 0};
  const items = [];
  const note = (px, side, text) => {
    if (px <= 0) return;
    worst[side] = Math.max(worst[side], px);
    items.push({px: Math.round(px), side, text: text.replace(/\s+/g, ' ').trim().slice(0, 60)});
  };
  const range = document.createRange();
  const walker = document.createTreeWalker(sec, NodeFilter.SHOW_TEXT);
  let texts = 0;
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!n.data.trim() || !el || el.closest(MATH) || hidden(el)) continue;
    texts += 1;
    const c = clipOf(el);
    range.selectNodeContents(n);
    const whole = Array.from(range.getClientRects()).filter(r => r.width > 0 && r.height > 0);
    if (!whole.some(r => out(r, c)[1] > 0.5)) continue;
    // it reaches out: word by word (spaces hang past a line's end and show nothing)
    let px = 0, side = 'right', at = -1;
    for (const m of n.data.matchAll(/\S+/g)) {
      range.setStart(n, m.index); range.setEnd(n, m.index + m[0].length);
      for (const r of range.getClientRects()) {
        if (!(r.width > 0 && r.height > 0)) continue;
        const [s, o] = out(r, c);
        if (o <= 0.5) continue;
        if (at < 0) at = m.index;
        if (o > px) { px = o; side = s; }
      }
    }
    if (at < 0) continue;
    // the text from the start of its line (at most 24 characters before the first word cut off)
    const from = Math.max(n.data.lastIndexOf('\n', at) + 1, at - 24);
    const before = n.data.slice(0, from).trim() ? '…' : '';
    note(px, side, before + n.data.slice(from));
  }
  // a formula's TeX (its MathJax 3 math item), else the text before it in its cell
  const mathItems = ((window.MathJax || {}).startup || {}).document;
  const texOf = m => {
    if (mathItems && mathItems.math) for (const it of mathItems.math) if (it.typesetRoot === m) return it.math;
    const cell = m.closest('.jp-Cell') || sec, r = document.createRange();
    r.setStart(cell, 0); r.setEndBefore(m);
    return 'after "' + r.toString().replace(/\s+/g, ' ').trim().slice(-40) + '"';
  };
  // pictures and mathematics: their boxes (mathematics: the drawn formula)
  const boxes = [];
  for (const el of sec.querySelectorAll('img, canvas, video, iframe, svg')) {
    if (el.closest(MATH) || (el.tagName.toLowerCase() === 'svg' && el.parentElement.closest('svg'))) continue;
    boxes.push([el, el.getAttribute('alt') || `<${el.tagName.toLowerCase()}>`]);
  }
  for (const m of sec.querySelectorAll('mjx-container')) {
    if (m.parentElement.closest('mjx-container')) continue;
    const drawn = m.querySelector(':scope > mjx-math, :scope > svg') || m;
    boxes.push([drawn, 'math: ' + texOf(m)]);
  }
  for (const [el, label] of boxes) {
    if (hidden(el)) continue;
    const r = el.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) continue;
    const [side, px] = out(r, clipOf(el.parentElement));
    note(px, side, label);
  }
  items.sort((a, b) => b.px - a.px);
  const round = x => Math.round(x * 10) / 10;
  return {
    left: round(worst.left), right: round(worst.right), top: round(worst.top), bottom: round(worst.bottom),
    over: round(Math.max(worst.left, worst.right, worst.top, worst.bottom)),
    items: items.slice(0, 5), texts, boxes: boxes.length,
  };
}
"""

# The present slide of RISE with all its fragments shown: what a reader sees of it and where
# (FIT, against the viewport), and the smallest body-text and code font sizes on it.
MEASURE_SLIDE = (
    r"""
(target) => {
  const fit = """
    + FIT
    + r""";
  const [h, v] = target;
  const sec = document.querySelector(`.reveal .slides > section:nth-of-type(${h + 1}) > section:nth-of-type(${v + 1})`);
  if (!sec || !sec.classList.contains('present')) {
    // (re)navigate: a hash that differs from the current one, so that reveal.js hears it
    location.hash = location.hash === `#/${h}/${v}` ? `#/${h}/${v}/0` : `#/${h}/${v}`;
    return null;
  }
  // every fragment shown at once: reveal.js fades a fragment in (0.2 s), and at the fade's start
  // a fragment is still visibility: hidden (the fit below would leave it out) and later part
  // transparent (axe, run right after, would read its colours part-way)
  sec.querySelectorAll('.fragment').forEach(f => { f.style.transition = 'none'; f.classList.add('visible'); });
  const vh = window.innerHeight, vw = window.innerWidth;
  const cells = Array.from(sec.querySelectorAll('.jp-Cell'))
    .filter(c => !c.closest('aside.notes') && !c.classList.contains('reveal-skip'));
  const sizes = sel => Array.from(sec.querySelectorAll(sel))
    .filter(e => !e.closest('aside.notes') && e.textContent.trim() && e.getBoundingClientRect().height > 0)
    .map(e => parseFloat(getComputedStyle(e).fontSize));
  const text = sizes('.jp-RenderedMarkdown p, .jp-RenderedMarkdown li');
  const code = sizes('.jp-InputArea-editor .cm-line, .jp-OutputArea-output pre');
  const wide = Array.from(sec.querySelectorAll('.jp-OutputArea-output'))
    .filter(o => o.scrollWidth > o.clientWidth + 2).length;
  return {
    cells: cells.length, vh, vw, wide,
    fit: fit(sec, {left: 0, top: 0, right: vw, bottom: vh}),
    text: text.length ? Math.min(...text) : null, code: code.length ? Math.min(...code) : null,
    // characters a line, estimated from the paragraphs' width (0.55 em a character)
    chars: Math.max(0, ...Array.from(sec.querySelectorAll('.jp-MarkdownCell .jp-RenderedMarkdown p'))
      .map(p => { const r = p.getBoundingClientRect(); const fs = parseFloat(getComputedStyle(p).fontSize);
                   return Math.round(r.width / (0.55 * fs)); })),
  };
}
"""
)

# The exported deck's reveal.js (nbconvert loads it through require.js, as an anonymous module
# named by its URL) and a promise that MathJax 3 has typeset the deck: [Reveal, settled].
DECK = r"""
(() => {
  const url = Array.from(document.scripts).map(s => s.textContent.match(/"([^"]*reveal\.js\/dist\/reveal\.js)"/))
    .filter(Boolean).map(m => m[1])[0];
  const Reveal = window.Reveal || (url && window.require && window.require(url));
  const startup = window.MathJax && window.MathJax.startup;
  return [Reveal, () => (startup && startup.promise) || Promise.resolve()];
})()
"""

# An exported deck (nbconvert's reveal.js, scaled to the window): every (sub)slide in turn with
# its fragments shown, measured by FIT against the slide's own 1280x720 box (`.reveal .slides`),
# once MathJax has re-rendered it (the deck re-renders a slide's formulas when it is shown; they
# were typeset while hidden). Returns [[h, v, fit], ...]; leaves the deck on its first slide.
MEASURE_DECK = (
    r"""
async () => {
  const fit = """
    + FIT
    + r""";
  const [Reveal, settled] = """
    + DECK
    + r""";
  const out = [];
  const hs = Array.from(document.querySelectorAll('.reveal .slides > section'));
  for (const [h, hsec] of hs.entries()) {
    const subs = Array.from(hsec.querySelectorAll(':scope > section'));
    for (const [v, sec] of (subs.length ? subs : [hsec]).entries()) {
      Reveal.slide(h, v);
      await settled();
      sec.querySelectorAll('.fragment').forEach(f => f.classList.add('visible'));
      const r = document.querySelector('.reveal .slides').getBoundingClientRect();
      out.push([h, v, fit(sec, {left: r.left, top: r.top, right: r.right, bottom: r.bottom})]);
    }
  }
  Reveal.slide(0, 0);
  await settled();
  return out;
}
"""
)

# An exported page or deck (nbconvert, MathJax 3): raw TeX left outside MathJax's own elements,
# once MathJax's first typeset is done (`mathjax`: false while MathJax has not started).
EXPORT_STATE = r"""
async () => {
  const startup = window.MathJax && window.MathJax.startup;
  const started = !!(startup && startup.promise);
  if (started) await startup.promise;
  const c = document.body.cloneNode(true);
  c.querySelectorAll('mjx-container, script, code, pre, style, .jp-OutputArea-output[data-mime-type="text/plain"]').forEach(e => e.remove());
  const t = c.textContent;
  const raw = ['$$', '\\begin', '\\frac'].filter(r => t.includes(r));
  return {
    raw,
    rendered: document.querySelectorAll('mjx-container').length,
    mathjax: started,
    reveal: !!document.querySelector('.reveal.ready'),
    present: (document.querySelector('.reveal .slides section.present section.present') ||
              document.querySelector('.reveal .slides section.present') || {}).id || location.hash,
    hash: location.hash,
  };
}
"""

# The exported deck: how many subslides each slide has ([1, 3, 2, ...]).
DECK_SLIDES = r"""
() => Array.from(document.querySelectorAll('.reveal .slides > section'))
  .map(h => Math.max(1, h.querySelectorAll(':scope > section').length))
"""

# The exported deck on slide [h, v], typeset and with its fragments shown, for axe (on PRESENT,
# or around the slides): the other slides are taken out of the document meanwhile (hidden, they
# change nothing axe measures on this one, but axe walks the whole document on every run) until
# DECK_RESTORE, or the next DECK_SHOW, puts them back. Returns whether the slide asked for is the
# present one.
DECK_RESTORE = r"""
() => { (window.__rotlibAway || []).forEach(([s, mark]) => mark.replaceWith(s)); window.__rotlibAway = []; }
"""
DECK_SHOW = (
    r"""
async ([h, v]) => {
  ("""
    + DECK_RESTORE
    + r""")();
  const [Reveal, settled] = """
    + DECK
    + r""";
  Reveal.slide(h, v);
  await settled();
  const sec = document.querySelector(PRESENT_SELECTOR);
  if (!sec) return false;
  // all fragments shown, at once (no fade: axe would read the colours half-way)
  sec.querySelectorAll('.fragment').forEach(f => { f.style.transition = 'none'; f.classList.add('visible'); });
  const stack = sec.closest('.reveal .slides > section');
  window.__rotlibAway = Array.from(document.querySelectorAll('.reveal .slides > section'))
    .filter(s => s !== stack).map(s => { const mark = document.createComment('slide'); s.replaceWith(mark); return [s, mark]; });
  return sec === Reveal.getCurrentSlide();
}
"""
)

# The exported deck with every (sub)slide shown at once, one below the other, each laid out as
# when it is the present slide (its 1280 px width, its fragments shown, nothing faded, hidden
# or aria-hidden), for one axe run over them all (axe's set-up walks the whole document on
# every run: once instead of once per slide). Speaker notes stay hidden, as in the deck. Returns
# the number of sections shown. The deck stays so: measure it last.
DECK_UNROLL = (
    r"""
async () => {
  const [Reveal, settled] = """
    + DECK
    + r""";
  Reveal.slide(0, 0);
  await settled();
  const style = document.createElement('style');
  style.textContent = `
    html, body, .reveal, .reveal .slides { height: auto !important; overflow: visible !important; }
    .reveal .slides { position: relative !important; inset: auto !important; margin: 0 !important;
      transform: none !important; zoom: 1 !important; }
    .reveal .slides section { display: block !important; position: relative !important;
      inset: auto !important; transform: none !important; opacity: 1 !important;
      visibility: visible !important; pointer-events: auto !important; transition: none !important; }
    .reveal .slides section .fragment { opacity: 1 !important; visibility: visible !important;
      transform: none !important; transition: none !important; }`;
  document.head.appendChild(style);
  const sections = Array.from(document.querySelectorAll('.reveal .slides section'));
  for (const s of sections) {
    s.removeAttribute('hidden');
    s.removeAttribute('aria-hidden');
    s.classList.remove('past', 'future');
    s.classList.add('present');
  }
  document.querySelectorAll('.reveal .slides .fragment').forEach(f => f.classList.add('visible'));
  return sections.length;
}
"""
)

# The slide ("h/v") of each element named by an axe target in an exported deck, or "?".
DECK_WHERE = r"""
targets => targets.map(t => {
  const e = document.querySelector(t);
  const sec = e && e.closest('.reveal .slides section:not(.stack)');
  if (!sec) return '?';
  const top = sec.parentElement.closest('.reveal .slides > section') || sec;
  const h = Array.from(document.querySelectorAll('.reveal .slides > section')).indexOf(top);
  const v = top === sec ? 0 : Array.from(top.querySelectorAll(':scope > section')).indexOf(sec);
  return `${h}/${v}`;
})
"""

# The present slide of a deck or slideshow (the innermost present section, not the stack).
PRESENT = ".reveal .slides section.present:not(.stack)"
DECK_SHOW = DECK_SHOW.replace("PRESENT_SELECTOR", repr(PRESENT))

# A page's structure for a screen reader: its language, its headings in order (level, text), and
# the typeset formulas (MathJax 3's mjx-container) that carry no MathML for assistive
# technology (its assistive-mml).
PAGE_A11Y = r"""
() => {
  const headings = Array.from(document.querySelectorAll('h1, h2, h3, h4, h5, h6'))
    .filter(h => !h.closest('aside.notes, mjx-container'))
    .map(h => [Number(h.tagName[1]), h.textContent.replace(/\s+/g, ' ').replace(/[#¶]$/, '').trim().slice(0, 60)]);
  const math = Array.from(document.querySelectorAll('mjx-container'));
  const silent = math.filter(m => !m.querySelector('mjx-assistive-mml math'));
  return {
    lang: document.documentElement.getAttribute('lang'),
    headings,
    math: math.length,
    silent: silent.length,
    silentTex: silent.slice(0, 3).map(m => m.id || m.textContent.slice(0, 40)),
  };
}
"""
