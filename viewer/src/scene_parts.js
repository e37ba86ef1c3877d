// The 3D objects of the viewer, each built once from the map's data and moved by setBlend(t): t = 0
// places everything by the odometry poses, t = 1 by the optimised ones (map_data.js, PoseBlend).
import * as THREE from 'three';

export const COLOURS = {
  optimised: 0xff8c42, odometry: 0x8fa3bf, keyframes: 0xffffff, loops: 0xff3d7f,
  edges: 0x5ad1e6, path: 0x7cfc00, points: 0xc0c4cc, selected: 0xffffff,
};

function lineMaterial(colour, opacity = 1) {
  return new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity });
}

/** Fan triangles and the unique edges of a polytope's faces (vertex index lists). */
function topology(faces) {
  const triangles = [], edges = [], seen = new Set();
  for (const face of faces) {
    for (let k = 1; k + 1 < face.length; ++k) triangles.push(face[0], face[k], face[k + 1]);
    for (let k = 0; k < face.length; ++k) {
      const a = face[k], b = face[(k + 1) % face.length];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!seen.has(key)) { seen.add(key); edges.push(a, b); }
    }
  }
  return { triangles, edges };
}

/** One translucent mesh and one outline per polytope; their vertices blend between `vo` and `v`. */
export class Polytopes {
  constructor(data, parent) {
    this.group = new THREE.Group();
    this.outlines = new THREE.Group();
    parent.add(this.group, this.outlines);
    this.items = data.polytopes.map((p) => {
      const before = new Float32Array(p.vo), after = new Float32Array(p.v);
      const attribute = new THREE.BufferAttribute(new Float32Array(after), 3);
      const { triangles, edges } = topology(p.faces);
      const meshGeometry = new THREE.BufferGeometry();
      meshGeometry.setAttribute('position', attribute);
      meshGeometry.setIndex(triangles);
      const lineGeometry = new THREE.BufferGeometry();
      lineGeometry.setAttribute('position', attribute);
      lineGeometry.setIndex(edges);
      const material = new THREE.MeshPhongMaterial({
        transparent: true, opacity: 0.28, depthWrite: false, side: THREE.DoubleSide, flatShading: true,
        shininess: 10,
      });
      const mesh = new THREE.Mesh(meshGeometry, material);
      mesh.userData.polytope = p.id;
      const outline = new THREE.LineSegments(lineGeometry, lineMaterial(0xffffff, 0.55));
      this.group.add(mesh);
      this.outlines.add(outline);
      return { p, mesh, outline, attribute, before, after, colour: new THREE.Color() };
    });
  }
  setBlend(t) {
    for (const item of this.items) {
      const out = item.attribute.array;
      for (let i = 0; i < out.length; ++i) out[i] = item.before[i] + t * (item.after[i] - item.before[i]);
      item.attribute.needsUpdate = true;
      item.mesh.geometry.computeBoundingSphere();
      item.mesh.geometry.computeBoundingBox();
    }
  }
  /** Mean of polytope k's current vertices. */
  centroid(k) {
    const a = this.items[k].attribute.array, c = new THREE.Vector3();
    for (let i = 0; i < a.length; i += 3) c.x += a[i], c.y += a[i + 1], c.z += a[i + 2];
    return c.divideScalar(a.length / 3);
  }
  /** Colours from values in [0, 1]; the selected polytope and the path's chain stand out. */
  paint(values, ramp, selected, chain) {
    this.items.forEach((item, k) => {
      item.colour.copy(ramp(values[k]));
      const picked = k === selected;
      item.mesh.material.color.copy(item.colour);
      item.mesh.material.emissive.setHex(picked ? 0x444444 : 0x000000);
      item.mesh.material.opacity = picked ? 0.6 : 0.28;
      const outline = picked ? COLOURS.selected : chain.has(k) ? COLOURS.path : item.colour.getHex();
      item.outline.material.color.setHex(outline);
      item.outline.material.opacity = picked || chain.has(k) ? 1 : 0.55;
    });
  }
}

/** A polyline through fixed points (the two trajectories). */
export function polyline(points, colour, opacity = 1) {
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  return new THREE.Line(geometry, lineMaterial(colour, opacity));
}

/** Segments between pairs of points given by a function of the blend (loop closures, connectivity). */
export class Segments {
  constructor(pairs, colour, opacity, parent) {
    this.pairs = pairs;
    this.attribute = new THREE.BufferAttribute(new Float32Array(pairs.length * 6), 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.attribute);
    this.object = new THREE.LineSegments(geometry, lineMaterial(colour, opacity));
    parent.add(this.object);
  }
  update(pointOf) {
    this.pairs.forEach(([a, b], k) => {
      this.attribute.setXYZ(2 * k, ...pointOf(a).toArray());
      this.attribute.setXYZ(2 * k + 1, ...pointOf(b).toArray());
    });
    this.attribute.needsUpdate = true;
    this.object.geometry.computeBoundingSphere();
  }
}

/** Round markers of a fixed size in pixels whose positions are recomputed on each blend. */
export class Markers {
  constructor(count, colour, size, parent) {
    this.attribute = new THREE.BufferAttribute(new Float32Array(count * 3), 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.attribute);
    const material = new THREE.PointsMaterial({ color: colour, size, sizeAttenuation: false });
    this.object = new THREE.Points(geometry, material);
    parent.add(this.object);
  }
  update(positions) {
    positions.forEach((p, k) => this.attribute.setXYZ(k, p.x, p.y, p.z));
    this.attribute.needsUpdate = true;
    this.object.geometry.computeBoundingSphere();
  }
}

/** The decimated keyframe points: stored in their keyframe's frame, placed by its blended pose. */
export class KeyframePoints {
  constructor(data, parent) {
    this.clouds = data.points || [];
    const count = this.clouds.reduce((n, c) => n + c.local.length / 3, 0);
    this.markers = new Markers(count, COLOURS.points, 1.5, parent);
    this.count = count;
  }
  update(blend, t) {
    const out = [], p = new THREE.Vector3();
    for (const cloud of this.clouds) {
      const T = blend.matrix(cloud.keyframe, t);
      for (let i = 0; i < cloud.local.length; i += 3) {
        out.push(p.set(cloud.local[i], cloud.local[i + 1], cloud.local[i + 2]).clone().applyMatrix4(T));
      }
    }
    this.markers.update(out);
  }
}
