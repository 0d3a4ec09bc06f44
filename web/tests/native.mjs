// The native programs as the browser tests' oracle: --report for a preset (its values, its viewport),
// --list-presets. Each run is an argument vector (no shell), in a temporary folder of the test's.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

// noUi: the scene alone (the browser's canvas); probe: 'X,Y', the pixel probe's --probe.
export function nativeReport(bin, { preset, lang = 'en', size = '640x360', set = {}, dir, noUi = false, probe }) {
    const tag = [preset ?? 'none', lang, size, noUi ? 'noui' : 'ui', probe ?? '', ...Object.keys(set)].join('-');
    const out = path.join(dir, `${path.basename(bin)}-${tag.replace(/[^A-Za-z0-9_.-]/g, '_')}.json`);
    const args = ['--offscreen', '--size', size, '--time', '0', '--lang', lang, '--report', out];
    if (noUi) args.push('--no-ui');
    if (probe) args.push('--probe', probe);
    if (preset) args.push('--preset', preset);
    for (const [k, v] of Object.entries(set)) args.push('--set', `${k}=${v}`);
    execFileSync(bin, args, { stdio: ['ignore', 'ignore', 'pipe'], timeout: 60000 });
    return JSON.parse(fs.readFileSync(out, 'utf8'));
}

export function nativePresets(bin, lang = 'en') {
    const text = execFileSync(bin, ['--list-presets', '--lang', lang], { encoding: 'utf8', timeout: 30000 });
    return text.split('\n').filter(Boolean).map((line) => {
        const [head, caption = ''] = line.split('\t');
        const m = head.match(/^(\S+)\s+(.*)$/);
        return { name: m[1], title: m[2].trim(), caption };
    });
}
