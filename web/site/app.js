// A chapter's page: the scene on a WebGL canvas drawn by the wasm module, its overlay on
// a 2D canvas above it, the panel as HTML (panel.js), the keys of docs/using.md, and the state in the
// URL hash (lighting.html#preset=spot&lang=fr&alpha=64), so that a link reopens the same picture like
// --preset spot --lang fr --set alpha=64. The module is reached only through mathsynth-api.js.
import { loadMathsynth } from './mathsynth-api.js';
import { RecordView, ControlsView, valueText, typesetLine } from './panel.js';
import { pageText, pageLanguage, readHash, writeHash } from './page.js';
import { placeLabels } from './labels.js';

const $ = (id) => document.getElementById(id);
const page = { errors: [], firstFrameMs: null, demo: null, ms: null };
window.mathsynthPage = page;  // what web/tests/ reads (the state, the first-frame time)

// The chapter is the page's own name: lighting.html -> "lighting" (a copied site keeps it).
const chapterId = document.body.dataset.chapter || decodeURIComponent(location.pathname.split('/').pop().replace(/\.html?$/, ''));

let changed = {};      // the parameters set by hand since the last preset: NAME -> TEXT, as --set takes them
let hashErrors = [];   // what the link asked for and the module refused, one line each
let lecture = false;   // L: the step's title and caption large over the scene

// A sentence of the course's notation (the step's caption, the chapter's summary) with its mathematics
// typeset (C_f = C_af + C_df + C_sf), set again only when its text changes (draw runs every frame).
function setProse(el, text) {
    if (el.dataset.text === text) return;
    el.dataset.text = text;
    typesetLine(el, text, { prose: true });
}

function showError(lines) {
    const box = $('error');
    box.replaceChildren(...lines.map((l) => Object.assign(document.createElement('div'), { textContent: l })));
    box.hidden = lines.length === 0;
}

function setLanguageUi(lang) {
    document.documentElement.lang = lang;
    for (const el of document.querySelectorAll('[data-text]')) el.textContent = pageText(lang, el.dataset.text);
    for (const el of document.querySelectorAll('[data-title]')) el.title = pageText(lang, el.dataset.title);
    for (const el of document.querySelectorAll('[data-aria]')) el.setAttribute('aria-label', pageText(lang, el.dataset.aria));
    for (const b of document.querySelectorAll('.lang button')) b.setAttribute('aria-pressed', b.dataset.lang === lang ? 'true' : 'false');
    $('home').href = 'index.html#lang=' + lang;
}

// The link: the module's state.link (what reopens this state over the preset, in --set's order:
// a coupled chapter's followers left out, Params::changedSincePreset), else what was set by hand.
function updateHash(state) {
    writeHash({ preset: state.preset ?? '', lang: state.language, ...(state.link ?? changed) });
}

// ---------------------------------------------------------------- drawing the state
const records = new RecordView($('record'));
const controls = new ControlsView($('controls'));

function apply(action) {
    const err = page.demo.apply(action);
    if (action?.preset && !err) changed = {};
    else if (action?.set && !err) Object.assign(changed, action.set);
    showError(err ? [err] : hashErrors);
    updateHash(page.demo.state());
    return err;
}

function onSet(name, text) {
    const err = page.demo.set(name, text);
    if (!err) changed[name] = text;
    updateHash(page.demo.state());
    return err;
}

function drawPresets(state) {
    const sel = $('preset');
    const names = state.language + state.presets.map((p) => p.name + '|' + p.title).join(',');
    if (sel.dataset.names !== names) {
        const none = Object.assign(document.createElement('option'), { value: '', disabled: true, textContent: pageText(state.language, 'no-preset') });
        sel.replaceChildren(none, ...state.presets.map((p, i) => {
            const o = document.createElement('option');
            o.value = p.name;
            o.textContent = `${i + 1}. ${p.title}`;
            return o;
        }));
        sel.dataset.names = names;
    }
    const i = state.preset_index ?? -1;
    sel.value = i >= 0 ? state.presets[i].name : '';
    const p = i >= 0 ? state.presets[i] : null;
    setProse($('caption'), p ? p.caption : '');
    $('prev').disabled = i <= 0;
    $('next').disabled = i >= state.presets.length - 1;
    const lect = $('lecture');
    lect.hidden = !lecture || !p;
    if (p) {
        $('lecture-title').textContent = p.title;
        $('lecture-caption').textContent = p.caption;
        $('lecture-step').textContent = `${i + 1} / ${state.presets.length}`;
    }
}

