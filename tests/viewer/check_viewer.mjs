// The viewer in a real browser (ctest viewer_browser, tests/viewer/CMakeLists.txt): makes a small map
// with a loop (topomap simulate + build on a 1.4-lap circle), writes its page with `topomap view`, loads
// it from disk in headless Chromium (playwright-core from viewer/node_modules), and checks through
// window.topomapViewer that the page shows what the map holds: polytope meshes, loop closures,
// trajectory points, overlap edges and a path query's waypoints, compared with `topomap query info`,
// `topomap query path` and metrics.json. Then: no network request, no page error, a non-blank
// screenshot, and a synthetic click on a polytope selects it and shows its details.
// Usage: node check_viewer.mjs --topomap BIN --work DIR --chromium PATH --screenshot FILE.png
// Exit 77 (ctest: skipped) when Chromium is not installed.
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath, pathToFileURL } from 'node:url';

const args = {};
for (let k = 2; k + 1 < process.argv.length; k += 2) args[process.argv[k].replace(/^--/, '')] = process.argv[k + 1];
const here = path.dirname(fileURLToPath(import.meta.url));
const failures = [];
function check(condition, what) {
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}`);
  if (!condition) failures.push(what);
}

/** An RGB PNG of RGBA pixels, each channel cut to 5 bits, each row with the filter that sums smallest. */
function smallPng(width, height, rgba) {
  const stride = 3 * width, rows = [];
  let previous = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const row = Buffer.alloc(stride);
    for (let x = 0; x < width; ++x)
      for (let c = 0; c < 3; ++c) row[3 * x + c] = (rgba[4 * (y * width + x) + c] & 0xf8) | 4;
    let best = null;
    for (let filter = 0; filter < 5; ++filter) {
      const out = Buffer.alloc(stride + 1);
      out[0] = filter;
      let cost = 0;
      for (let i = 0; i < stride; ++i) {
        const a = i >= 3 ? row[i - 3] : 0, b = previous[i], c = i >= 3 ? previous[i - 3] : 0;
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        const predictor = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
        out[i + 1] = (row[i] - predictor) & 0xff;
        cost += out[i + 1] < 128 ? out[i + 1] : 256 - out[i + 1];
      }
      if (!best || cost < best.cost) best = { out, cost };
    }
    rows.push(best.out);
    previous = row;
  }
  const chunk = (type, data) => {
    const length = Buffer.alloc(4), crc = Buffer.alloc(4), body = Buffer.concat([Buffer.from(type), data]);
    length.writeUInt32BE(data.length);
    crc.writeUInt32BE(zlib.crc32(body));
    return Buffer.concat([length, body, crc]);
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8); // 8 bits, RGB, deflate, adaptive filters, no interlace
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', header),
    chunk('IDAT', zlib.deflateSync(Buffer.concat(rows), { level: 9, memLevel: 9 })), chunk('IEND', Buffer.alloc(0))]);
}

if (!args.chromium || !fs.existsSync(args.chromium)) {
  console.log(`SKIPPED: Chromium not found (${args.chromium || 'no --chromium'}); the Debian package chromium ` +
    '(tools/install_deps.sh installs it) is needed for the browser test of topomap view');
  process.exit(77);
}
const playwright = path.join(here, '..', '..', 'viewer', 'node_modules', 'playwright-core', 'index.mjs');
if (!fs.existsSync(playwright)) {
  console.error(`${playwright} is missing: run tools/install_deps.sh (npm ci --prefix viewer)`);
  process.exit(1);
}
const { chromium } = await import(pathToFileURL(playwright).href);

const topomap = (...a) => execFileSync(args.topomap, a, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const work = path.resolve(args.work);
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// A circle of radius 15 m driven 1.4 times at 0.8 m per frame (KITTI poses, camera frame: y down, z
// forward), so that the last keyframes revisit the first ones and loops close.
const lines = [];
for (let i = 0; i < 160; ++i) {
  const a = (i * 0.8) / 15, c = Math.cos(a), s = Math.sin(a);
  lines.push(`${c} 0 ${s} ${15 * (1 - c)} 0 1 0 0 ${-s} 0 ${c} ${15 * s}`);
}
fs.writeFileSync(path.join(work, 'circle.txt'), `${lines.join('\n')}\n`);
fs.writeFileSync(path.join(work, 'config.yaml'), 'loop_min_keyframe_gap: 5\n');
const seq = path.join(work, 'seq'), out = path.join(work, 'map');
topomap('simulate', '--out', seq, '--frames', '160', '--trajectory', path.join(work, 'circle.txt'), '--seed', '2',
  '--threads', '2');
topomap('build', seq, '--poses', path.join(seq, 'poses_odometry.txt'), '--config', path.join(work, 'config.yaml'),
  '--out', out, '--quiet');
fs.rmSync(seq, { recursive: true, force: true }); // 60 MB of scans, no longer needed
const map = path.join(out, 'map.topomap');
const info = JSON.parse(topomap('query', map, 'info', '--json'));
const metrics = JSON.parse(fs.readFileSync(path.join(out, 'metrics.json'), 'utf8'));
// A path from the start to the keyframe pose 60 frames on (world frame, metres).
const goal = fs.readFileSync(path.join(out, 'trajectory_optimized_tum.txt'), 'utf8').split('\n')[60].split(' ').slice(1, 4);
const query = JSON.parse(topomap('query', map, 'path', '0', '0', '0', ...goal, '--json'));
check(metrics.loop_keyframes.length > 0 && metrics.loop_keyframes.length === metrics.loops,
  `the test map has loop closures (${metrics.loops}) and metrics.json lists each (${metrics.loop_keyframes.length})`);
check(query.found === true, `the path query finds a path (${query.waypoints.length} waypoints)`);

const page = path.join(work, 'map.html');
const report = topomap('view', map, '--out', page, '--points', '4000', '--path', '0', '0', '0', ...goal);
console.log(report.trim());
const refused = spawnSync(args.topomap, ['view', map, '--out', map], { encoding: 'utf8' });
check(refused.status === 1 && /--out/.test(refused.stderr), `view --out MAP is refused: ${refused.stderr.trim()}`);

const began = Date.now();
const browser = await chromium.launch({
  executablePath: args.chromium,
  // Root in a container: no sandbox; WebGL without a GPU: SwiftShader (Chromium's fallback; naming it
  // with --use-angle=swiftshader made the start several times slower here).
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--disable-dev-shm-usage'],
});
try {
  const tab = await browser.newPage({ viewport: { width: 880, height: 560 } });
  const errors = [], requests = [];
  tab.on('pageerror', (e) => errors.push(e.message));
  tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  tab.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) requests.push(r.url()); });
  await tab.goto(pathToFileURL(page).href);
  await tab.waitForFunction(() => window.topomapViewer !== undefined, null, { timeout: 120000 });
  const viewer = await tab.evaluate(() => ({ ready: window.topomapViewer.ready, error: window.topomapViewer.error,
    counts: window.topomapViewer.counts, startMs: window.topomapViewer.startMs }));
  console.log(`page loaded in ${Date.now() - began} ms (viewer start ${Math.round(viewer.startMs)} ms)`);
  check(viewer.ready === true, `the viewer started${viewer.error ? `: ${viewer.error}` : ''}`);
  const c = viewer.counts;
  check(c.polytopeMeshes === info.polytope_list.length, `polytope meshes ${c.polytopeMeshes} = polytopes in the map ${info.polytope_list.length}`);
  check(c.polytopeOutlines === info.polytope_list.length, `polytope outlines ${c.polytopeOutlines}`);
  check(c.loopEdges === metrics.loop_keyframes.length, `loop edges ${c.loopEdges} = loop closures of the build ${metrics.loop_keyframes.length}`);
  check(c.overlapEdges === info.edges, `overlap edges ${c.overlapEdges} = edges of the map ${info.edges}`);
  for (const set of ['optimised', 'odometry'])
    check(c.trajectoryPoints[set] === info.keyframes, `${set} trajectory points ${c.trajectoryPoints[set]} = keyframes ${info.keyframes}`);
  check(c.pathWaypoints === query.waypoints.length, `path waypoints ${c.pathWaypoints} = the path query's ${query.waypoints.length}`);
  check(c.points > 0 && c.points <= 4000, `keyframe points shown: ${c.points} (at most --points 4000)`);
  check(requests.length === 0, `no network request (${requests.join(', ') || 'none'})`);

  // The screenshot, decoded by the browser itself: most pixels differ from the background and it has colour.
  const png = await tab.screenshot();
  const picture = await tab.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const pixels = context.getImageData(0, 0, image.width, image.height).data;
    let differing = 0;
    const colours = new Set();
    for (let i = 0; i < pixels.length; i += 4) {
      if (Math.abs(pixels[i] - 0x1b) + Math.abs(pixels[i + 1] - 0x1f) + Math.abs(pixels[i + 2] - 0x27) > 24) ++differing;
      colours.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
    }
    return { fraction: differing / (pixels.length / 4), colours: colours.size };
  }, png.toString('base64'));
  check(picture.fraction > 0.1 && picture.colours > 200,
    `the screenshot is not blank: ${(100 * picture.fraction).toFixed(1)} % of pixels off the background, ${picture.colours} colours`);

  // A synthetic click where polytope `id` is the nearest face under the pointer selects it.
  let target = null, id = -1;
  for (id = 0; id < c.polytopeMeshes && !target; ++id) target = await tab.evaluate((k) => window.topomapViewer.clickTarget(k), id);
  --id;
  check(target !== null, `a visible point of polytope ${id} to click at: ${JSON.stringify(target)}`);
  if (target) {
    await tab.mouse.move(target.x, target.y);
    const tip = await tab.textContent('#tip');
    check(tip === `polytope ${id}`, `hovering shows "${tip}"`);
    await tab.mouse.click(target.x, target.y);
    const selected = await tab.evaluate(() => window.topomapViewer.selected);
    const details = await tab.textContent('#info');
    const polytope = info.polytope_list[id];
    check(selected === id, `the click selected polytope ${selected}`);
    check(details.includes(`polytope ${id}`) && details.includes(`keyframe: ${polytope.keyframe}`) &&
      details.includes('volume') && details.includes('depth') && details.includes('neighbours'),
      `the details name it, its keyframe, volume, depth and neighbours: "${details}"`);
  }
  // The picture of the README (docs/viewer.png): the map with the clicked polytope's details.
  // Its colours are reduced to 32 levels a channel (pixels read back by the browser through a canvas)
  // and it is encoded here with the best row filters and the strongest deflate, so that the PNG
  // committed stays small.
  if (args.screenshot) {
    await tab.mouse.move(0, 0);
    const shot = (await tab.screenshot()).toString('base64');
    const rgba = await tab.evaluate(async (base64) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      const pixels = context.getImageData(0, 0, image.width, image.height).data;
      let text = '';
      for (let i = 0; i < pixels.length; i += 8192) text += String.fromCharCode(...pixels.subarray(i, i + 8192));
      return { width: image.width, height: image.height, base64: btoa(text) };
    }, shot);
    fs.writeFileSync(args.screenshot, smallPng(rgba.width, rgba.height, Buffer.from(rgba.base64, 'base64')));
  }
  // The slider: at 0 the page shows the odometry poses, and moves back.
  await tab.evaluate(() => window.topomapViewer.setBlend(0));
  check((await tab.textContent('#morph-label')).startsWith('odometry'), 'the slider at 0 shows the odometry poses');
  check(errors.length === 0, `no page error (${errors.join('; ') || 'none'})`);
  console.log(`browser part took ${Date.now() - began} ms`);
} finally {
  await browser.close();
}
if (failures.length > 0) {
  console.error(`${failures.length} check(s) failed:\n  ${failures.join('\n  ')}`);
  process.exit(1);
}
