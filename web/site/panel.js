// The panel as a web page: state().panel (the framework's panel record, common/app/record.hpp)
// drawn as HTML with the mathematics typeset by KaTeX, and state().schema (what --list-params prints)
// as HTML controls. Items are redrawn only when their record entry changed, so that an animation
// does not typeset the whole panel every frame.
import { toTex, toSegments, matrixTex, formatNumber } from './tex.js';
import { pageText } from './page.js';

// KaTeX's minified build, loaded by the page before its modules (katex/katex.min.js: half the size
// of its ES module build).
const katex = globalThis.katex;

/** Typesets `tex` into `el`; on a KaTeX error the line is shown as it came (never a red box). */
export function typeset(el, tex, fallback) {
    try {
        katex.render(tex, el, { throwOnError: true, strict: 'ignore', output: 'html' });
    } catch {
        el.textContent = fallback;
    }
}

/**
 * A line of the course's notation into `el`: its words as text (they wrap as text does), each piece of
 * mathematics typeset inline; a line KaTeX refuses is shown as it came. `prose` (a note, a warning): a
 * sentence in which only the pieces that are mathematics (C_af + C_df, n • d ≤ 0) are typeset.
 */
export function typesetLine(el, line, { prose = false } = {}) {
    try {
        const nodes = toSegments(line, { prose }).map((seg) => {
            if (seg.text !== undefined) return document.createTextNode(seg.text);
            const span = document.createElement('span');
            span.className = 'math';
            katex.render(seg.tex, span, { throwOnError: true, strict: 'ignore', output: 'html' });
            return span;
        });
        el.replaceChildren(...nodes);
    } catch {
        el.textContent = line;
    }
}

const h = (tag, cls, text) => {
    const el = document.createElement(tag);
    if (cls) el.className = cls;
    if (text !== undefined) el.textContent = text;
    return el;
};

const cssColor = (c, alpha = 1) =>
    `rgba(${Math.round(c[0] * 255)}, ${Math.round(c[1] * 255)}, ${Math.round(c[2] * 255)}, ${c.length > 3 ? c[3] : alpha})`;

// A vector as a column, a matrix as its rows: "name = [ ... ]" with the numbers in the state's language.
function numbersTex(item, rows, lang) {
    const name = item.text ? toTex(item.text) + ' = ' : '';
    return name + matrixTex(rows, { lang, decimals: item.decimals ?? 2, highlight: item.highlight ?? 0 });
}

function plotSvg(item) {
    const ns = 'http://www.w3.org/2000/svg';
    const W = 320, H = 120;
    const svg = document.createElementNS(ns, 'svg');
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    svg.setAttribute('class', 'plot');
    svg.setAttribute('role', 'img');
    svg.setAttribute('aria-label', item.text);
    const [y0, y1] = item.y_range ?? [item.y_min ?? 0, item.y_max ?? 1];
    const y = (v) => H - 4 - ((v - y0) / ((y1 - y0) || 1)) * (H - 8);
    const frame = document.createElementNS(ns, 'rect');
    Object.entries({ x: 0, y: 0, width: W, height: H, class: 'plot-frame' }).forEach(([k, v]) => frame.setAttribute(k, v));
    svg.append(frame);
    (item.series ?? []).forEach((s, i) => {
        if (!s.length) return;
        const line = document.createElementNS(ns, 'polyline');
        line.setAttribute('points', s.map((v, k) => `${(k / Math.max(1, s.length - 1)) * W},${y(v)}`).join(' '));
        line.setAttribute('fill', 'none');
        line.setAttribute('stroke-width', '2');
        line.setAttribute('stroke', item.colors?.[i] ? cssColor(item.colors[i]) : 'currentColor');
        svg.append(line);
    });
    if (typeof item.t === 'number') {  // where the animation is: t in [0, 1]
        const m = document.createElementNS(ns, 'line');
        Object.entries({ x1: item.t * W, x2: item.t * W, y1: 0, y2: H, class: 'plot-t' }).forEach(([k, v]) => m.setAttribute(k, v));
        svg.append(m);
    }
    return svg;
}

