// The labels' placement (web/site/labels.js), as common/ui/label_layout.cpp places them: checked on
// cases worked out by hand from the rule (centred; a second box pushed one ring up; priority first).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { placeLabels } from '../site/labels.js';

const clip = [0, 0, 200, 100];

test('a lone label is centred on its anchor', () => {
    assert.deepEqual(placeLabels([{ anchor: [50, 50], size: [20, 10], clip, priority: 0 }]), [[40, 45]]);
});

test('a second label on the same anchor goes one ring above (half its size plus the gap)', () => {
    const boxes = [{ anchor: [50, 50], size: [20, 10], clip, priority: 0 }, { anchor: [50, 50], size: [20, 10], clip, priority: 0 }];
    // step = (10.5, 5.5): ring 1 straight up is y = 45 - 5.5 = 39.5, still overlapping [45, 55)? 39.5 + 10 = 49.5 > 45: yes;
    // ring 1 below: 50.5 overlaps too; right: x = 50.5 clears [40, 60)? no (50.5 < 60); left 29.5 + 20 = 49.5 > 40: no;
    // diagonals overlap as well; ring 2 straight up: 45 - 11 = 34, 34 + 10 = 44 <= 45: free.
    assert.deepEqual(placeLabels(boxes), [[40, 45], [40, 34]]);
});

test('the higher priority keeps its place; labels in other clips do not push', () => {
    const boxes = [{ anchor: [50, 50], size: [20, 10], clip, priority: -1 }, { anchor: [50, 50], size: [20, 10], clip, priority: 0 }];
    assert.deepEqual(placeLabels(boxes)[1], [40, 45]);
    const other = [{ anchor: [50, 50], size: [20, 10], clip, priority: 0 }, { anchor: [50, 50], size: [20, 10], clip: [0, 0, 100, 100], priority: 0 }];
    assert.deepEqual(placeLabels(other), [[40, 45], [40, 45]]);
});
