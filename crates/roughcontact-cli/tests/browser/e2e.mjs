// End-to-end test of `roughcontact serve` in headless Chromium (playwright-core driving
// Debian's /usr/bin/chromium). Usage: node e2e.mjs BINARY [SCREENSHOT.png]
//
// Starts the server on a free loopback port, fills in the paper's Table 1 case (with a
// conductivity and a body radius) field by field, submits, and checks the page against
// the CLI's own JSON for the same case: P0 and a_L as shown (5 significant digits), the
// joint resistance, the two figures; the case downloaded as TOML, run through the CLI,
// gives the same answer; a link with the case reproduces it; a bad value shows the
// library's message beside its field; with Persson's law the spectrum's figure.
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

const [binary, screenshot] = process.argv.slice(2);
if (!binary) {
  console.error("usage: node e2e.mjs BINARY [SCREENSHOT.png]");
  process.exit(2);
}
const CASE = {
  load: "50N", radius: "25mm", roughness: "1.41um", slope: "0.107", modulus: "112.1GPa",
  vickers_c1: "6.27GPa", vickers_c2: "-0.15", conductivity: "16.6W/mK", body_radius: "12.5mm",
};
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
}
// The number of a summary value such as "314.32 MPa   (P0/P0_Hz = 0.54246)", in SI.
const SCALE = { MPa: 1e6, GPa: 1e9, kPa: 1e3, Pa: 1, um: 1e-6, mm: 1e-3, nm: 1e-9, m: 1, "K/W": 1 };
function si(text) {
  const m = /^(-?[0-9.e+-]+)\s*(\S+)/.exec(text.trim());
  return m ? Number(m[1]) * (SCALE[m[2]] ?? NaN) : NaN;
}
// Same to 5 significant digits (the summary's precision): within half a unit of the 5th.
const close5 = (shown, exact) => Math.abs(shown - exact) <= 0.5e-4 * Math.abs(exact) * 1.0001;

function cliJson(args) {
  return JSON.parse(execFileSync(binary, [...args, "--format", "json"], { encoding: "utf8" }));
}
const flags = Object.entries(CASE).flatMap(([k, v]) => [`--${k.replaceAll("_", "-")}`, v]);
const reference = cliJson(["thermal", ...flags]);

