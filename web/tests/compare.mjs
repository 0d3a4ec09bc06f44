// The suite's golden rule (common/image/image.cpp, ms::image::compare) in JavaScript, for the browser's
// canvas against a native golden: the 3x3 edge allowance both ways, 8-connected clusters, the largest
// difference, the differing fraction and the mean absolute error. Pure: RGBA arrays in, figures out
// (web/tests/compare.test.mjs checks it against planted differences).

// maxThinRunPixels: 0, no exception (the golden rule); the browser rule's is below.
export const kGoldenRule = { pixelTolerance: 4, minClusterPixels: 16, largeDifference: 32, maxDifferingFraction: 0.001, maxMeanError: 0.5,
                             maxThinRunPixels: 0 };

export function compareRgba(a, e, width, height, opt = kGoldenRule) {
    const r = { differing: 0, meanAbsError: 0, worstDiff: 0, worstAfterAllowance: 0, largestCluster: 0, clusters: 0, failingClusters: 0,
                thinRuns: 0, largestThinRun: 0, reasons: [] };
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
        let pixels = 0, worst = 0, x0 = width, x1 = -1, y0 = height, y1 = -1;
        const stack = [i0];
        seen[i0] = 1;
        while (stack.length) {
            const i = stack.pop();
            const px = i % width, py = (i / width) | 0;
            ++pixels;
            worst = Math.max(worst, left[i]);
            x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
            for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx) {
                const nx = px + dx, ny = py + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                const j = ny * width + nx;
                if (left[j] && !seen[j]) { seen[j] = 1; stack.push(j); }
            }
        }
        ++r.clusters;
        r.largestCluster = Math.max(r.largestCluster, pixels);
        // a thin run: one row or one column, unbroken (a 1-px line one row apart, kBrowserRule)
        const thin = (x0 === x1 || y0 === y1) && pixels === Math.max(x1 - x0, y1 - y0) + 1;
        if (thin && pixels >= opt.minClusterPixels && pixels <= opt.maxThinRunPixels && worst <= opt.largeDifference) {
            ++r.thinRuns;
            r.largestThinRun = Math.max(r.largestThinRun, pixels);
            continue;  // still counted in the differing fraction and the mean
        }
        big += pixels >= opt.minClusterPixels;
        strong += worst > opt.largeDifference;
        if (pixels >= opt.minClusterPixels || worst > opt.largeDifference) ++r.failingClusters;
    }
    if (big > 0) r.reasons.push(`${big} cluster(s) of ${opt.minClusterPixels}+ differing pixels (largest ${r.largestCluster} px)` +
                                (opt.maxThinRunPixels ? ` (a one-row or one-column run of at most ${opt.maxThinRunPixels} px excepted)` : ''));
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
// A 1-px line (GL_LINES) within 1/32 px of a pixel boundary may light the next row: SwiftShader snaps
// positions to 1/16 px (SUBPIXEL_BITS 4, measured: a horizontal line at y = 4 + 0.031 lights row 3, at
// 4.032 row 4), llvmpipe to 1/256; in that row the depth test may then hide it (projections: the grid
// line z = 11 at 0.028 px from a row boundary, 20 px). So a cluster that is one row or one column,
// unbroken, at most maxThinRunPixels long, none of its pixels beyond largeDifference, does not fail as a
// cluster (it counts in the fraction and the mean); a missing object, a wrong colour or matrix (2-D
// clusters, or thousands of pixels) still fails, and so does a missing line longer than that.
export const kBrowserRule = { ...kGoldenRule, largeDifference: 96, maxLabelColourError: 16, maxThinRunPixels: 32 };
