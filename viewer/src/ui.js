// The panels around the 3D view: the map's source and summary, the layer switches, the legend and the
// details of the selected polytope. Text only goes in through textContent (the data holds file names).
import { COLOURS } from './scene_parts.js';
import { rampGradient } from './map_data.js';

function element(tag, text, className) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
}

function hex(colour) {
  return `#${colour.toString(16).padStart(6, '0')}`;
}

function number(value, digits = 3) {
  return Number(value).toPrecision(digits);
}

/** Title, source and the summary table. */
export function showSummary(data) {
  document.getElementById('map-name').textContent = data.map_file;
  document.getElementById('source').textContent = `built from ${data.source}`;
  const s = data.summary;
  const loops = data.loops ? String(data.loops.length) : 'unknown';
  const rows = [
    ['keyframes', s.keyframes], ['polytopes', s.polytopes], ['overlap edges', s.edges],
    ['components', s.components], ['free volume', `${number(s.total_volume_m3, 4)} m³`],
    ['loop closures', loops], ['largest correction', `${number(s.largest_correction_m)} m`],
  ];
  if (data.path) {
    const p = data.path;
    rows.push(['path', p.found ? `${number(p.length_m, 4)} m, ${p.polytopes.length} polytopes` : `none: ${p.reason}`]);
  }
  const table = document.getElementById('summary');
  for (const [key, value] of rows) {
    const tr = element('tr');
    tr.append(element('td', key), element('td', String(value)));
    table.append(tr);
  }
  if (!data.loops) table.title = data.loops_source;
  if (data.configuration_yaml) {
    const details = element('details');
    details.append(element('summary', 'build configuration'), element('pre', data.configuration_yaml));
    table.after(details);
  }
}

/** A checkbox per layer; `layers` is [{name, label, colour, object, visible}]. */
export function layerSwitches(layers, onChange) {
  const box = document.getElementById('layers');
  for (const layer of layers) {
    const label = element('label');
    const input = element('input');
    input.type = 'checkbox';
    input.checked = layer.visible;
    input.dataset.layer = layer.name;
    input.addEventListener('change', () => {
      layer.object.visible = input.checked;
      onChange();
    });
    layer.object.visible = layer.visible;
    const swatch = element('span', undefined, layer.dot ? 'dot' : 'swatch');
    swatch.style.background = layer.colour === undefined ? rampGradient() : hex(layer.colour);
    label.append(input, ' ', swatch, layer.label);
    box.append(label);
  }
}

/** The colour bar of the polytopes and the grid's scale. */
export function showLegend(scale, gridCell, data) {
  const legend = document.getElementById('legend');
  legend.replaceChildren();
  legend.append(element('div', scale.title));
  const bar = element('div', undefined, 'bar');
  bar.style.background = rampGradient();
  const range = element('div', undefined, 'range');
  range.append(element('span', scale.low), element('span', scale.high));
  legend.append(bar, range);
  const lines = [
    [COLOURS.optimised, 'trajectory, optimised poses (keyframes)'],
    [COLOURS.odometry, 'trajectory, odometry poses'],
    [COLOURS.loops, data.loops ? 'loop closures (keyframe pairs)' : 'loop closures: unknown'],
    [COLOURS.edges, 'overlap edges between polytope centres'],
  ];
  if (data.path && data.path.found) lines.push([COLOURS.path, 'path query: waypoints, its polytopes outlined']);
  for (const [colour, text] of lines) {
    const row = element('div');
    const swatch = element('span', undefined, 'swatch');
    swatch.style.background = hex(colour);
    row.append(swatch, text);
    legend.append(row);
  }
  legend.append(element('div', `grid: ${gridCell} m cells in the plane z = const (world frame, z up)`));
}

/** The details of polytope `p` (or hides the panel for null); neighbour buttons call select(id). */
export function showInfo(data, p, select) {
  const info = document.getElementById('info');
  if (!p) {
    info.hidden = true;
    return;
  }
  info.replaceChildren();
  info.hidden = false;
  const keyframe = data.keyframes[p.anchor_keyframe];
  info.append(element('h2', `polytope ${p.id}`));
  const rows = [
    ['keyframe', `${p.anchor_keyframe} (frame ${keyframe.frame_index}, ${number(keyframe.time_s, 4)} s)`],
    ['volume', `${number(p.volume_m3)} m³`],
    ['depth', `${number(p.depth_m)} m (largest inscribed ball radius)`],
    ['interior', p.interior.map((x) => x.toFixed(2)).join(', ')],
    ['before optimisation', p.odometry_exact ? 'rebuilt from its points' : 'moved with its keyframe'],
  ];
  for (const [key, value] of rows) info.append(element('div', `${key}: ${value}`));
  const neighbours = element('div', `neighbours (${p.neighbours.length}): `);
  neighbours.id = 'neighbours';
  if (p.neighbours.length === 0) neighbours.append('none');
  for (const n of p.neighbours) {
    const button = element('button', String(n));
    button.addEventListener('click', () => select(n));
    neighbours.append(button);
  }
  info.append(neighbours);
}

/** The hover label near the pointer (null hides it). */
export function showTip(text, x, y) {
  const tip = document.getElementById('tip');
  tip.hidden = text === null;
  if (text === null) return;
  tip.textContent = text;
  tip.style.left = `${x + 14}px`;
  tip.style.top = `${y + 10}px`;
}
