// Plays the page in headless Chromium with real key presses, then checks
// that the host build, replaying the input track the page recorded, ends
// in the page's hash. Run by scripts/web-test.sh, which builds and serves
// the page; alone: URL=http://127.0.0.1:8000/ REPLAY=../target/release/replay node browser.mjs
//
// Environment: URL (the served page), REPLAY (the host replay binary),
// OUT (the screenshots' folder, default out/web), WEB_SHOT (also write the
// canvas's screenshot at the idle swing's first wrap there), CHROMIUM
// (default /usr/bin/chromium).
import { execFileSync } from "node:child_process";
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import puppeteer from "puppeteer-core";

const url = process.env.URL;
const replay = process.env.REPLAY;
const out = process.env.OUT || "out/web";
if (!url || !replay) throw new Error("URL and REPLAY must be set");
mkdirSync(out, { recursive: true });

const failures = [];
let passed = 0;
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (ok) passed++;
  else failures.push(what);
};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const args = ["--disable-gpu", "--window-size=760,640"];
if (process.getuid && process.getuid() === 0) args.push("--no-sandbox");
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args,
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 760, height: 640 });
  page.on("pageerror", (e) => failures.push(`page error: ${e.message}`));
  await page.goto(url, { waitUntil: "load" });
  await page.waitForFunction(() => window.umirope && (window.umirope.ready || window.umirope.error), { timeout: 15000 });
  const error = await page.evaluate(() => window.umirope.error || null);
  check(!error, `the module loads${error ? `: ${error}` : ""}`);
  if (error) throw new Error(error);
  await page.focus("#room");

  const state = () =>
    page.evaluate(() => ({ mode: umirope.mode(), tally: umirope.tally(), frame: umirope.frame(), wraps: umirope.wraps() }));
  // polls until pred(state); on timeout a failed check, unless soft
  const until = async (what, pred, ms = 4000, soft = false) => {
    const end = Date.now() + ms;
    for (;;) {
      const s = await state();
      if (pred(s)) return s;
      if (Date.now() > end) {
        if (!soft) check(false, `${what} (timed out at ${JSON.stringify(s)})`);
        return s;
      }
      await sleep(20);
    }
  };
  const hold = async (key, ms) => { await page.keyboard.down(key); await sleep(ms); await page.keyboard.up(key); };

  await until("the page steps", (s) => s.frame >= 1);
  await page.screenshot({ path: join(out, "start.png") });
  check((await state()).mode === "HOOKED", "it starts hooked on");
  // the first swing, untouched, catches the right-hand post's corner
  const wrapped = await until("the idle swing wraps a corner", (s) => s.wraps > 0);
  check(wrapped.wraps > 0 && wrapped.tally.wraps > 0, `the idle swing wraps a corner (frame ${wrapped.frame})`);
  // hold that frame for the pictures (a paused page neither steps nor
  // records, so the track is as if it never paused)
  await page.evaluate(() => { umirope.paused = true; });
  await sleep(100);
  await page.screenshot({ path: join(out, "wrap.png") });
  if (process.env.WEB_SHOT) await (await page.$("#room")).screenshot({ path: process.env.WEB_SHOT });
  await page.evaluate(() => { umirope.paused = false; });

  // let go, land on the right-hand floor, walk left, throw up and left
  await hold("KeyX", 50);
  check((await until("X lets go", (s) => s.mode === "FREE")).tally.lets_go === 1, "one let-go");
  await sleep(1200);
  await hold("ArrowLeft", 300);
  let s = await state();
  for (let tries = 0; tries < 3 && s.tally.hooks === 0; tries++) {
    const throws = s.tally.throws;
    await hold("KeyC", 50);
    await until("C throws", (t) => t.tally.throws > throws);
    s = await until("the lure hooks on or is pulled back", (t) => t.mode !== "THROWN");
  }
  check(s.tally.hooks >= 1 && s.mode === "HOOKED", "the throw hooks on");

  // swing: pump right, reel in, pump left
  await hold("ArrowRight", 1500);
  await hold("ArrowUp", 400);
  await hold("ArrowLeft", 1000);
  await page.screenshot({ path: join(out, "play.png") });
  // for the picture: stop on a frame with the rope round a corner (not
  // required: how the swing goes depends on when the keys landed)
  await until("a wrap to stop on", (t) => t.wraps > 0, 3000, true);

  // pause, and read the track and the hash in one go (no frame between)
  const got = await page.evaluate(() => {
    umirope.paused = true;
    return { track: umirope.track.slice(), hash: umirope.hash(), frame: umirope.frame(), mode: umirope.mode(), tally: umirope.tally() };
  });
  await sleep(100); // a frame drawn paused: the state line shows the hash read
  await page.screenshot({ path: join(out, "paused.png") });
  check(got.frame === got.track.length, `the page's track has a mask for each of its ${got.frame} frames (${got.track.length})`);
  const keyed = got.track.filter((b) => b !== 0).length;
  check(keyed > 0, `the keys reached the track (${keyed} frames with keys)`);
  console.log(`page:   frames=${got.frame} hash=${got.hash} mode=${got.mode} ${JSON.stringify(got.tally)}`);

  const trackFile = join(out, "track.txt");
  writeFileSync(trackFile, "# input masks the page fed its module, one a frame\n" + got.track.join("\n") + "\n");
  const host = execFileSync(replay, [trackFile], { encoding: "utf8" }).trim();
  console.log(`host:   ${host}`);
  const fields = Object.fromEntries(host.split(" ").map((kv) => kv.split("=")));
  check(fields.hash === got.hash, `the host replay's hash ${fields.hash} is the page's ${got.hash}`);
  check(Number(fields.frames) === got.frame && fields.mode === got.mode, "and its frame count and mode");
  check(Object.entries(got.tally).every(([k, v]) => Number(fields[k]) === v), "and its tally");

  const idleFile = join(out, "idle.txt");
  writeFileSync(idleFile, got.track.map(() => "0").join("\n") + "\n");
  const idle = execFileSync(replay, [idleFile], { encoding: "utf8" }).trim();
  const idleHash = Object.fromEntries(idle.split(" ").map((kv) => kv.split("="))).hash;
  check(idleHash !== got.hash, `the keys changed the state (idle for as long: ${idleHash})`);
} finally {
  await browser.close();
}
for (const f of failures) console.log(`failed: ${f}`);
console.log(`web: ${passed} passed, ${failures.length} failed`);
process.exit(failures.length ? 1 : 0);
