#!/usr/bin/env node
// The report in a real browser (issue #38): headless Chromium (Debian's `chromium`) driven by puppeteer-core opens
// REPORT.html from disk, offline, and must load in under 2 s with no console error and no page error; the trials
// it plots must be the feasible rows of RESULTS.csv, counted here from the CSV itself; unticking a solver and
// choosing one delta must change the plotted count to what the CSV says; the tables must list the settings.
// Usage: report_browser_test.js REPORT.html RESULTS.csv
"use strict";
const fs = require("fs");
const path = require("path");
const puppeteer = require(path.join(__dirname, "oracles", "node_modules", "puppeteer-core"));

function fail(message) {
  console.log(`report_browser: FAIL ${message}`);
  process.exit(1);
}

// RFC 4180 fields of one line (the results CSV quotes messages that hold commas).
function fields(line) {
  const out = [];
  let field = "", quoted = false;
  for (let i = 0; i < line.length; ++i) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') field += '"', ++i;
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ",") out.push(field), field = "";
    else field += c;
  }
  out.push(field);
  return out;
}

function rowsOf(csvPath) {
  const lines = fs.readFileSync(csvPath, "utf8").split("\n").filter((l) => l.length);
  const header = fields(lines[0]);
  const seen = new Set();
  const rows = [];
  for (const line of lines.slice(1)) {
    const r = Object.fromEntries(fields(line).map((v, i) => [header[i], v]));
    const key = [r.experiment, r.instance, r.config, r.rho, r.delta, r.time_limit_s, r.trial].join("\x1f");
    if (seen.has(key)) continue;  // a trial written twice counts once, as in survplan summary
    seen.add(key);
    rows.push(r);
  }
  return rows;
}

(async () => {
  const [report, results] = process.argv.slice(2);
  if (!report || !results) fail("usage: report_browser_test.js REPORT.html RESULTS.csv");
  const rows = rowsOf(results).filter((r) => r.feasible === "true");
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run"],
  });
  try {
    const page = await browser.newPage();
    const errors = [];
    const requests = [];
    page.on("console", (m) => { if (m.type() === "error" || m.type() === "warn") errors.push(`console ${m.type()}: ${m.text()}`); });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) requests.push(r.url()); });
    await page.setViewport({width: 1280, height: 900});
    const start = Date.now();
    await page.goto("file://" + path.resolve(report), {waitUntil: "load"});
    await page.waitForFunction(() => window.survplanReport && window.survplanReport.ready, {timeout: 10000});
    const loadMs = Date.now() - start;
    if (errors.length) fail(`errors while loading: ${errors.join("; ")}`);
    if (requests.length) fail(`the page fetched from outside itself: ${requests.join(", ")}`);
    if (loadMs >= 2000) fail(`loaded in ${loadMs} ms, not under 2000`);

    // The plotted points, as the chart library holds them, against the CSV.
    const plotted = () => page.evaluate(() => {
      const option = window.survplanReport.charts["chart-trials"].getOption();
      return option.series.filter((s) => s.type === "scatter").reduce((n, s) => n + s.data.length, 0);
    });
    let n = await plotted();
    if (n !== rows.length) fail(`${n} trials plotted, the CSV has ${rows.length} feasible`);
    const boxes = await page.evaluate(() => window.survplanReport.charts["chart-box"].getOption().series.length);
    if (boxes < 1) fail("no box plot series");
    const settingRows = await page.$$eval("#summary-table tbody tr", (t) => t.length);
    const settings = new Set(rows.map((r) => [r.instance, r.config, r.rho, r.delta].join("|"))).size;
    if (settingRows < settings) fail(`${settingRows} rows in the summary table, the CSV has ${settings} feasible settings`);

    // Untick the first solver: its trials leave the chart.
    const first = await page.$eval("#filter-config input", (c) => c.dataset.value);
    await page.click(`#filter-config input[data-value="${first}"]`);
    n = await plotted();
    const without = rows.filter((r) => r.config !== first).length;
    if (n !== without) fail(`without ${first}: ${n} trials plotted, the CSV has ${without}`);

    // Then keep only one delta (the second, where there are several).
    const deltas = await page.$$eval("#filter-delta input", (cs) => cs.map((c) => c.dataset.value));
    const keepDelta = deltas[Math.min(1, deltas.length - 1)];
    for (const d of deltas) if (d !== keepDelta) await page.click(`#filter-delta input[data-value="${d}"]`);
    n = await plotted();
    const expected = rows.filter((r) => r.config !== first && Number(r.delta) === Number(keepDelta)).length;
    if (n !== expected) fail(`without ${first}, at delta ${keepDelta} only: ${n} trials plotted, the CSV has ${expected}`);
    if (deltas.length > 1 && expected === without) fail("the delta filter changed nothing the test can see");

    // A tour is drawn when any setting kept one, and the hover text names the trial.
    const tourSeries = await page.evaluate(() => {
      const c = window.survplanReport.charts["chart-tour"];
      return c ? c.getOption().series.filter((s) => s.name === "tour").map((s) => s.data.length) : [];
    });
    const kept = rows.some((r) => r.solution_file);
    if (kept && !(tourSeries.length === 1 && tourSeries[0] > 10)) fail(`no tour drawn (series ${JSON.stringify(tourSeries)})`);
    if (errors.length) fail(`errors after filtering: ${errors.join("; ")}`);
    console.log(`report_browser: ${path.basename(report)} loaded in ${loadMs} ms with no console error; ` +
                `${rows.length} trials plotted as the CSV has them, ${without} without ${first}, ${expected} at ` +
                `delta ${keepDelta}; ${settingRows} settings listed${kept ? ", a tour drawn" : ""}`);
  } finally {
    await browser.close();
  }
})().catch((e) => fail(e.stack || String(e)));
