// The chooser: one card per chapter the module lists (ms.chapters(), in the page's language), each a
// link to <id>.html with the language in its hash.
import { loadMathsynth } from './mathsynth-api.js';
import { pageText, pageLanguage, readHash, writeHash } from './page.js';

const page = { errors: [] };
window.mathsynthPage = page;

async function main() {
    const ms = await loadMathsynth();
    let lang = readHash().lang === 'fr' || readHash().lang === 'en' ? readHash().lang : pageLanguage();
    const draw = () => {
        document.documentElement.lang = lang;
        for (const el of document.querySelectorAll('[data-text]')) el.textContent = pageText(lang, el.dataset.text);
        for (const b of document.querySelectorAll('.lang button')) b.setAttribute('aria-pressed', b.dataset.lang === lang ? 'true' : 'false');
        const chapters = ms.chapters(lang);
        page.chapters = chapters;
        document.getElementById('chapters').replaceChildren(...chapters.map((c) => {
            const li = document.createElement('li');
            const a = document.createElement('a');
            a.href = `${encodeURIComponent(c.id)}.html#lang=${lang}`;
            a.className = 'card';
            a.dataset.chapter = c.id;
            const num = Object.assign(document.createElement('span'), { className: 'number', textContent: c.chapter });
            const title = Object.assign(document.createElement('span'), { className: 'title', textContent: c.title });
            const summary = Object.assign(document.createElement('span'), { className: 'summary', textContent: c.summary });
            a.append(num, title, summary);
            li.append(a);
            return li;
        }));
        writeHash({ lang });
        page.ready = true;
    };
    for (const b of document.querySelectorAll('.lang button')) b.addEventListener('click', () => { lang = b.dataset.lang; ms.language?.(lang); draw(); });
    ms.language?.(lang);
    draw();
}

main().catch((e) => {
    const box = document.getElementById('error');
    box.textContent = String(e?.message ?? e).split('\n')[0];
    box.hidden = false;
    page.failed = box.textContent;
    console.error(box.textContent);
});
