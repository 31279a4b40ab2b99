// SPDX-License-Identifier: MIT
// Manual driving: the arrow keys or WASD, and any gamepad the browser sees (Gamepad API: the left
// stick), as a stick position (x right, y forward, each in [-1, 1]) sent to the viewer server
// 20 times a second while it is off centre, and once more at rest. The server maps it to wheel
// powers as the joystick firmware does, and stops the chair if the page goes quiet.
const SEND_PERIOD_MS = 50;
const DEADZONE = 0.12;
const KEYS = { ArrowUp: [0, 1], w: [0, 1], W: [0, 1], ArrowDown: [0, -1], s: [0, -1], S: [0, -1],
               ArrowLeft: [-1, 0], a: [-1, 0], A: [-1, 0], ArrowRight: [1, 0], d: [1, 0], D: [1, 0] };

export class Drive {
  constructor(send) {
    this.send = send;
    this.held = new Set();
    this.lastSent = 0; this.wasActive = false;
    this.stick = [0, 0];
    this.gamepad = null;
    const typing = (e) => e.target && (e.target.tagName === "INPUT" || e.target.tagName === "SELECT");
    window.addEventListener("keydown", (e) => { if (KEYS[e.key] && !typing(e)) { this.held.add(e.key); e.preventDefault(); } });
    window.addEventListener("keyup", (e) => this.held.delete(e.key));
    window.addEventListener("blur", () => this.held.clear());
    window.addEventListener("gamepadconnected", (e) => { this.gamepad = e.gamepad.id; });
  }

  read() {
    let x = 0, y = 0;
    for (const k of this.held) { x += KEYS[k][0]; y += KEYS[k][1]; }
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    for (const p of pads || []) {
      if (!p || p.axes.length < 2) continue;
      const gx = Math.abs(p.axes[0]) > DEADZONE ? p.axes[0] : 0, gy = Math.abs(p.axes[1]) > DEADZONE ? -p.axes[1] : 0;
      if (gx || gy) { x = gx; y = gy; this.gamepad = p.id; }
    }
    return [Math.max(-1, Math.min(1, x)), Math.max(-1, Math.min(1, y))];
  }

  tick(now, enabled) {
    if (!enabled) return;
    this.stick = this.read();
    const active = this.stick[0] !== 0 || this.stick[1] !== 0;
    if ((active && now - this.lastSent >= SEND_PERIOD_MS) || (!active && this.wasActive)) {
      this.send({ type: "drive", x: this.stick[0], y: this.stick[1] });
      this.lastSent = now;
    }
    this.wasActive = active;
  }
}
