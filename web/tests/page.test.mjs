// The URL hash that holds a chapter's state (web/site/page.js): what hashText writes, readHash reads
// back, whatever the values hold; vectors stay readable (1,0.5,0).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { hashText, readHash, pageText, kText } from '../site/page.js';

test('a state written into the hash reads back the same', () => {
    const state = { preset: 'spot', lang: 'fr', alpha: '64', C_d: '0.2,0.6,0.9', odd: 'a&b=c #d é' };
    const text = hashText(state);
    assert.equal(text.split('&').length, 5);
    assert.deepEqual(readHash('#' + text), state);
    assert.ok(text.includes('C_d=0.2,0.6,0.9'), text);
});

test('the order is kept and empty entries are left out', () => {
    assert.equal(hashText({ preset: '', lang: 'en', alpha: '2' }), 'lang=en&alpha=2');
    assert.deepEqual(Object.keys(readHash('#preset=a&lang=en&x=1')), ['preset', 'lang', 'x']);
    assert.deepEqual(readHash(''), {});
    assert.deepEqual(readHash('#flag'), { flag: '' });
});

test("the page's own words exist in both languages", () => {
    assert.deepEqual(Object.keys(kText.fr).sort(), Object.keys(kText.en).sort());
    for (const key of Object.keys(kText.en)) {
        assert.notEqual(pageText('fr', key), pageText('en', key), key);
        assert.notEqual(pageText('fr', key), key, key);
    }
});

test('numbers as the language writes and reads them: the decimal comma in French, the point in English', async () => {
    const { decimalText, parseDecimal, rangeText } = await import('../site/panel.js');
    assert.equal(decimalText(1.8, 'fr'), '1,8');
    assert.equal(decimalText(1.8, 'en'), '1.8');
    assert.equal(decimalText(-0.25, 'fr'), '-0,25');
    assert.equal(decimalText(-0, 'fr'), '0');
    assert.equal(decimalText(64, 'fr'), '64');
    assert.equal(parseDecimal('1,8', 'fr'), 1.8);
    assert.equal(parseDecimal(' 1.8 ', 'fr'), 1.8);
    assert.equal(parseDecimal('−0,5', 'fr'), -0.5);
    assert.equal(parseDecimal('1.8', 'en'), 1.8);
    assert.equal(parseDecimal('1e-3', 'en'), 0.001);
    for (const [text, lang] of [['1,8', 'en'], ['1,000.5', 'fr'], ['1,2,3', 'fr'], ['abc', 'fr'], ['', 'en'], ['1..2', 'en'], ['0x10', 'en']])
        assert.ok(Number.isNaN(parseDecimal(text, lang)), `${lang} ${JSON.stringify(text)}`);
    assert.equal(rangeText({ min: 0.5, max: 100 }, 'fr'), '[0,5 ; 100]');
    assert.equal(rangeText({ min: -6, max: 6 }, 'en'), '[-6, 6]');
});
