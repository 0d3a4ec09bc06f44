// The JavaScript golden rule (compare.mjs) against differences planted in a synthetic picture: each
// classic regression the C++ rule catches (a missing disc, a moved thin line, a drift) is caught here
// too, and a one-pixel edge shift is forgiven.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { compareRgba, kBrowserRule, kGoldenRule } from './compare.mjs';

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

// The browser rule's one exception: a 1-px line one row apart (SwiftShader's 1/16 px snapping), as
// measured in projections (a 20-px run, 33/255), passes; what it must not forgive still fails.
test('the browser rule forgives a one-row run of a missing line, 32 px at most, nothing thicker', () => {
    const BW = 300, BH = 200;  // 40 px are 0.067 % of it: each case below fails (or not) on its cluster alone
    const big = (draw) => {
        const p = new Uint8ClampedArray(BW * BH * 4);
        for (let i = 0; i < BW * BH; ++i) p.set([...(draw(i % BW, (i / BW) | 0) ?? [i % BW % 256, 100, 60]), 255], i * 4);
        return p;
    };
    const run = (x0, len, rows = 1, v = [84, 84, 84]) => (x, y) => (x >= x0 && x < x0 + len && y >= 40 && y < 40 + rows ? v : null);
    const ground = (x, y) => (y >= 38 ? [51, 58, 51] : null);
    const withLine = (line) => big((x, y) => line(x, y) ?? ground(x, y));
    const measured = compareRgba(big(ground), withLine(run(5, 20)), BW, BH, kBrowserRule);
    assert.equal(measured.pass, true, JSON.stringify(measured));
    assert.equal(measured.thinRuns, 1);
    assert.equal(measured.largestThinRun, 20);
    assert.ok(measured.differing === 20, 'still counted as differing pixels');
    assert.equal(compareRgba(big(ground), withLine(run(5, 20)), BW, BH, kGoldenRule).pass, false, 'the golden rule');
    // longer than 32 px, two rows thick (a missing bar), or far off in colour (a wrong colour): fail
    assert.equal(compareRgba(big(ground), withLine(run(5, 40)), BW, BH, kBrowserRule).pass, false, '40 px');
    assert.equal(compareRgba(big(ground), withLine(run(5, 10, 2)), BW, BH, kBrowserRule).pass, false, '2 rows');
    assert.equal(compareRgba(big(ground), withLine(run(5, 20, 1, [255, 255, 0])), BW, BH, kBrowserRule).pass, false, 'far off');
    // a missing object (a 5-px disc, as faint as the line) is not a run: it fails the browser rule too
    const disc = (x, y) => ((x - 60) ** 2 + (y - 60) ** 2 <= 6.25 ? [84, 84, 84] : null);
    const missing = compareRgba(big(ground), withLine(disc), BW, BH, kBrowserRule);
    assert.equal(missing.pass, false, 'a missing disc');
    assert.equal(missing.thinRuns, 0);
    // a run broken in two is two runs, each judged alone; an L-shaped cluster is not a run
    const ell = (x, y) => (run(5, 20)(x, y) ?? (x === 5 && y >= 30 && y < 40 ? [84, 84, 84] : null));
    assert.equal(compareRgba(big(ground), withLine(ell), BW, BH, kBrowserRule).pass, false, 'an L');
});
