// mathsynth in the browser: the JS API over the wasm module's C functions (common/web/exports.cpp).
// Its contract with the pages is docs/web-api.md; the pages use only this file.
//
//   import { loadMathsynth } from './mathsynth-api.js';
//   const ms = await loadMathsynth();
//   const demo = await ms.open({canvas, chapter: 'lighting', lang: 'fr', preset: 'spot', set: {alpha: '64'}});
//   demo.onChange(state => panel.draw(state));
import createMathsynth from './mathsynth.js';

let loading = null;
let canvasCount = 0;

// A one-line text from the module, or an Error for a non-empty one.
function check(text) {
  if (text) throw new Error(text);
}

// `set: {NAME: TEXT}` as the module's NAME=TEXT lines (a line break inside a value would make it
// two assignments: refused here, as the command line would refuse the value).
function assignments(set) {
  const lines = [];
  for (const [name, value] of Object.entries(set || {})) {
    const text = String(value);
    if (/[\r\n]/.test(name) || /[\r\n]/.test(text)) throw new Error(`bad value for ${name}: a line break is not allowed`);
    lines.push(`${name}=${text}`);
  }
  return lines.join('\n');
}

class Demo {
  constructor(module, handle, canvas) {
    this._m = module;
    this._h = handle;
    this._canvas = canvas;
    this._listeners = [];
    this._state = null;
    this._closed = false;
    this._resizeObserver = null;
    this._call = (name, ret, types, args) => module.ccall(name, ret, types, args);
    this._fitCanvas();
    if (typeof ResizeObserver !== 'undefined') {
      this._resizeObserver = new ResizeObserver(() => this._fitCanvas());
      this._resizeObserver.observe(canvas);
    }
    this._tick = (now) => {
      if (this._closed) return;
      const r = this._call('ms_frame', 'number', ['number', 'number'], [this._h, now]);
      if (r === 1) {
        this._state = null;
        const state = this.state();
        for (const cb of this._listeners) cb(state);
      } else if (r < 0) {
        const error = this._call('ms_error', 'string', [], []);
        if (error !== this._lastError) console.error(`mathsynth: ${error}`);  // once, not every frame
        this._lastError = error;
      }
      this._raf = requestAnimationFrame(this._tick);
    };
  }

  _start() {
    this._tick(performance.now());  // the first frame now, so that state() is fresh at once
  }

  // The drawing buffer follows the canvas's CSS size times devicePixelRatio.
  _fitCanvas() {
    const rect = this._canvas.getBoundingClientRect();
    if (rect.width > 0 && rect.height > 0) this.resize(rect.width, rect.height, window.devicePixelRatio || 1);
  }

  _string(name, types, args) {
    if (this._closed) throw new Error('this chapter is closed');
    return this._call(name, 'string', ['number', ...types], [this._h, ...args]);
  }

  state() {
    if (!this._state) this._state = JSON.parse(this._string('ms_state', [], []));
    return this._state;
  }

  _changed(error) {
    if (!error) this._state = null;
    return error;
  }

  set(name, text) { return this._changed(this._string('ms_set', ['string', 'string'], [String(name), String(text)])); }

  // A record action: {preset: NAME} or {set: {NAME: TEXT, ...}} (one change: all or none).
  apply(action) {
    let preset = '', lines = '';
    if (action && typeof action.preset === 'string' && action.preset) {
      preset = action.preset;
    } else if (action && action.set && typeof action.set === 'object') {
      try {
        lines = assignments(action.set);
      } catch (e) {
        return e.message;
      }
    } else {
      return 'unknown action: allowed {preset: NAME} or {set: {NAME: TEXT, ...}}';
    }
    return this._changed(this._string('ms_apply', ['string', 'string'], [preset, lines]));
  }

  preset(name) { return this._changed(this._string('ms_preset', ['string'], [String(name)])); }
  step(direction) { this._string('ms_step', ['number'], [direction < 0 ? -1 : 1]); this._state = null; }
  reset() { this._string('ms_reset', [], []); this._state = null; }

  language(lang) {
    check(this._call('ms_language', 'string', ['string'], [String(lang)]));
    this._state = null;
  }

  click(x, y) { this._string('ms_click', ['number', 'number'], [x, y]); this._state = null; }
  orbit(dx, dy) { this._string('ms_orbit', ['number', 'number'], [dx, dy]); this._state = null; }
  zoom(factor) { this._string('ms_zoom', ['number'], [factor]); this._state = null; }

  resize(cssWidth, cssHeight, ratio = window.devicePixelRatio || 1) {
    const w = Math.max(1, Math.round(cssWidth * ratio)), h = Math.max(1, Math.round(cssHeight * ratio));
    if (this._canvas.width !== w) this._canvas.width = w;
    if (this._canvas.height !== h) this._canvas.height = h;
    this._string('ms_resize', ['number', 'number', 'number'], [w, h, ratio]);
    this._state = null;
  }

  onChange(cb) { this._listeners.push(cb); }

  close() {
    if (this._closed) return;
    cancelAnimationFrame(this._raf);
    if (this._resizeObserver) this._resizeObserver.disconnect();
    this._call('ms_close', null, ['number'], [this._h]);
    this._closed = true;
    this._listeners = [];
  }
}

class Mathsynth {
  constructor(module) { this._m = module; }

  chapters() { return JSON.parse(this._m.ccall('ms_chapters', 'string', [], [])); }

  language(lang) { check(this._m.ccall('ms_language', 'string', ['string'], [String(lang)])); }

  // Opens a chapter on `canvas`; throws Error(one line) for a bad chapter, preset, name or value.
  async open({ canvas, chapter, lang, preset = '', set = {} }) {
    if (!(canvas instanceof HTMLCanvasElement)) throw new Error('open: canvas must be a <canvas> element');
    if (lang) this.language(lang);
    if (!canvas.id) canvas.id = `mathsynth-canvas-${++canvasCount}`;
    const handle = this._m.ccall('ms_open', 'number', ['string', 'string', 'string', 'string'],
                                 [String(chapter), `#${canvas.id}`, String(preset || ''), assignments(set)]);
    if (!handle) throw new Error(this._m.ccall('ms_error', 'string', [], []));
    const demo = new Demo(this._m, handle, canvas);
    demo._start();
    return demo;
  }

  // Every shader of the project compiled as GLSL ES 3.00 on `canvas` (the test of the web build).
  checkShaders(canvas) {
    if (!canvas.id) canvas.id = `mathsynth-canvas-${++canvasCount}`;
    return JSON.parse(this._m.ccall('ms_check_shaders', 'string', ['string'], [`#${canvas.id}`]));
  }
}

// Loads the module once (mathsynth.js and .wasm beside this file, the data embedded); `lang` 'fr' | 'en'.
export function loadMathsynth({ lang = 'en' } = {}) {
  if (!loading) {
    loading = createMathsynth({
      // mathsynth.wasm beside this file, whatever folder the page is in.
      locateFile: (path) => new URL(path, import.meta.url).href,
      print: (text) => console.log(text),
      printErr: (text) => console.warn(text),
    }).then((module) => {
      check(module.ccall('ms_init', 'string', ['string'], [lang]));
      return new Mathsynth(module);
    });
  }
  return loading;
}