// The overlay: the labels, text, lines and circles the native program draws over the scene, in
// framebuffer pixels (top-left origin), on a 2D canvas of the framebuffer's size over the WebGL one.
// Labels as common/ui/ui_layer.cpp draws them: the panel font's 16 px times the label's size, in a
// box of black at 150/255 with a margin of 3·size by 1 px, placed by the same rule (labels.js).
const kLabelFontPx = 16;
const kEmPerPixelHeight = 2048 / 2384;
const kLabelBox = 'rgba(0, 0, 0, 0.588)';

function drawOverlay(state) {
    const canvas = $('overlay');
    const [w, h] = state.framebuffer ?? [canvas.width, canvas.height];
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    const g = canvas.getContext('2d');
    g.clearRect(0, 0, w, h);
    const ratio = canvas.clientWidth > 0 ? w / canvas.clientWidth : 1;  // framebuffer pixels per CSS pixel
    const rgba = (c) => (c ? `rgba(${c[0] * 255}, ${c[1] * 255}, ${c[2] * 255}, ${c[3] ?? 1})` : '#fff');
    // ImGui's font size is the font's ascent − descent in pixels (stb_truetype's ScaleForPixelHeight),
    // CSS's the em: DejaVu Sans, the UI font, has ascent − descent = 2384/2048 em.
    const font = (size) =>
        `${kLabelFontPx * (size ?? 1) * ratio * kEmPerPixelHeight}px "DejaVu Sans", "Segoe UI", sans-serif`;
    const shapes = state.overlay ?? [];
    const labels = shapes.filter((s) => s.shape === 'label' && s.at && s.text);
    const boxes = labels.map((l) => {
        g.font = font(l.size);
        const margin = [3 * (l.size ?? 1) * ratio, ratio];
        return { anchor: l.at, size: [g.measureText(l.text).width + 2 * margin[0], kLabelFontPx * (l.size ?? 1) * ratio + 2 * margin[1]],
                 clip: l.clip ?? [0, 0, w, h], priority: l.priority ?? 0, margin };
    });
    const corners = placeLabels(boxes);
    const textBoxes = [], strokeBoxes = [];
    // The scene overlay first (gl/overlay.hpp, in the order queued), the labels over it, as the
    // native UI layer draws them (ui_layer.cpp: drawOverlay, then drawLabels).
    for (const s of shapes) {
        if (s.shape === 'label') continue;
        g.save();
        if (Array.isArray(s.clip)) { g.beginPath(); g.rect(...s.clip); g.clip(); }
        g.strokeStyle = g.fillStyle = rgba(s.color);
        g.lineWidth = (s.width ?? 1) * ratio;
        // as ImGui draws them: a line through pixel centres (its ends + 0.5 UI px), a ring as a
        // polygon of `segments` sides at radius − 0.5 (ImDrawList::AddLine, AddCircle)
        const half = 0.5 * ratio;
        if (s.shape === 'line' && s.from && s.to) {
            g.beginPath(); g.moveTo(s.from[0] + half, s.from[1] + half); g.lineTo(s.to[0] + half, s.to[1] + half); g.stroke();
            const x0 = Math.min(s.from[0], s.to[0]), y0 = Math.min(s.from[1], s.to[1]);
            strokeBoxes.push([x0 - g.lineWidth, y0 - g.lineWidth, Math.abs(s.to[0] - s.from[0]) + 2 * g.lineWidth + 1,
                              Math.abs(s.to[1] - s.from[1]) + 2 * g.lineWidth + 1]);
        } else if (s.shape === 'circle' && s.at) {
            const r = ((s.radius ?? 4) - 0.5) * ratio, n = s.segments > 2 ? s.segments : 0;
            g.beginPath();
            if (n) for (let i = 0; i < n; ++i) g.lineTo(s.at[0] + r * Math.cos(2 * Math.PI * i / n), s.at[1] + r * Math.sin(2 * Math.PI * i / n));
            else g.arc(s.at[0], s.at[1], r, 0, 2 * Math.PI);
            g.closePath();
            if (s.filled) g.fill(); else g.stroke();
            const e = r + g.lineWidth;
            strokeBoxes.push([s.at[0] - e, s.at[1] - e, 2 * e + 1, 2 * e + 1]);
        } else if (s.shape === 'text' && s.at && s.text) {
            textBoxes.push(drawOverlayText(g, s, ratio, rgba, font));
        } else if (s.text) {  // a shape this page does not know: its text, where it says
            g.font = font(1);
            g.textBaseline = 'top';
            g.fillText(s.text, ...(s.at ?? [4, 4]));
        }
        g.restore();
    }
    labels.forEach((l, i) => {
        const b = boxes[i], c = corners[i];
        g.save();
        g.beginPath(); g.rect(...b.clip); g.clip();
        g.fillStyle = kLabelBox;
        g.beginPath(); g.roundRect(c[0], c[1], b.size[0], b.size[1], 3 * (l.size ?? 1) * ratio); g.fill();
        g.font = font(l.size);
        g.textBaseline = 'top';
        g.fillStyle = rgba(l.color);
        g.fillText(l.text, c[0] + b.margin[0], c[1] + b.margin[1]);
        g.restore();
    });
    // the tests' mask: everything the page's 2D canvas draws rather than the module's WebGL: the
    // labels and captions (the browser's font engine), the overlay's lines and rings (its stroker)
    page.labelBoxes = [...boxes.map((b, i) => [corners[i][0], corners[i][1], b.size[0], b.size[1]]), ...textBoxes,
                       ...strokeBoxes];
}

