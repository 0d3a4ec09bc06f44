// The browser edition in a real browser: Debian's headless chromium (WebGL 2 through
// SwiftShader) through every chapter the module lists: it loads, its first frame is a picture, a
// preset step and a slider change change the state, the French panel is French with decimal commas,
// the URL reopens the same state, a bad link says what is wrong, the canvas matches the native golden
// of the same preset (the browser rule below), state().values equal native --report's, and no
// console error. Screenshots at 1280x720 and 390x844, in French and English, go to MATHSYNTH_WEB_OUT.
//
//   MATHSYNTH_SITE=build-web/site MATHSYNTH_BIN=build/bin MATHSYNTH_WEB_OUT=DIR node --test web/tests/
// (./run web-tests sets them); without MATHSYNTH_SITE this file skips (the node-only tests still run).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';
import { launch, newPage } from './browser.mjs';
import { nativeReport, nativePresets } from './native.mjs';
import { compareRgba, kBrowserRule } from './compare.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const site = process.env.MATHSYNTH_SITE;
const bin = process.env.MATHSYNTH_BIN ?? path.join(root, 'build/bin');
const out = process.env.MATHSYNTH_WEB_OUT ?? fs.mkdtempSync(path.join(os.tmpdir(), 'mathsynth-web-'));
const skip = site ? false : 'MATHSYNTH_SITE is not set (./run web-tests sets it)';

let server, url, browser, chapters = [];
const summary = [];  // one line per chapter: first frame, golden figures, values
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'mathsynth-native-'));

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const state = (page) => page.evaluate(() => {
    const s = window.mathsynthPage.demo.state();
    return JSON.parse(JSON.stringify(s));
});

async function open(address, size = {}) {
    const { page, errors } = await newPage(browser, size);
    await page.goto(url + address, { waitUntil: 'load', timeout: 60000 });
    await page.waitForFunction(() => window.mathsynthPage && (window.mathsynthPage.ready || window.mathsynthPage.failed),
                               { timeout: 90000 });
    const failed = await page.evaluate(() => window.mathsynthPage.failed ?? null);
    assert.equal(failed, null, `${address}: the page failed: ${failed}`);
    return { page, errors };
}

// A picture's RGBA pixels, decoded by the browser itself (no PNG library): PNG bytes in, pixels out.
async function decodePng(page, base64) {
    return page.evaluate(async (b64) => {
        const img = new Image();
        img.src = 'data:image/png;base64,' + b64;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width; c.height = img.height;
        const g = c.getContext('2d', { willReadFrequently: true });
        g.drawImage(img, 0, 0);
        return { width: img.width, height: img.height, data: Array.from(g.getImageData(0, 0, img.width, img.height).data) };
    }, base64);
}

// The part of a picture (x, y from the top-left), as RGBA.
function crop(img, x, y, w, h) {
    const outPx = new Uint8ClampedArray(w * h * 4);
    for (let r = 0; r < h; ++r) outPx.set(img.data.slice(((y + r) * img.width + x) * 4, ((y + r) * img.width + x + w) * 4), r * w * 4);
    return outPx;
}

async function savePng(page, rgba, w, h, file, gain = 1, other = null) {
    const b64 = await page.evaluate((px, w, h, gain, other) => {
        const c = document.createElement('canvas');
        c.width = w; c.height = h;
        const d = new ImageData(w, h);
        for (let i = 0; i < px.length; ++i) d.data[i] = other ? ((i & 3) === 3 ? 255 : Math.min(255, Math.abs(px[i] - other[i]) * gain)) : px[i];
        c.getContext('2d').putImageData(d, 0, 0);
        return c.toDataURL('image/png').split(',')[1];
    }, Array.from(rgba), w, h, gain, other ? Array.from(other) : null);
    fs.writeFileSync(file, Buffer.from(b64, 'base64'));
}

// Values equal as --report writes them: strings and booleans exactly, numbers to float precision
// (the wasm build computes in the same float32 as native, printed through the same JSON writer).
function differences(a, b, where = 'values', outList = []) {
    if (typeof a === 'number' && typeof b === 'number') {
        if (Math.abs(a - b) > 1e-5 * Math.max(1, Math.abs(b))) outList.push(`${where}: browser ${a}, native ${b}`);
    } else if (Array.isArray(a) && Array.isArray(b)) {
        if (a.length !== b.length) outList.push(`${where}: browser ${a.length} entries, native ${b.length}`);
        else a.forEach((x, i) => differences(x, b[i], `${where}[${i}]`, outList));
    } else if (a && b && typeof a === 'object' && typeof b === 'object') {
        for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
            if (!(k in a)) outList.push(`${where}.${k}: missing in the browser`);
            else if (!(k in b)) outList.push(`${where}.${k}: not in native --report`);
            else differences(a[k], b[k], `${where}.${k}`, outList);
        }
    } else if (a !== b) outList.push(`${where}: browser ${JSON.stringify(a)}, native ${JSON.stringify(b)}`);
    return outList;
}

