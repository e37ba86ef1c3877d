// The map's data as `topomap view` embeds it (docs/formats.md, "The viewer"), and what the viewer
// derives from it: keyframe poses between the odometry (t = 0) and the optimised ones (t = 1), and the
// polytope colours. World frame (z up), metres.
import * as THREE from 'three';

/** The JSON object of the page's <script id="topomap-data">. */
export function readData() {
  const element = document.getElementById('topomap-data');
  return JSON.parse(element.textContent);
}

/** A keyframe's [x, y, z, qx, qy, qz, qw] as a position and a quaternion. */
function split(pose) {
  return {
    position: new THREE.Vector3(pose[0], pose[1], pose[2]),
    rotation: new THREE.Quaternion(pose[3], pose[4], pose[5], pose[6]).normalize(),
  };
}

/** Keyframe poses interpolated between the two pose sets: position linearly, rotation by slerp. */
export class PoseBlend {
  constructor(keyframes) {
    this.odometry = keyframes.map((k) => split(k.odometry));
    this.optimised = keyframes.map((k) => split(k.optimised));
  }
  /** T_world_keyframe of keyframe k at blend t in [0, 1] as a Matrix4. */
  matrix(k, t) {
    const a = this.odometry[k], b = this.optimised[k];
    const position = new THREE.Vector3().lerpVectors(a.position, b.position, t);
    const rotation = new THREE.Quaternion().slerpQuaternions(a.rotation, b.rotation, t);
    return new THREE.Matrix4().compose(position, rotation, new THREE.Vector3(1, 1, 1));
  }
  position(k, t) {
    return new THREE.Vector3().lerpVectors(this.odometry[k].position, this.optimised[k].position, t);
  }
  positions(t) {
    return this.optimised.map((_, k) => this.position(k, t));
  }
}

// A perceptually ordered ramp (dark blue, teal, green, yellow), as [position, r, g, b].
const RAMP = [
  [0.0, 0.27, 0.0, 0.33], [0.25, 0.23, 0.32, 0.55], [0.5, 0.13, 0.57, 0.55],
  [0.75, 0.37, 0.79, 0.38], [1.0, 0.99, 0.91, 0.14],
];

/** The ramp's colour at s in [0, 1]. */
export function rampColour(s) {
  const x = Math.min(1, Math.max(0, s));
  for (let k = 1; k < RAMP.length; ++k) {
    if (x <= RAMP[k][0]) {
      const [p0, ...c0] = RAMP[k - 1], [p1, ...c1] = RAMP[k];
      const f = (x - p0) / (p1 - p0);
      return new THREE.Color(c0[0] + f * (c1[0] - c0[0]), c0[1] + f * (c1[1] - c0[1]), c0[2] + f * (c1[2] - c0[2]));
    }
  }
  return new THREE.Color(...RAMP[RAMP.length - 1].slice(1));
}

/** CSS gradient of the ramp, for the legend. */
export function rampGradient() {
  const stops = RAMP.map(([p]) => `#${rampColour(p).getHexString()} ${p * 100}%`);
  return `linear-gradient(to right, ${stops.join(', ')})`;
}

/**
 * For each polytope a value in [0, 1] and the legend's ends: `age` is the anchor keyframe's position in
 * the map (oldest 0), `volume` the volume on a logarithmic scale.
 */
export function colourScale(data, mode) {
  const polytopes = data.polytopes;
  if (mode === 'volume') {
    const logs = polytopes.map((p) => Math.log(Math.max(p.volume_m3, 1e-9)));
    const lo = Math.min(...logs), hi = Math.max(...logs);
    return {
      values: logs.map((l) => (hi > lo ? (l - lo) / (hi - lo) : 0.5)),
      low: `${Math.exp(lo).toPrecision(3)} m³`,
      high: `${Math.exp(hi).toPrecision(3)} m³`,
      title: 'polytope volume (log scale)',
    };
  }
  const last = Math.max(1, data.keyframes.length - 1);
  return {
    values: polytopes.map((p) => p.anchor_keyframe / last),
    low: 'keyframe 0 (first)',
    high: `keyframe ${last} (last)`,
    title: 'anchor keyframe age',
  };
}

/** A length in metres rounded to 1, 2 or 5 times a power of ten, at most `metres`. */
export function niceLength(metres) {
  const power = 10 ** Math.floor(Math.log10(Math.max(metres, 1e-6)));
  for (const m of [5, 2, 1]) if (m * power <= metres) return m * power;
  return power;
}