// An overlay text as the native UI layer places it (common/gl/overlay.cpp's placeText, in UI
// pixels = CSS pixels: framebuffer pixels / ratio): aligned on its anchor, offset, `row` lines
// down, kept inside `within` by `margin` (or wrapped at its width), on its box (3·size px beside,
// 1 px above and below). Returns its box in framebuffer pixels.
function drawOverlayText(g, t, ratio, rgba, font) {
    const size = t.size ?? 1, fontPx = kLabelFontPx * size;
    g.font = font(size);
    const within = Array.isArray(t.within) && t.within[2] > 0 ? t.within : null;
    const wrapAt = t.wrap && within ? Math.max(1, within[2] / ratio - 2 * (t.margin ?? 0)) : 0;
    const lines = [];
    for (const para of String(t.text).split('\n')) {
        if (!wrapAt) { lines.push(para); continue; }
        let line = '';
        for (const word of para.split(' ')) {
            const next = line ? line + ' ' + word : word;
            if (line && g.measureText(next).width / ratio > wrapAt) { lines.push(line); line = word; } else line = next;
        }
        lines.push(line);
    }
    const w = Math.ceil(Math.max(...lines.map((l) => g.measureText(l).width)) / ratio), h = fontPx * lines.length;
    let x = t.at[0] / ratio, y = t.at[1] / ratio;
    if (t.align === 'centre') x -= 0.5 * w; else if (t.align === 'right') x -= w;
    x += t.offset?.[0] ?? 0;
    y = (t.valign === 'bottom' ? y - h : y) + (t.offset?.[1] ?? 0) + (t.row ?? 0) * fontPx;
    if (within && !t.wrap) {
        const lo = within[0] / ratio + (t.margin ?? 0), hi = (within[0] + within[2]) / ratio - w - (t.margin ?? 0);
        x = Math.max(Math.min(Math.max(x, lo), hi), lo);
    }
    const box = [(x - 3 * size) * ratio, (y - 1) * ratio, (w + 6 * size) * ratio, (h + 2) * ratio];
    if (Array.isArray(t.box) && t.box[3] > 0) {
        g.fillStyle = rgba(t.box);
        g.beginPath(); g.roundRect(...box, 3 * size * ratio); g.fill();
    }
    g.fillStyle = rgba(t.color);
    g.textBaseline = 'top';
    lines.forEach((l, i) => g.fillText(l, x * ratio, (y + i * fontPx) * ratio));
    return box;
}