function goldenDir(id) {
    const base = path.join(root, 'tests/golden');
    const dir = fs.readdirSync(base).find((d) => d.replace(/^\d+_/, '') === id);
    return dir ? path.join(base, dir) : null;
}

before(async () => {
    if (skip) return;
    fs.mkdirSync(out, { recursive: true });
    ({ server, url } = await serve(site));
    browser = await launch();
    const { page, errors } = await open('index.html#lang=en');
    chapters = await page.evaluate(() => window.mathsynthPage.chapters);
    await page.screenshot({ path: path.join(out, 'index-en-1280x720.png') });
    assert.deepEqual(errors, [], 'the chooser: console errors');
    await page.close();
});

after(async () => {
    if (skip) return;
    await browser?.close();
    server?.close();
    fs.writeFileSync(path.join(out, 'summary.txt'), summary.join('\n') + '\n');
    console.log('# ' + summary.join('\n# '));
    console.log('# screenshots and figures: ' + out);
});

// The site ships a page for each chapter the module has and for no other (a chapter left out of the
// module, cmake/Web.cmake, has no page to open), and no stale preloaded data (it is in the wasm).
test('the site holds the pages of the module\'s chapters only', { skip }, () => {
    const ids = chapters.map((c) => c.id);
    assert.deepEqual(JSON.parse(fs.readFileSync(path.join(site, 'chapters.json'), 'utf8')), ids, 'chapters.json');
    const pages = fs.readdirSync(site).filter((f) => f.endsWith('.html')).sort();
    assert.deepEqual(pages, ['index.html', ...ids.map((id) => id + '.html')].sort());
    assert.ok(!fs.existsSync(path.join(site, 'mathsynth.data')), 'mathsynth.data: the data are embedded in the wasm');
});

test('the chooser lists the chapters the module has, in French and English', { skip }, async () => {
    assert.ok(chapters.length >= 1, 'the module lists no chapter');
    for (const lang of ['fr', 'en']) {
        for (const [w, h] of [[1280, 720], [390, 844]]) {
            const { page, errors } = await open(`index.html#lang=${lang}`, { width: w, height: h });
            const cards = await page.$$eval('.card', (els) => els.map((e) => [e.dataset.chapter, e.querySelector('.title').textContent]));
            assert.deepEqual(cards.map((c) => c[0]), chapters.map((c) => c.id));
            await page.screenshot({ path: path.join(out, `index-${lang}-${w}x${h}.png`) });
            assert.deepEqual(errors, []);
            await page.close();
        }
    }
});

