// What the pages themselves say (the module's strings come from its gettext catalogue, in French
// as natively), the language the page starts in, and the URL hash that holds a chapter's state.

// Each text the page itself shows, [English, French], side by side (a key in one language only
// cannot happen); kText.en / kText.fr are the two columns.
const kBoth = {
    prev: ['◀ Previous', '◀ Précédent'],
    next: ['Next ▶', 'Suivant ▶'],
    reset: ['Reset', 'Réinitialiser'],
    presets: ['The lecture\'s steps', 'Les étapes du cours'],
    parameters: ['Parameters', 'Paramètres'],
    panel: ['The mathematics, live', 'Les mathématiques, en direct'],
    lecture: ['Lecture captions (L)', 'Légendes du cours (L)'],
    fullscreen: ['Full screen (F)', 'Plein écran (F)'],
    keys: ['Keys: PageDown / PageUp: next / previous step; Home: reset; L: lecture captions; B: black screen; F: full screen. Drag to orbit, wheel or pinch to zoom, click the scene to probe a pixel.',
        'Touches : Pg Suiv / Pg Préc : étape suivante / précédente ; Début : réinitialiser ; L : légendes du cours ; B : écran noir ; F : plein écran. Glisser pour tourner, molette ou pincement pour zoomer, clic sur la scène pour sonder un pixel.'],
    home: ['All chapters', 'Tous les chapitres'],
    loading: ['Loading the chapter…', 'Chargement du chapitre…'],
    chooser: ['Mathematics for image synthesis', 'Mathématiques pour la synthèse d\'images'],
    'chooser-lead': ['Each chapter of the course as an interactive demo: the slides\' formulas with today\'s numbers beside the picture, and the lecture\'s steps.',
        'Chaque chapitre du cours en démonstration interactive : les formules des diapositives avec les valeurs du moment à côté de l\'image, et les étapes du cours.'],
    'bad-lang': ['lang: unknown language "{1}"; allowed: fr, en',
        'lang : langue inconnue « {1} » ; possibles : fr, en'],
    chapter: ['chapter', 'chapitre'],
    'not-a-number': ['{1}: "{2}" is not a number (allowed: {3}, with a decimal point: 1.8)',
        '{1} : « {2} » n\'est pas un nombre (possible : {3}, avec la virgule décimale : 1,8)'],
    'a-number': ['a number', 'un nombre'],
    'preset-select': ['The lecture\'s step', 'L\'étape du cours'],
    'no-preset': ['— no step: the parameters as they are —', '— aucune étape : les paramètres tels quels —'],
    'no-webgl': ['This browser gives no WebGL 2 context: the chapters need WebGL 2 (a recent Firefox, Chrome, Edge or Safari).',
        'Ce navigateur ne donne pas de contexte WebGL 2 : les chapitres en ont besoin (un Firefox, Chrome, Edge ou Safari récent).'],
};

export const kText = { en: {}, fr: {} };
for (const [key, [en, fr]] of Object.entries(kBoth)) { kText.en[key] = en; kText.fr[key] = fr; }

export function pageText(lang, key) { return (kText[lang] ?? kText.en)[key] ?? kText.en[key] ?? key; }

/** The browser's language when the link does not say: French for fr-*, else English. */
export function pageLanguage() {
    const l = (navigator.languages?.[0] ?? navigator.language ?? 'en').toLowerCase();
    return l.startsWith('fr') ? 'fr' : 'en';
}

/** The hash as NAME -> TEXT, in its order (#preset=spot&lang=fr&alpha=64). */
export function readHash(hash = location.hash) {
    const out = {};
    const body = hash.replace(/^#/, '');
    if (!body) return out;
    for (const part of body.split('&')) {
        if (!part) continue;
        const eq = part.indexOf('=');
        const name = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
        out[name] = eq < 0 ? '' : decodeURIComponent(part.slice(eq + 1).replace(/\+/g, ' '));
    }
    return out;
}

/** Writes the state into the hash without a history entry per slider step; empty values left out. */
export function hashText(entries) {
    const enc = (s) => encodeURIComponent(s).replace(/%2C/gi, ',');  // 1,0.5,0 stays readable
    return Object.entries(entries).filter(([, v]) => v !== '' && v !== undefined && v !== null)
        .map(([k, v]) => `${enc(k)}=${enc(String(v))}`).join('&');
}

export function writeHash(entries) {
    const text = hashText(entries);
    if (location.hash.replace(/^#/, '') !== text) history.replaceState(null, '', '#' + text);
}
