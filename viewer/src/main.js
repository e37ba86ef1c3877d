// The viewer of `topomap view`: the map of the page's data in 3D (three.js), orbit/pan/zoom, hover and
// click on polytopes, the odometry-to-optimised slider. Bundled with three.js into one classic script
// (viewer/build.mjs). window.topomapViewer is the hook the browser test (tests/viewer/) reads.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { PoseBlend, colourScale, niceLength, rampColour, readData } from './map_data.js';
import { COLOURS, KeyframePoints, Markers, Polytopes, Segments, polyline } from './scene_parts.js';
import { layerSwitches, showInfo, showLegend, showSummary, showTip } from './ui.js';

function bounds(data, blend) {
  const box = new THREE.Box3();
  const v = new THREE.Vector3();
  for (const p of data.polytopes) {
    for (const flat of [p.v, p.vo]) for (let i = 0; i < flat.length; i += 3) box.expandByPoint(v.fromArray(flat, i));
  }
  for (const t of [0, 1]) for (const p of blend.positions(t)) box.expandByPoint(p);
  if (box.isEmpty()) box.expandByPoint(new THREE.Vector3());
  return box;
}

function start() {
  const data = readData();
  const blend = new PoseBlend(data.keyframes);
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0x1b1f27);
  document.body.prepend(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  sun.position.set(0.4, -0.6, 1);
  scene.add(sun);

  const box = bounds(data, blend);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const extent = Math.max(size.x, size.y, size.z, 1);
  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, extent / 2000, extent * 50);
  camera.up.set(0, 0, 1);
  const distance = (0.62 * extent) / Math.tan(THREE.MathUtils.degToRad(22.5));
  camera.position.copy(centre).add(new THREE.Vector3(0, -0.55, 1).normalize().multiplyScalar(distance));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.screenSpacePanning = true;
  controls.update();

  // The grid: square cells of a round length, just below the map.
  const cell = niceLength(extent / 8);
  const cells = Math.ceil(Math.max(size.x, size.y) / cell) + 2;
  const grid = new THREE.GridHelper(cells * cell, cells, 0x566075, 0x2f3644);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(centre.x, centre.y, box.min.z - 0.05 * extent);
  scene.add(grid);

  const world = new THREE.Group();
  scene.add(world);
  const polytopes = new Polytopes(data, world);
  const trajectoryOptimised = polyline(blend.positions(1), COLOURS.optimised);
  const trajectoryOdometry = polyline(blend.positions(0), COLOURS.odometry, 0.85);
  world.add(trajectoryOptimised, trajectoryOdometry);
  const keyframes = new Markers(data.keyframes.length, COLOURS.keyframes, 5, world);
  const loops = new Segments(data.loops || [], COLOURS.loops, 1, world);
  const edges = new Segments(data.edges, COLOURS.edges, 0.45, world);
  const points = new KeyframePoints(data, world);
  const path = new THREE.Group();
  world.add(path);
  const chain = new Set(data.path && data.path.found ? data.path.polytopes : []);
  let pathWaypoints = 0;
  if (data.path && data.path.found) {
    const w = [];
    for (let i = 0; i < data.path.waypoints.length; i += 3) w.push(new THREE.Vector3().fromArray(data.path.waypoints, i));
    path.add(polyline(w, COLOURS.path));
    const markers = new Markers(w.length, COLOURS.path, 7, path);
    markers.update(w);
    pathWaypoints = w.length;
  }

  const state = { t: data.initial_poses === 'odometry' ? 0 : 1, mode: 'age', selected: null };
  const render = () => renderer.render(scene, camera);
  const repaint = () => {
    const scale = colourScale(data, state.mode);
    polytopes.paint(scale.values, rampColour, state.selected, chain);
    showLegend(scale, cell, data);
    render();
  };
  const setBlend = (t) => {
    state.t = Math.min(1, Math.max(0, t));
    polytopes.setBlend(state.t);
    keyframes.update(blend.positions(state.t));
    loops.update((k) => blend.position(k, state.t));
    edges.update((k) => polytopes.centroid(k));
    points.update(blend, state.t);
    const slider = document.getElementById('morph');
    slider.value = String(Math.round(state.t * 1000));
    document.getElementById('morph-label').textContent =
      state.t === 1 ? 'optimised' : state.t === 0 ? 'odometry (before loop closure)' : `${Math.round(state.t * 100)} % optimised`;
    render();
  };
  const select = (id) => {
    state.selected = id === null || id === undefined ? null : id;
    showInfo(data, state.selected === null ? null : data.polytopes[state.selected], select);
    repaint();
  };

  showSummary(data);
  const showOdometry = data.initial_poses !== 'optimised';
  layerSwitches([
    { name: 'polytopes', label: 'polytopes (translucent)', object: polytopes.group, visible: true },
    { name: 'outlines', label: 'polytope outlines', colour: 0xffffff, object: polytopes.outlines, visible: true },
    { name: 'optimised', label: 'trajectory, optimised', colour: COLOURS.optimised, object: trajectoryOptimised,
      visible: data.initial_poses !== 'odometry' },
    { name: 'odometry', label: 'trajectory, odometry', colour: COLOURS.odometry, object: trajectoryOdometry, visible: showOdometry },
    { name: 'keyframes', label: 'keyframes (at the slider poses)', colour: COLOURS.keyframes, dot: true, object: keyframes.object, visible: true },
    { name: 'loops', label: `loop closures (${data.loops ? data.loops.length : 'unknown'})`, colour: COLOURS.loops, object: loops.object, visible: true },
    { name: 'edges', label: 'overlap edges', colour: COLOURS.edges, object: edges.object, visible: true },
    { name: 'points', label: `keyframe points (${points.count})`, colour: COLOURS.points, dot: true, object: points.markers.object, visible: points.count > 0 },
    { name: 'path', label: 'path query', colour: COLOURS.path, object: path, visible: pathWaypoints > 0 },
  ], render);
  if (!data.summary.poses_differ) {
    document.getElementById('morph-group').title = 'the odometry and optimised poses are the same';
  }
  document.getElementById('morph').addEventListener('input', (e) => setBlend(Number(e.target.value) / 1000));
  document.getElementById('colour-by').addEventListener('change', (e) => { state.mode = e.target.value; repaint(); });

  // Picking: the nearest polytope face under a point of the window.
  const raycaster = new THREE.Raycaster();
  const pickAt = (x, y) => {
    if (!polytopes.group.visible) return null;
    const r = renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - r.left) / r.width) * 2 - 1, -((y - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObjects(polytopes.group.children, false)[0];
    return hit ? hit.object.userData.polytope : null;
  };
  // A window point where a click lands on polytope `id` (not under a panel), or null.
  const clickTarget = (id) => {
    const item = polytopes.items[id];
    if (!item) return null;
    const candidates = [polytopes.centroid(id), new THREE.Vector3().fromArray(item.p.interior)];
    const a = item.attribute.array;
    for (const face of item.p.faces) {
      const c = new THREE.Vector3();
      for (const k of face) c.add(new THREE.Vector3(a[3 * k], a[3 * k + 1], a[3 * k + 2]));
      candidates.push(c.divideScalar(face.length));
    }
    const r = renderer.domElement.getBoundingClientRect();
    for (const c of candidates) {
      const p = c.clone().project(camera);
      const x = r.left + ((p.x + 1) / 2) * r.width, y = r.top + ((1 - p.y) / 2) * r.height;
      if (p.z > 1 || x < r.left || y < r.top || x >= r.right || y >= r.bottom) continue;
      if (document.elementFromPoint(x, y) === renderer.domElement && pickAt(x, y) === id) return { x, y };
    }
    return null;
  };
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 4) select(pickAt(e.clientX, e.clientY));
    down = null;
  });
  renderer.domElement.addEventListener('pointermove', (e) => {
    if (e.buttons !== 0) return showTip(null);
    const id = pickAt(e.clientX, e.clientY);
    showTip(id === null ? null : `polytope ${id}`, e.clientX, e.clientY);
  });
  renderer.domElement.addEventListener('pointerleave', () => showTip(null));
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    render();
  });

  setBlend(state.t);
  repaint();
  window.topomapViewer = {
    ready: true,
    counts: {
      polytopeMeshes: polytopes.group.children.filter((o) => o.isMesh).length,
      polytopeOutlines: polytopes.outlines.children.length,
      loopEdges: loops.attribute.count / 2,
      overlapEdges: edges.attribute.count / 2,
      trajectoryPoints: {
        optimised: trajectoryOptimised.geometry.attributes.position.count,
        odometry: trajectoryOdometry.geometry.attributes.position.count,
      },
      keyframes: keyframes.attribute.count,
      points: points.count,
      pathWaypoints,
    },
    get selected() { return state.selected; },
    get blend() { return state.t; },
    select, setBlend, pickAt, clickTarget, render,
  };
}

try {
  const began = performance.now();
  start();
  window.topomapViewer.startMs = performance.now() - began;
} catch (error) {
  const box = document.getElementById('error');
  box.hidden = false;
  box.textContent = `topomap view: the map could not be shown: ${error && error.message ? error.message : error}`;
  window.topomapViewer = { ready: false, error: String(error && error.stack ? error.stack : error) };
}
