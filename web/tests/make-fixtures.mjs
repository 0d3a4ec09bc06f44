// Fixtures for web/tests/fake/ (developing the page without the wasm module): every chapter's
// presets, schema and --report of each preset, in English and French, from the native programs.
//   node web/tests/make-fixtures.mjs BUILD_BIN_DIR OUT_DIR
import fs from 'node:fs';
import path from 'node:path';
import { nativeReport, nativePresets, nativeSchema } from './native.mjs';

const [bin, out] = process.argv.slice(2);
fs.mkdirSync(out, { recursive: true });
const ids = ['homogeneous', 'transforms', 'projections', 'rotations', 'lighting', 'shading'];
const chapters = { en: [], fr: [] };
for (const id of ids) {
    const exe = path.join(bin, id);
    for (const lang of ['en', 'fr']) {
        const presets = nativePresets(exe, lang);
        const schema = nativeSchema(exe, lang);
        const reports = {};
        for (const p of presets.slice(0, 3)) reports[p.name] = nativeReport(exe, { preset: p.name, lang, dir: out });
        const first = reports[presets[0].name];
        chapters[lang].push({ id, chapter: first.chapter, title: first.panel_text[0].replace(/^\S+\s+/, ''), summary: first.panel_text[1] });
        fs.writeFileSync(path.join(out, `${id}.${lang}.json`), JSON.stringify({ presets, schema, reports }));
    }
}
fs.writeFileSync(path.join(out, 'chapters.json'), JSON.stringify(chapters));
for (const f of fs.readdirSync(out)) if (/-(en|fr)-\.json$/.test(f)) fs.unlinkSync(path.join(out, f));
