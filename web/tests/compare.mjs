// The suite's golden rule (common/image/image.cpp, ms::image::compare) in JavaScript, for the browser's
// canvas against a native golden: the 3x3 edge allowance both ways, 8-connected clusters, the largest
// difference, the differing fraction and the mean absolute error. Pure: RGBA arrays in, figures out
// (web/tests/compare.test.mjs checks it against planted differences).

export const kGoldenRule = { pixelTolerance: 4, minClusterPixels: 16, largeDifference: 32, maxDifferingFraction: 0.001, maxMeanError: 0.5 };

export function compareRgba(a, e, width, height, opt = kGoldenRule) {
    const r = { differing: 0, meanAbsError: 0, worstDiff: 0, worstAfterAllowance: 0, largestCluster: 0, clusters: 0, failingClusters: 0, reasons: [] };
    if (a.length !== e.length || a.length !== width * height * 4) { r.reasons.push('size mismatch'); r.pass = false; return r; }
    let sumAbs = 0;
    for (let i = 0; i < a.length; i += 4) for (let c = 0; c < 3; ++c) sumAbs += Math.abs(a[i + c] - e[i + c]);
    r.meanAbsError = sumAbs / (a.length / 4 * 3);
    const diff = (p, i, q, j) => Math.max(Math.abs(p[i] - q[j]), Math.abs(p[i + 1] - q[j + 1]), Math.abs(p[i + 2] - q[j + 2]), Math.abs(p[i + 3] - q[j + 3]));
    const left = new Int32Array(width * height);
    for (let y = 0; y < height; ++y) for (let x = 0; x < width; ++x) {
        const i = (y * width + x) * 4;
        const direct = diff(a, i, e, i);
        r.worstDiff = Math.max(r.worstDiff, direct);
        if (direct <= opt.pixelTolerance) continue;
        const nearest = (from, to) => {
            let best = direct;
            for (let dy = -1; dy <= 1 && best > 0; ++dy) for (let dx = -1; dx <= 1; ++dx) {
                const nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                best = Math.min(best, diff(from, i, to, (ny * width + nx) * 4));
            }
            return best;
        };
        const best = Math.max(nearest(a, e), nearest(e, a));
        if (best <= opt.pixelTolerance) continue;
        left[y * width + x] = best;
        ++r.differing;
        r.worstAfterAllowance = Math.max(r.worstAfterAllowance, best);
    }
    r.differingFraction = r.differing / (width * height);
    const seen = new Uint8Array(width * height);
    let big = 0, strong = 0;
    for (let i0 = 0; i0 < left.length; ++i0) {
        if (!left[i0] || seen[i0]) continue;
        let pixels = 0, worst = 0;
        const stack = [i0];
        seen[i0] = 1;
        while (stack.length) {
            const i = stack.pop();
            const px = i % width, py = (i / width) | 0;
            ++pixels;
            worst = Math.max(worst, left[i]);
            for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx) {
                const nx = px + dx, ny = py + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                const j = ny * width + nx;
                if (left[j] && !seen[j]) { seen[j] = 1; stack.push(j); }
            }
        }
        ++r.clusters;
        r.largestCluster = Math.max(r.largestCluster, pixels);
        big += pixels >= opt.minClusterPixels;
        strong += worst > opt.largeDifference;
        if (pixels >= opt.minClusterPixels || worst > opt.largeDifference) ++r.failingClusters;
    }
    if (big > 0) r.reasons.push(`${big} cluster(s) of ${opt.minClusterPixels}+ differing pixels (largest ${r.largestCluster} px)`);
    if (strong > 0) r.reasons.push(`${strong} cluster(s) with a pixel off by more than ${opt.largeDifference}/255 after the 3x3 allowance (worst ${r.worstAfterAllowance}/255)`);
    if (r.differingFraction > opt.maxDifferingFraction) r.reasons.push(`${(100 * r.differingFraction).toFixed(3)} % of the pixels differ (at most ${100 * opt.maxDifferingFraction} %)`);
    if (r.meanAbsError > opt.maxMeanError) r.reasons.push(`mean error ${r.meanAbsError.toFixed(3)}/255 (at most ${opt.maxMeanError})`);
    r.pass = r.reasons.length === 0;
    return r;
}

// The browser rule (docs/web.md, "The browser rule", has the differences measured that set it):
// SwiftShader (the browser) against llvmpipe (the goldens) is the golden rule but for single specks on
// thin lines (up to 78/255 measured, in clusters of 1-2 px: largeDifference 96); the scene labels,
// whose glyphs the browser's font engine sets (not ImGui's), are taken out of that comparison and
// each label box's average colour must be within maxLabelColourError/255 of the golden's (4-7 measured;
// a missing label is the scene's colour instead of a dark box with ink: tens).
export const kBrowserRule = { ...kGoldenRule, largeDifference: 96, maxLabelColourError: 16 };
