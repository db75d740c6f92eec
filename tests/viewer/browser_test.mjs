// SPDX-License-Identifier: MIT
// Opens pages written by `landloc view` in headless Chromium (Debian's, driven by puppeteer-core:
// no browser download) straight from disk, as a user would: checks that the scene holds the
// expected drones and anchors, moves the time slider with the mouse, plays and pauses, follows a
// drone, saves screenshots, and fails on any console error, page error or network request (the
// page must work offline). Run by browser_test.sh; one argument, a JSON object:
//   {"nodeModules": DIR, "chromium": PATH, "shots": DIR,
//    "cases": [{"name", "html", "mds", "anchors", "setpoints", "ranges": bool, "decimated": bool}]}
import { createRequire } from 'node:module';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const config = JSON.parse(process.argv[2]);
const require = createRequire(join(config.nodeModules, 'noop.js'));
const puppeteer = require('puppeteer-core');
mkdirSync(config.shots, { recursive: true });

const failures = [];
function check(name, ok, what) {
  if (!ok) failures.push(`${name}: ${what}`);
  return ok;
}

const status = (page) =>
  page.evaluate(() => {
    const v = window.landlocView;
    return v ? { ...Object.fromEntries(Object.keys(v).map((k) => [k, v[k]])) } : null;
  });

async function nextFrames(page, count) {
  const start = (await status(page)).frames;
  await page.waitForFunction((n) => window.landlocView.frames >= n, { timeout: 60000, polling: 50 }, start + count);
}

async function runCase(browser, c) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1100, height: 700 });
  const consoleErrors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
  const url = pathToFileURL(c.html).href;
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    // Only the file itself; anything else (a CDN, a second file) means it is not self-contained.
    if (r.url() === url || r.url().startsWith('data:') || r.url().startsWith('blob:')) r.continue();
    else {
      requests.push(r.url());
      r.abort();
    }
  });
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction(() => window.landlocView && (window.landlocView.ready || window.landlocView.error),
                             { timeout: 120000, polling: 100 });
  let s = await status(page);
  const loadMs = Date.now() - t0;
  if (!check(c.name, s.error === null, `the viewer reports: ${s.error}`)) return page.close();
  await nextFrames(page, 1);
  s = await status(page);
  const sc = s.scene;
  check(c.name, sc.missionDrones === c.mds, `${sc.missionDrones} MD truth markers in the scene, expected ${c.mds}`);
  check(c.name, sc.estimateMarkers === c.mds, `${sc.estimateMarkers} MD estimate markers, expected ${c.mds}`);
  check(c.name, sc.setpointMarkers === c.setpoints, `${sc.setpointMarkers} setpoint markers, expected ${c.setpoints}`);
  check(c.name, sc.anchorsAnnounced === c.anchors, `${sc.anchorsAnnounced} announced anchors, expected ${c.anchors}`);
  check(c.name, (s.decimation > 1) === !!c.decimated, `decimation ${s.decimation} (expected ${c.decimated ? '> 1' : '1'})`);
  await page.screenshot({ path: join(config.shots, `${c.name}-start.png`) });

  // The slider, moved by the mouse as a user would.
  for (const f of [0.3, 0.8]) {
    const box = await (await page.$('#time')).boundingBox();
    await page.mouse.click(box.x + f * box.width, box.y + box.height / 2);
    await nextFrames(page, 1);
    s = await status(page);
    const want = s.begin + f * (s.end - s.begin);
    check(c.name, Math.abs(s.time - want) < 0.05 * (s.end - s.begin), `slider at ${f}: t ${s.time.toFixed(2)} s, expected ≈ ${want.toFixed(2)} s`);
    check(c.name, s.scene.visibleTruth === c.mds, `at t ${s.time.toFixed(2)} s ${s.scene.visibleTruth} of ${c.mds} MDs visible`);
    check(c.name, c.ranges ? s.scene.rangeLines > 0 : s.scene.rangeLines === 0, `${s.scene.rangeLines} range lines at t ${s.time.toFixed(2)} s`);
    check(c.name, s.scene.trailPoints > 0, 'no trail drawn');
  }
  await page.screenshot({ path: join(config.shots, `${c.name}-slider.png`) });
  // What was drawn, not only what the scene graph holds: the middle of the screenshot (no panel
  // there) must show coloured drones and trails, not just the grey floor.
  const shot = await page.screenshot({ encoding: 'base64' });
  const coloured = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const cv = document.createElement('canvas');
    cv.width = img.width;
    cv.height = img.height;
    const ctx = cv.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const w = Math.round(img.width * 0.3);
    const h = Math.round(img.height * 0.3);
    const px = ctx.getImageData(Math.round(img.width * 0.35), Math.round(img.height * 0.3), w, h).data;
    let n = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (Math.max(px[i], px[i + 1], px[i + 2]) - Math.min(px[i], px[i + 1], px[i + 2]) > 60) n += 1;
    }
    return n;
  }, shot);
  check(c.name, coloured > 100, `only ${coloured} coloured pixels in the middle of the screenshot: the scene did not render`);

  // Play, then pause: time runs, then stops.
  await page.select('#speed', '10');
  check(c.name, (await status(page)).speed === 10, 'the speed select did not set 10x');
  await page.select('#speed', '1');  // at 10x the run would end (and pause by itself) between the clicks below
  const before = s.time;
  await page.click('#play');
  await page.waitForFunction((t) => window.landlocView.time > t + 0.05, { timeout: 60000, polling: 50 }, before);
  check(c.name, (await status(page)).playing, 'not playing after the play button');
  await page.click('#play');
  s = await status(page);
  check(c.name, !s.playing, 'still playing after the second click');

  // The same from the keyboard: space on the focused slider.
  await page.focus('#time');
  await page.keyboard.press('Space');
  check(c.name, (await status(page)).playing, 'space did not start playing');
  await page.keyboard.press('Space');
  check(c.name, !(await status(page)).playing, 'a second space did not pause');

  // Follow the first drone: the camera goes with it.
  await page.select('#follow', '0');
  await nextFrames(page, 2);
  s = await status(page);
  check(c.name, s.follow === 0, `follow is ${s.follow}, expected 0`);
  await page.screenshot({ path: join(config.shots, `${c.name}-follow.png`) });

  check(c.name, consoleErrors.length === 0, `console errors: ${consoleErrors.join(' | ')}`);
  check(c.name, requests.length === 0, `the page requested ${requests.join(', ')} (it must be self-contained)`);
  const size = (await page.evaluate(() => document.documentElement.outerHTML.length)) / 1e6;
  console.log(`${c.name}: ${c.mds} MDs, ${c.anchors} anchors, ${s.samples} samples, decimation ${s.decimation}, ` +
              `${size.toFixed(1)} MB page loaded in ${loadMs} ms, ${coloured} coloured pixels mid-screen; last frame: update ${s.updateMs.toFixed(1)} ms, ` +
              `render ${s.renderMs.toFixed(1)} ms (software WebGL)`);
  await page.close();
}

const browser = await puppeteer.launch({
  executablePath: config.chromium,
  headless: true,
  // Root in CI needs --no-sandbox; SwiftShader is Chromium's software WebGL where there is no GPU.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--mute-audio'],
});
try {
  for (const c of config.cases) {
    try {
      await runCase(browser, c);
    } catch (e) {
      failures.push(`${c.name}: ${e.message}`);
    }
  }
} finally {
  await browser.close();
}
if (failures.length) {
  for (const f of failures) console.error(`FAIL ${f}`);
  process.exit(1);
}
console.log(`all ${config.cases.length} pages passed; screenshots in ${config.shots}`);