const server = spawn(binary, ["serve", "--port", "0"], { stdio: ["ignore", "pipe", "inherit"] });
const url = await new Promise((resolve, reject) => {
  let out = "";
  server.stdout.on("data", (d) => {
    out += d;
    const m = /(http:\/\/\S+)/.exec(out);
    if (m) resolve(m[1]);
  });
  server.on("exit", (code) => reject(new Error(`server exited with ${code}`)));
  setTimeout(() => reject(new Error("server did not start within 10 s")), 10000);
});
const profile = mkdtempSync(join(tmpdir(), "rc-chromium-"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-quic", "--no-first-run", "--disable-component-update", "--disable-sync"],
  // launch() starts Chromium with a new, empty user data directory of its own
}).catch((e) => { server.kill(); throw e; });
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1100 }, acceptDownloads: true });
  page.setDefaultTimeout(20000);
  await page.goto(url);
  // as a user would: open a field's section if it is closed, then type
  const type = async (name, text) => {
    const field = page.locator(`[name="${name}"]`);
    const section = page.locator("details", { has: field });
    if (!(await section.evaluate((d) => d.open))) await section.locator("summary").click();
    await field.fill(text);
  };
  for (const [k, v] of Object.entries(CASE)) await type(k, v);
  await page.click("#submit");
  await page.waitForSelector("#summary table");
  const value = async (label) =>
    page.locator("#summary tr", { has: page.locator("th", { hasText: label }) }).first().locator("td").innerText();
  const p0 = si(await value("max pressure P0"));
  const aL = si(await value("macrocontact radius a_L"));
  const rj = si(await value("joint resistance R_j"));
  const ref = reference.mechanics;
  check(close5(p0, ref.max_pressure), `P0 on the page ${p0} = CLI ${ref.max_pressure}`);
  check(close5(aL, ref.macrocontact_radius), `a_L on the page ${aL} = CLI ${ref.macrocontact_radius}`);
  check(close5(rj, reference.joint_resistance), `R_j on the page ${rj} = CLI ${reference.joint_resistance}`);
  check(await page.locator("#pressure-svg svg").count() === 1, "pressure profile drawn as SVG");
  check(await page.locator("#resistance-svg svg").count() === 1, "R_j against load drawn as SVG");
  if (screenshot) await page.screenshot({ path: screenshot, fullPage: false });

  // the TOML download is a case file the CLI reads to the same answer
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#dl-toml")]);
  const tomlPath = join(profile, "case.toml");
  await download.saveAs(tomlPath);
  const again = cliJson(["thermal", tomlPath]);
  check(again.joint_resistance === reference.joint_resistance, `downloaded case.toml gives R_j ${again.joint_resistance}`);
  const [json] = await Promise.all([page.waitForEvent("download"), page.click("#dl-json")]);
  const jsonPath = join(profile, "result.json");
  await json.saveAs(jsonPath);
  check(JSON.stringify(JSON.parse(readFileSync(jsonPath, "utf8"))) === JSON.stringify(reference),
    "downloaded result.json equals the CLI's JSON");

  // the link reproduces the case
  const link = page.url();
  check(link.includes("#") && link.includes("load=50N"), `the URL carries the case (${link.slice(0, 60)}...)`);
  const second = await browser.newPage();
  await second.goto(link);
  await second.waitForSelector("#summary table");
  const p0Again = si(await second.locator("#summary tr", { has: second.locator("th", { hasText: "max pressure P0" }) }).first().locator("td").innerText());
  check(p0Again === p0, "opening the link computes the same P0");
  await second.close();

  // a bad value: the library's message beside the field it names
  await page.fill('[name="radius"]', "-25mm");
  await page.click("#submit");
  const msg = page.locator('.msg[data-for="radius"]');
  await msg.filter({ hasText: /\S/ }).waitFor();
  const text = await msg.innerText();
  check(text.includes("radius") && text.includes("must be"), `bad radius: "${text}" beside the field`);
  check(await page.locator("#summary table").count() === 0, "no results shown for the bad case");
  await page.fill('[name="radius"]', "25 parsecs");
  await page.click("#submit");
  await msg.filter({ hasText: /cannot read/ }).waitFor();
  check(true, `unreadable radius: "${await msg.innerText()}"`);
  await page.fill('[name="radius"]', "25mm");
  await type("body1.modulus", "-1GPa");
  await page.click("#submit");
  const m1 = page.locator('.msg[data-for="body1.modulus"]');
  await m1.filter({ hasText: /\S/ }).waitFor();
  check((await m1.innerText()).includes("body1.modulus"), `per-body field: "${await m1.innerText()}"`);

  // Persson's law on the case's spectrum: its curve drawn beside the pressure profile
  await page.fill('[name="body1.modulus"]', "");
  await type("vickers_c1", "");
  await type("vickers_c2", "");
  await type("rolloff", "1mm");
  const law = page.locator('[name="asperity_model"]');
  const lawSection = page.locator("details", { has: law });
  if (!(await lawSection.evaluate((d) => d.open))) await lawSection.locator("summary").click();
  await law.selectOption("persson");
  await page.click("#submit");
  await page.locator("#spectrum-svg svg").waitFor();
  check(await page.locator("#spectrum-figure").isVisible(), "Persson's curve on the case's spectrum drawn as SVG");
  check(await page.locator("#pressure-svg svg").count() === 1, "the Persson law's pressure profile drawn too");
} catch (e) {
  check(false, `browser test: ${e.message}`);
} finally {
  await browser.close();
  server.kill();
  rmSync(profile, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : "all browser checks passed");
process.exit(failures ? 1 : 0);
