// The course's Unicode notation -> TeX for KaTeX. The panel's formula lines are written
// as the slides write them (C_df = C_d · I_d · (n • d), ‖n‖, (v • r)^α, λ₁, RᵀR, 0,25 in French)
// and mix words with symbols ("Phong at the centroid: (0.52, 0.31, 0.20)"): symbols become TeX,
// words stay upright text, numbers keep the language's decimal separator (the C++ wrote them).
// A pure module (no DOM): web/tests/tex.test.mjs checks it under node.

const kGreek = {
    α: '\\alpha', β: '\\beta', γ: '\\gamma', δ: '\\delta', ε: '\\varepsilon', ζ: '\\zeta', η: '\\eta',
    θ: '\\theta', ι: '\\iota', κ: '\\kappa', λ: '\\lambda', μ: '\\mu', ν: '\\nu', ξ: '\\xi', π: '\\pi',
    ρ: '\\rho', σ: '\\sigma', τ: '\\tau', υ: '\\upsilon', φ: '\\varphi', χ: '\\chi', ψ: '\\psi', ω: '\\omega',
    Γ: '\\Gamma', Δ: '\\Delta', Θ: '\\Theta', Λ: '\\Lambda', Ξ: '\\Xi', Π: '\\Pi', Σ: '\\Sigma', Φ: '\\Phi',
    Ψ: '\\Psi', Ω: '\\Omega',
};

// Symbols of the slides: • is the course's dot product, · its product, ‖ its norm.
const kSymbols = {
    '•': '\\bullet ', '·': '\\cdot ', '×': '\\times ', '−': '-', '–': '-', '≡': '\\equiv ', '≢': '\\not\\equiv ',
    '≈': '\\approx ', '≠': '\\neq ', '≤': '\\leq ', '≥': '\\geq ', '→': '\\to ', '←': '\\leftarrow ',
    '⇒': '\\Rightarrow ', '∞': '\\infty ', '‖': '\\Vert ', '°': '^{\\circ}', '∘': '\\circ ', '±': '\\pm ',
    '√': '\\sqrt ', '∈': '\\in ', '⊥': '\\perp ', '∑': '\\sum ', '∫': '\\int ', '∂': '\\partial ',
    '⟨': '\\langle ', '⟩': '\\rangle ', '…': '\\ldots ', '{': '\\{', '}': '\\}', '#': '\\#', '%': '\\%',
    '&': '\\&', '$': '\\$', '~': '\\sim ', '\\': '\\backslash ', '|': '|', ':': '\\mathpunct{:}',
};

// Unicode super- and subscripts (λ₁, RᵀR, [u]×², x⁻¹).
const kSuper = { '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8',
                 '⁹': '9', '⁻': '-', '⁺': '+', '⁼': '=', '⁽': '(', '⁾': ')', 'ᵀ': 'T', 'ⁿ': 'n', 'ⁱ': 'i' };
// ₓ is the slides' "by" in a block's size (R₃ₓ₃, 0₃ₓ₁: a 3 by 3 block), a × in the subscript.
const kSub = { '₀': '0', '₁': '1', '₂': '2', '₃': '3', '₄': '4', '₅': '5', '₆': '6', '₇': '7', '₈': '8',
               '₉': '9', '₊': '+', '₋': '-', '₌': '=', '₍': '(', '₎': ')', 'ₐ': 'a', 'ₑ': 'e', 'ₒ': 'o',
               'ₓ': '\\times ', 'ₕ': 'h', 'ᵢ': 'i', 'ⱼ': 'j', 'ₖ': 'k', 'ₗ': 'l', 'ₘ': 'm', 'ₙ': 'n', 'ₚ': 'p',
               'ᵣ': 'r', 'ₛ': 's', 'ₜ': 't', 'ᵤ': 'u', 'ᵥ': 'v' };

// Multi-letter names that are mathematics, not words.
const kOperators = { sin: '\\sin', cos: '\\cos', tan: '\\tan', det: '\\det', max: '\\max', min: '\\min',
                     exp: '\\exp', log: '\\log', ln: '\\ln', atan2: '\\operatorname{atan2}',
                     arccos: '\\arccos', arcsin: '\\arcsin', arctan: '\\arctan' };

const kLetter = /\p{L}/u;
const kWordPunct = /[,.;:!?'’«»\-/]/;

/** Escapes text for \text{...}. */
export function escapeText(s) {
    return s.replace(/[\\{}#$%&_^~]/g, (c) => ({
        '\\': '\\textbackslash{}', '{': '\\{', '}': '\\}', '#': '\\#', '$': '\\$', '%': '\\%', '&': '\\&',
        _: '\\_', '^': '\\textasciicircum{}', '~': '\\textasciitilde{}',
    })[c]);
}

