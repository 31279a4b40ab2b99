// SPDX-License-Identifier: MIT
// The robot list and the selected robot's memo box (the seed's): physical characteristics, type,
// state, pose, speed, motor outputs, sensor values and collisions.
import { world } from "./world.js";

const f = (v, d = 3) => (typeof v === "number" && isFinite(v) ? v.toFixed(d) : "-");

export class Panel {
  constructor(onSelect) {
    this.body = document.querySelector("#robot-list tbody");
    this.memo = document.getElementById("memo");
    this.selected = null;
    this.onSelect = onSelect;
    this.listed = "";
    this.body.addEventListener("click", (e) => {
      const tr = e.target.closest("tr");
      if (tr) this.select(Number(tr.dataset.id));
    });
  }

  select(id) {
    this.selected = id;
    this.listed = "";
    if (this.onSelect) this.onSelect(id);
  }

  update() {
    const rows = [...world.robots.values()].sort((a, b) => a.id - b.id);
    const key = rows.map((r) => [r.id, r.name, r.type, r.state, r.collisions].join("|")).join(";") + "#" + this.selected;
    if (key !== this.listed) {
      this.listed = key;
      this.body.replaceChildren(...rows.slice(0, 500).map((r) => {
        const tr = document.createElement("tr");
        tr.dataset.id = r.id;
        if (r.id === this.selected) tr.className = "selected";
        for (const v of [r.id, r.name, r.type, r.state || "", r.collisions]) {
          const td = document.createElement("td"); td.textContent = String(v); tr.appendChild(td);
        }
        return tr;
      }));
    }
    const r = world.robots.get(this.selected);
    if (!r) { this.memo.textContent = this.selected == null ? "(click a robot)" : "robot " + this.selected + " is gone"; return; }
    const lines = [
      `${r.name} (Id ${r.id})  type ${r.type}${r.type === "Unknown" ? " (declared " + r.declared_type + ")" : ""}`,
      `body ${r.shape} W ${f(r.width, 2)} m  H ${f(r.height, 2)} m  COM ${f(r.com, 2)}`,
      `state ${r.state || "-"}  score ${r.score ?? "-"}  collisions ${r.collisions}${r.collision ? "  TOUCHING" : ""}`,
      `pose x ${f(r.x)} m  y ${f(r.y)} m  dir ${f(r.dir, 1)} deg`,
      `speed v ${f(r.v)} m/s  omega ${f(r.omega)} rad/s  path ${f(r.path, 2)} m`,
    ];
    if (r.motors) lines.push(`motors in ${f(r.motors.in_left)} / ${f(r.motors.in_right)}  out ${f(r.motors.left)} / ${f(r.motors.right)}`);
    for (const s of r.sensors || [])
      lines.push(`sensor ${s.id} @(${f(s.x, 2)}, ${f(s.y, 2)}) ${f(s.angle, 0)} deg: value ${f(s.value, 2)}  distance ${s.distance >= 0 ? f(s.distance, 2) + " m" : "none"}`);
    this.memo.textContent = lines.join("\n");
  }
}
