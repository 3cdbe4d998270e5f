// Screenshot of the Rerun web viewer: node scripts/rerun_screenshot.mjs URL OUT.png [WAIT_MS] [X,Y]
// (X,Y: a point of the 1600x900 page to click before the shot, e.g. a tab of the blueprint).
// Drives Debian's headless Chromium with puppeteer-core (see scripts/rerun_screenshot.sh).
import puppeteer from "puppeteer-core";

const [url, out, waitMs = "12000", click = ""] = process.argv.slice(2);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--enable-unsafe-swiftshader", "--disable-component-update", "--no-first-run",
         "--window-size=1600,900"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1600, height: 900 });
  await page.goto(url, { waitUntil: "load", timeout: 60000 });
  await new Promise((r) => setTimeout(r, Number(waitMs)));
  if (click) {
    const [x, y] = click.split(",").map(Number);
    await page.mouse.click(x, y);
    await new Promise((r) => setTimeout(r, 2000));
  }
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
}
