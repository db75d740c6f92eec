// SPDX-License-Identifier: MIT
// The 3D scene (three.js, z up as in the simulator): the arena's floor and walls, the anchors (true
// landed position and the position they announced), every mission-drone as truth, estimate and
// setpoint with trails, and the ranges of the current instant as lines from the MD to the anchor.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { arenaBounds, indexAt, sampleAt, trailCount } from './data.js';

export function droneColor(index, count) {
  // Evenly spaced hues; a golden-ratio walk keeps neighbours apart when there are many.
  const h = count <= 12 ? index / Math.max(1, count) : (index * 0.618034) % 1;
  return new THREE.Color().setHSL(h, 0.75, 0.45);
}

function textSprite(text, color, height) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const px = 48;
  ctx.font = `600 ${px}px sans-serif`;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 16;
  canvas.height = px + 16;
  ctx.font = `600 ${px}px sans-serif`;
  ctx.fillStyle = color;
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 8, canvas.height / 2);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}

function lineGeometry(points) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(points, 3));
  g.computeBoundingSphere();
  return g;
}

export class SceneView {
  constructor(container, model) {
    this.model = model;
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 500);
    this.camera.up.set(0, 0, 1);
    this.bounds = arenaBounds(model);
    const { min, max } = this.bounds;
    this.extent = Math.max(max[0] - min[0], max[1] - min[1], 1);
    this.markerSize = Math.min(0.5, Math.max(0.03, this.extent / 70));
    this.center = new THREE.Vector3((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, 0);
    this.camera.position.set(this.center.x - 0.45 * this.extent, this.center.y - 0.95 * this.extent, 0.75 * this.extent);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(this.center);
    this.controls.enableDamping = false;
    this.controls.update();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(2, -3, 6);
    this.scene.add(sun);
    this.addArena();
    this.addAnchors();
    this.addDrones();
    this.addRanges();
    this.follow = -1;
    this.trailSeconds = model.drones.length > 16 ? 5 : Infinity;
    this.show = { truth: true, estimate: true, setpoint: true, ranges: true, trails: true };
    this.tmp = [0, 0, 0];
    this.visibleRanges = 0;
    this.trailPoints = 0;
    this.resize();
  }

