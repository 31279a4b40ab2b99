// SPDX-License-Identifier: MIT
// What the page knows of the world: the lab, checkpoints, robots (live statuses or a replay's
// frame, in one shape), their trails and the clock. Views read it; main.js and timeline.js fill it.
export const TRAIL_POINTS = 3000;   // per robot; older points are dropped

export const world = {
  mode: "live",
  connected: false,
  lab: null,            // {name, width, height, walls: [{height, corners}], beacons, targets}
  grid: [],
  checkpoints: [],
  parameters: {},
  robots: new Map(),    // id -> {id, name, type, shape, width, height, com, x, y, dir (deg), v,
                        //        motors, sensors: [{id, x, y, angle, cone, max_range, value, distance}],
                        //        collision, collisions, state, score}
  trails: new Map(),    // id -> [[x, y], ...]
  time: 0,              // cycles (live) or seconds (replay: timeSeconds)
  timeSeconds: 0,
  manual: null,         // the id of the chair this viewer drives
  version: 0,           // bumped on every change: views redraw when it moved
};

// A robot's body corners in the world (m), as the library's Obb::at: the centre of movement
// com*width behind the front, (1-com)*width ahead of the rear.
export function corners(r) {
  const a = r.dir * Math.PI / 180, c = Math.cos(a), s = Math.sin(a);
  const front = r.com * r.width, rear = -(1 - r.com) * r.width, half = r.height / 2;
  const p = (u, v) => [r.x + c * u - s * v, r.y + s * u + c * v];
  return [p(front, half), p(front, -half), p(rear, -half), p(rear, half)];
}

// A sensor's mounting point and axis in the world: [x, y, angle rad].
export function sensorPose(r, s) {
  const a = r.dir * Math.PI / 180, c = Math.cos(a), sn = Math.sin(a);
  return [r.x + c * s.x - sn * s.y, r.y + sn * s.x + c * s.y, a + s.angle * Math.PI / 180];
}

export function setRobots(list) {
  const seen = new Set();
  for (const r of list) {
    seen.add(r.id);
    world.robots.set(r.id, r);
    let t = world.trails.get(r.id);
    if (!t) world.trails.set(r.id, t = []);
    const last = t[t.length - 1];
    if (!last || Math.hypot(last[0] - r.x, last[1] - r.y) > 0.01) {
      t.push([r.x, r.y]);
      if (t.length > TRAIL_POINTS) t.splice(0, t.length - TRAIL_POINTS);
    }
  }
  for (const id of [...world.robots.keys()]) if (!seen.has(id)) { world.robots.delete(id); world.trails.delete(id); }
  world.version++;
}

export function bounds() {
  if (world.lab) return [0, 0, world.lab.width, world.lab.height];
  let x0 = 0, y0 = 0, x1 = 10, y1 = 10;
  for (const r of world.robots.values()) { x0 = Math.min(x0, r.x - 2); y0 = Math.min(y0, r.y - 2); x1 = Math.max(x1, r.x + 2); y1 = Math.max(y1, r.y + 2); }
  return [x0, y0, x1, y1];
}
