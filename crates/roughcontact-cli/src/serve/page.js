// roughcontact calculator: sends the form to /api/view, shows the answer. No library;
// every name comes from the page the server generated (the form's fields are the
// parameter table's TOML keys).
"use strict";
const form = document.getElementById("case");
const $ = (id) => document.getElementById(id);
const EXAMPLE = JSON.parse(document.getElementById("example").textContent);
let last = null;

function caseObject() {
  const o = {};
  for (const el of form.elements) {
    if (!el.name) continue;
    const v = el.value.trim();
    if (v !== "") o[el.name] = v;
  }
  return o;
}

function fill(obj) {
  for (const el of form.elements) {
    if (!el.name) continue;
    el.value = Object.prototype.hasOwnProperty.call(obj, el.name) ? String(obj[el.name]) : "";
  }
  // open the sections that hold a value
  for (const d of form.querySelectorAll("details")) {
    if ([...d.querySelectorAll("input, select")].some((el) => el.value !== "")) d.open = true;
  }
}

function clearMessages() {
  for (const m of form.querySelectorAll(".msg")) m.textContent = "";
  for (const f of form.querySelectorAll(".field.bad")) f.classList.remove("bad");
  for (const id of ["error", "thermal-error", "warnings", "notes"]) {
    $(id).hidden = true;
    $(id).textContent = "";
  }
}

// Shows an error beside the field it names (every field it names), else above the results.
function showError(err, box) {
  const names = (err.parameters && err.parameters.length) ? err.parameters : (err.parameter ? [err.parameter] : []);
  let placed = false;
  for (const name of names) {
    const msg = form.querySelector(`.msg[data-for="${CSS.escape(name)}"]`);
    if (msg) {
      msg.textContent = err.message;
      msg.parentElement.classList.add("bad");
      const d = msg.closest("details");
      if (d) d.open = true;
      placed = true;
    }
  }
  $(box).hidden = false;
  $(box).textContent = (placed ? "" : "") + err.message;
}

function esc(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c]));
}

function showView(v) {
  let html = "";
  for (const s of v.summary) {
    html += `<table class="summary"><caption>${esc(s.title)}</caption>`;
    for (const [label, value] of s.rows) html += `<tr><th>${esc(label)}</th><td>${esc(value)}</td></tr>`;
    html += "</table>";
  }
  $("summary").innerHTML = html;
  if (v.warnings.length) {
    $("warnings").hidden = false;
    $("warnings").innerHTML = v.warnings.map((w) => `<div>warning: ${esc(w)}</div>`).join("");
  }
  if (v.notes.length) {
    $("notes").hidden = false;
    $("notes").innerHTML = v.notes.map((w) => `<div>note: ${esc(w)}</div>`).join("");
  }
  if (v.thermal_error) showError(v.thermal_error, "thermal-error");
  // The SVG is the server's own figure code's output (plotters), not user text.
  $("pressure-figure").hidden = !v.pressure_svg;
  $("pressure-svg").innerHTML = v.pressure_svg || "";
  $("resistance-figure").hidden = !v.resistance_svg;
  $("resistance-svg").innerHTML = v.resistance_svg || "";
  $("spectrum-figure").hidden = !v.spectrum_svg;
  $("spectrum-svg").innerHTML = v.spectrum_svg || "";
  $("downloads").hidden = false;
  $("dl-csv").disabled = !v.profile_csv;
}

function download(name, type, text) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 0);
}

async function compute() {
  clearMessages();
  const c = caseObject();
  history.replaceState(null, "", "#" + new URLSearchParams(c).toString());
  $("status").textContent = "Computing...";
  const t0 = performance.now();
  let response, body;
  try {
    response = await fetch("/api/view", { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(c) });
    body = await response.json();
  } catch (e) {
    $("status").textContent = "The server did not answer: " + e;
    return;
  }
  if (!response.ok) {
    $("status").textContent = `Not computed (HTTP ${response.status}).`;
    $("summary").innerHTML = "";
    $("pressure-figure").hidden = true;
    $("resistance-figure").hidden = true;
    $("spectrum-figure").hidden = true;
    $("downloads").hidden = true;
    showError(body.error, "error");
    last = null;
    return;
  }
  last = body;
  $("status").textContent = `Computed in ${Math.round(performance.now() - t0)} ms.`;
  showView(body);
}

form.addEventListener("submit", (e) => { e.preventDefault(); compute(); });
$("table1").addEventListener("click", () => { fill(EXAMPLE); compute(); });
$("clear").addEventListener("click", () => { fill({}); clearMessages(); history.replaceState(null, "", "#"); });
$("dl-toml").addEventListener("click", () => last && download("case.toml", "application/toml", last.case_toml));
$("dl-json").addEventListener("click", () => last && download("result.json", "application/json",
  // the CLI's document: the schema version first, then the result
  JSON.stringify({ schema_version: last.schema_version, ...last.result }, null, 2) + "\n"));
$("dl-csv").addEventListener("click", () => last && last.profile_csv && download("profile.csv", "text/csv", last.profile_csv));
$("copy-link").addEventListener("click", () => navigator.clipboard && navigator.clipboard.writeText(location.href));

// A link carries its case: fill the form from the URL and compute.
if (location.hash.length > 1) {
  const o = {};
  for (const [k, v] of new URLSearchParams(location.hash.slice(1))) o[k] = v;
  fill(o);
  compute();
}
