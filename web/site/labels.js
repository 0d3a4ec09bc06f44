// Where the scene's labels go: common/ui/label_layout.cpp's placeLabels, the same rule in JavaScript
// (a label centred on its anchor, else the nearest free spot in rings of half its size: above, below,
// right, left, then the diagonals; higher priority placed first), so that the browser's labels stand
// where the native program draws them. Pure: web/tests/labels.test.mjs checks it.

const kDirections = [[0, -1], [0, 1], [1, 0], [-1, 0], [1, -1], [-1, -1], [1, 1], [-1, 1]];

const overlap = (a, as, b, bs) => a[0] < b[0] + bs[0] && b[0] < a[0] + as[0] && a[1] < b[1] + bs[1] && b[1] < a[1] + as[1];
const inside = (m, s, c) => m[0] >= c[0] && m[1] >= c[1] && m[0] + s[0] <= c[0] + c[2] && m[1] + s[1] <= c[1] + c[3];
const sameClip = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);

/** labels: [{anchor:[x,y], size:[w,h], clip:[x,y,w,h], priority}] -> each box's top-left corner. */
export function placeLabels(labels, gap = 1) {
    const order = labels.map((_, i) => i).sort((a, b) => (labels[b].priority - labels[a].priority) || (a - b));
    const placed = [];
    const out = new Array(labels.length);
    for (const index of order) {
        const l = labels[index];
        const size = [Math.max(0, l.size[0]), Math.max(0, l.size[1])];
        const centred = [l.anchor[0] - 0.5 * size[0], l.anchor[1] - 0.5 * size[1]];
        const step = [Math.max(0.5 * (size[0] + gap), 1), Math.max(0.5 * (size[1] + gap), 1)];
        const free = (m) => placed.every((p) => !sameClip(p.clip, l.clip) || !overlap(m, size, p.min, p.size));
        let reach = 0;
        for (const p of placed) if (sameClip(p.clip, l.clip)) reach = Math.max(reach, Math.abs(p.min[1] - centred[1]) + p.size[1] + size[1]);
        const lastRing = Math.ceil(reach / step[1]) + 1;
        const wantsInside = inside(centred, size, l.clip);
        let chosen = [centred[0], centred[1] - lastRing * step[1]];
        let firstFreeRing = -1;
        for (let r = 0; r <= lastRing && (firstFreeRing < 0 || r <= firstFreeRing + 2); ++r) {
            let done = false;
            for (let k = 0; k < (r === 0 ? 1 : 8) && !done; ++k) {
                const m = [centred[0] + kDirections[k][0] * r * step[0], centred[1] + kDirections[k][1] * r * step[1]];
                if (!free(m)) continue;
                if (firstFreeRing < 0) { firstFreeRing = r; chosen = m; }
                if (!wantsInside || inside(m, size, l.clip)) { chosen = m; done = true; }
            }
            if (done) break;
        }
        placed.push({ min: chosen, size, clip: l.clip });
        out[index] = chosen;
    }
    return out;
}