// Every chapter the module lists: one subtest each (registered when the list is known).
test('every chapter in the browser', { skip, timeout: 1800000 }, async (t) => {
    const only = process.env.MATHSYNTH_WEB_CHAPTERS?.split(',');  // MATHSYNTH_WEB_CHAPTERS=lighting,shading: those only
    for (const { id } of chapters.filter((c) => !only || only.includes(c.id))) {
        await t.test(id, async () => {
            const exe = path.join(bin, id);
            const line = [id];
            const allErrors = [];

            // -- loads, first frame (a picture, not one colour), in English at 1280x720
            const { page, errors } = await open(`${id}.html#lang=en`);
            await page.waitForFunction(() => window.mathsynthPage.firstFrameMs !== null, { timeout: 60000 });
            const [firstMs, moduleMs] = await page.evaluate(() => [window.mathsynthPage.firstFrameMs, window.mathsynthPage.moduleMs]);
            line.push(`first frame ${Math.round(firstMs)} ms after navigation (module loaded at ${Math.round(moduleMs)} ms)`);
            const shot = await decodePng(page, await (await page.$('#scene')).screenshot({ encoding: 'base64' }));
            const colours = new Set();
            for (let i = 0; i < shot.data.length && colours.size < 3; i += 4 * 7) colours.add(shot.data.slice(i, i + 3).join());
            assert.ok(colours.size > 1, `${id}: the first frame is one colour (${[...colours]})`);
            await page.screenshot({ path: path.join(out, `${id}-en-1280x720.png`) });

            // -- a preset step (PageDown), then a slider
            const s0 = await state(page);
            assert.ok(s0.presets.length >= 2, `${id}: fewer than two presets`);
            // A step animates as in a native window (app/transitions.hpp, 0.6 s): the checks wait for
            // its end (state().stepping false), where the values are exactly --preset's.
            await page.evaluate(() => {
                window.stepFrames = 0;
                window.mathsynthPage.demo.onChange((st) => { if (st.stepping) ++window.stepFrames; });
            });
            await page.focus('#scene');
            await page.keyboard.press('PageDown');
            await page.waitForFunction((i) => {
                const st = window.mathsynthPage.demo.state();
                return st.preset_index > i && !st.stepping;
            }, { timeout: 10000 }, s0.preset_index);
            const s1 = await state(page);
            assert.equal(s1.preset, s0.presets[s1.preset_index].name);
            const moved = s1.schema.filter((p) => ['float', 'vec3', 'vec4', 'color'].includes(p.type) &&
                                                  JSON.stringify(s0.params[p.name]) !== JSON.stringify(s1.params[p.name]));
            const stepFrames = await page.evaluate(() => window.stepFrames);
            if (moved.length > 0) {
                assert.ok(stepFrames >= 2, `${id}: the step to ${s1.preset} changed ${moved[0].name} in ${stepFrames} frames (not animated)`);
            }
            line.push(`step to ${s1.preset}: ${moved.length} values animated over ${stepFrames} frames`);
            const stepped = nativeReport(exe, { preset: s1.preset, dir: tmp });
            assert.deepEqual(differences(s1.params, stepped.params, 'params'), [], `${id}: the step did not end in --preset ${s1.preset}`);
            assert.match(await page.evaluate(() => location.hash), new RegExp(`preset=${s1.preset}(&|$)`));
            // L: the step's title and caption large over the scene; B: a black screen, and back
            await page.keyboard.press('l');
            const lectureText = await page.$eval('#lecture', (e) => (e.hidden ? '' : e.textContent));
            assert.ok(lectureText.includes(s1.presets[s1.preset_index].caption), `${id}: L shows « ${lectureText} »`);
            await page.screenshot({ path: path.join(out, `${id}-lecture-en-1280x720.png`) });
            await page.keyboard.press('l');
            await page.keyboard.press('b');
            assert.equal(await page.$eval('#black', (e) => e.hidden), false, `${id}: B did not blank the scene`);
            await page.keyboard.press('PageDown');  // ignored while black, as natively
            assert.equal((await state(page)).preset_index, s1.preset_index);
            await page.keyboard.press('b');
            assert.equal(await page.$eval('#black', (e) => e.hidden), true);
            // shown: not hidden, or placed among the mathematics by a record "param" item (rotations)
            const placed = new Set(Object.values(s1.panel ?? {}).filter((i) => i.kind === 'param').map((i) => i.param));
            const slider = s1.schema.find((p) => (p.type === 'float' || p.type === 'int') && p.max > p.min &&
                                               (!p.hidden || placed.has(p.name)) && !p.name.startsWith('camera_'));
            assert.ok(slider, `${id}: no float or int parameter`);
            const target = slider.type === 'int' ? Math.round((slider.min + slider.max) / 2) : +(slider.min + 0.37 * (slider.max - slider.min)).toPrecision(4);
            await page.evaluate((name, v) => {
                const r = document.querySelector(`[data-param="${name}"] input[type="range"]`);
                r.value = String(v);
                r.dispatchEvent(new Event('input', { bubbles: true }));
            }, slider.name, target);
            const s2 = await state(page);
            assert.ok(Math.abs(s2.params[slider.name] - target) <= (slider.step ?? 1e-3), `${id}: ${slider.name} is ${s2.params[slider.name]}, the slider said ${target}`);
            assert.notDeepEqual(s2.params, s1.params);
            const link = page.url();
            assert.ok(link.includes(`${slider.name}=`), `${id}: the link ${link} lacks ${slider.name}`);

            // -- the URL round trip: the link opens the same preset and parameters
            const again = await open(link.slice(url.length));
            const s3 = await state(again.page);
            assert.equal(s3.preset, s2.preset);
            assert.deepEqual(s3.params, s2.params, `${id}: ${link} reopened other parameters`);
            allErrors.push(...again.errors);
            await again.page.close();

            // -- the French panel: the native French panel's heading, decimal commas
            await page.click('.lang button[data-lang="fr"]');
            await page.waitForFunction(() => window.mathsynthPage.demo.state().language === 'fr', { timeout: 10000 });
            await sleep(300);
            // the same state natively: the preset and the link's assignments (a coupled chapter's
            // edited representation moves the "edited" mark between headings)
            const fr = nativeReport(exe, { preset: s2.preset, lang: 'fr', set: s2.link ?? {}, dir: tmp });
            // a heading of the French record, or (a chapter whose panel is not a record yet) the step's caption
            const heading = Object.values(fr.panel ?? {}).find((i) => i.kind === 'heading')?.text ??
                            nativePresets(exe, 'fr').find((p) => p.name === s2.preset)?.caption;
            const text = await page.$eval('main', (e) => e.textContent);
            assert.ok(heading && text.includes(heading), `${id}: the French panel lacks « ${heading} »`);
            assert.match(text, /\d,\d/, `${id}: no decimal comma in the French panel`);
            assert.match(page.url(), /lang=fr/);
            await page.screenshot({ path: path.join(out, `${id}-fr-1280x720.png`) });
            allErrors.push(...errors);
            await page.close();

            // -- a phone in portrait, both languages
            for (const lang of ['fr', 'en']) {
                const phone = await open(`${id}.html#lang=${lang}`, { width: 390, height: 844 });
                await sleep(300);
                const wide = await phone.page.evaluate(() => document.documentElement.scrollWidth);
                assert.ok(wide <= 392, `${id}: the page is ${wide} px wide on a 390 px phone`);
                await phone.page.screenshot({ path: path.join(out, `${id}-${lang}-390x844.png`) });
                allErrors.push(...phone.errors);
                await phone.page.close();
            }

            // -- a bad link says what is wrong, in one line, on the page
            for (const [hash, word] of [['preset=no-such-preset', 'no-such-preset'], ['no_such_param=1', 'no_such_param']]) {
                const bad = await open(`${id}.html#${hash}&lang=en`);
                const shown = await bad.page.$eval('#error', (e) => (e.hidden ? '' : e.textContent));
                assert.ok(shown.includes(word), `${id}: #${hash} shows « ${shown} »`);
                await bad.page.close();
            }

            // -- the canvas against the native golden of the first preset, at the golden's scene size;
            //    state().values against native --report's for that preset
            const p0 = s0.presets[0].name;
            const native = nativeReport(exe, { preset: p0, lang: 'en', dir: tmp });
            const [vx, vy, vw, vh] = native.viewport;
            const [fw, fh] = native.framebuffer;
            const g = await open(`${id}.html#preset=${p0}&lang=en`);
            await g.page.addStyleTag({ content: `#stage{flex:none!important;width:${vw}px!important;height:${vh}px!important;min-height:0!important}` });
            await g.page.waitForFunction((w, h) => {
                const s = window.mathsynthPage.demo.state();
                return s.framebuffer[0] === w && s.framebuffer[1] === h;
            }, { timeout: 20000 }, vw, vh);
            await sleep(500);
            const sg = await state(g.page);
            // values against the native scene alone at the canvas's size (--no-ui): the same viewport,
            // so that framebuffer pixels (a pixel probe's) are the same pixels
            const scene = nativeReport(exe, { preset: p0, lang: 'en', size: `${vw}x${vh}`, noUi: true, dir: tmp });
            // the pixel probe's depth and the point taken back from it are the rasterizer's (SwiftShader's
            // against llvmpipe's): the probe's own test compares them, with what was measured
            const rasterized = /^values\.pixel_probe\.(depth|pos_ndc\[2\]|p_eye|p_world|color)/;
            const valueDiffs = differences(sg.values, scene.values).filter((d) => !rasterized.test(d));
            const actual = await decodePng(g.page, await (await g.page.$('#stage')).screenshot({ encoding: 'base64' }));
            const golden = await decodePng(g.page, fs.readFileSync(path.join(goldenDir(id), p0 + '.png')).toString('base64'));
            assert.equal(golden.width, fw);
            const expected = crop(golden, vx, fh - vy - vh, vw, vh);  // the viewport is GL's (bottom-left origin)
            const a = new Uint8ClampedArray(actual.data);
            // The labels' text is set by the browser's font engine, not ImGui's: each label box is
            // checked on its own (its mean error: a missing or moved label is far off), the rest of
            // the scene by the rule, with the boxes (2 px around) taken out.
            const boxes = await g.page.evaluate(() => window.mathsynthPage.labelBoxes ?? []);
            // a label box's average colour, browser against golden (0..255, the largest channel): the glyphs
            // differ pixel by pixel, their ink and the box do not; a label missing or elsewhere is far off
            const labelErrors = boxes.map(([x, y, w, h]) => {
                const sa = [0, 0, 0], se = [0, 0, 0];
                let n = 0;
                for (let yy = Math.max(0, Math.floor(y)); yy < Math.min(vh, Math.ceil(y + h)); ++yy)
                    for (let xx = Math.max(0, Math.floor(x)); xx < Math.min(vw, Math.ceil(x + w)); ++xx, ++n) {
                        const i = (yy * vw + xx) * 4;
                        for (let c = 0; c < 3; ++c) { sa[c] += a[i + c]; se[c] += expected[i + c]; }
                    }
                return n ? Math.max(...sa.map((v, c) => Math.abs(v - se[c]) / n)) : 0;
            });
            const masked = new Uint8ClampedArray(a);
            for (const [x, y, w, h] of boxes)
                for (let yy = Math.max(0, Math.floor(y) - 2); yy < Math.min(vh, Math.ceil(y + h) + 2); ++yy)
                    for (let xx = Math.max(0, Math.floor(x) - 2); xx < Math.min(vw, Math.ceil(x + w) + 2); ++xx) {
                        const i = (yy * vw + xx) * 4;
                        masked.set(expected.subarray(i, i + 4), i);
                    }
            const r = compareRgba(masked, expected, vw, vh, kBrowserRule);
            const worstLabel = Math.max(0, ...labelErrors);
            if (worstLabel > kBrowserRule.maxLabelColourError)
                r.reasons.push(`a label box's average colour is off by ${worstLabel.toFixed(1)}/255 (at most ${kBrowserRule.maxLabelColourError})`), r.pass = false;
            await savePng(g.page, a, vw, vh, path.join(out, `${id}-${p0}.browser.png`));
            await savePng(g.page, expected, vw, vh, path.join(out, `${id}-${p0}.golden.png`));
            await savePng(g.page, a, vw, vh, path.join(out, `${id}-${p0}.diff-x16.png`), 16, expected);
            line.push(`${p0} ${vw}x${vh} vs golden, ${boxes.length} label boxes (average colour off by ${labelErrors.map((e) => e.toFixed(1)).join(', ')}) out; ` +
                      `${(100 * r.differingFraction).toFixed(3)} % differ, mean ${r.meanAbsError.toFixed(3)}/255, ` +
                      `worst ${r.worstDiff} (${r.worstAfterAllowance} after 3x3), largest cluster ${r.largestCluster} px, ` +
                      `${r.thinRuns} one-row runs (largest ${r.largestThinRun} px): ${r.pass ? 'pass' : 'FAIL ' + r.reasons.join('; ')}`);
            line.push(`values: ${valueDiffs.length === 0 ? 'equal to native --report' : valueDiffs.length + ' differences, first ' + valueDiffs[0]}`);
            allErrors.push(...g.errors);
            await g.page.close();
            summary.push(line.join(' | '));
            fs.writeFileSync(path.join(out, `${id}-values-diff.txt`), valueDiffs.join('\n') + '\n');

            assert.deepEqual(valueDiffs, [], `${id}: state().values differ from native --report (${out}/${id}-values-diff.txt)`);
            assert.ok(r.pass, `${id}: the canvas against tests/golden's ${p0}.png: ${r.reasons.join('; ')} (${out}/${id}-${p0}.*.png)`);
            assert.deepEqual(allErrors, [], `${id}: console errors`);
        });
    }
});