function draw(state) {
    $('title').textContent = state.title;
    $('chapter-number').textContent = state.chapter;
    setProse($('summary'), state.summary ?? '');
    document.title = `${state.chapter} ${state.title} — mathsynth`;
    drawPresets(state);
    records.update(state.panel, { lang: state.language, apply });
    // A parameter the native panel draws among the mathematics (a record "param" item, declared
    // hidden from its Parameters section) is a control here like the others.
    const placed = new Set(Object.values(state.panel ?? {}).filter((i) => i.kind === 'param').map((i) => i.param));
    const schema = (state.schema ?? []).map((p) => (placed.has(p.name) ? { ...p, hidden: false } : p));
    controls.update(schema, state.params, { lang: state.language, onSet });
    drawOverlay(state);
    const notices = (state.notices ?? []).map(String);
    const box = $('notices');
    if (box.dataset.text !== notices.join('\n')) {
        box.dataset.text = notices.join('\n');
        box.replaceChildren(...notices.map((n) => Object.assign(document.createElement('p'), { className: 'rec-warning', textContent: n })));
    }
}

// ---------------------------------------------------------------- input: keys, mouse, touch
function step(delta) { showError(hashErrors = []); page.demo.step(delta); changed = {}; updateHash(page.demo.state()); }

function toggleFullscreen() {
    if (document.fullscreenElement) document.exitFullscreen();
    else $('stage').requestFullscreen?.().catch(() => {});
}

function onKey(e) {
    if (e.target.closest?.('input, select, textarea') && !['PageUp', 'PageDown'].includes(e.key)) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const black = !$('black').hidden;
    if (black && !['b', 'B', '.', 'Escape'].includes(e.key)) return;  // a black screen: only B, . and Esc
    switch (e.key) {
        case 'PageDown': step(+1); break;
        case 'PageUp': step(-1); break;
        case 'Home': showError(hashErrors = []); page.demo.reset(); changed = {}; updateHash(page.demo.state()); break;
        case 'l': case 'L': lecture = !lecture; drawPresets(page.demo.state()); break;
        case 'b': case 'B': case '.': $('black').hidden = black; break;
        case 'Escape': $('black').hidden = true; return;
        case 'f': case 'F': toggleFullscreen(); break;
        default: return;
    }
    e.preventDefault();
}

function wireStage() {
    const stage = $('stage');
    const pointers = new Map();
    let moved = 0;
    let pinch = 0;
    stage.addEventListener('pointerdown', (e) => {
        stage.setPointerCapture(e.pointerId);
        pointers.set(e.pointerId, [e.clientX, e.clientY]);
        moved = 0;
        if (pointers.size === 2) { const [a, b] = [...pointers.values()]; pinch = Math.hypot(a[0] - b[0], a[1] - b[1]); }
    });
    stage.addEventListener('pointermove', (e) => {
        const last = pointers.get(e.pointerId);
        if (!last) return;
        const dx = e.clientX - last[0], dy = e.clientY - last[1];
        pointers.set(e.pointerId, [e.clientX, e.clientY]);
        moved += Math.abs(dx) + Math.abs(dy);
        if (pointers.size === 1) { if (moved > 3) page.demo.orbit(dx, dy); return; }
        const [a, b] = [...pointers.values()];
        const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
        if (pinch > 0 && d > 0) page.demo.zoom(pinch / d);
        pinch = d;
    });
    const end = (e) => {
        if (!pointers.has(e.pointerId)) return;
        pointers.delete(e.pointerId);
        if (pointers.size === 0 && moved <= 3) {  // a click, not a drag: the pixel probe
            const r = $('scene').getBoundingClientRect();
            page.demo.click(e.clientX - r.left, e.clientY - r.top);
        } else if (pointers.size === 0) {
            rememberCamera();
        }
    };
    stage.addEventListener('pointerup', end);
    stage.addEventListener('pointercancel', (e) => pointers.delete(e.pointerId));
    stage.addEventListener('wheel', (e) => { e.preventDefault(); page.demo.zoom(Math.exp(e.deltaY * 0.001)); rememberCamera(); }, { passive: false });
    new ResizeObserver(() => {
        const r = $('scene').getBoundingClientRect();
        if (r.width > 0 && r.height > 0) page.demo.resize(Math.round(r.width), Math.round(r.height), window.devicePixelRatio || 1);
    }).observe($('scene'));
}