/** One record item as an element; `apply` runs a record action (a button, a table cell). */
export function renderItem(item, { lang, apply }) {
    const kind = item.kind;
    if (kind === 'param') return h('span', 'rec-param', '');  // its control is with the parameters (app.js)
    if (kind === 'heading') return h('h3', 'rec-heading', item.text);
    if (kind === 'note' || kind === 'warning') {
        const el = h('p', 'rec-' + kind);
        typesetLine(el, item.text ?? '', { prose: true });
        return el;
    }
    if (kind === 'formula') {
        const el = h('div', 'rec-formula');
        typesetLine(el, item.text);
        return el;
    }
    if (kind === 'vector' && Array.isArray(item.value)) {
        const el = h('div', 'rec-formula rec-vector');
        typeset(el, numbersTex(item, item.value.map((x) => [x]), lang), item.text + ' = ' + item.value.join(', '));
        return el;
    }
    if (kind === 'matrix' && Array.isArray(item.value)) {
        const el = h('div', 'rec-formula rec-matrix');
        typeset(el, numbersTex(item, item.value, lang), item.text);
        return el;
    }
    if (kind === 'symbolic_matrix' && Array.isArray(item.cells)) {
        const el = h('div', 'rec-formula rec-matrix');
        const name = item.text ? toTex(item.text) + ' = ' : '';
        typeset(el, name + matrixTex(item.cells, { lang }), item.text);
        return el;
    }
    if (kind === 'plot') {
        const el = h('figure', 'rec-plot');
        el.append(plotSvg(item), h('figcaption', '', item.text));
        return el;
    }
    if (kind === 'readout') {
        const el = h('div', 'rec-readout');
        for (const line of String(item.text).split('\n')) {
            if (line.startsWith('! ')) {
                const w = h('p', 'rec-warning');
                typesetLine(w, line.slice(2), { prose: true });
                el.append(w);
                continue;
            }
            const p = h('div', 'rec-formula');
            typesetLine(p, line);
            el.append(p);
        }
        return el;
    }
    if (kind === 'buttons' && Array.isArray(item.buttons)) {
        const el = h('div', 'rec-buttons');
        if (item.text) el.append(h('span', 'rec-label', item.text));
        for (const b of item.buttons) {
            // style: small | normal | up | down (record.hpp's ButtonStyle); up and down are arrows
            const arrow = { up: '▲', down: '▼' }[b.style];
            const button = h('button', `rec-button style-${b.style ?? 'normal'}`, b.label || arrow || '');  // the label says it; an arrow only when it is empty
            if (arrow && !b.label) button.setAttribute('aria-label', b.style);
            button.disabled = b.enabled === false;
            button.addEventListener('click', () => apply(b.action));
            el.append(button);
        }
        return el;
    }
    if (kind === 'table' && Array.isArray(item.rows)) {
        const table = h('table', 'rec-table');
        if (item.text) table.append(h('caption', '', item.text));
        if (item.columns?.length) {
            const tr = h('tr');
            tr.append(h('th', '', ''));
            for (const c of item.columns) tr.append(h('th', '', c));
            table.appendChild(h('thead')).append(tr);
        }
        const body = table.appendChild(h('tbody'));
        for (const row of item.rows) {
            const tr = body.appendChild(h('tr'));
            tr.append(h('th', '', row.label ?? ''));
            for (const cell of row.cells ?? []) {
                const td = tr.appendChild(h('td', cell.active ? 'active' : ''));
                if (cell.note) td.title = cell.note;
                if (cell.action) {
                    const b = td.appendChild(h('button', 'rec-cell', cell.text));
                    b.addEventListener('click', () => apply(cell.action));
                } else {
                    td.textContent = cell.text;
                }
            }
        }
        return table;
    }
    return h('p', 'rec-text', item.text ?? '');  // a kind this page does not know: its text
}