// A page of `id` opened on `preset` with its canvas (the scene) exactly w x h CSS pixels, at ratio 1.
async function openSized(id, preset, w, h) {
    const o = await open(`${id}.html#preset=${preset}&lang=en`);
    await o.page.addStyleTag({ content: `#stage{flex:none!important;width:${w}px!important;height:${h}px!important;min-height:0!important}` });
    await o.page.waitForFunction((w, h) => {
        const s = window.mathsynthPage.demo.state();
        return s.framebuffer[0] === w && s.framebuffer[1] === h;
    }, { timeout: 20000 }, w, h);
    return o;
}

// projections' probe reads the depth under the pixel (WebGL 2 reads no depth buffer: the canvas's
// stand-in target's depth texture, common/gl/webgl/canvas_target.cpp): the same pixel, the same
// colour, the same depth to the rasterizers' rounding, and the point p = P⁻¹·posNdc taken back from
// that depth by the same maths as natively (checked here against the image view's matrix itself).
const kProbePixels = [[350, 120], [620, 120], [480, 300], [400, 250], [480, 200], [600, 30]];  // boxes, rails, ground, sky
// SwiftShader's depth against llvmpipe's (both 24-bit), measured at these pixels: 34–313 steps of 2^-24,
// the browser's point always a little beyond native's (2.7e-4 of its distance at most, 1e-4 on a rail):
// a rasterizer's rounding of z, not a pixel or a surface apart (a wrong row or surface is metres off).
const kProbeDepthSteps = 512;
const kProbePointApart = 1e-3;

