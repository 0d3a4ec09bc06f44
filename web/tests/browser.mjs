// Debian's chromium, headless, through puppeteer-core: WebGL 2 through SwiftShader (no GPU needed).
import puppeteer from 'puppeteer-core';

export const kChromium = process.env.MATHSYNTH_CHROMIUM || '/usr/bin/chromium';

export function launch() {
    return puppeteer.launch({
        executablePath: kChromium,
        headless: true,
        args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
               '--enable-webgl', '--disable-dev-shm-usage', '--no-first-run', '--hide-scrollbars', '--font-render-hinting=none'],
        protocolTimeout: 120000,
    });
}

/** A page that records every console error and page error into `errors`. */
export async function newPage(browser, { width = 1280, height = 720, lang = 'en-US' } = {}) {
    const page = await browser.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
    page.on('pageerror', (e) => errors.push('page: ' + String(e.message ?? e).split('\n')[0]));
    page.on('requestfailed', (r) => errors.push('request: ' + r.url() + ' ' + (r.failure()?.errorText ?? '')));
    await page.setViewport({ width, height, deviceScaleFactor: 1, isMobile: width < 600, hasTouch: width < 600 });
    await page.setExtraHTTPHeaders({ 'Accept-Language': lang });
    return { page, errors };
}
