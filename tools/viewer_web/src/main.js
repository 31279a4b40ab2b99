// SPDX-License-Identifier: MIT
// The viewer page: URL options (?view=2d|3d&camera=first|third|free&robot=ID&lod=hi|lo&aa=1&res=fixed
// &labels=0&x=&y=&zoom=), the
// WebSocket to tools/viewer, the views, the tools (place, move, delete, manual chair), the clock.
// window.iwsimViewer exposes the state for tests and the console.
import { world, setRobots } from "./world.js";
import { View2D, COLORS } from "./view2d.js";
import { View3D } from "./view3d.js";
import { Panel } from "./panel.js";
import { Timeline } from "./timeline.js";
import { Drive } from "./drive.js";
import { messages, say } from "./messages.js";

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
let view = params.get("view") === "3d" ? "3d" : "2d";
const wantRobot = params.has("robot") ? Number(params.get("robot")) : null;
let ws = null, timeline = null, view3d = null, models = {};
const view2d = new View2D($("canvas2d"));
const panel = new Panel((id) => { view2d.selected = id; if (view3d) view3d.target = id; view2d.drawn = -1; });
const drive = new Drive((m) => send(m));
let frames = 0, fps = 0, fpsSince = performance.now();

function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
  else say("not connected: " + msg.type + " not sent", true);
}

function setView(v) {
  view = v;
  $("canvas2d").style.display = v === "2d" ? "" : "none";
  $("view3d").style.display = v === "3d" ? "" : "none";
  $("view-2d").classList.toggle("active", v === "2d");
  $("view-3d").classList.toggle("active", v === "3d");
  $("camera").disabled = v !== "3d";
  if (v === "3d" && !view3d) {
    view3d = new View3D($("view3d"), models, params.get("lod") === "lo" ? "lo" : (params.get("lod") === "hi" ? "hi" : "auto"),
                        { antialias: params.get("aa") === "1", labels: params.get("labels") !== "0",
                          adaptive: params.get("res") !== "fixed" });
    view3d.mode = $("camera").value;
    view3d.target = panel.selected;
    view3d.placed = view2d.placed;
  }
  view2d.drawn = -1;
}

function onMessage(m) {
  switch (m.type) {
    case "hello":
      world.mode = m.mode; models = m.models || {};
      if (view3d) view3d.modelUrls = models;
      if (m.lab) world.lab = m.lab;
      world.grid = m.grid || []; world.checkpoints = m.checkpoints || [];
      world.parameters = m.parameters || {}; world.connected = !!m.connected;
      world.manual = m.manual; world.version++;
      view2d.fitted = false;
      if (m.mode === "replay") loadReplay(); else zoomFromUrl();
      break;
    case "connected": world.connected = true; world.parameters = m.parameters || {}; world.version++; break;
    case "lab": world.lab = m.lab; view2d.fitted = false; zoomFromUrl(); world.version++; break;
    case "grid": world.grid = m.grid; break;
    case "frame":
      world.time = m.time;
      world.timeSeconds = m.time * Number(world.parameters.CycleTime || 0) / 1000;
      setRobots(m.robots);
      for (const r of m.robots) if (r.type === "Unknown" && !warned.has(r.id)) {
        warned.add(r.id); say(`robot ${r.id}: unknown type "${r.declared_type}", drawn as a plain body`, true);
      }
      if (panel.selected == null && world.robots.size) panel.select(wantRobot != null && world.robots.has(wantRobot) ? wantRobot : [...world.robots.keys()].sort((a, b) => a - b)[0]);
      break;
    case "body_added": view2d.placed.set(m.id, m.kind || "box"); say(`body ${m.id} placed (${m.kind})`); world.version++; break;
    case "body_moved": say(`body ${m.id} moved`); break;
    case "manual": world.manual = m.id; say(`manual chair ${m.id}: drive with the arrows, WASD or a gamepad`); panel.select(m.id); break;
    case "refused": say("refused: " + m.message, true); break;
    case "server_error": say("from the server: " + m.message, true); break;
    case "pong": break;
    default: say("the viewer server sent an unknown message: " + String(m.type).slice(0, 40), true);
  }
}
const warned = new Set();

async function loadReplay() {
  const r = await fetch("/replay");
  if (!r.ok) { say("replay: " + r.status + " " + (await r.text()), true); return; }
  const data = await r.json();
  world.lab = data.scenario.map; world.checkpoints = data.scenario.checkpoints || [];
  view2d.fitted = false;
  timeline = new Timeline(data);
  zoomFromUrl();
  $("sim-controls").hidden = true; $("tools").hidden = true;
  if (panel.selected == null && world.robots.size) panel.select(wantRobot != null && world.robots.has(wantRobot) ? wantRobot : [...world.robots.keys()][0]);
  say(`replay of ${data.log}: ${data.frames.length} frames, ${timeline.start.toFixed(2)}-${timeline.end.toFixed(2)} s`);
}