function invert4(m) {  // rows in, rows out (Gauss-Jordan, partial pivoting, in doubles)
    const a = m.map((r, i) => [...r, ...[0, 1, 2, 3].map((j) => (i === j ? 1 : 0))]);
    for (let c = 0; c < 4; ++c) {
        let p = c;
        for (let r = c + 1; r < 4; ++r) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
        [a[c], a[p]] = [a[p], a[c]];
        const d = a[c][c];
        for (let j = 0; j < 8; ++j) a[c][j] /= d;
        for (let r = 0; r < 4; ++r) if (r !== c) { const f = a[r][c]; for (let j = 0; j < 8; ++j) a[r][j] -= f * a[c][j]; }
    }
    return a.map((r) => r.slice(4));
}
function unproject(matrixRows, ndc) {
    const inv = invert4(matrixRows), v = [...ndc, 1];
    const h = inv.map((r) => r.reduce((s, x, j) => s + x * v[j], 0));
    return h.slice(0, 3).map((x) => x / h[3]);
}
const relErr = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i]) / Math.max(1, Math.abs(b[i]))));

test('projections: the pixel probe equals native --probe at the same pixel', { skip }, async (t) => {
    if (!chapters.some((c) => c.id === 'projections')) return t.skip('projections is not in the module');
    const [w, h] = [640, 360];
    const exe = path.join(bin, 'projections');
    const { page, errors } = await openSized('projections', 'perspective', w, h);
    const figures = [];
    for (const [x, y] of kProbePixels) {
        await page.evaluate((x, y) => window.mathsynthPage.demo.click(x, y), x, y);
        await page.waitForFunction((x, y) => {
            const p = window.mathsynthPage.demo.state().values.pixel_probe;
            return p && p.pixel[0] === x && p.pixel[1] === y;
        }, { timeout: 10000 }, x, y);
        const sb = await state(page);
        const b = sb.values.pixel_probe;
        const native = nativeReport(exe, { preset: 'perspective', size: `${w}x${h}`, noUi: true, probe: `${x},${y}`, dir: tmp });
        const n = native.values.pixel_probe;
        const where = `probe at ${x},${y}`;
        assert.deepEqual([b.pixel, b.in_image, b.hit], [n.pixel, n.in_image, n.hit], where);
        assert.ok(n.in_image, `${where}: not in the image view`);
        assert.deepEqual(differences(b.pos_ndc.slice(0, 2), n.pos_ndc.slice(0, 2), 'pos_ndc'), [], where);
        const dColour = Math.max(...b.color.map((c, i) => Math.abs(c - n.color[i]))) * 255;
        const dDepth = Math.abs(b.depth - n.depth) * 16777215;
        assert.ok(dColour <= 2.5, `${where}: colour ${b.color} in the browser, ${n.color} natively`);
        assert.ok(dDepth <= kProbeDepthSteps, `${where}: depth ${b.depth} in the browser, ${n.depth} natively (${dDepth.toFixed(1)} steps of 2^-24)`);
        let apart = 0;
        if (n.hit) {
            // each side's point is its own depth taken back through the image view's matrix, as the slide's P⁻¹
            for (const [who, p, s] of [['browser', b, sb], ['native', n, native]]) {
                const expect = unproject(s.values.image_view.matrix, [p.pos_ndc[0], p.pos_ndc[1], 2 * p.depth - 1]);
                assert.ok(relErr(p.p_eye, expect) <= 1e-4, `${where}: ${who} p_eye ${p.p_eye}, P⁻¹·posNdc = ${expect}`);
            }
            apart = relErr(b.p_eye, n.p_eye);
            assert.ok(apart <= kProbePointApart, `${where}: p_eye ${b.p_eye} in the browser, ${n.p_eye} natively`);
        }
        figures.push(`(${x},${y}) ${n.hit ? 'hit' : 'nothing'}: depth ${dDepth.toFixed(0)} steps apart, p_eye ${apart.toExponential(1)}`);
    }
    summary.push(`projections probe vs native --probe: ${figures.join('; ')}`);
    assert.deepEqual(errors, []);
    await page.close();
});