  addArena() {
    const { min, max } = this.bounds;
    const pts = [];
    const step = this.extent > 20 ? 2 : 0.5;
    for (let x = min[0]; x <= max[0] + 1e-6; x += step) pts.push(x, min[1], 0, x, max[1], 0);
    for (let y = min[1]; y <= max[1] + 1e-6; y += step) pts.push(min[0], y, 0, max[0], y, 0);
    const grid = new THREE.LineSegments(lineGeometry(new Float32Array(pts)), new THREE.LineBasicMaterial({ color: 0xc9ccd2 }));
    grid.userData.role = 'arena';
    this.scene.add(grid);
    const floor = new THREE.Mesh(
      new THREE.PlaneGeometry(max[0] - min[0], max[1] - min[1]),
      new THREE.MeshBasicMaterial({ color: 0xe9ebee, side: THREE.DoubleSide }),
    );
    floor.position.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, -0.002);
    this.scene.add(floor);
    const box = new THREE.Box3(new THREE.Vector3(...min), new THREE.Vector3(...max));
    const edges = new THREE.Box3Helper(box, 0x9aa0aa);
    edges.material.transparent = true;
    edges.material.opacity = 0.5;
    this.scene.add(edges);
    const axes = new THREE.AxesHelper(Math.max(0.3, this.extent / 12));
    axes.position.set(0, 0, 0.001);
    this.scene.add(axes);
  }

  addAnchors() {
    const s = this.markerSize;
    const trueMat = new THREE.MeshStandardMaterial({ color: 0xe07b00, roughness: 0.6 });
    const deadMat = new THREE.MeshStandardMaterial({ color: 0x8a8a8a, roughness: 0.6 });
    const announcedMat = new THREE.MeshBasicMaterial({ color: 0x7a3d00, wireframe: true });
    const cone = new THREE.ConeGeometry(1.1 * s, 2.4 * s, 18);
    cone.rotateX(Math.PI / 2);  // three's cones point along +y; the simulator's up is +z
    const ring = new THREE.TorusGeometry(1.5 * s, 0.18 * s, 8, 28);
    this.anchorObjects = [];
    for (const a of this.model.anchors) {
      const label = this.model.summary.system === 'lps' || !a.landed ? `A${a.id}` : `AD${a.id}`;  // LPS: fixed anchors
      if (a.landed) {
        const m = new THREE.Mesh(cone, a.failed ? deadMat : trueMat);
        m.position.set(a.landed[0], a.landed[1], a.landed[2] + 1.2 * s);
        m.userData = { role: 'anchor-true', id: a.id };
        this.scene.add(m);
      }
      if (a.announced) {
        const r = new THREE.Mesh(ring, announcedMat);
        r.position.set(a.announced[0], a.announced[1], a.announced[2] + 0.01);
        r.userData = { role: 'anchor-announced', id: a.id };
        this.scene.add(r);
        if (a.landed) {  // the landing error the MDs' EKF never sees
          const l = new THREE.Line(
            lineGeometry(new Float32Array([...a.landed, ...a.announced])),
            new THREE.LineBasicMaterial({ color: 0x7a3d00 }),
          );
          this.scene.add(l);
        }
      }
      const at = a.landed || a.announced;
      if (at) {
        const t = textSprite(label + (a.failed ? ' (dead)' : ''), '#5a2d00', 2.4 * s);
        t.position.set(at[0], at[1], at[2] + 3.6 * s);
        this.scene.add(t);
      }
    }
  }

  addDrones() {
    const s = this.markerSize;
    const sphere = new THREE.SphereGeometry(s, 20, 14);
    const octa = new THREE.OctahedronGeometry(1.25 * s);
    const cube = new THREE.BoxGeometry(1.2 * s, 1.2 * s, 1.2 * s);
    const n = this.model.drones.length;
    this.droneObjects = this.model.drones.map((d) => {
      const color = droneColor(d.index, n);
      const o = { color };
      if (d.truth) {
        o.truth = new THREE.Mesh(sphere, new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
        o.truth.userData = { role: 'md-truth', index: d.index };
        this.scene.add(o.truth);
        o.truthTrail = new THREE.Line(lineGeometry(d.truthTrail), new THREE.LineBasicMaterial({ color }));
        o.truthTrail.userData = { role: 'trail', index: d.index };
        this.scene.add(o.truthTrail);
      }
      if (d.estimate) {
        const light = color.clone().lerp(new THREE.Color(0xffffff), 0.35);
        o.estimate = new THREE.Mesh(octa, new THREE.MeshBasicMaterial({ color: color.clone().multiplyScalar(0.7), wireframe: true }));
        o.estimate.userData = { role: 'md-estimate', index: d.index };
        this.scene.add(o.estimate);
        o.estimateTrail = new THREE.Line(
          lineGeometry(d.estimateTrail),
          new THREE.LineBasicMaterial({ color: light, transparent: true, opacity: 0.75 }),
        );
        o.estimateTrail.userData = { role: 'trail', index: d.index };
        this.scene.add(o.estimateTrail);
      }
      if (d.truth && d.estimate) {  // the error vector, truth → estimate
        o.errorLine = new THREE.Line(lineGeometry(new Float32Array(6)), new THREE.LineBasicMaterial({ color: 0x222222 }));
        o.errorLine.frustumCulled = false;
        this.scene.add(o.errorLine);
      }
      if (d.setpoint) {
        o.setpoint = new THREE.Mesh(cube, new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.3, depthWrite: false }));
        o.setpoint.userData = { role: 'md-setpoint', index: d.index };
        this.scene.add(o.setpoint);
      }
      return o;
    });
  }

  addRanges() {
    const r = this.model.ranges;
    if (!r) return;
    // Room for the busiest window of the whole run, found once.
    let most = 0;
    for (let i = 0, j = 0; i < r.n; ++i) {
      while (r.t[j] <= r.t[i] - this.model.rangeWindow) ++j;
      most = Math.max(most, i - j + 1);
    }
    this.rangeCapacity = most;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6 * most), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(6 * most), 3));
    g.setDrawRange(0, 0);
    this.rangeLines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.8 }));
    this.rangeLines.frustumCulled = false;
    this.rangeLines.userData.role = 'ranges';
    this.scene.add(this.rangeLines);
  }

  // Puts everything where it is at `time`.
  update(time) {
    const p = this.tmp;
    let trailPoints = 0;
    this.model.drones.forEach((d, k) => {
      const o = this.droneObjects[k];
      const started = time >= d.t[0];
      const i = indexAt(d.t, time);
      const n = d.t.length;
      const place = (mesh, series, visible) => {
        if (!mesh) return false;
        const ok = visible && started && sampleAt(series, d.t, time, p);
        mesh.visible = ok;
        if (ok) mesh.position.set(p[0], p[1], p[2]);
        return ok;
      };
      const truthShown = place(o.truth, d.truth, this.show.truth);
      const estimateShown = place(o.estimate, d.estimate, this.show.estimate);
      place(o.setpoint, d.setpoint, this.show.setpoint);
      if (o.errorLine) {
        o.errorLine.visible = truthShown && estimateShown;
        if (o.errorLine.visible) {
          const a = o.errorLine.geometry.attributes.position;
          a.setXYZ(0, o.truth.position.x, o.truth.position.y, o.truth.position.z);
          a.setXYZ(1, o.estimate.position.x, o.estimate.position.y, o.estimate.position.z);
          a.needsUpdate = true;
        }
      }
      // Trails: the decimated path from (time − trail length) to now; the buffer never changes.
      const from = Number.isFinite(this.trailSeconds) ? indexAt(d.t, time - this.trailSeconds) : 0;
      const first = Math.max(0, trailCount(from, n, d.stride) - 1);
      const count = Math.max(0, trailCount(i, n, d.stride) - first);
      for (const [trail, shown] of [[o.truthTrail, this.show.truth], [o.estimateTrail, this.show.estimate]]) {
        if (!trail) continue;
        trail.visible = this.show.trails && shown && count > 1;
        trail.geometry.setDrawRange(first, count);
        if (trail.visible) trailPoints += count;
      }
    });
    this.trailPoints = trailPoints;
    this.updateRanges(time);
    if (this.follow >= 0) {
      const o = this.droneObjects[this.follow];
      const target = o.truth && o.truth.visible ? o.truth.position : o.estimate && o.estimate.visible ? o.estimate.position : null;
      if (target) {
        const delta = target.clone().sub(this.controls.target);
        this.controls.target.add(delta);
        this.camera.position.add(delta);
      }
    }
  }

  updateRanges(time) {
    this.visibleRanges = 0;
    if (!this.rangeLines) return;
    const r = this.model.ranges;
    const lo = indexAt(r.t, time - this.model.rangeWindow) + 1;
    const hi = indexAt(r.t, time);
    const pos = this.rangeLines.geometry.attributes.position;
    const col = this.rangeLines.geometry.attributes.color;
    let c = 0;
    for (let i = lo; this.show.ranges && i <= hi && c < this.rangeCapacity; ++i) {
      const color = this.droneObjects[r.md[i]].color;
      // Older ranges of the window fade towards the background.
      const age = (time - r.t[i]) / this.model.rangeWindow;
      const f = 0.6 * Math.max(0, Math.min(1, age));
      pos.setXYZ(2 * c, r.mdPos[3 * i], r.mdPos[3 * i + 1], r.mdPos[3 * i + 2]);
      pos.setXYZ(2 * c + 1, r.anchorPos[3 * i], r.anchorPos[3 * i + 1], r.anchorPos[3 * i + 2]);
      for (const v of [2 * c, 2 * c + 1]) {
        col.setXYZ(v, color.r + f * (0.96 - color.r), color.g + f * (0.96 - color.g), color.b + f * (0.97 - color.b));
      }
      ++c;
    }
    pos.needsUpdate = true;
    col.needsUpdate = true;
    this.rangeLines.geometry.setDrawRange(0, 2 * c);
    this.visibleRanges = c;
  }

  setFollow(index) {
    this.follow = index;
    if (index < 0) {
      this.controls.target.copy(this.center);
      this.controls.update();
    }
  }

  resize() {
    const w = this.container.clientWidth || window.innerWidth;
    const h = this.container.clientHeight || window.innerHeight;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // What the scene holds (counted from the scene graph, not from the data): for the status object.
  census() {
    const count = { 'md-truth': 0, 'md-estimate': 0, 'md-setpoint': 0, 'anchor-true': 0, 'anchor-announced': 0 };
    const visible = { 'md-truth': 0, 'md-estimate': 0, 'md-setpoint': 0 };
    this.scene.traverse((o) => {
      const role = o.userData && o.userData.role;
      if (role in count) count[role] += 1;
      if (role in visible && o.visible) visible[role] += 1;
    });
    return { count, visible };
  }
}
