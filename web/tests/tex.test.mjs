// The notation converter (web/site/tex.js): the course's Unicode lines -> TeX, checked against TeX
// written by hand, and every line of every chapter's panel typeset by KaTeX without an error.
// Run: node --test web/tests/  (./run web-tests runs it first).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import katex from 'katex';
import { toTex, toSegments, matrixTex, formatNumber } from '../site/tex.js';

const squash = (s) => s.replace(/\s+/g, ' ').replace(/ ?([{}()=^_]) ?/g, '$1').trim();
const same = (line, tex) => assert.equal(squash(toTex(line)), squash(tex), line);

test('subscripts, products and the dot product as the slides write them', () => {
    same('C_df = C_d · I_d · (n • d)', 'C_{df} = C_{d} \\cdot I_{d} \\cdot (n \\bullet d)');
    same('x_A', 'x_{A}');
    same('n_{12}', 'n_{12}');
    same('k·A', 'k\\cdot A');
});

test('Greek letters, exponents, norms and Unicode scripts', () => {
    same('(v • r)^α', '(v \\bullet r)^{\\alpha}');
    same('x^12', 'x^{12}');
    same('‖n‖', '\\Vert n\\Vert');
    same('RᵀR', 'R^{T}R');
    same('(2, 4, 6, 2)₄', '(2, 4, 6, 2)_{4}');
    same('λi', '\\lambda_{i}');
    same('C1 + λ2', 'C_{1} + \\lambda_{2}');
    same('90°', '90^{\\circ}');
    same('A ≢ 0·A', 'A \\not\\equiv 0\\cdot A');
});

test('words stay text with their spaces; operators stay mathematics', () => {
    same('Phong at the centroid: C', '\\text{Phong at the centroid: } C');
    same('det R', '\\det R');
    same('sin θ', '\\sin \\theta');
    same('(shortest path)', '(\\text{shortest path})');
    assert.ok(toTex("0.50 × A's").endsWith("\\text{A's}"), toTex("0.50 × A's"));  // a possessive, not A prime s
    same("λi'", "\\lambda_{i}'");  // a prime stays a prime
    // a word is never split into italic letters
    assert.ok(toTex('rendered pixel').includes('\\text{rendered pixel}'));
    assert.ok(toTex('pixel rendu : 0,5').includes('\\text{pixel rendu'));
});

test('the French decimal comma stays one number; a list comma stays a separator', () => {
    same('(0,25 ; 0,10)', '(0{,}25 ; 0{,}10)');
    same('(1, 2)', '(1, 2)');
    assert.equal(formatNumber(0.5, 2, 'fr'), '0{,}50');
    assert.equal(formatNumber(0.5, 2, 'en'), '0.50');
    assert.equal(formatNumber(-0.0001, 2, 'en'), '0.00');  // no "-0.00"
});

test('TeX specials in words are escaped', () => {
    assert.ok(toTex('50 % of {x}').includes('\\%'));
    assert.doesNotThrow(() => katex.renderToString(toTex('a_b & c # d $ e ~ f \\ g { h'), { throwOnError: true }));
});

test('a matrix from its numbers, with highlighted cells', () => {
    const tex = matrixTex([[1, 0.5], [0, 2]], { lang: 'fr', highlight: 1 << 1 });
    assert.equal(tex, '\\begin{bmatrix}1{,}00 & \\colorbox{#ffd54a}{$0{,}50$} \\\\ 0{,}00 & 2{,}00\\end{bmatrix}');
    assert.doesNotThrow(() => katex.renderToString(tex, { throwOnError: true }));
    // bit r*4+c: the 4x4 layout of record.hpp, also for a 3x3
    assert.ok(matrixTex([[0, 0, 0], [0, 0, 0], [0, 0, 7]], { highlight: 1 << 10 }).includes('{$7.00$}'));
});

test("every formula line the chapters' source writes typesets without an error", async () => {
    const fs = await import('node:fs');
    const path = await import('node:path');
    const { fileURLToPath } = await import('node:url');
    const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../demos');
    const lines = [];
    for (const dir of fs.readdirSync(root)) {
        for (const f of fs.readdirSync(path.join(root, dir))) {
            if (!/\.(cpp|hpp)$/.test(f)) continue;
            const src = fs.readFileSync(path.join(root, dir, f), 'utf8');
            for (const m of src.matchAll(/formula\([^;]*?"((?:[^"\\]|\\.)*)"/g)) lines.push(m[1]);
        }
    }
    assert.ok(lines.length > 30, `found ${lines.length} formula lines`);
    for (const line of lines) {
        assert.doesNotThrow(() => katex.renderToString(toTex(line), { throwOnError: true, strict: 'ignore' }), line);
    }
});

