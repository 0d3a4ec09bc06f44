// A fake of web-core's mathsynth-api.js (the contract in WEB-API.md), for developing the page before
// the wasm module exists: the state is the native --report of the preset (fixtures/, made by
// web/tests/make-fixtures.mjs), set() only records the value; the canvas is cleared to a colour.
const load = async (f) => (await fetch('fixtures/' + f)).json();

export async function loadMathsynth() {
    const chapters = await load('chapters.json');
    let current = 'en';
    return {
        chapters: (lang) => chapters[lang ?? current],
        language: (lang) => { current = lang; },
        async open({ canvas, chapter, lang = 'en', preset, set = {} }) {
            const data = { en: await load(chapter + '.en.json'), fr: await load(chapter + '.fr.json') };
            let language = lang, presetName = preset ?? null;
            const d = () => data[language];
            if (presetName && !d().reports[presetName]) throw new Error(`--preset: unknown preset "${presetName}"; allowed: ${d().presets.map((p) => p.name).join(', ')}`);
            const params = { ...(d().reports[presetName ?? d().presets[0].name]).params };
            const listeners = [];
            const gl = canvas.getContext('webgl2');
            const frame = () => { gl.clearColor(0.2, 0.3, 0.4, 1); gl.clear(gl.COLOR_BUFFER_BIT); };
            const notify = () => requestAnimationFrame(() => { frame(); listeners.forEach((cb) => cb(state())); });
            const setOne = (name, text) => {
                const p = d().schema.find((s) => s.name === name);
                if (!p) return `--set: unknown parameter "${name}"; see --list-params`;
                if (p.type === 'float' || p.type === 'int') {
                    const x = Number(text);
                    if (!Number.isFinite(x) || x < p.min || x > p.max) return `--set ${name}=${text}: out of range [${p.min}, ${p.max}]`;
                    params[name] = x;
                } else params[name] = text;
                return '';
            };
            for (const [k, v] of Object.entries(set)) { const e = setOne(k, v); if (e) throw new Error(e); }
            const state = () => {
                const r = d().reports[presetName] ?? d().reports[d().presets[0].name];
                const i = d().presets.findIndex((p) => p.name === presetName);
                return { ...r, params: { ...params }, preset: presetName, language, title: r.panel_text[0], summary: r.panel_text[1],
                         schema: d().schema, presets: d().presets, preset_index: i, overlay: [
                             { shape: 'label', at: [20, 20], text: 'fake overlay', color: [1, 1, 0, 1], size: 16 },
                             { shape: 'circle', at: [60, 60], radius: 10, color: [1, 0, 0, 1], width: 2 }] };
            };
            const usePreset = (name) => {
                if (!d().reports[name]) return `unknown preset "${name}"`;
                presetName = name;
                Object.assign(params, d().reports[name].params);
                notify();
                return '';
            };
            frame();
            setTimeout(notify, 10);
            return {
                state,
                set: (n, t) => { const e = setOne(n, t); notify(); return e; },
                apply: (a) => (a.preset ? usePreset(a.preset) : Object.entries(a.set).map(([k, v]) => setOne(k, v)).find(Boolean) ?? ''),
                preset: usePreset,
                step: (k) => { const ps = d().presets; const i = Math.max(0, ps.findIndex((p) => p.name === presetName));
                               const n = ps[Math.min(Math.max(i + k, 0), Math.min(ps.length, 3) - 1)]; usePreset(n.name); },
                reset: () => usePreset(d().presets[0].name),
                language: (l) => { language = l; notify(); },
                click: () => {}, orbit: () => {}, zoom: () => {},
                resize: (w, h, dpr) => { canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr); notify(); },
                onChange: (cb) => listeners.push(cb),
                close: () => {},
            };
        },
    };
}