/** The record's items in a container, each redrawn only when its entry changed. */
export class RecordView {
    constructor(root) {
        this.root = root;
        this.items = new Map();  // key -> {json, el}
        this.lang = '';
    }

    update(panel, { lang, apply }) {
        const keys = Object.keys(panel ?? {});
        const relayout = lang !== this.lang || keys.length !== this.items.size || keys.some((k) => !this.items.has(k));
        if (lang !== this.lang) this.items.clear();
        this.lang = lang;
        const seen = new Set();
        keys.forEach((key) => {
            const item = panel[key];
            const json = JSON.stringify(item);
            const old = this.items.get(key);
            seen.add(key);
            if (old && old.json === json) return;
            const el = renderItem(item, { lang, apply });
            el.dataset.key = key;
            if (old) old.el.replaceWith(el);
            this.items.set(key, { json, el });
        });
        for (const key of [...this.items.keys()]) if (!seen.has(key)) this.items.delete(key);
        if (relayout) this.root.replaceChildren(...keys.map((k) => this.items.get(k).el));
    }
}

// A parameter's value as --set NAME=TEXT takes it.
export function valueText(v) {
    if (Array.isArray(v)) return v.map(valueText).join(',');
    if (typeof v === 'boolean') return v ? 'true' : 'false';
    return String(v);
}

const toHex = (rgb) => '#' + rgb.slice(0, 3).map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('');
const fromHex = (hex) => [1, 3, 5].map((i) => +(parseInt(hex.slice(i, i + 2), 16) / 255).toFixed(3));

/**
 * The parameters as HTML controls, one row each: range + number for float/int (with the range and the
 * unit), colour for color, select for enum, checkbox for bool, three (four) numbers for vec3 (vec4).
 * `onSet(name, text)` returns '' or the module's one-line error, shown under the control.
 */
export class ControlsView {
    constructor(root) { this.root = root; this.rows = new Map(); this.signature = ''; }

    update(schema, params, { lang, onSet }) {
        const signature = lang + '|' + schema.map((p) => p.name + ':' + p.type + (p.hidden ? ':h' : '')).join(',');
        if (signature !== this.signature) this.build(schema, lang, onSet);
        for (const p of schema) {
            const row = this.rows.get(p.name);
            if (row && !row.contains(document.activeElement) && !row.dragging) row.setValue(params?.[p.name]);
        }
    }