// rotations' representations are coupled: editing the angle θ makes the axis-angle pair the one
// edited and rewrites the three others. The link must hold what reopens that (the edited pair,
// `edit`, the rest left out as followers: state.link), the same in the browser and natively.
test('rotations: a link after editing a coupled representation reopens the same state', { skip }, async (t) => {
    if (!chapters.some((c) => c.id === 'rotations')) return t.skip('rotations is not in the module');
    const exe = path.join(bin, 'rotations');
    const { page, errors } = await open('rotations.html#preset=yaw-pitch-roll&lang=en');
    await page.evaluate(() => {
        const r = document.querySelector('[data-param="angle_deg"] input[type="range"]');
        r.value = '50';
        r.dispatchEvent(new Event('input', { bubbles: true }));
    });
    const edited = await state(page);
    assert.equal(edited.values.orientation.edited, 'axis_angle');
    assert.equal(edited.params.angle_deg, 50);
    const check = async (what, s2) => {
        const link = page.url();
        const again = await open(link.slice(url.length));
        const s3 = await state(again.page);
        assert.equal(s3.preset, s2.preset);
        assert.deepEqual(s3.params, s2.params, `${what}: ${link} reopened other parameters`);
        assert.deepEqual(differences(s3.values, s2.values), [], `${what}: ${link} reopened other values`);
        errors.push(...again.errors);
        await again.page.close();
        // the same link's assignments on the native command line (--preset, then --set in its order)
        const n = nativeReport(exe, { preset: s2.preset, size: `${s2.framebuffer[0]}x${s2.framebuffer[1]}`, noUi: true,
                                      set: s2.link, dir: tmp });
        assert.deepEqual(differences(s2.values.orientation, n.values.orientation, 'orientation'), [], `${what}: native --set`);
        return link;
    };
    const link1 = await check('after θ', edited);
    // then the Euler triple: the Euler angles edited now, the axis and angle follow them
    await page.evaluate(() => {
        const boxes = document.querySelectorAll('[data-param="euler_deg"] input.param-number');
        [40, -25, 15].forEach((v, i) => { boxes[i].value = String(v); });
        boxes[0].dispatchEvent(new Event('change', { bubbles: true }));
    });
    const again = await state(page);
    assert.equal(again.values.orientation.edited, 'euler');
    assert.deepEqual(again.params.euler_deg, [40, -25, 15]);
    const link2 = await check('after θ then the Euler angles', again);
    summary.push(`rotations links: ${link1.slice(url.length)} ; ${link2.slice(url.length)}`);
    assert.deepEqual(errors, []);
    await page.close();
});