// ?x=&y=&zoom= (m, m, px/m) centres the 2D view there.
function zoomFromUrl() {
  if (params.has("zoom")) view2d.zoomTo(Number(params.get("x") || 0), Number(params.get("y") || 0), Number(params.get("zoom")));
}

function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onmessage = (e) => {
    let m;
    try { m = JSON.parse(e.data); } catch (err) { say("the viewer server sent something that is not JSON", true); return; }
    onMessage(m);
  };
  ws.onclose = () => { world.connected = false; world.version++; say("the viewer server closed the connection; retrying", true); setTimeout(connect, 1000); };
}

// Tools: what a click in 2D does.
const tool = () => document.querySelector("input[name=tool]:checked").value;
const num = (id) => Number($(id).value);
document.querySelectorAll("input[name=tool]").forEach((el) => el.addEventListener("change", () => {
  view2d.tool = tool();
  const sizes = { box: [0.6, 0.6], table: [1.2, 0.8], door: [0.9, 0.05] };
  if (sizes[tool()]) { $("body-w").value = sizes[tool()][0]; $("body-h").value = sizes[tool()][1]; }
}));
view2d.tool = tool();
view2d.onClick = (x, y) => {
  const t = tool();
  if (t === "box" || t === "table" || t === "door")
    send({ type: "add_body", kind: t, width: num("body-w"), height: num("body-h"), x, y, dir: num("body-dir") });
  else if (t === "delete") { const r = view2d.robotAt(x, y); if (r) send({ type: "remove", id: r.id }); }
  else if (t === "chair") send({ type: "spawn_manual", x, y, dir: num("body-dir") });
  else { const r = view2d.robotAt(x, y); if (r) panel.select(r.id); }
};
view2d.onDragBody = (id, x, y) => {
  const r = world.robots.get(id);
  send({ type: "move_body", id, x, y, dir: r ? r.dir : 0 });
};
$("start").onclick = () => send({ type: "start" });
$("stop").onclick = () => send({ type: "stop" });
$("view-2d").onclick = () => setView("2d");
$("view-3d").onclick = () => setView("3d");
$("camera").value = ["first", "third", "free"].includes(params.get("camera")) ? params.get("camera") : "free";
$("camera").onchange = () => { if (view3d) { view3d.mode = $("camera").value; if (view3d.mode === "free") view3d.resetFree(); } };
if (wantRobot != null) panel.select(wantRobot);

let last = performance.now(), shown = -1, shownSelected = null;
function setText(id, text) { const el = $(id); if (el.textContent !== text) el.textContent = text; }
function frame(now) {
  const dt = Math.min(0.25, (now - last) / 1000); last = now;
  if (timeline) timeline.tick(dt);
  drive.tick(now, world.manual != null && world.mode === "live");
  if (view === "2d") view2d.draw(); else view3d.draw(dt);
  // The DOM only when something changed: a write, even of the same text, costs a layout.
  if (world.version !== shown || panel.selected !== shownSelected) {
    shown = world.version; shownSelected = panel.selected;
    panel.update();
    setText("conn", world.mode === "replay" ? "replay" : (world.connected ? "live" : "not connected"));
    setText("sim-time", world.timeSeconds.toFixed(1));
    setText("cycle", String(world.time));
  }
  frames++;
  if (now - fpsSince >= 1000) { fps = frames * 1000 / (now - fpsSince); frames = 0; fpsSince = now; setText("fps", fps.toFixed(0) + " fps"); }
  requestAnimationFrame(frame);
}

window.iwsimViewer = {
  world, messages, COLORS,
  get view() { return view; }, setView,
  get fps() { return fps; },
  worldToScreen: (x, y) => { const r = $("canvas2d").getBoundingClientRect(); const [a, b] = view2d.worldToScreen(x, y); return [r.left + a, r.top + b]; },
  pixel2d: (x, y) => {  // the 2D canvas's colour at a world point, [r, g, b, a]
    view2d.draw(true);
    const [a, b] = view2d.worldToScreen(x, y), dpr = window.devicePixelRatio || 1;
    return Array.from(view2d.ctx.getImageData(Math.round(a * dpr), Math.round(b * dpr), 1, 1).data);
  },
  zoomTo: (x, y, scale) => view2d.zoomTo(x, y, scale),
  camera3d: () => (view3d ? view3d.cameraPose() : null),
  get view3d() { return view3d; },
  seek: (t) => timeline && timeline.seek(t),
  get timeline() { return timeline; },
  select: (id) => panel.select(id),
  send,
};

setView(view);
connect();
requestAnimationFrame(frame);
