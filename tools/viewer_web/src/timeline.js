// SPDX-License-Identifier: MIT
// Replay: a recorded run's frames on a timeline: play, pause, speed 0.1x-100x, step, scrub.
// Seeking to time T shows the last frame logged at or before T.
import { world, setRobots } from "./world.js";

export class Timeline {
  constructor(data) {
    this.frames = data.frames;                   // [[t, rows], ...] in time order
    this.times = this.frames.map((f) => f[0]);
    this.defs = new Map(data.scenario.robots.map((r) => [r.id, r]));
    this.sensorIds = data.sensor_ids;
    this.start = this.times[0]; this.end = this.times[this.times.length - 1];
    this.t = this.start; this.index = -1;
    this.playing = false; this.speed = 1;
    this.el = { play: document.getElementById("play"), scrub: document.getElementById("scrub"),
                speed: document.getElementById("speed"), text: document.getElementById("replay-time") };
    document.getElementById("timeline").hidden = false;
    this.el.play.onclick = () => this.toggle();
    document.getElementById("step-back").onclick = () => this.step(-1);
    document.getElementById("step-fwd").onclick = () => this.step(1);
    this.el.speed.onchange = () => { this.speed = Number(this.el.speed.value); };
    this.el.scrub.oninput = () => this.seek(this.start + (this.end - this.start) * this.el.scrub.value / 1000);
    this.seek(this.start);
  }

  frameAt(t) {  // the last frame at or before t (binary search)
    let lo = 0, hi = this.times.length - 1;
    if (t <= this.times[0]) return 0;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (this.times[mid] <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }

  robotOf(row) {
    const [id, x, y, dir, v, ml, mr, collision, collisions, values, dists] = row;
    const d = this.defs.get(id) || { name: "#" + id, type: "Unknown", declared_type: "(not in the scenario)",
                                      shape: "Rectangle", width: 1, height: 1, com: 0.5, sensors: [] };
    const byId = new Map((d.sensors || []).map((s) => [s.id, s]));
    const sensors = this.sensorIds.map((sid, k) => {
      const s = byId.get(sid);
      return s ? { ...s, value: values[k], distance: dists[k] == null ? -1 : dists[k] } : null;
    }).filter(Boolean);
    return { id, name: d.name, type: d.type, declared_type: d.declared_type || d.type, shape: d.shape, width: d.width, height: d.height,
             com: d.com, x, y, dir, v, motors: { left: ml, right: mr, in_left: NaN, in_right: NaN },
             collision, collisions, sensors, state: "replay" };
  }

  show(index) {
    if (index === this.index) return;
    // Trails: rebuilt from the start when going back, extended when going on.
    if (index < this.index) world.trails.clear();
    const from = index < this.index || this.index < 0 ? 0 : this.index + 1;
    for (let k = from; k < index; k += Math.max(1, Math.floor((index - from) / 3000)))
      for (const row of this.frames[k][1]) {
        let tr = world.trails.get(row[0]); if (!tr) world.trails.set(row[0], tr = []);
        tr.push([row[1], row[2]]);
      }
    this.index = index;
    setRobots(this.frames[index][1].map((row) => this.robotOf(row)));
    world.timeSeconds = this.frames[index][0];
    world.time = index;
  }

  seek(t) {
    this.t = Math.max(this.start, Math.min(this.end, t));
    this.show(this.frameAt(this.t));
    this.el.scrub.value = String(Math.round(1000 * (this.t - this.start) / Math.max(1e-9, this.end - this.start)));
    this.el.text.textContent = `${this.t.toFixed(2)} / ${this.end.toFixed(2)} s`;
  }

  step(n) {
    this.playing = false; this.el.play.textContent = "Play";
    const k = Math.max(0, Math.min(this.frames.length - 1, this.index + n));
    this.seek(this.times[k]);
  }

  toggle() {
    if (!this.playing && this.t >= this.end) this.seek(this.start);
    this.playing = !this.playing;
    this.el.play.textContent = this.playing ? "Pause" : "Play";
  }

  tick(dt) {
    if (!this.playing) return;
    this.seek(this.t + dt * this.speed);
    if (this.t >= this.end) this.toggle();
  }
}
