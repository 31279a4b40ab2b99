// SPDX-License-Identifier: MIT
// The 2D view (thesis 6.3): lab limits, walls, beacons, targets, checkpoints, every robot as its
// true rectangle or disc with its heading and centre of movement, sensor cones with their
// readings, trails, collisions, labels, a 1 m grid; zoom (wheel) and pan (drag).
import { world, corners, sensorPose, bounds } from "./world.js";

export const COLORS = {
  floor: "#f4f1ea", outside: "#9a9a9a", grid: "#dcd6c8", wall: "#4a4a58",
  body: { Simulated: "#2f7de1", Real: "#1e9e5a", Door: "#a0522d", Unknown: "#8c8c8c", placed: "#c08a20" },
  collision: "#e02020", cone: "rgba(255,170,0,0.22)", coneEdge: "rgba(200,120,0,0.6)",
  trail: "rgba(47,125,225,0.55)", checkpoint: "#18a058", selected: "#ff00ff",
};

export class View2D {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.scale = 40; this.ox = 0; this.oy = 0;   // screen = (ox + scale x, oy - scale y), CSS px
    this.fitted = false;
    this.drawn = -1;
    this.selected = null;
    this.placed = new Map();   // body id -> its kind (box, table, door), for the bodies placed from pages
    this.drag = null;
    this.onClick = null;      // (x, y, event) in world metres
    this.onDragBody = null;   // (id, x, y) when a drag of a body ends
    canvas.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    canvas.addEventListener("pointerdown", (e) => this.down(e));
    canvas.addEventListener("pointermove", (e) => this.move(e));
    canvas.addEventListener("pointerup", (e) => this.up(e));
  }

  worldToScreen(x, y) { return [this.ox + this.scale * x, this.oy - this.scale * y]; }
  screenToWorld(px, py) { return [(px - this.ox) / this.scale, (this.oy - py) / this.scale]; }

  fit() {
    const [x0, y0, x1, y1] = bounds();
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    if (!w || !h) return;
    this.scale = Math.min(w / (x1 - x0 + 1), h / (y1 - y0 + 1));
    this.ox = (w - this.scale * (x1 + x0)) / 2;
    this.oy = (h + this.scale * (y1 + y0)) / 2;
    this.fitted = true;
    this.drawn = -1;
  }

  // Centres the view on (cx, cy) m at `scale` px/m.
  zoomTo(cx, cy, scale) {
    this.scale = Math.max(0.5, Math.min(2000, scale));
    this.ox = this.canvas.clientWidth / 2 - this.scale * cx;
    this.oy = this.canvas.clientHeight / 2 + this.scale * cy;
    this.fitted = true;
    this.drawn = -1;
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    if (this.canvas.width !== Math.round(w * dpr) || this.canvas.height !== Math.round(h * dpr)) {
      this.canvas.width = Math.round(w * dpr); this.canvas.height = Math.round(h * dpr);
      this.drawn = -1;
    }
  }

  wheel(e) {
    e.preventDefault();
    const r = this.canvas.getBoundingClientRect();
    const [wx, wy] = this.screenToWorld(e.clientX - r.left, e.clientY - r.top);
    this.scale = Math.max(0.5, Math.min(2000, this.scale * Math.exp(-e.deltaY * 0.0015)));
    this.ox = e.clientX - r.left - this.scale * wx;
    this.oy = e.clientY - r.top + this.scale * wy;
    this.drawn = -1;
  }

  robotAt(x, y) {
    for (const r of world.robots.values()) {
      const a = -r.dir * Math.PI / 180, dx = x - r.x, dy = y - r.y;
      const u = Math.cos(a) * dx - Math.sin(a) * dy, v = Math.sin(a) * dx + Math.cos(a) * dy;
      if (r.shape === "Disc" ? Math.hypot(dx, dy) <= r.width / 2
          : u <= r.com * r.width && u >= -(1 - r.com) * r.width && Math.abs(v) <= r.height / 2) return r;
    }
    return null;
  }

  down(e) {
    const rect = this.canvas.getBoundingClientRect();
    const px = e.clientX - rect.left, py = e.clientY - rect.top;
    const [x, y] = this.screenToWorld(px, py);
    this.drag = { px, py, x, y, moved: false, ox: this.ox, oy: this.oy, body: null };
    if (this.tool === "move") {
      const r = this.robotAt(x, y);
      if (r) this.drag.body = { id: r.id, dx: r.x - x, dy: r.y - y, x: r.x, y: r.y };
    }
    this.canvas.setPointerCapture(e.pointerId);
  }

  move(e) {
    if (!this.drag) return;
    const rect = this.canvas.getBoundingClientRect();
    const px = e.clientX - rect.left, py = e.clientY - rect.top;
    if (Math.hypot(px - this.drag.px, py - this.drag.py) > 3) this.drag.moved = true;
    if (this.drag.body) {
      const [x, y] = this.screenToWorld(px, py);
      this.drag.body.x = x + this.drag.body.dx; this.drag.body.y = y + this.drag.body.dy;
    } else if (this.tool === "pan" || !this.tool) {
      this.ox = this.drag.ox + px - this.drag.px; this.oy = this.drag.oy + py - this.drag.py;
    }
    this.drawn = -1;
  }

  up(e) {
    const d = this.drag;
    this.drag = null;
    if (!d) return;
    if (d.body && d.moved && this.onDragBody) this.onDragBody(d.body.id, d.body.x, d.body.y);
    else if (!d.moved && this.onClick) this.onClick(d.x, d.y, e);
    this.drawn = -1;
  }

  draw(force = false) {
    this.resize();
    if (!this.fitted) this.fit();
    if (!force && this.drawn === world.version) return false;
    this.drawn = world.version;
    const ctx = this.ctx, dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = COLORS.outside;
    ctx.fillRect(0, 0, this.canvas.clientWidth, this.canvas.clientHeight);
    const T = (x, y) => this.worldToScreen(x, y);
    const lab = world.lab;
    if (lab) {
      const [ax, ay] = T(0, lab.height), [bx, by] = T(lab.width, 0);
      ctx.fillStyle = COLORS.floor; ctx.fillRect(ax, ay, bx - ax, by - ay);
      this.grid(lab.width, lab.height);
      ctx.strokeStyle = "#333"; ctx.lineWidth = 2; ctx.strokeRect(ax, ay, bx - ax, by - ay);
      ctx.fillStyle = COLORS.wall;
      for (const w of lab.walls) this.polygon(w.corners, true);
      for (const t of lab.targets) this.circle(t.x, t.y, t.radius, "rgba(24,160,88,0.25)", COLORS.checkpoint);
      for (const b of lab.beacons) this.circle(b.x, b.y, 0.15, "#ffd400", "#806a00");
    }
    world.checkpoints.forEach((c, i) => {
      this.circle(c.x, c.y, c.radius, null, COLORS.checkpoint, [6, 4]);
      this.label(c.x, c.y, String(i + 1), COLORS.checkpoint);
    });
    for (const [id, t] of world.trails) this.trail(t);
    for (const r of world.robots.values()) this.robot(r);
    if (this.drag && this.drag.body) {
      const r = world.robots.get(this.drag.body.id);
      if (r) this.robot({ ...r, x: this.drag.body.x, y: this.drag.body.y, sensors: [] }, true);
    }
    return true;
  }

  grid(w, h) {
    const ctx = this.ctx;
    const step = this.scale < 4 ? 10 : 1;
    ctx.strokeStyle = COLORS.grid; ctx.lineWidth = 1; ctx.beginPath();
    for (let x = 0; x <= w; x += step) { const [a, b] = this.worldToScreen(x, 0), [, c] = this.worldToScreen(x, h); ctx.moveTo(a, b); ctx.lineTo(a, c); }
    for (let y = 0; y <= h; y += step) { const [a, b] = this.worldToScreen(0, y), [c] = this.worldToScreen(w, y); ctx.moveTo(a, b); ctx.lineTo(c, b); }
    ctx.stroke();
  }

  polygon(pts, fill) {
    const ctx = this.ctx;
    ctx.beginPath();
    pts.forEach(([x, y], i) => { const [a, b] = this.worldToScreen(x, y); i ? ctx.lineTo(a, b) : ctx.moveTo(a, b); });
    ctx.closePath();
    if (fill) ctx.fill(); else ctx.stroke();
  }

  circle(x, y, r, fill, stroke, dash) {
    const ctx = this.ctx, [a, b] = this.worldToScreen(x, y);
    ctx.beginPath(); ctx.arc(a, b, Math.max(1, r * this.scale), 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1.5; ctx.setLineDash(dash || []); ctx.stroke(); ctx.setLineDash([]); }
  }

  label(x, y, text, color) {
    const ctx = this.ctx, [a, b] = this.worldToScreen(x, y);
    ctx.font = "12px sans-serif"; ctx.fillStyle = color; ctx.textAlign = "center"; ctx.fillText(text, a, b - 4);
  }

  trail(t) {
    if (t.length < 2) return;
    const ctx = this.ctx;
    ctx.strokeStyle = COLORS.trail; ctx.lineWidth = 1.5; ctx.beginPath();
    t.forEach(([x, y], i) => { const [a, b] = this.worldToScreen(x, y); i ? ctx.lineTo(a, b) : ctx.moveTo(a, b); });
    ctx.stroke();
  }

  robot(r, ghost = false) {
    const ctx = this.ctx;
    for (const s of r.sensors || []) this.cone(r, s);
    const color = this.placed.has(r.id) ? COLORS.body.placed : (COLORS.body[r.type] || COLORS.body.Unknown);
    ctx.globalAlpha = ghost ? 0.5 : 1;
    ctx.fillStyle = color;
    if (r.shape === "Disc") this.circle(r.x, r.y, r.width / 2, color, null);
    else this.polygon(corners(r), true);
    ctx.lineWidth = r.collision ? 3 : 1.5;
    ctx.strokeStyle = r.collision ? COLORS.collision : (this.selected === r.id ? COLORS.selected : "#102040");
    if (r.type === "Unknown") ctx.setLineDash([4, 3]);
    if (r.shape === "Disc") this.circle(r.x, r.y, r.width / 2, null, ctx.strokeStyle); else this.polygon(corners(r), false);
    ctx.setLineDash([]);
    // heading from the centre of movement, and the centre itself
    const a = r.dir * Math.PI / 180, len = Math.max(r.width * r.com, 0.3);
    const [x0, y0] = this.worldToScreen(r.x, r.y), [x1, y1] = this.worldToScreen(r.x + Math.cos(a) * len, r.y + Math.sin(a) * len);
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
    ctx.fillStyle = "#fff"; ctx.beginPath(); ctx.arc(x0, y0, 3, 0, 2 * Math.PI); ctx.fill();
    ctx.globalAlpha = 1;
    this.label(r.x, r.y + Math.max(r.width, r.height) * 0.6, r.name || "#" + r.id, "#111");
  }

  cone(r, s) {
    const ctx = this.ctx;
    const [sx, sy, axis] = sensorPose(r, s);
    const half = s.cone * Math.PI / 360;
    const seen = s.distance >= 0;
    const reach = seen ? s.distance : (s.max_range || 0);
    if (!(reach > 0)) return;
    const [a, b] = this.worldToScreen(sx, sy);
    ctx.beginPath(); ctx.moveTo(a, b);
    // canvas angles run clockwise (y down): negate the world's
    ctx.arc(a, b, reach * this.scale, -axis - half, -axis + half);
    ctx.closePath();
    if (seen) { ctx.fillStyle = COLORS.cone; ctx.fill(); }
    ctx.strokeStyle = seen ? COLORS.coneEdge : "rgba(120,120,120,0.25)"; ctx.lineWidth = 1; ctx.stroke();
  }
}
