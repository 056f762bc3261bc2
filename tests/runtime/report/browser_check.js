// Loads a report in headless Chromium and checks what a reader sees: no console errors, one drawn
// uPlot canvas with ink on it per plot of the report's data, every table, heat map and stick figure
// there, the stick figure advancing when played and holding when paused, the slider moving it, a
// recording's points drawn where the data has them; then takes a screenshot. Prints the load times (load_ms from the driver's request to the drawn
// page, page_ms as the page counts it) and counts as JSON; exits 1 on a failed check.
//   node browser_check.js REPORT.html SCREENSHOT.png CHROMIUM PLAYWRIGHT_CORE_DIR
"use strict";
const path = require("path");
const [reportFile, screenshot, chromiumPath, playwrightDir] = process.argv.slice(2);
const { chromium } = require(path.resolve(playwrightDir));

function check(ok, what) {
  if (!ok) throw new Error("check failed: " + what);
}

async function inkedPlots(page) {
  // per plot element: drawn flag, canvas size, and the number of non-blank pixels
  return page.$$eval(".item.plot", boxes => boxes.map(b => {
    const c = b.querySelector("canvas");
    if (!c) return { drawn: b.dataset.drawn, ink: 0 };
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ink++;
    return { drawn: b.dataset.drawn, width: c.width, height: c.height, ink: ink };
  }));
}

// the recorded points the figure drew at its frame, against those with a position there in the data
async function checkRecorded(canvas, item) {
  const k = Number(await canvas.getAttribute("data-frame"));
  const want = item.recorded.filter(p => p.x[k] !== null && p.y[k] !== null).length;
  const drawn = Number(await canvas.getAttribute("data-recorded"));
  check(drawn === want, "the stick figure drew " + drawn + " recorded points of " + want + " at frame " + k);
  return drawn;
}

async function checkStickFigures(page, items) {
  const sticks = await page.$$(".item.stick");
  let recorded = 0;
  for (const [i, s] of sticks.entries()) {
    const canvas = await s.$("canvas"), play = await s.$("button.play"), slider = await s.$("input[type=range]");
    const frame = async () => Number(await canvas.getAttribute("data-frame"));
    check(await frame() === 0, "a stick figure starts at frame 0");
    await play.click();
    await page.waitForTimeout(1200);
    const playing = await frame();
    check(playing > 0, "the stick figure advances when played (frame " + playing + ")");
    await play.click();
    const paused = await frame();
    await page.waitForTimeout(400);
    check(await frame() === paused, "the stick figure holds when paused");
    await slider.evaluate(e => { e.value = e.max; e.dispatchEvent(new Event("input")); });
    check(await frame() === Number(await slider.getAttribute("max")), "the slider sets the frame");
    await slider.evaluate(e => { e.value = Math.floor(e.max / 2); e.dispatchEvent(new Event("input")); });
    recorded += await checkRecorded(canvas, items[i]);
  }
  return { count: sticks.length, recorded: recorded };
}

(async () => {
  const browser = await chromium.launch({ executablePath: chromiumPath, args: ["--no-sandbox"] });
  const errors = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1300, height: 900 } });
    page.on("console", m => { if (m.type() === "error" || m.type() === "warning") errors.push(m.text()); });
    page.on("pageerror", e => errors.push(String(e)));
    page.on("request", r => { if (!r.url().startsWith("file:")) errors.push("fetched " + r.url()); });
    const t0 = Date.now();
    await page.goto("file://" + path.resolve(reportFile));
    await page.waitForSelector("body[data-ready=true]", { timeout: 20000 });
    const loadMs = Date.now() - t0;
    // from the navigation's start to the drawn page, as the page measures it (an upper bound)
    const pageMs = Math.round(await page.evaluate(() => performance.now()));
    const data = await page.$eval("#report-data", e => JSON.parse(e.textContent));
    const want = type => data.sections.reduce((n, s) => n + s.items.filter(i => i.type === type).length, 0);
    const plots = await inkedPlots(page);
    check(want("plot") > 0, "the report has plots");
    check(plots.length === want("plot"), plots.length + " plots drawn of " + want("plot"));
    plots.forEach((p, i) => {
      check(p.drawn === "true", "plot " + i + " drew");
      check(p.width > 100 && p.height > 100, "plot " + i + " has a canvas");
      check(p.ink > 500, "plot " + i + " has ink on its canvas (" + p.ink + " pixels)");
    });
    const tables = await page.$$eval(".item.table table", ts => ts.length);
    check(tables === want("table"), tables + " tables of " + want("table"));
    const heatmaps = await page.$$eval(".item.heatmap table", ts => ts.length);
    check(heatmaps === want("heatmap"), heatmaps + " heat maps of " + want("heatmap"));
    const sections = await page.$$eval("main > section", ss => ss.length);
    check(sections === data.sections.length, "every section shown");
    const licence = await page.$eval("#uplot-licence", e => e.textContent);
    check(licence.includes("MIT License") && licence.includes("Leon Sorokin"), "uPlot's licence is in the page");
    const stickItems = data.sections.flatMap(s => s.items.filter(i => i.type === "stick"));
    const { count: sticks, recorded } = await checkStickFigures(page, stickItems);
    check(sticks === want("stick"), sticks + " stick figures of " + want("stick"));
    const withRecording = stickItems.some(i => i.recorded.length > 0);
    check(!withRecording || recorded > 0, "the recording's points are drawn on the stick figure");
    await page.screenshot({ path: screenshot, fullPage: true });
    check(errors.length === 0, "no console errors: " + errors.join("; "));
    console.log(JSON.stringify({ load_ms: loadMs, page_ms: pageMs, sections: sections, plots: plots.length, tables: tables,
      heatmaps: heatmaps, stick_figures: sticks, recorded_points: recorded, screenshot: screenshot }));
  } finally {
    await browser.close();
  }
})().catch(e => { console.error(String(e.message || e)); process.exit(1); });
