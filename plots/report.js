// The report page's script (plots/report.py inlines it beside Apache ECharts and the data): filters, tables and
// charts of one or more sweeps. Everything is drawn from the embedded data; nothing is fetched.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("report-data").textContent);
  const columns = data.trial_columns;
  const trials = data.trials.map((row) => Object.fromEntries(columns.map((c, i) => [c, row[i]])));
  const charts = {};
  const palette = ["#d62728", "#7f7f7f", "#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#ff7f0e", "#bcbd22",
                   "#e377c2", "#17becf", "#000000", "#555555", "#aec7e8", "#98df8a"];
  const configs = [...new Set(data.settings.map((s) => s.config))];
  const colour = (config) => palette[configs.indexOf(config) % palette.length];
  const label = (config, rho) => (rho === "" || rho === null ? config : `${config} ρ=${rho}`);
  const number = (x) => (x === "" || x === null || x === undefined ? null : Number(x));
  const fixed = (x, digits = 2) => (x === null ? "–" : Number(x).toFixed(digits));
  const el = (id) => document.getElementById(id);

  // ---- filters -----------------------------------------------------------------------------------------------
  const instances = [...new Set(data.settings.map((s) => s.instance))];
  const deltas = [...new Set(data.settings.map((s) => s.delta))].sort((a, b) => Number(a) - Number(b));
  function fillFilters() {
    const select = el("filter-instance");
    for (const name of ["(every instance)", ...instances]) {
      const o = document.createElement("option");
      o.value = name === "(every instance)" ? "" : name;
      o.textContent = name;
      select.appendChild(o);
    }
    select.addEventListener("change", render);
    const box = (parent, kind, value, text) => {
      const l = document.createElement("label");
      const c = document.createElement("input");
      c.type = "checkbox";
      c.checked = true;
      c.id = `filter-${kind}-${value}`;
      c.dataset.value = value;
      c.addEventListener("change", render);
      l.appendChild(c);
      l.appendChild(document.createTextNode(" " + text));
      parent.appendChild(l);
    };
    for (const d of deltas) box(el("filter-delta"), "delta", d, `δ = ${d} m`);
    for (const c of configs) box(el("filter-config"), "config", c, c);
  }
  function checked(kind) {
    return new Set([...document.querySelectorAll(`#filter-${kind} input:checked`)].map((c) => c.dataset.value));
  }
  function selection() {
    const instance = el("filter-instance").value, d = checked("delta"), c = checked("config");
    return (row) => (!instance || row.instance === instance) && d.has(String(row.delta)) && c.has(row.config);
  }

  // ---- statistics the charts need (the tables' come from `survplan summary`) ----------------------------------
  function quantile(sorted, p) {
    const at = p * (sorted.length - 1), below = Math.floor(at), above = Math.min(below + 1, sorted.length - 1);
    return sorted[below] + (at - below) * (sorted[above] - sorted[below]);
  }

  // ---- tables ---------------------------------------------------------------------------------------------------
  function table(id, header, rows) {
    const t = el(id);
    t.innerHTML = "";
    const head = t.createTHead().insertRow();
    for (const h of header) {
      const th = document.createElement("th");
      th.textContent = h;
      head.appendChild(th);
    }
    const body = t.createTBody();
    for (const r of rows) {
      const tr = body.insertRow();
      for (const v of r) tr.insertCell().textContent = v;
    }
  }
  function renderTables(keep) {
    const settings = data.settings.filter(keep);
    table("summary-table",
          ["instance", "solver", "ρ", "δ", "feasible", "mean TTE [s]", "95 % CI of mean", "median", "quartiles",
           "best", "median CPU [s]", "TTE bound", "gap", "flight-time bound", "gap"],
          settings.map((s) => {
            const m = number(s.mean_tte_s), lb = number(s.tte_lb_s), ft = number(s.flight_time_lb_s);
            return [s.instance, s.config, s.rho || "–", s.delta, `${s.feasible}/${s.trials}`, fixed(m),
                    m === null ? "–" : `[${fixed(s.mean_tte_ci_lo)}, ${fixed(s.mean_tte_ci_hi)}]`,
                    fixed(number(s.median_tte_s)),
                    m === null ? "–" : `${fixed(s.q1_tte_s)} – ${fixed(s.q3_tte_s)}`, fixed(number(s.best_tte_s)),
                    fixed(number(s.median_cpu_s), 3), fixed(lb), lb && m ? `${fixed(100 * (m / lb - 1), 1)} %` : "–",
                    fixed(ft), ft && m ? `${fixed(100 * (m / ft - 1), 1)} %` : "–"];
          }));
    const comparisons = data.comparisons.filter((c) => keep({instance: c.instance, delta: c.delta, config: c.versus}));
    el("versus-note").textContent = data.reference
      ? `Each setting against ${data.reference}, seed by seed (docs/statistics.md): the difference is its TTE less ` +
        `${data.reference}'s (positive: ${data.reference} is faster); win/tie/loss counts the seeds where ` +
        `${data.reference} was faster, equal, slower; p is the two-sided Wilcoxon signed-rank test, then Holm's ` +
        "adjustment over every comparison of the sweep."
      : "No reference solver: the results hold no solver to compare with.";
    table("versus-table",
          ["instance", "δ", "versus", "ρ", "pairs", "win/tie/loss", "median difference [s]", "95 % CI", "p",
           "p (Holm)"],
          comparisons.map((c) => [c.instance, c.delta, c.versus, c.versus_rho || "–", c.pairs,
                                  `${c.wins}/${c.ties}/${c.losses}`, fixed(number(c.median_difference_s)),
                                  `[${fixed(c.difference_ci_lo)}, ${fixed(c.difference_ci_hi)}]`,
                                  Number(c.p).toPrecision(3), Number(c.holm_p).toPrecision(3)]));
  }

  // ---- charts ---------------------------------------------------------------------------------------------------
  function chart(id) {
    if (!charts[id]) charts[id] = echarts.init(el(id), null, {renderer: "canvas"});
    return charts[id];
  }
  const tooltipOf = (t) =>
    `${t.instance} · ${t.config}${t.rho !== "" ? ` ρ=${t.rho}` : ""} · δ=${t.delta} m<br>` +
    `trial ${t.trial}, seed ${t.seed}<br>TTE ${fixed(t.tte_s, 3)} s, length ${fixed(t.length_m, 1)} m<br>` +
    `CPU ${fixed(t.cpu_s, 3)} s, wall ${fixed(t.wall_s, 3)} s`;

  function renderBoxes(shown) {
    // The axis is what the shown trials sweep: delta, else rho, else the configuration.
    const distinct = (key) => new Set(shown.map((t) => String(t[key]))).size;
    const axis = distinct("delta") > 1 ? "delta" : distinct("rho") > 1 ? "rho" : "config";
    const categories = [...new Set(shown.map((t) => String(t[axis])))].sort((a, b) =>
      axis === "config" ? 0 : (a === "" ? -1 : b === "" ? 1 : Number(a) - Number(b)));
    const seriesKey = (t) => (axis === "rho" ? t.config : label(t.config, t.rho));
    const groups = new Map();
    for (const t of shown) {
      const k = seriesKey(t);
      if (!groups.has(k)) groups.set(k, {config: t.config, values: new Map()});
      const g = groups.get(k).values;
      const c = String(t[axis]);
      if (!g.has(c)) g.set(c, []);
      g.get(c).push(t.tte_s);
    }
    const series = [...groups].map(([name, g]) => ({
      name, type: "boxplot", itemStyle: {borderColor: colour(g.config)},
      data: categories.map((c) => {
        const v = (g.values.get(c) || []).slice().sort((a, b) => a - b);
        return v.length ? [v[0], quantile(v, 0.25), quantile(v, 0.5), quantile(v, 0.75), v[v.length - 1]] : [];
      }),
    }));
    chart("chart-box").setOption({
      title: {text: `TTE per setting (box: quartiles, whiskers: best and worst trial), by ${axis}`, left: "center",
              textStyle: {fontSize: 13}},
      tooltip: {trigger: "item"}, legend: {type: "scroll", bottom: 0},
      grid: {left: 60, right: 20, top: 40, bottom: 60},
      xAxis: {type: "category", data: categories.map((c) => (c === "" ? "–" : c)), name: axis === "delta" ? "δ [m]" : axis === "rho" ? "ρ [m]" : ""},
      yAxis: {type: "value", name: "TTE [s]", scale: true}, series,
    }, true);
  }

  function renderTrials(shown) {
    const by = new Map();
    for (const t of shown) {
      const k = label(t.config, t.rho);
      if (!by.has(k)) by.set(k, {config: t.config, points: []});
      by.get(k).points.push({value: [Math.max(t.cpu_s, 1e-4), t.tte_s], trial: t});
    }
    chart("chart-trials").setOption({
      title: {text: "Every feasible trial: TTE against CPU time", left: "center", textStyle: {fontSize: 13}},
      tooltip: {trigger: "item", formatter: (p) => tooltipOf(p.data.trial)},
      legend: {type: "scroll", bottom: 0}, grid: {left: 60, right: 20, top: 40, bottom: 60},
      xAxis: {type: "log", name: "CPU [s]", nameLocation: "middle", nameGap: 25},
      yAxis: {type: "value", name: "TTE [s]", scale: true},
      dataZoom: [{type: "inside", xAxisIndex: 0}, {type: "inside", yAxisIndex: 0}],
      series: [...by].map(([name, g]) => ({name, type: "scatter", symbolSize: 6, data: g.points,
                                            itemStyle: {color: colour(g.config), opacity: 0.75}})),
    }, true);
  }

  // A chart's section: its note says what the chart shows, or why there is nothing to show and the chart is hidden.
  function section(id, shown, what, whyNot) {
    el(`${id}-note`).textContent = shown ? what : whyNot;
    el(`chart-${id}`).style.display = shown ? "" : "none";
    return shown;
  }

  function renderAnytime(keep) {
    const traces = data.traces.filter((t) => keep(t));
    if (!section("anytime", traces.length > 0,
                 "Each line is the mean over seeds of the best verified TTE found by that CPU time (a trial counts " +
                 "from its first tour on); the band is the bootstrap 95 % interval of that mean, where every seed has " +
                 "a tour.",
                 "These results hold no traces (`solve --trace`, or \"trace\": true in the experiment, records them)."))
      return;
    const series = [];
    for (const t of traces) {
      const name = label(t.config, t.rho) + (instances.length > 1 ? ` · ${t.instance}` : "") + ` · δ=${t.delta}`;
      const line = (values, extra) => ({name, type: "line", showSymbol: false, step: "end",
                                         data: t.times.map((x, i) => [x, values[i]]), itemStyle: {color: colour(t.config)},
                                         ...extra, lineStyle: {color: colour(t.config), ...extra.lineStyle}});
      series.push(line(t.mean, {}));
      for (const edge of [t.hi, t.lo])  // the band's edges, without a tooltip of their own
        series.push(line(edge, {lineStyle: {opacity: 0.25, type: "dashed"}, tooltip: {show: false}}));
    }
    chart("chart-anytime").setOption({
      title: {text: "Quality against time: mean best TTE by CPU time", left: "center", textStyle: {fontSize: 13}},
      tooltip: {trigger: "axis"}, legend: {type: "scroll", bottom: 0},
      grid: {left: 60, right: 20, top: 40, bottom: 60},
      xAxis: {type: "log", name: "CPU [s]", nameLocation: "middle", nameGap: 25},
      yAxis: {type: "value", name: "best TTE [s]", scale: true}, series,
    }, true);
  }

  function renderGap(keep) {
    const settings = data.settings.filter((s) => keep(s) && number(s.tte_lb_s) && number(s.mean_tte_s));
    if (!section("gap", settings.length > 0,
                 "How far each mean TTE is above the certified TTE bound (solid) and, where computed, the flight-time " +
                 "bound over all orders (dashed): the bound no tour can beat (docs/bounds.md).",
                 "These results have no certified bounds beside them (the sweep's \"bounds\": true writes them)."))
      return;
    const by = new Map();
    for (const s of settings) {
      const k = label(s.config, s.rho) + (instances.length > 1 ? ` · ${s.instance}` : "");
      if (!by.has(k)) by.set(k, {config: s.config, tte: [], flight: []});
      const m = number(s.mean_tte_s);
      by.get(k).tte.push([Number(s.delta), 100 * (m / number(s.tte_lb_s) - 1)]);
      if (number(s.flight_time_lb_s)) by.get(k).flight.push([Number(s.delta), 100 * (m / number(s.flight_time_lb_s) - 1)]);
    }
    const series = [];
    for (const [name, g] of by) {
      series.push({name, type: "line", data: g.tte, itemStyle: {color: colour(g.config)}});
      if (g.flight.length) series.push({name, type: "line", data: g.flight, lineStyle: {type: "dashed"}, itemStyle: {color: colour(g.config)}});
    }
    chart("chart-gap").setOption({
      title: {text: "Mean TTE above the certified bounds", left: "center", textStyle: {fontSize: 13}},
      tooltip: {trigger: "item", formatter: (p) => `${p.seriesName}<br>δ=${p.value[0]} m: ${p.value[1].toFixed(1)} %`},
      legend: {type: "scroll", bottom: 0}, grid: {left: 60, right: 20, top: 40, bottom: 60},
      xAxis: {type: "value", name: "δ [m]"}, yAxis: {type: "value", name: "above the bound [%]"}, series,
    }, true);
  }

  function renderTour(keep) {
    const tours = data.tours.filter(keep);
    const select = el("tour-select");
    const before = select.value;
    select.innerHTML = "";
    tours.forEach((t, i) => {
      const o = document.createElement("option");
      o.value = String(data.tours.indexOf(t));
      o.textContent = `${t.instance} · ${label(t.config, t.rho)} · δ=${t.delta} m: trial ${t.trial}, TTE ${fixed(t.tte_s, 2)} s`;
      select.appendChild(o);
      if (o.value === before) select.selectedIndex = i;
    });
    if (!section("tour", tours.length > 0,
                 "The best kept tour of each setting on its instance: locations (the depot a square) with their " +
                 "sensing discs.",
                 "No setting shown kept its solutions (the experiment's \"keep_solutions\" keeps them)."))
      return;
    const t = data.tours[Number(select.value)];
    const discs = [];
    for (const [x, y, r] of t.locations)
      if (r > 0) {
        const ring = [];
        for (let k = 0; k <= 48; ++k) ring.push([x + r * Math.cos(k * Math.PI / 24), y + r * Math.sin(k * Math.PI / 24)]);
        discs.push({type: "line", data: ring, showSymbol: false, silent: true, lineStyle: {color: "#d4a017", width: 1},
                    areaStyle: null, tooltip: {show: false}});
      }
    const xs = t.locations.map((l) => l[0]).concat(t.path.map((p) => p[0]));
    const ys = t.locations.map((l) => l[1]).concat(t.path.map((p) => p[1]));
    const pad = 5, cx = (Math.min(...xs) + Math.max(...xs)) / 2, cy = (Math.min(...ys) + Math.max(...ys)) / 2;
    const half = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) / 2 + pad;
    chart("chart-tour").setOption({
      title: {text: `${t.config} on ${t.instance}, δ = ${t.delta} m: TTE ${fixed(t.tte_s, 2)} s`, left: "center",
              textStyle: {fontSize: 13}},
      tooltip: {trigger: "item"}, animation: false,
      grid: {left: 50, right: 20, top: 40, bottom: 40, containLabel: false},
      xAxis: {type: "value", min: Math.floor(cx - half), max: Math.ceil(cx + half), name: "x [m]"},
      yAxis: {type: "value", min: Math.floor(cy - half), max: Math.ceil(cy + half), name: "y [m]"},
      series: [...discs,
               {name: "tour", type: "line", data: t.path, showSymbol: false, lineStyle: {color: colour(t.config), width: 2}},
               {name: "locations", type: "scatter", symbolSize: 6, itemStyle: {color: "#333"},
                data: t.locations.slice(1).map((l, i) => ({value: [l[0], l[1]], name: `location ${i + 1}`}))},
               {name: "depot", type: "scatter", symbol: "rect", symbolSize: 9, itemStyle: {color: "#8b0000"},
                data: [{value: [t.locations[0][0], t.locations[0][1]], name: "depot"}]}],
    }, true);
  }

  function render() {
    const keep = selection();
    const shown = trials.filter((t) => t.feasible && keep(t));
    renderTables(keep);
    renderBoxes(shown);
    renderTrials(shown);
    renderAnytime(keep);
    renderGap(keep);
    renderTour(keep);
    el("shown-count").textContent = `${shown.length} feasible trials shown of ${trials.filter((t) => t.feasible).length}`;
    window.survplanReport.plottedTrials = shown.length;
  }

  window.survplanReport = {ready: false, plottedTrials: 0, charts};
  fillFilters();
  el("tour-select").addEventListener("change", () => renderTour(selection()));
  render();
  window.addEventListener("resize", () => Object.values(charts).forEach((c) => c.resize()));
  window.survplanReport.ready = true;
})();
