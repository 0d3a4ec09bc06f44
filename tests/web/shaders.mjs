// Every shader of the project compiled as GLSL ES 3.00 in Debian's headless Chromium (WebGL 2
// through SwiftShader), with the module's own loader and rewrite (ms.checkShaders, common/web/
// shader_check.cpp). A shader of shaders/common or of a chapter the module holds must compile
// and link; a chapter not in the web build yet (its demo still draws with ImGui) is listed, not
// failed.   node tests/web/shaders.mjs build-web/site   (exit 0: all good, 1: a failure)
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(process.argv[2] || path.join(here, '../../build-web/site'));
if (!fs.existsSync(path.join(site, 'mathsynth.js'))) {
  console.error(`shaders: ${site}/mathsynth.js not found: build the site first (./run web --build)`);
  process.exit(2);
}
// web/node_modules (web/package-lock.json pins puppeteer-core), or MATHSYNTH_NODE_MODULES.
const modules = process.env.MATHSYNTH_NODE_MODULES || path.join(here, '../../web/node_modules');
const puppeteerPath = path.join(modules, 'puppeteer-core/lib/esm/puppeteer/puppeteer-core.js');
if (!fs.existsSync(puppeteerPath)) {
  console.error(`shaders: puppeteer-core not found in web/node_modules: run npm ci in web/ (./run web does)`);
  process.exit(2);
}
const { default: puppeteer } = await import(puppeteerPath);

const types = { '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json', '.data': 'application/octet-stream' };
const page = '<!doctype html><meta charset="utf-8"><canvas id="c" width="64" height="64"></canvas>';
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://x');
  if (url.pathname === '/__shaders.html') return res.writeHead(200, { 'Content-Type': 'text/html' }).end(page);
  const file = path.join(site, path.normalize(url.pathname).replace(/^([/\\])+/, ''));
  if (!file.startsWith(site) || !fs.existsSync(file) || !fs.statSync(file).isFile()) return res.writeHead(404).end();
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}`;
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
let code = 1;
try {
  const tab = await browser.newPage();
  await tab.goto(`${base}/__shaders.html`);
  const result = await tab.evaluate(async (api) => {
    const { loadMathsynth } = await import(api);
    const ms = await loadMathsynth();
    return { chapters: ms.chapters().map((c) => c.id), report: ms.checkShaders(document.getElementById('c')) };
  }, `${base}/mathsynth-api.js`);
  const { chapters, report } = result;
  if (report.error) throw new Error(report.error);
  // shaders/NN_ID/...: chapter ID's; shaders/common/...: everyone's.
  const owner = (file) => (file.startsWith('common/') ? 'common' : file.split('/')[0].replace(/^\d+_/, ''));
  const inBuild = (file) => owner(file) === 'common' || chapters.includes(owner(file));
  const failures = report.failed.filter((f) => inBuild(f.file));
  const later = report.failed.filter((f) => !inBuild(f.file));
  console.log(`shaders: ${report.files} files on ${report.renderer}: ${report.compiled} stages compiled, ${report.linked} programs linked`);
  for (const f of failures) console.log(`FAIL ${f.file}: ${f.error}`);
  const waiting = [...new Set(later.map((f) => owner(f.file)))];
  if (waiting.length) console.log(`not in the web build yet (${waiting.join(', ')}): ${later.length} failures listed, not counted`);
  for (const f of later) console.log(`  later ${f.file}: ${f.error}`);
  code = failures.length ? 1 : 0;
} catch (e) {
  console.error(`shaders: ${e.message}`);
} finally {
  await browser.close();
  server.close();
}
process.exit(code);