// A space inside a sentence: the plain one and the no-break spaces French puts before : ; ! ?
const isSpace = (c) => c === ' ' || c === '\u00a0' || c === '\u202f';
const isGreek = (c) => c in kGreek;
const isApostrophe = (c) => c === "'" || c === '’';
const isLatin = (c) => /[A-Za-z]/.test(c);

/** One symbol-letter as TeX: a Greek letter by name, a Latin one as itself. */
function letterTex(c) { return isGreek(c) ? kGreek[c] + ' ' : c; }

// A subscript after '_' (chars[i] is the character after it): {…} as written, or the run of letters
// and digits (C_af, x_A, n_12). Returns the body and the index after it.
function readSubscript(chars, i) {
    if (chars[i] === '{') {
        const end = chars.indexOf('}', i);
        if (end > i) return { body: chars.slice(i + 1, end).join(''), next: end + 1 };
    }
    let j = i;
    while (j < chars.length && (kLetter.test(chars[j]) || /[0-9]/.test(chars[j]))) ++j;
    return { body: chars.slice(i, j).join(''), next: j };
}

/**
 * Converts one line of the course's notation to TeX. Words of two letters or more (that are not an
 * operator's name) become \text{...}, with the spaces and punctuation between them; one letter,
 * Greek or Latin, is a symbol; C1 / λ1 / λi before a non-letter get their index as a subscript.
 */
export function toTex(line) {
    return toParts(line).map((p) => (p.text !== undefined ? '\\text{' + escapeText(p.text) + '}' : p.tex)).join('');
}

/**
 * The same line as segments to set one by one: [{text}, {tex}, ...], the words as plain text (so that a
 * long sentence wraps as text does) and each piece of mathematics as TeX.
 */
export function toSegments(line, { prose = false } = {}) {
    const out = [];
    for (const p of toParts(line)) {
        // prose (a note, a warning): a piece with no sign of mathematics in it (a lone letter, a
        // number, punctuation: "d direction de la source", "chapitre 3.3") stays the sentence's text
        const pieces = p.text !== undefined ? [{ text: p.text }] : (prose ? proseMath(p.src) : [{ tex: p.tex }]);
        for (const piece of pieces) {
            const prev = out[out.length - 1];
            if (piece.text !== undefined) {
                if (prev && prev.text !== undefined) prev.text += /\s$/.test(prev.text) ? piece.text.replace(/^\s+/, '') : piece.text;
                else out.push({ text: piece.text });
            } else if (prev && prev.tex !== undefined) prev.tex += piece.tex;
            else out.push({ tex: piece.tex });
        }
    }
    return out.filter((p) => p.text !== undefined || p.tex.trim() !== '');
}