// The orbit camera is parameters too (camera_yaw, ...): a link keeps the view the student chose.
function rememberCamera() {
    const state = page.demo.state();
    for (const name of Object.keys(state.params)) if (name.startsWith('camera_')) changed[name] = valueText(state.params[name]);
    updateHash(state);
}

// ---------------------------------------------------------------- opening the chapter from the link
async function openFromHash(ms, canvas) {
    const want = readHash();
    const lang = want.lang ?? pageLanguage();
    const { preset, lang: _l, ...set } = want;
    hashErrors = [];
    if (want.lang && !['fr', 'en'].includes(want.lang)) hashErrors.push(pageText(pageLanguage(), 'bad-lang').replace('{1}', want.lang));
    const safeLang = ['fr', 'en'].includes(lang) ? lang : 'en';
    try {
        const demo = await ms.open({ canvas, chapter: chapterId, lang: safeLang, preset: preset || undefined, set });
        if (hashErrors.length === 0) { changed = { ...set }; return demo; }
        demo.close();
    } catch (e) {
        hashErrors.push(String(e.message ?? e));
    }
    // The link asked for something the module refuses: say so (above), and open what it accepts.
    let demo;
    try {
        demo = await ms.open({ canvas, chapter: chapterId, lang: safeLang, preset: preset || undefined });
    } catch {
        demo = await ms.open({ canvas, chapter: chapterId, lang: safeLang });  // a bad chapter throws here: no page
    }
    for (const [name, text] of Object.entries(set)) {
        const err = demo.set(name, text);
        if (err) { if (!hashErrors.includes(err)) hashErrors.push(err); } else changed[name] = text;
    }
    return demo;
}

async function main() {
    setLanguageUi(readHash().lang === 'fr' ? 'fr' : pageLanguage());
    const ms = await loadMathsynth();
    page.ms = ms;
    page.moduleMs = performance.now();  // milliseconds since the navigation started (the time origin)
    const canvas = $('scene');
    const demo = await openFromHash(ms, canvas);
    page.demo = demo;
    showError(hashErrors);
    const first = demo.state();
    setLanguageUi(first.language);
    draw(first);
    updateHash(first);
    demo.onChange((state) => {
        if (page.firstFrameMs === null) page.firstFrameMs = performance.now();
        draw(state);
    });
    wireStage();
    $('prev').addEventListener('click', () => step(-1));
    $('next').addEventListener('click', () => step(+1));
    $('reset').addEventListener('click', () => onKey({ key: 'Home', target: document.body, preventDefault() {} }));
    $('preset').addEventListener('change', (e) => apply({ preset: e.target.value }));
    $('fullscreen').addEventListener('click', toggleFullscreen);
    $('lecture-toggle').addEventListener('click', () => { lecture = !lecture; drawPresets(demo.state()); });
    for (const b of document.querySelectorAll('.lang button')) {
        b.addEventListener('click', () => {
            demo.language(b.dataset.lang);
            const s = demo.state();
            setLanguageUi(s.language);
            draw(s);
            updateHash(s);
        });
    }
    document.addEventListener('keydown', onKey);
    window.addEventListener('hashchange', () => {  // a link pasted into the same page
        location.reload();
    });
    page.ready = true;
    // open() draws the first frame before it returns: the next animation frame has it on screen
    requestAnimationFrame(() => { if (page.firstFrameMs === null) page.firstFrameMs = performance.now(); });
}

main().catch((e) => {
    const line = String(e?.message ?? e).split('\n')[0];
    showError([line]);
    page.failed = line;
    console.error(line, e && e.stack);
});