test("French typography: the no-break space before a colon stays in the sentence", () => {
    const tex = toTex('Conventions\u00a0: vecteurs normalisés ‖n‖ = 1');
    assert.ok(tex.startsWith('\\text{Conventions\u00a0: vecteurs normalisés }'), tex);
    assert.ok(toTex('a\u202f; b').includes('\\,'));
});

test('segments: words as text to wrap, the mathematics between them as TeX', () => {
    const segs = toSegments('Phong at the centroid: C_f = 0.5');
    assert.deepEqual(segs.map((s) => (s.text !== undefined ? 'text' : 'tex')), ['text', 'tex']);
    assert.equal(segs[0].text, 'Phong at the centroid: ');
    assert.equal(squash(segs[1].tex), squash('C_{f} = 0.5'));
    const pixel = toSegments('rendered pixel = (0.50, 0.25)');
    assert.equal(pixel[0].text, 'rendered pixel ');
    assert.equal(squash(pixel[1].tex), squash('= (0.50, 0.25)'));
});

test("a block's size R₃ₓ₃ (the slides' 3 by 3) is a subscript with a ×", () => {
    same('R₃ₓ₃', 'R_{3\\times 3}');
    same('0₁ₓ₃', '0_{1\\times 3}');
    assert.doesNotThrow(() => katex.renderToString(toTex('R₃ₓ₃'), { throwOnError: true, strict: 'ignore' }));
});

test('prose (a note, a warning): only its mathematics is typeset, the rest stays the sentence', () => {
    const kinds = (segs) => segs.map((s) => (s.text !== undefined ? 'text' : 'tex'));
    const ci = toSegments('Ci: the lighting C_af + C_df + C_sf at vertex i; 12 triangles.', { prose: true });
    assert.deepEqual(kinds(ci), ['text', 'tex', 'text']);
    assert.equal(squash(ci[1].tex), squash('C_{af} + C_{df} + C_{sf}'));
    assert.equal(ci[2].text.trim(), 'at vertex i; 12 triangles.');
    // a lone letter, a number, a chapter's number: the sentence's words, not italic mathematics
    const notation = 'Notations : n normale à la surface, d direction de la source (chapitre 3.3)';
    assert.deepEqual(toSegments(notation, { prose: true }), [{ text: notation }]);
    assert.deepEqual(toSegments('il y a 3 sommets', { prose: true }), [{ text: 'il y a 3 sommets' }]);
    const guard = toSegments('Au-delà du cours : C_sf = 0 là où n • d ≤ 0, C_f borné', { prose: true });
    assert.deepEqual(kinds(guard), ['text', 'tex', 'text', 'tex', 'text']);
    assert.equal(squash(guard[3].tex), squash('n \\bullet d \\leq 0, C_{f}'));
    // a French word at a piece's end that touches no operator stays in the sentence (« 1 a » = "1 has")
    const has = toSegments('ici seule la source 1 a I_a ≠ 0', { prose: true });
    assert.deepEqual(kinds(has), ['text', 'tex']);
    assert.equal(has[0].text, 'ici seule la source 1 a ');
    assert.equal(squash(has[1].tex), squash('I_{a} \\neq 0'));
    const max = toSegments('Beyond the slide: max(0, n • d), C_f bounded', { prose: true });
    assert.deepEqual(kinds(max), ['text', 'tex', 'text']);
    assert.ok(max[1].tex.startsWith('\\max'), max[1].tex);
    // the same line as a formula: every piece typeset, as before
    assert.equal(toSegments('d direction de la source').filter((s) => s.tex !== undefined).length, 1);
});

test("an apostrophe inside a word keeps the word: light's, l'objet, n'est (not a prime)", () => {
    assert.equal(toSegments("each light's C_af = C_a")[0].text, "each light's ");
    assert.deepEqual(toSegments("l'objet n'est pas C_f").map((s) => s.text ?? 'TEX'), ["l'objet n'est pas ", 'TEX']);
    same("λi' = 2", "\\lambda_{i}' = 2");  // a prime after a symbol stays a prime
    same("r' = r", "r' = r");
});