// A piece of a sentence the converter took for mathematics, as prose sees it: no sign of mathematics in
// it, it is text; else the words at its ends that are no mathematics and touch no operator go back to
// the sentence ("la source 1 a I_a ≠ 0": « 1 a » is French, I_a ≠ 0 is mathematics; in "n • d ≤ 0" the
// n is an operand).
function proseMath(src) {
    if (!kMathSign.test(src)) return [{ text: src }];
    const tokens = src.split(/(\s+)/);  // words and the spaces between them
    const words = tokens.map((t, k) => (k % 2 === 0 ? t : null));
    const plain = (k) => /^[\p{L}\d.,;:!?'’«»]+$/u.test(words[k]);  // a word or a number, no bracket: max(0, stays
    let a = 0, b = tokens.length - 1;
    while (a < b && (words[a] === '' || (plain(a) && !kOperatorStart.test(words[a + 2] ?? '')))) a += 2;
    while (b > a && (words[b] === '' || (plain(b) && !kOperatorEnd.test(words[b - 2] ?? '')))) b -= 2;
    const lead = tokens.slice(0, a).join(''), mid = tokens.slice(a, b + 1).join(''), tail = tokens.slice(b + 1).join('');
    return [{ text: lead }, { tex: toTex(mid) }, { text: tail }].filter((x) => (x.text ?? x.tex) !== '');
}
// The operators and relations a word beside them binds to the mathematics (prose keeps "n • d" whole).
const kOperatorChars = '=+−\\-•·×/<>≤≥≠≈≡≢→←⇒∈⊥±';
const kOperatorStart = new RegExp(`^[${kOperatorChars}]`, 'u');
const kOperatorEnd = new RegExp(`[${kOperatorChars}]$`, 'u');

// What makes a piece of a sentence mathematics: a subscript or an exponent (C_af, x², (v • r)^α), a
// Greek letter, a relation or an operator of the slides (=, +, •, ·, ‖, ≤, −, °...).
const kMathSign = /[_^=<>+×·•‖≤≥≠≈≡≢→←⇒∞√∈⊥∑∫∂⟨⟩−°\u0370-\u03ff\u2070-\u209f\u1d40-\u1d6a]/u;

function toParts(line) {
    const parts = [];
    let out = '';
    // each piece of TeX keeps the source it came from (src: what a prose line shows when it is no
    // mathematics after all)
    let outStart = 0;
    const flush = () => { if (out) parts.push({ tex: out, src: chars.slice(outStart, i).join('') }); out = ''; };
    const chars = [...String(line)];  // code points, one by one
    let i = 0;
    const n = chars.length;
    const peek = (k) => (k < n ? chars[k] : '');
    while (i < n) {
        if (!out) outStart = i;
        const c = chars[i];
        // a word: two letters or more (a letter followed by '_' is a symbol with a subscript)
        if (kLetter.test(c) && !(c in kSuper) && !(c in kSub)) {
            let j = i;
            while (j < n && kLetter.test(chars[j]) && !(chars[j] in kSuper) && !(chars[j] in kSub)) ++j;
            const word = chars.slice(i, j).join('');
            const wordLen = j - i;
            const asciiOp = word === 'atan' && peek(j) === '2' ? kOperators.atan2 : kOperators[word];
            if (wordLen >= 2 && peek(j) !== '_' && !(wordLen === 2 && isGreek(chars[i]) && /[a-z]/.test(chars[i + 1]))) {
                if (asciiOp) {
                    out += asciiOp + ' ';
                    i = j + (word === 'atan' && peek(j) === '2' ? 1 : 0);
                    continue;
                }
                // the text run: words, single spaces and the punctuation of prose
                let k = j;
                let end = j;
                while (k < n) {
                    if (isSpace(chars[k]) && !isSpace(chars[k + 1] ?? '')) { ++k; continue; }
                    // an apostrophe inside a word: light's, n'est, l'objet, aujourd'hui
                    const elision = isApostrophe(chars[k]) ? k : (kLetter.test(chars[k]) && isApostrophe(peek(k + 1)) ? k + 1 : -1);
                    if (elision >= 0 && kLetter.test(peek(elision - 1)) && kLetter.test(peek(elision + 1))) {
                        k = elision + 1;
                        while (k < n && kLetter.test(chars[k])) ++k;
                        end = k;
                        continue;
                    }
                    if (kWordPunct.test(chars[k]) && !(chars[k] === ',' && /[0-9]/.test(peek(k - 1)) && /[0-9]/.test(peek(k + 1)))) {
                        // punctuation stays in the text only when a word follows it
                        let m = k;
                        while (m < n && (kWordPunct.test(chars[m]) || isSpace(chars[m]))) ++m;
                        if (m < n && kLetter.test(chars[m]) && isWordAt(chars, m)) { k = m; continue; }
                        if (/[,.;:!?»’]/.test(chars[k])) { k += 1; end = k; }
                        break;
                    }
                    if (kLetter.test(chars[k]) && isWordAt(chars, k)) {
                        while (k < n && kLetter.test(chars[k])) ++k;
                        end = k;
                        continue;
                    }
                    break;
                }
                let text = chars.slice(i, end).join('');
                if (isSpace(chars[end] ?? '')) text += ' ';      // the space to the math that follows
                if (i > 0 && isSpace(chars[i - 1])) text = ' ' + text;  // and from the math before
                flush();
                parts.push({ text });
                i = end;
                continue;
            }
            // "A's", "k's": a possessive, not a prime; "l'objet", "d'un", "n'est": an elision — words of the sentence
            if (wordLen === 1 && isApostrophe(peek(j)) && kLetter.test(peek(j + 1))) {
                let e = j + 1;
                while (e < n && kLetter.test(chars[e])) ++e;
                if (chars[e] !== '_' && (e - j - 1 >= 2 || peek(j + 1) === 's')) {
                    flush();
                    parts.push({ text: chars.slice(i, e).join('') + (isSpace(chars[e] ?? '') ? ' ' : '') });
                    i = e + (isSpace(chars[e] ?? '') ? 1 : 0);
                    continue;
                }
            }
            // one letter (Greek letters by name), then its subscript or index
            out += letterTex(c);
            i += 1;
            if (wordLen === 2 && isGreek(c)) { out += '_{' + chars[i] + '}'; i += 1; continue; }  // λi
            if (peek(i) === '_') {
                const sub = readSubscript(chars, i + 1);
                out += '_{' + [...sub.body].map((ch) => (isGreek(ch) ? kGreek[ch] + ' ' : ch)).join('') + '}';
                i = sub.next;
                continue;
            }
            if (/[0-9]/.test(peek(i)) && !/[0-9.,]/.test(peek(i - 2) || '') ) {
                // C1, λ1, Q0: an index written after the letter (not 2x or 1e3)
                let j2 = i;
                while (j2 < n && /[0-9]/.test(chars[j2])) ++j2;
                if (!(j2 < n && (kLetter.test(chars[j2]) && !(chars[j2] in kSub)))) {
                    out += '_{' + chars.slice(i, j2).join('') + '}';
                    i = j2;
                }
            }
            continue;
        }
        if (c in kSub) {
            let body = '';
            while (i < n && chars[i] in kSub) body += kSub[chars[i++]];
            out += '_{' + body + '}';
            continue;
        }
        if (c in kSuper) {
            let body = '';
            while (i < n && chars[i] in kSuper) body += kSuper[chars[i++]];
            out += '^{' + body + '}';
            continue;
        }
        if (c === '^') {  // ^α, ^2, ^{...}, ^(n+1)
            const next = peek(i + 1);
            if (next === '{') {
                const end = chars.indexOf('}', i + 1);
                if (end > i) { out += '^{' + toTex(chars.slice(i + 2, end).join('')) + '}'; i = end + 1; continue; }
            }
            let j = i + 1;
            if (/[0-9]/.test(next)) { while (j < n && /[0-9]/.test(chars[j])) ++j; }
            else if (kLetter.test(next)) j += 1;
            if (j > i + 1) { out += '^{' + toTex(chars.slice(i + 1, j).join('')) + '}'; i = j; continue; }
            out += '\\hat{}';
            i += 1;
            continue;
        }
        if (/[0-9]/.test(c)) {  // a number; a comma between digits is a French decimal comma
            let j = i;
            while (j < n && (/[0-9]/.test(chars[j]) || ((chars[j] === '.' || chars[j] === ',') && /[0-9]/.test(peek(j + 1)) && /[0-9]/.test(peek(j - 1))))) ++j;
            out += chars.slice(i, j).join('').replace(/,/g, '{,}');
            i = j;
            continue;
        }
        if (c === ' ') {  // two spaces or more separate parts of a line
            let j = i;
            while (j < n && chars[j] === ' ') ++j;
            out += j - i >= 2 ? '\\quad ' : ' ';
            i = j;
            continue;
        }
        if (c === '\u00a0' || c === '\u202f') { out += '\\,'; i += 1; continue; }  // French: the thin space before : ; ! ?
        if (c === '_') { out += '\\_'; i += 1; continue; }
        if (c in kSymbols) { out += kSymbols[c]; i += 1; continue; }
        if (/[A-Za-z0-9+\-=<>()[\]/,.;!?'*]/.test(c)) { out += c; i += 1; continue; }
        flush();
        parts.push({ text: c });  // anything else, as text
        i += 1;
    }
    flush();
    return parts;
}

// Whether a word starts at k (two letters or more, not a symbol with a subscript, not "λi").
function isWordAt(chars, k) {
    let j = k;
    while (j < chars.length && kLetter.test(chars[j])) ++j;
    if (j - k < 2 || chars[j] === '_') return false;
    if (j - k === 2 && isGreek(chars[k])) return false;
    return !(chars.slice(k, j).join('') in kOperators);
}

/** A number as the language writes it: the dot becomes a comma in French. */
export function formatNumber(x, decimals, lang) {
    if (!Number.isFinite(x)) return String(x);
    let t = x.toFixed(decimals);
    if (/^-0(\.0*)?$/.test(t)) t = t.slice(1);  // no "-0.00"
    return lang === 'fr' ? t.replace('.', '{,}') : t;
}

/**
 * A vector or matrix from its numbers: a bmatrix (rows of cells), with the cells whose bit is set in
 * highlight (row-major, bit r*4+c, as common/app/record.hpp) boxed in colour.
 */
export function matrixTex(rows, { decimals = 2, lang = 'en', highlight = 0 } = {}) {
    const body = rows.map((row, r) => row.map((x, c) => {
        const cell = typeof x === 'number' ? formatNumber(x, decimals, lang) : toTex(String(x));
        return highlight & (1 << (r * 4 + c)) ? '\\colorbox{#ffd54a}{$' + cell + '$}' : cell;
    }).join(' & ')).join(' \\\\ ');
    return '\\begin{bmatrix}' + body + '\\end{bmatrix}';
}