    build(schema, lang, onSet) {
        this.signature = lang + '|' + schema.map((p) => p.name + ':' + p.type + (p.hidden ? ':h' : '')).join(',');
        this.rows.clear();
        const list = [];
        let group = null;
        for (const p of schema) {
            if (p.hidden) continue;  // set by the scene itself (the orbit camera, the probe's pixel)
            if ((p.group ?? '') !== (group?.name ?? '')) {  // the schema's groups ("A", "light 1"...) as fieldsets
                group = p.group ? { name: p.group, el: h('fieldset', 'param-group') } : null;
                if (group) { group.el.append(h('legend', '', p.group)); list.push(group.el); }
            }
            const row = h('div', 'param');
            row.dataset.param = p.name;
            const id = 'param-' + p.name;
            const label = h('label', 'param-label', p.label || p.name);
            label.htmlFor = id;
            if (p.description) label.title = p.description;
            const err = h('div', 'param-error');
            err.setAttribute('role', 'alert');
            const send = (text) => {
                const e = onSet(p.name, text);
                err.textContent = e || '';
                row.classList.toggle('invalid', !!e);
            };
            const refuse = (message) => {  // what was typed is no number: the module is not asked
                err.textContent = message;
                row.classList.add('invalid');
            };
            const unit = p.unit ? h('span', 'param-unit', p.unit) : null;
            const input = h('div', 'param-input');
            let setValue = () => {};
            if (p.type === 'float' || p.type === 'int') {
                const range = h('input');
                range.type = 'range';
                if (typeof p.min === 'number') range.min = p.min;
                if (typeof p.max === 'number') range.max = p.max;
                range.step = p.step > 0 ? p.step : (p.type === 'int' ? 1 : 'any');
                if (p.type === 'float' && !(p.step > 0) && typeof p.min === 'number' && typeof p.max === 'number') range.step = (p.max - p.min) / 1000;
                const num = numberField(p, lang, id, p.label || p.name, (text) => { range.value = text; send(text); }, refuse);
                range.setAttribute('aria-label', p.label || p.name);
                range.addEventListener('input', () => { num.value = decimalText(+range.value, lang); send(range.value); });
                range.addEventListener('pointerdown', () => { row.dragging = true; });
                range.addEventListener('pointerup', () => { row.dragging = false; });
                input.append(range, num);
                if (unit) input.append(unit);
                if (typeof p.min === 'number' && typeof p.max === 'number')
                    input.append(h('span', 'param-range', rangeText(p, lang)));
                setValue = (v) => { if (typeof v === 'number') { range.value = v; num.value = decimalText(v, lang); } };
            } else if (p.type === 'bool') {
                const box = h('input');
                box.type = 'checkbox';
                box.id = id;
                box.addEventListener('change', () => send(box.checked ? 'true' : 'false'));
                input.append(box);
                setValue = (v) => { box.checked = !!v; };
            } else if (p.type === 'enum' && Array.isArray(p.choices)) {
                const sel = h('select');
                sel.id = id;
                p.choices.forEach((c, i) => {  // the value as --set takes it, shown by its translated label
                    const o = h('option', '', p.choice_labels?.[i] || c);
                    o.value = c;
                    sel.append(o);
                });
                sel.addEventListener('change', () => send(sel.value));
                input.append(sel);
                setValue = (v) => { if (v !== undefined) sel.value = v; };
            } else if (p.type === 'color') {
                const col = h('input');
                col.type = 'color';
                col.id = id;
                col.addEventListener('input', () => send(fromHex(col.value).join(',')));
                input.append(col);
                setValue = (v) => { if (Array.isArray(v)) col.value = toHex(v); };
            } else if (p.type === 'vec3' || p.type === 'vec4') {
                const n = p.type === 'vec3' ? 3 : 4;
                const boxes = [];
                // a component's text is checked by numberField; the vector goes as --set takes it (1.8,1.5,2.2)
                const sendAll = () => {
                    const xs = boxes.map((b) => parseDecimal(b.value, lang));
                    if (xs.every(Number.isFinite)) send(xs.map(String).join(','));
                };
                for (let i = 0; i < n; ++i) {
                    const name = (p.label || p.name) + ' ' + 'xyzw'[i];
                    boxes.push(numberField({ ...p, step: 0 }, lang, i === 0 ? id : '', name, sendAll, refuse));
                }
                input.append(...boxes);
                if (unit) input.append(unit);
                setValue = (v) => { if (Array.isArray(v)) boxes.forEach((b, i) => { b.value = decimalText(v[i], lang); }); };
            } else {
                const t = h('input');
                t.type = 'text';
                t.id = id;
                t.addEventListener('change', () => send(t.value));
                input.append(t);
                setValue = (v) => { if (v !== undefined) t.value = valueText(v); };
            }
            row.setValue = setValue;
            row.append(label, input, err);
            // the description repeats the label first ("alpha — α, the shininess"): its rest only
            const about = String(p.description ?? '').startsWith((p.label || p.name) + ' — ') ? p.description.slice((p.label || p.name).length + 3) : p.description;
            if (about && about !== (p.label || p.name)) row.append(h('div', 'param-description', about));
            this.rows.set(p.name, row);
            if (group) group.el.append(row); else list.push(row);
        }
        this.root.replaceChildren(...list);
    }
}

// ---------------------------------------------------------------- numbers as the language writes them
// A number field is a text field of our own, not <input type=number>: that one writes and reads numbers
// in the browser's locale, not the page's language (a French page in an English browser showed 1.8 and
// refused 1,8). French writes the decimal comma and reads 1,8 or 1.8; English writes and reads the point
// (a comma there is refused: 1,000 is not 1).

