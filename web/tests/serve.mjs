// A static server for the tests: the site folder on 127.0.0.1 at a free port (never another address),
// with the types a browser needs for ES modules and WebAssembly. Files outside the folder are refused.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const kTypes = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
                 '.css': 'text/css', '.json': 'application/json', '.wasm': 'application/wasm', '.data': 'application/octet-stream',
                 '.woff2': 'font/woff2', '.png': 'image/png', '.svg': 'image/svg+xml' };

export function serve(root) {
    const base = path.resolve(root);
    const server = http.createServer((req, res) => {
        const rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
        const file = path.resolve(base, '.' + (rel.endsWith('/') ? rel + 'index.html' : rel));
        if (!file.startsWith(base + path.sep) && file !== base) { res.writeHead(403).end(); return; }
        fs.stat(file, (err, st) => {
            if (err || !st.isFile()) { res.writeHead(404).end('not found: ' + rel); return; }
            res.writeHead(200, { 'Content-Type': kTypes[path.extname(file)] ?? 'application/octet-stream', 'Content-Length': st.size,
                                 'Cache-Control': 'no-store' });
            fs.createReadStream(file).pipe(res);
        });
    });
    return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({ server, url: `http://127.0.0.1:${server.address().port}/` })));
}