// Every formula of every chapter's record typeset, in both languages, at every step: a formula line,
// a vector, a matrix or a readout that KaTeX refused shows as plain text (the fallback), and a note or
// a warning's mathematics (C_af + C_df + C_sf, n • d ≤ 0) left in its sentence shows C_af with its
// underscore. The record is drawn by the page's own renderItem (panel.js) at each step. The groups of
// parameters (the fieldsets' legends) are translated: a name of two letters or more that is the same
// on the French page as on the English one is English left on the French page ("Light 1").
const kMathInText = /[A-Za-zα-ω]_[A-Za-z0-9{(]|[•·‖≤≥≠^]/u;
test('every formula of every chapter is typeset, and the groups are translated', { skip, timeout: 300000 }, async () => {
    const legends = {};
    const problems = [];
    let formulas = 0;
    for (const { id } of chapters) {
        const { page, errors } = await open(`${id}.html#lang=fr`);
        for (const lang of ['fr', 'en']) {
            await page.click(`.lang button[data-lang="${lang}"]`);
            await page.waitForFunction((l) => window.mathsynthPage.demo.state().language === l, { timeout: 10000 }, lang);
            const r = await page.evaluate(async (re) => {
                const { renderItem } = await import('./panel.js');
                const mathInText = new RegExp(re, 'u');
                const demo = window.mathsynthPage.demo;
                // one frame of the module now (what the API's animation-frame tick calls), so that the record
                // is the step's: waiting for the page's own frames, which typeset the whole panel, takes a minute
                const frame = () => { demo._call('ms_frame', 'number', ['number', 'number'], [demo._h, performance.now()]); demo._state = null; };
                const bad = [];
                let count = 0;
                // the text of an element outside KaTeX's output
                const plain = (el) => {
                    const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT, (n) =>
                        (n.parentElement.closest('.katex') ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT));
                    let t = '';
                    while (walker.nextNode()) t += walker.currentNode.textContent;
                    return t;
                };
                for (const p of demo.state().presets) {
                    demo.preset(p.name);
                    frame();
                    const st = demo.state();
                    for (const [key, item] of Object.entries(st.panel ?? {})) {
                        const el = renderItem(item, { lang: st.language, apply: () => '' });
                        const lines = el.matches('.rec-formula') ? [el] : [...el.querySelectorAll('.rec-formula')];
                        for (const f of lines) {
                            ++count;
                            if (!f.querySelector('.katex')) bad.push(`${p.name} ${key} (${item.kind}): not typeset: ${f.textContent}`);
                        }
                        const left = plain(el);
                        if (['formula', 'note', 'warning', 'readout', 'vector', 'matrix', 'symbolic_matrix'].includes(item.kind) && mathInText.test(left))
                            bad.push(`${p.name} ${key} (${item.kind}): mathematics left as text: ${left}`);
                    }
                }
                return { bad, count, legends: [...document.querySelectorAll('#controls legend')].map((e) => e.textContent) };
            }, kMathInText.source);
            problems.push(...r.bad.map((b) => `${id} ${lang}: ${b}`));
            formulas += r.count;
            legends[`${id}-${lang}`] = r.legends;
        }
        assert.deepEqual(errors, [], `${id}: console errors`);
        await page.close();
        const english = new Set(legends[`${id}-en`]);
        for (const l of legends[`${id}-fr`]) if ([...l].filter((c) => /\p{L}/u.test(c)).length >= 2 && english.has(l)) problems.push(`${id} fr: the group « ${l} » is English`);
    }
    summary.push(`typeset: ${formulas} formula lines over every chapter's steps in both languages; ${problems.length} problems`);
    assert.ok(formulas > 100, `only ${formulas} formula lines seen`);
    assert.deepEqual(problems, []);
});

// The French page writes and reads the decimal comma in its number fields (an <input type=number>
// follows the browser's locale instead), the English one the point; the typeset numbers are French too.
test('lighting: French number fields show and take the decimal comma, English the point', { skip }, async (t) => {
    if (!chapters.some((c) => c.id === 'lighting')) return t.skip('lighting is not in the module');
    const { page, errors } = await open('lighting.html#preset=four-lights&lang=fr', { lang: 'en-US' });
    // a parameter's number field (the i-th of a vector's), as an element
    const field = async (name, i = 0) => (await page.$$(`[data-param="${name}"] input.param-number`))[i];
    const type = async (el, text) => {
        await el.evaluate((e) => { e.value = ''; });
        await el.type(text);
        await el.press('Enter');
    };
    const value = async (el) => el.evaluate((e) => e.value);
    const s0 = await state(page);
    assert.equal(s0.params.light1_position[0], 1.8);
    assert.equal(await value(await field('light1_position')), '1,8');
    const shown = await page.$$eval('input.param-number', (els) => els.map((e) => e.value));
    assert.ok(shown.length > 10 && shown.every((v) => !v.includes('.')), `a French field with a point: ${shown}`);
    const ranges = await page.$$eval('.param-range', (els) => els.map((e) => e.textContent));
    assert.ok(ranges.includes('[0,5 ; 100]') || ranges.some((r) => /\d,\d/.test(r)), `ranges: ${ranges}`);
    // the typeset numbers (KaTeX's output) and the whole French page: decimal commas, no "Light"
    const tex = await page.$$eval('#record .katex', (els) => els.map((e) => e.textContent).join(' '));
    assert.ok(/\d,\d/.test(tex) && !/\d\.\d/.test(tex), `typeset French numbers: ${tex.slice(0, 300)}`);
    const words = await page.evaluate(() => document.body.innerText + ' ' + [...document.querySelectorAll('[title], [aria-label]')]
        .map((e) => (e.title ?? '') + ' ' + (e.getAttribute('aria-label') ?? '')).join(' '));
    assert.ok(!/\bLight\b/.test(words), `the French page says « ${words.match(/.{0,30}\bLight\b.{0,30}/)?.[0]} »`);
    assert.ok(/Source 4/.test(words), 'no « Source 4 » group on the French page');
    // typed with a comma or a point, the module gets 1.25; not a number: the page says so, nothing set
    await type(await field('light1_position'), '1,25');
    assert.equal((await state(page)).params.light1_position[0], 1.25);
    await type(await field('alpha'), '12.5');
    assert.equal((await state(page)).params.alpha, 12.5);
    await type(await field('alpha'), '64,5');
    assert.equal((await state(page)).params.alpha, 64.5);
    await type(await field('alpha'), 'douze');
    assert.equal((await state(page)).params.alpha, 64.5);
    const err = await page.$eval('[data-param="alpha"] .param-error', (e) => e.textContent);
    assert.match(err, /« douze » n'est pas un nombre.*\[1 ; 256\]/, err);
    await type(await field('alpha'), '300');  // out of its range: the module refuses, with its line
    assert.equal((await state(page)).params.alpha, 64.5);
    assert.match(await page.$eval('[data-param="alpha"] .param-error', (e) => e.textContent), /300|256/);
    await type(await field('alpha'), '64,5');
    await (await field('alpha')).press('ArrowUp');  // the keyboard steps the value, as a number field does
    const up = (await state(page)).params.alpha;
    assert.ok(up > 64.5 && up <= 256, `ArrowUp: alpha ${up}`);
    assert.equal(await value(await field('alpha')), String(up).replace('.', ','));
    await page.screenshot({ path: path.join(out, 'lighting-four-lights-fr-1280x720.png') });
    // English: the point, and a comma is refused (1,000 is not 1)
    await page.click('.lang button[data-lang="en"]');
    await page.waitForFunction(() => window.mathsynthPage.demo.state().language === 'en', { timeout: 10000 });
    await page.focus('#scene');
    await sleep(300);
    assert.equal(await value(await field('light1_position', 1)), '1.5');
    await type(await field('alpha'), '2,5');
    assert.notEqual((await state(page)).params.alpha, 2.5);
    assert.match(await page.$eval('[data-param="alpha"] .param-error', (e) => e.textContent), /"2,5" is not a number/);
    await type(await field('alpha'), '2.5');
    assert.equal((await state(page)).params.alpha, 2.5);
    await page.screenshot({ path: path.join(out, 'lighting-four-lights-en-1280x720.png') });
    assert.deepEqual(errors, []);
    await page.close();
});
