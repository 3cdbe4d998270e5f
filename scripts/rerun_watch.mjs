// Keep the Rerun web viewer open on a live run and report what happens to it:
//   node scripts/rerun_watch.mjs URL OUT.png SECONDS
// It watches for SECONDS, or until its standard input ends, whichever is first.
// Drives Debian's headless Chromium with puppeteer-core (see scripts/rerun_screenshot.sh). Prints
// one JSON line per event: {"t": s, "kind": "console"|"pageerror"|"heap", ...} ("console": errors,
// and any message naming a panic or the memory limit); "heap" every 30 s
// with the page's JS heap and the wasm memory of the viewer (the largest WebAssembly.Memory the
// page made or instantiated, read through hooks installed before the viewer loads), and a
// screenshot to OUT.png every 2 minutes (the last one taken while the viewer was still live).
import puppeteer from "puppeteer-core";

const [url, out, seconds = "60"] = process.argv.slice(2);
const t0 = Date.now();
const emit = (o) => console.log(JSON.stringify({ t: (Date.now() - t0) / 1000, ...o }));
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  protocolTimeout: 600000,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--enable-unsafe-swiftshader", "--disable-component-update", "--no-first-run",
         "--window-size=1600,900"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1600, height: 900 });
  // Every WebAssembly.Memory the page makes or a module it instantiates exports, kept so that
  // its size can be read later.
  await page.evaluateOnNewDocument(() => {
    const mems = (window.__wasmMemories = []);
    const keep = (res) => {
      const exp = (res && (res.instance || res).exports) || {};
      for (const v of Object.values(exp)) if (v instanceof WebAssembly.Memory) mems.push(v);
      return res;
    };
    const inst = WebAssembly.instantiate, stream = WebAssembly.instantiateStreaming;
    WebAssembly.instantiate = (...a) => inst(...a).then(keep);
    if (stream) WebAssembly.instantiateStreaming = (...a) => stream(...a).then(keep);
    const Orig = WebAssembly.Memory;
    WebAssembly.Memory = function (desc) {
      const m = new Orig(desc);
      mems.push(m);
      return m;
    };
    WebAssembly.Memory.prototype = Orig.prototype;
  });
  page.on("console", (m) => {
    if (m.type() === "error" || /panick|memory limit|unreachable/i.test(m.text())) {
      emit({ kind: "console", level: m.type(), text: m.text().slice(0, 400) });
    }
  });
  page.on("pageerror", (e) => emit({ kind: "pageerror", text: String(e).slice(0, 400) }));
  await page.goto(url, { waitUntil: "load", timeout: 60000 });
  let stopped = false;
  process.stdin.on("end", () => { stopped = true; });
  process.stdin.resume();
  const end = t0 + Number(seconds) * 1000;
  let nextHeap = Date.now() + 30000, nextShot = Date.now() + 120000;
  while (!stopped && Date.now() < end) {
    await new Promise((r) => setTimeout(r, 1000));
    if (Date.now() >= nextHeap) {
      nextHeap += 30000;
      const heap = await page.evaluate(() => ({
        js_heap_bytes: performance.memory ? performance.memory.usedJSHeapSize : null,
        wasm_bytes: Math.max(0, ...(window.__wasmMemories || []).map((m) => m.buffer.byteLength)),
      }));
      emit({ kind: "heap", ...heap });
    }
    if (Date.now() >= nextShot) {
      nextShot += 120000;
      await page.screenshot({ path: out });
      emit({ kind: "screenshot", path: out });
    }
  }
} finally {
  await browser.close();
}
