// The JavaScript golden rule (compare.mjs) against differences planted in a synthetic picture: each
// classic regression the C++ rule catches (a missing disc, a moved thin line, a drift) is caught here
// too, and a one-pixel edge shift is forgiven.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { compareRgba, kGoldenRule } from './compare.mjs';

const W = 64, H = 48;
function picture(draw) {  // a grey ramp with a dark square, then `draw(x, y)` -> [r,g,b] or null
    const p = new Uint8ClampedArray(W * H * 4);
    for (let y = 0; y < H; ++y) for (let x = 0; x < W; ++x) {
        const i = (y * W + x) * 4;
        let c = x >= 20 && x < 40 && y >= 10 && y < 30 ? [20, 30, 40] : [x * 3, 100, y * 4];
        c = draw?.(x, y) ?? c;
        p.set([...c, 255], i);
    }
    return p;
}

test('identical pictures pass with zero error', () => {
    const r = compareRgba(picture(), picture(), W, H);
    assert.equal(r.pass, true);
    assert.equal(r.differing, 0);
    assert.equal(r.meanAbsError, 0);
});

test('a one-pixel shift of an edge is forgiven', () => {
    const shifted = picture((x, y) => (x === 40 && y >= 10 && y < 30 ? [20, 30, 40] : null));
    assert.equal(compareRgba(shifted, picture(), W, H).pass, true);
});

test('a missing 5-px disc fails (a cluster of 16+ pixels)', () => {
    const disc = (x, y) => ((x - 10) ** 2 + (y - 38) ** 2 <= 6.25 ? [255, 255, 0] : null);
    const r = compareRgba(picture(), picture(disc), W, H);
    assert.equal(r.pass, false);
    assert.ok(r.largestCluster >= 16, JSON.stringify(r));
});

test('a single pixel far off fails (largeDifference), a small one passes', () => {
    const speck = (v) => (x, y) => (x === 50 && y === 5 ? [v, 100, 20] : null);
    assert.equal(compareRgba(picture(speck(255)), picture(), W, H).pass, false);
    assert.equal(compareRgba(picture(speck(150 + 20)), picture(speck(150)), W, H).pass, true);
});

test('a uniform drift of 3/255 fails on the mean error', () => {
    const a = picture(), e = picture();
    for (let i = 0; i < a.length; i += 4) a[i + 1] = e[i + 1] + 3;
    const r = compareRgba(a, e, W, H);
    assert.equal(r.differing, 0);
    assert.ok(r.meanAbsError > kGoldenRule.maxMeanError);
    assert.equal(r.pass, false);
});

test('a size mismatch fails', () => {
    assert.equal(compareRgba(picture(), picture().slice(4), W, H).pass, false);
});
