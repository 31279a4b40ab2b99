// SPDX-License-Identifier: MIT
// The 3D view (thesis 6.4), three.js with z up: floor and 1 m grid, walls extruded to their
// Height, robots drawn from STL models scaled to their Width and Height with the centre of
// movement at their pose (tools/viewer_lib/models.py: the model frame), labels; cameras free
// (orbit, pan, zoom; fly with I J K L U O), first person (a seated eye on the selected chair,
// along its heading) and third person (behind and above it).
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { CSS2DRenderer, CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";
import { world } from "./world.js";
import { say } from "./messages.js";

export const EYE_HEIGHT = 1.2;      // m: a seated person's eyes
export const EYE_FORWARD = 0.25;    // m ahead of the centre of movement
const THIRD_BACK = 3.0, THIRD_UP = 2.0;
const BODY_COLORS = { Simulated: 0x2f7de1, Real: 0x1e9e5a, Door: 0xa0522d, Unknown: 0x8c8c8c, placed: 0xc08a20 };

// Unit bodies in the model frame (x in [0, 1], y in [-0.5, 0.5], z in [0, 1]), made once.
let boxGeo = null, discGeo = null;
function unitBox() {
  if (!boxGeo) boxGeo = new THREE.BoxGeometry(1, 1, 1).translate(0.5, 0, 0.5);
  return boxGeo;
}
function unitDisc() {
  if (!discGeo) discGeo = new THREE.CylinderGeometry(0.5, 0.5, 1, 32).rotateX(Math.PI / 2).translate(0, 0, 0.5);
  return discGeo;
}

export class View3D {
  constructor(el, modelUrls, lod, options = {}) {
    this.el = el;
    // Antialiasing multiplies the pixel work; with software WebGL (SwiftShader) it costs most of
    // the frame rate, so it is off unless asked for (?aa=1).
    this.renderer = new THREE.WebGLRenderer({ antialias: !!options.antialias, preserveDrawingBuffer: true });
    this.showLabels = options.labels !== false;
    // Adaptive resolution: with software WebGL the frame time is the pixels', so below 32 frames/s
    // the view renders fewer pixels (down to half the resolution each way) and takes them back
    // above 50. ?res=fixed keeps the full resolution.
    this.adaptive = options.adaptive !== false;
    this.fullRatio = window.devicePixelRatio || 1;
    this.ratio = this.fullRatio;
    this.rateFrames = 0; this.rateSince = performance.now();
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    el.appendChild(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    this.labels.domElement.style.position = "absolute"; this.labels.domElement.style.top = "0";
    this.labels.domElement.style.pointerEvents = "none";
    el.appendChild(this.labels.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xbfd4e6);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4); sun.position.set(10, -20, 30); this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(60, 1, 0.05, 2000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.mode = "free";
    this.target = null;         // the robot id the first and third person cameras follow
    this.placed = new Map();   // shared with the 2D view: placed body id -> kind
    this.bodies = new Map();    // id -> {group, label}: what follows each robot
    this.batches = new Map();   // body kind -> {mesh: InstancedMesh, capacity}
    this.geoms = new Map();     // model url -> BufferGeometry (or null while loading / failed)
    this.modelUrls = modelUrls;
    this.lodMode = lod;        // "hi", "lo" or "auto" (hi up to 20 robots)
    this.lod = lod === "auto" ? "hi" : lod;
    this.staticVersion = null;
    this.keys = new Set();
    window.addEventListener("keydown", (e) => { if (this.mode === "free" && "ijkluo".includes(e.key)) this.keys.add(e.key); });
    window.addEventListener("keyup", (e) => this.keys.delete(e.key));
  }

  buildStatic() {
    if (this.static) this.scene.remove(this.static);
    const g = this.static = new THREE.Group();
    const lab = world.lab;
    if (!lab) return;
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(lab.width, lab.height),
                                 new THREE.MeshBasicMaterial({ color: 0xe8e4da }));  // unlit: the floor fills most of the screen
    floor.position.set(lab.width / 2, lab.height / 2, 0);
    g.add(floor);
    const grid = new THREE.GridHelper(Math.ceil(Math.max(lab.width, lab.height)), Math.ceil(Math.max(lab.width, lab.height)), 0xb0a890, 0xd8d0bc);
    grid.rotation.x = Math.PI / 2;
    const n = Math.ceil(Math.max(lab.width, lab.height));
    grid.position.set(n / 2, n / 2, 0.002);
    g.add(grid);
    const wallMat = new THREE.MeshLambertMaterial({ color: 0x70707e });
    for (const w of lab.walls) {
      const shape = new THREE.Shape(w.corners.map(([x, y]) => new THREE.Vector2(x, y)));
      const geo = new THREE.ExtrudeGeometry(shape, { depth: w.height, bevelEnabled: false });
      g.add(new THREE.Mesh(geo, wallMat));
    }
    world.checkpoints.forEach((c, i) => {
      const ring = new THREE.Mesh(new THREE.RingGeometry(c.radius * 0.9, c.radius, 48),
                                  new THREE.MeshBasicMaterial({ color: 0x18a058, side: THREE.DoubleSide }));
      ring.position.set(c.x, c.y, 0.01); g.add(ring);
      const div = document.createElement("div"); div.className = "label"; div.textContent = "checkpoint " + (i + 1);
      const l = new CSS2DObject(div); l.position.set(c.x, c.y, 0.3); g.add(l);
    });
    for (const b of lab.beacons) {
      const m = new THREE.Mesh(new THREE.CylinderGeometry(0.1, 0.1, b.height || 1, 16), new THREE.MeshLambertMaterial({ color: 0xffd400 }));
      m.rotation.x = Math.PI / 2; m.position.set(b.x, b.y, (b.height || 1) / 2); g.add(m);
    }
    this.scene.add(g);
    if (this.mode === "free" && !this.freeSet) this.resetFree();
  }

  resetFree() {
    const lab = world.lab || { width: 10, height: 10 };
    this.controls.target.set(lab.width / 2, lab.height / 2, 0);
    this.camera.position.set(lab.width / 2, -lab.height * 0.4, Math.max(lab.width, lab.height) * 0.6);
    this.controls.update();
    this.freeSet = true;
  }

  modelFor(r) {
    const user = this.modelUrls["user:" + r.name] || this.modelUrls["user:id:" + r.id];
    if (user) return user;
    const base = r.type === "Door" ? "door" : "chair";
    return this.modelUrls[base + "_" + this.lod];
  }

  geometry(url) {
    if (this.geoms.has(url)) return this.geoms.get(url);
    this.geoms.set(url, null);
    new STLLoader().load(url, (geo) => {
      geo.computeBoundingBox();
      const b = geo.boundingBox;
      if (!isFinite(b.min.x) || b.max.x - b.min.x <= 0 || b.max.y - b.min.y <= 0) {
        say("model " + url + ": empty or flat, drawn as a box", true);
        return;
      }
      // Fit into the model frame: x in [0, 1], y in [-0.5, 0.5], z from 0 (the shipped models
      // already are; a user's is fitted, its z scaled as its x and y on average).
      const sx = 1 / (b.max.x - b.min.x), sy = 1 / (b.max.y - b.min.y);
      geo.translate(-b.min.x, -(b.min.y + b.max.y) / 2, -b.min.z);
      geo.scale(sx, sy, url.includes("/user/") ? (sx + sy) / 2 : 1);
      geo.computeVertexNormals();
      this.geoms.set(url, geo);  // the robots that waited for it move to its batch next frame
    }, undefined, (err) => say("model " + url + " does not load (" + (err && err.message || err) + "): drawn as a box", true));
    return null;
  }

  // A robot's body as a unit geometry and the local transform that fits it to the robot (its
  // Width, Height and centre of movement), so that robots alike share one instanced mesh.
  bodyShape(r) {
    const placed = this.placed.get(r.id);  // a placed door leaf is drawn as a door, a box or table as a box
    if (r.shape === "Disc") return { key: "disc", geo: () => unitDisc(), local: new THREE.Matrix4().makeScale(r.width, r.width, 0.4) };
    const url = placed === "door" ? this.modelUrls["door_" + this.lod] : (placed ? null : this.modelFor(r));
    const geo = url ? this.geometry(url) : null;
    const back = new THREE.Matrix4().makeTranslation(-(1 - r.com) * r.width, 0, 0);
    if (geo) {
      const zs = url.includes("/user/") ? (r.width + r.height) / 2 : 1;
      return { key: url, geo: () => geo, local: back.multiply(new THREE.Matrix4().makeScale(r.width, r.height, zs)) };
    }
    const h = r.type === "Door" || placed === "door" ? 2.0 : (placed === "table" ? 0.75 : 1.0);
    return { key: "box", geo: () => unitBox(), local: back.multiply(new THREE.Matrix4().makeScale(r.width, r.height, h)) };
  }

  syncBodies() {
    if (this.lodMode === "auto") this.lod = world.robots.size > 20 ? "lo" : "hi";
    // labels and the followed robot: a group per robot
    for (const [id, b] of this.bodies) if (!world.robots.has(id)) { this.scene.remove(b.group); this.bodies.delete(id); }
    const groups = new Map();
    for (const r of world.robots.values()) {
      let b = this.bodies.get(r.id);
      if (!b) {
        const group = new THREE.Group();
        const div = document.createElement("div"); div.className = "label"; div.textContent = r.name || "#" + r.id;
        const label = new CSS2DObject(div); label.position.set(0, 0, 1.5); group.add(label);
        this.scene.add(group);
        this.bodies.set(r.id, b = { group, label });
      }
      b.group.position.set(r.x, r.y, 0);
      b.group.rotation.z = r.dir * Math.PI / 180;
      b.label.visible = !(this.mode === "first" && this.target === r.id);
      const shape = this.bodyShape(r);
      const key = [shape.key, r.width, r.height, r.com, r.type, this.placed.get(r.id) || ""].join("|");
      let g = groups.get(key);
      if (!g) groups.set(key, g = { shape, robots: [] });
      g.robots.push(r);
    }
    // bodies: one instanced mesh per kind of body
    for (const [key, batch] of this.batches) if (!groups.has(key)) { batch.mesh.count = 0; }
    const m = new THREE.Matrix4(), q = new THREE.Quaternion(), z = new THREE.Vector3(0, 0, 1), one = new THREE.Vector3(1, 1, 1);
    const c = new THREE.Color();
    for (const [key, g] of groups) {
      let batch = this.batches.get(key);
      if (!batch || batch.capacity < g.robots.length) {
        if (batch) this.scene.remove(batch.mesh);
        const capacity = Math.max(16, 2 * g.robots.length);
        const mesh = new THREE.InstancedMesh(g.shape.geo(), new THREE.MeshLambertMaterial({ color: 0xffffff }), capacity);
        mesh.frustumCulled = false;
        this.scene.add(mesh);
        this.batches.set(key, batch = { mesh, capacity });
      }
      g.robots.forEach((r, i) => {
        q.setFromAxisAngle(z, r.dir * Math.PI / 180);
        m.compose(new THREE.Vector3(r.x, r.y, 0), q, one).multiply(g.shape.local);
        batch.mesh.setMatrixAt(i, m);
        const base = this.placed.has(r.id) ? BODY_COLORS.placed : (BODY_COLORS[r.type] || BODY_COLORS.Unknown);
        batch.mesh.setColorAt(i, c.setHex(r.collision ? 0xe02020 : base));
      });
      batch.mesh.count = g.robots.length;
      batch.mesh.instanceMatrix.needsUpdate = true;
      if (batch.mesh.instanceColor) batch.mesh.instanceColor.needsUpdate = true;
    }
  }

  placeCamera(dt) {
    const r = this.target != null ? world.robots.get(this.target) : null;
    if (this.mode !== "free" && r) {
      const a = r.dir * Math.PI / 180, c = Math.cos(a), s = Math.sin(a);
      this.controls.enabled = false;
      if (this.mode === "first") {
        this.camera.position.set(r.x + c * EYE_FORWARD, r.y + s * EYE_FORWARD, EYE_HEIGHT);
        this.camera.lookAt(r.x + c * 10, r.y + s * 10, EYE_HEIGHT - 0.3);
      } else {
        this.camera.position.set(r.x - c * THIRD_BACK, r.y - s * THIRD_BACK, THIRD_UP);
        this.camera.lookAt(r.x + c * 1.0, r.y + s * 1.0, 0.5);
      }
      return;
    }
    this.controls.enabled = true;
    if (this.keys.size) {  // fly: move the camera and what it orbits together
      const fwd = new THREE.Vector3(); this.camera.getWorldDirection(fwd); fwd.z = 0; fwd.normalize();
      const right = new THREE.Vector3(fwd.y, -fwd.x, 0), step = new THREE.Vector3(), v = 5 * dt;
      if (this.keys.has("i")) step.addScaledVector(fwd, v);
      if (this.keys.has("k")) step.addScaledVector(fwd, -v);
      if (this.keys.has("l")) step.addScaledVector(right, v);
      if (this.keys.has("j")) step.addScaledVector(right, -v);
      if (this.keys.has("o")) step.z += v;
      if (this.keys.has("u")) step.z -= v;
      this.camera.position.add(step); this.controls.target.add(step);
    }
    this.controls.update();
  }

  adaptResolution() {
    this.rateFrames++;
    const now = performance.now();
    if (!this.adaptive || now - this.rateSince < 1000) return;
    const fps = this.rateFrames * 1000 / (now - this.rateSince);
    this.rateFrames = 0; this.rateSince = now;
    let r = this.ratio;
    if (fps < 32) r = Math.max(0.5 * this.fullRatio, r * 0.85);
    else if (fps > 50) r = Math.min(this.fullRatio, r / 0.9);
    if (r !== this.ratio) { this.ratio = r; this.renderer.setPixelRatio(r); }
  }

  draw(dt) {
    const w = this.el.clientWidth, h = this.el.clientHeight;
    if (!w || !h) return;
    this.adaptResolution();
    const size = this.renderer.getSize(new THREE.Vector2());
    if (size.x !== w || size.y !== h) {
      this.renderer.setSize(w, h); this.labels.setSize(w, h);
      this.camera.aspect = w / h; this.camera.updateProjectionMatrix();
    }
    if (this.staticVersion !== world.lab) { this.buildStatic(); this.staticVersion = world.lab; }
    this.syncBodies();
    this.placeCamera(dt);
    this.renderer.render(this.scene, this.camera);
    if (this.showLabels) this.labels.render(this.scene, this.camera);
  }

  // For tests and the memo: where the camera is and where it looks.
  cameraPose() {
    const d = new THREE.Vector3(); this.camera.getWorldDirection(d);
    const p = this.camera.position;
    return { x: p.x, y: p.y, z: p.z, heading: Math.atan2(d.y, d.x) * 180 / Math.PI, mode: this.mode, target: this.target,
             pixelRatio: this.ratio };
  }
}
