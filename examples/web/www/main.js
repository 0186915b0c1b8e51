// The page: loads the game's wasm module, feeds it one input mask a frame
// (recording each in `track`), and draws what it reads back. Every rope
// decision is the module's; this file only maps keys and draws.
"use strict";
const SCALE = 3;
const BITS = { ArrowLeft: 1, ArrowRight: 2, ArrowUp: 4, ArrowDown: 8, KeyZ: 16, KeyC: 16, KeyX: 32, KeyR: 64 };
const MODES = ["HOOKED", "THROWN", "FREE"];
const TALLY = ["throws", "hooks", "pulled_back", "lets_go", "wraps", "unwraps", "restarts"];
const canvas = document.getElementById("room");
const ctx = canvas.getContext("2d");
const stateLine = document.getElementById("state");
let held = 0; // keys down now
let tapped = 0; // keys pressed since the last step: a tap shorter than a frame still counts

addEventListener("keydown", (e) => {
  if (e.code === "Space") { game.paused = !game.paused; e.preventDefault(); return; }
  const bit = BITS[e.code];
  if (bit) { held |= bit; tapped |= bit; e.preventDefault(); }
});
addEventListener("keyup", (e) => {
  const bit = BITS[e.code];
  if (bit) { held &= ~bit; e.preventDefault(); }
});

// what the test reads: the track fed so far and the module's figures
const game = {
  ready: false, paused: false, track: [], wasm: null,
  hash() {
    const w = this.wasm;
    return (w.umirope_hash_hi() >>> 0).toString(16).padStart(8, "0") + (w.umirope_hash_lo() >>> 0).toString(16).padStart(8, "0");
  },
  mode() { return MODES[this.wasm.umirope_mode()]; },
  tally() { return Object.fromEntries(TALLY.map((k, i) => [k, this.wasm.umirope_tally(i) >>> 0])); },
  frame() { return this.wasm.umirope_frame() >>> 0; },
  wraps() { return this.wasm.umirope_wrap_count() >>> 0; },
};
window.umirope = game;

function draw(w) {
  const width = w.umirope_width(), height = w.umirope_height();
  const sky = ctx.createLinearGradient(0, 0, 0, height * SCALE);
  sky.addColorStop(0, "#101838"); sky.addColorStop(1, "#3050a0");
  ctx.fillStyle = sky;
  ctx.fillRect(0, 0, width * SCALE, height * SCALE);
  for (let i = 0; i < w.umirope_box_count(); i++) {
    const [x0, y0, x1, y1] = [0, 1, 2, 3].map((k) => w.umirope_box(i, k) * SCALE);
    ctx.fillStyle = "#5a4030"; ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
    ctx.strokeStyle = "#a07850"; ctx.lineWidth = 2; ctx.strokeRect(x0 + 1, y0 + 1, x1 - x0 - 2, y1 - y0 - 2);
  }
  const n = w.umirope_vertex_count();
  const px = (i) => [w.umirope_vertex_x_raw(i) / 65536 * SCALE, w.umirope_vertex_y_raw(i) / 65536 * SCALE];
  ctx.strokeStyle = "#f8f8c0"; ctx.lineWidth = 2; ctx.beginPath();
  for (let i = 0; i < n; i++) { const [x, y] = px(i); i ? ctx.lineTo(x, y) : ctx.moveTo(x, y); }
  ctx.stroke();
  const dot = (i, r, colour) => { const [x, y] = px(i); ctx.fillStyle = colour; ctx.beginPath(); ctx.arc(x, y, r, 0, 7); ctx.fill(); };
  for (let i = 1; i < n - 1; i++) dot(i, 4, "#40f860");
  dot(n - 1, 5, "#f8a020");
  dot(0, 7, "#f85050");
  const mode = game.mode(), len = (w.umirope_length_raw() / 65536).toFixed(1);
  const line = `${mode}  LEN ${len}  WRAPS ${game.wraps()}  FRAME ${game.frame()}  HASH ${game.hash()}`;
  ctx.fillStyle = "#fff"; ctx.font = "bold 16px monospace"; ctx.textBaseline = "top";
  ctx.fillText("UMIROPE  RSQRT256 FOLDED  ARC  WASM32", 12, 8);
  ctx.fillText(line + (game.paused ? "  PAUSED" : ""), 12, 32);
  ctx.fillStyle = "#d8b890"; ctx.font = "16px monospace";
  ctx.fillText("<> PUMP  ^v REEL  Z THROW", 12, 418);
  ctx.fillText("X LET GO  R RESTART", 12, 442);
  stateLine.textContent = line;
}

function frame() {
  const w = game.wasm;
  if (!game.paused) {
    const bits = held | tapped;
    tapped = 0;
    game.track.push(bits);
    w.umirope_step(bits);
  }
  draw(w);
  requestAnimationFrame(frame);
}

fetch("umirope_web.wasm")
  .then((r) => { if (!r.ok) throw new Error(`umirope_web.wasm: HTTP ${r.status}`); return r.arrayBuffer(); })
  .then((bytes) => WebAssembly.instantiate(bytes, {}))
  .then(({ instance }) => {
    game.wasm = instance.exports;
    game.wasm.umirope_init();
    game.ready = true;
    canvas.focus();
    requestAnimationFrame(frame);
  })
  .catch((e) => { stateLine.textContent = `failed to load the module: ${e.message}`; game.error = e.message; });
