// Loads report pages in Debian's headless Chromium through the DevTools
// protocol (Node's built-in WebSocket, `--experimental-websocket` on Node
// 20) and prints, per page, what tests/report_browser.rs checks: the
// matrix cells and state cards of each file section, console errors and
// exceptions, every request other than the page itself, the browser's load
// time, and a PNG screenshot; all in OUT_DIR/results.json.
//
// usage: node --experimental-websocket cdp.mjs OUT_DIR PAGE.html...
import { spawn } from "node:child_process";
import { mkdtempSync, writeFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve, basename } from "node:path";
import { pathToFileURL } from "node:url";

const [outDir, ...pages] = process.argv.slice(2);
const chromium = process.env.CHROMIUM || "/usr/bin/chromium";
const profile = mkdtempSync(join(tmpdir(), "report-chromium-"));
const browser = spawn(chromium, [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  `--user-data-dir=${profile}`, "--remote-debugging-port=0", "--window-size=1300,1000",
  "about:blank",
], { stdio: ["ignore", "ignore", "pipe"] });

const fail = (message) => {
  console.error(message);
  browser.kill();
  // Chromium may still be writing: a leftover profile in /tmp is no failure.
  try {
    rmSync(profile, { recursive: true, force: true, maxRetries: 5, retryDelay: 100 });
  } catch {}
  process.exit(1);
};
const timer = setTimeout(() => fail("timed out"), 120_000);

const wsUrl = await new Promise((ok, no) => {
  let text = "";
  browser.stderr.on("data", (chunk) => {
    text += chunk;
    const m = text.match(/DevTools listening on (ws:\/\/\S+)/);
    if (m) ok(m[1]);
  });
  browser.on("exit", (code) => no(new Error(`chromium exited ${code}: ${text}`)));
}).catch((e) => fail(String(e)));

const ws = new WebSocket(wsUrl);
await new Promise((ok) => ws.addEventListener("open", ok, { once: true }));
let nextId = 1;
const pending = new Map();
const listeners = [];
ws.addEventListener("message", (event) => {
  const msg = JSON.parse(event.data);
  if (msg.id && pending.has(msg.id)) {
    const { ok, no } = pending.get(msg.id);
    pending.delete(msg.id);
    msg.error ? no(new Error(JSON.stringify(msg.error))) : ok(msg.result);
  } else if (msg.method) {
    for (const l of listeners) l(msg);
  }
});
const send = (method, params = {}, sessionId) =>
  new Promise((ok, no) => {
    const id = nextId++;
    pending.set(id, { ok, no });
    ws.send(JSON.stringify({ id, method, params, sessionId }));
  });

// What the page shows, read in the page after it loaded.
const probe = `(() => {
  const nav = performance.getEntriesByType("navigation")[0];
  return JSON.stringify({
    loadMs: nav ? nav.loadEventEnd - nav.startTime : null,
    files: [...document.querySelectorAll("section.file")].map((f) => ({
      path: f.dataset.path,
      cells: [...f.querySelectorAll("svg.matrix g.cell")].map((c) => ({
        row: c.dataset.row, col: c.dataset.col, verdict: c.dataset.verdict,
        role: c.dataset.role || null,
        link: c.querySelector("a") ? c.querySelector("a").getAttribute("href") : null,
      })),
      diagonal: [...f.querySelectorAll("svg.matrix g.diag")].map((d) => [d.dataset.state, d.dataset.class]),
      cards: [...f.querySelectorAll("article.card")].map((c) => [c.dataset.state, c.dataset.class]),
      groups: [...f.querySelectorAll("li.group")].map((g) => g.dataset.states),
      evidence: [...f.querySelectorAll("li.pair")].map((p) => p.id),
    })),
  });
})()`;

const results = [];
for (const page of pages) {
  const url = pathToFileURL(resolve(page)).href;
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
  const errors = [];
  const requests = [];
  let loaded;
  const done = new Promise((ok) => (loaded = ok));
  const listener = (msg) => {
    if (msg.sessionId !== sessionId) return;
    const p = msg.params;
    if (msg.method === "Runtime.exceptionThrown") errors.push(p.exceptionDetails.text);
    if (msg.method === "Runtime.consoleAPICalled" && (p.type === "error" || p.type === "warning"))
      errors.push(p.args.map((a) => a.value ?? a.description).join(" "));
    if (msg.method === "Log.entryAdded" && (p.entry.level === "error" || p.entry.level === "warning"))
      errors.push(`${p.entry.source}: ${p.entry.text}`);
    if (msg.method === "Network.requestWillBeSent" && p.request.url !== url) requests.push(p.request.url);
    if (msg.method === "Page.loadEventFired") loaded();
  };
  listeners.push(listener);
  for (const domain of ["Page", "Runtime", "Log", "Network"]) await send(`${domain}.enable`, {}, sessionId);
  await send("Page.navigate", { url }, sessionId);
  await done;
  const { result } = await send("Runtime.evaluate", { expression: probe, returnByValue: true }, sessionId);
  const shot = await send("Page.captureScreenshot", { format: "png" }, sessionId);
  const png = join(outDir, basename(page).replace(/\.html$/, ".png"));
  writeFileSync(png, Buffer.from(shot.data, "base64"));
  results.push({ page, png, errors, requests, ...JSON.parse(result.value) });
  listeners.splice(listeners.indexOf(listener), 1);
  await send("Target.closeTarget", { targetId });
}

clearTimeout(timer);
// A file, not stdout: a pipe may be cut when the process ends.
writeFileSync(join(outDir, "results.json"), JSON.stringify(results));
ws.close();
// The profile can be removed once Chromium has stopped writing to it.
const exited = new Promise((ok) => (browser.exitCode !== null ? ok() : browser.once("exit", ok)));
browser.kill();
await exited;
// Chromium's helpers may still write to the profile after it exits (seen
// under load: ENOTEMPTY); a temporary profile left behind is harmless, and
// the results are already written.
try {
  rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
} catch (e) {
  console.error(`left the profile ${profile}: ${e.code}`);
}