/** A number as the page shows it in `lang`: the shortest text that reads back the same, a comma in French. */
export function decimalText(x, lang) {
    if (typeof x !== 'number' || !Number.isFinite(x)) return x === undefined || x === null ? '' : String(x);
    const t = String(Object.is(x, -0) ? 0 : x);
    return lang === 'fr' ? t.replace('.', ',') : t;
}

/** What a student typed, as a number (NaN when it is not one): spaces left out, − as -, 1,8 in French. */
export function parseDecimal(text, lang) {
    let t = String(text).replace(/[\s\u00a0\u202f]/g, '').replace(/[−–]/g, '-');
    if (lang === 'fr') {
        if (t.includes(',') && t.includes('.')) return NaN;  // 1.000,5 or 1,000.5: not a decimal number
        t = t.replace(',', '.');
    }
    return /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t) ? Number(t) : NaN;
}

/** A range's ends in the language: [0,5 ; 100] in French, [0.5, 100] in English. */
export function rangeText(p, lang) {
    return lang === 'fr' ? `[${decimalText(p.min, lang)} ; ${decimalText(p.max, lang)}]` : `[${decimalText(p.min, lang)}, ${decimalText(p.max, lang)}]`;
}

// The step of the arrow keys: the parameter's own, 1 for an integer, else a round hundredth of its range.
function arrowStep(p) {
    if (p.step > 0) return p.step;
    if (p.type === 'int') return 1;
    if (typeof p.min === 'number' && typeof p.max === 'number' && p.max > p.min) return 10 ** Math.floor(Math.log10((p.max - p.min) / 100));
    return 0.1;
}

/**
 * A number field: a text input (inputmode decimal for a phone's number keys; text where the range has
 * negatives, a phone's decimal keys having no minus sign) showing `lang`'s numbers. On change it parses
 * what was typed and calls `send(text)` with the number as --set reads it (the module refuses a value
 * out of range, with its message); text that is no number calls `refuse(message)`. ArrowUp / ArrowDown
 * step the value (Shift: ten steps), kept inside the range, as <input type=number> did.
 */
function numberField(p, lang, id, name, send, refuse) {
    const el = h('input', 'param-number');
    el.type = 'text';
    if (id) el.id = id;
    el.setAttribute('inputmode', typeof p.min === 'number' && p.min < 0 ? 'text' : (p.type === 'int' ? 'numeric' : 'decimal'));
    el.setAttribute('autocomplete', 'off');
    el.setAttribute('spellcheck', 'false');
    el.setAttribute('aria-label', name);
    const commit = () => {
        const x = parseDecimal(el.value, lang);
        if (!Number.isFinite(x)) {
            const allowed = typeof p.min === 'number' && typeof p.max === 'number' ? rangeText(p, lang) : pageText(lang, 'a-number');
            refuse(pageText(lang, 'not-a-number').replace('{1}', name).replace('{2}', el.value.trim()).replace('{3}', allowed));
            return;
        }
        send(String(x));
    };
    el.addEventListener('change', commit);  // on Enter too, and when the field loses the focus
    el.addEventListener('keydown', (e) => {
        if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
        e.preventDefault();
        const step = arrowStep(p) * (e.shiftKey ? 10 : 1);
        let x = parseDecimal(el.value, lang);
        if (!Number.isFinite(x)) x = typeof p.min === 'number' ? p.min : 0;
        x += e.key === 'ArrowUp' ? step : -step;
        if (typeof p.min === 'number') x = Math.max(p.min, x);
        if (typeof p.max === 'number') x = Math.min(p.max, x);
        const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));  // 0.1 -> 1 decimal: no 0.30000000000000004
        el.value = decimalText(+x.toFixed(decimals), lang);
        commit();
    });
    return el;
}

export { formatNumber };
