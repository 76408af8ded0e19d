// Builds the headset page into the Python package (labkit/live/web/), deterministically:
// one bundle (assets/labkit-ar.js), the page (index.html) and the bundled packages' licences
// (assets/LICENSES.txt). `node build.mjs [OUT_DIR]`; tests build into a temporary folder and
// compare with the shipped files byte for byte.
import * as esbuild from "esbuild";
import { copyFileSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.argv[2] ?? join(here, "..", "labkit", "live", "web"));
mkdirSync(join(out, "assets"), { recursive: true });

const result = await esbuild.build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  format: "iife",
  target: ["es2020"],
  minify: true,
  legalComments: "none",
  charset: "utf8",
  metafile: true,
  write: false,
  logLevel: "warning",
  absWorkingDir: here,
});
const bundle = result.outputFiles[0].contents;
writeFileSync(join(out, "assets", "labkit-ar.js"), bundle);
copyFileSync(join(here, "src", "index.html"), join(out, "index.html"));

// The licence of every npm package that went into the bundle.
const packages = new Set();
for (const input of Object.keys(result.metafile.inputs)) {
  const match = input.match(/node_modules\/((?:@[^/]+\/)?[^/]+)\//);
  if (match) packages.add(match[1]);
}
const sections = [
  "Licences of the npm packages bundled into labkit-ar.js (labkit's own code: MIT, see labkit).\n",
];
for (const name of [...packages].sort()) {
  const folder = join(here, "node_modules", name);
  const meta = JSON.parse(readFileSync(join(folder, "package.json"), "utf8"));
  const file = readdirSync(folder).sort().find((f) => /^(licen[cs]e|copying)/i.test(f));
  const text = file ? readFileSync(join(folder, file), "utf8").trim() : `License: ${meta.license}`;
  sections.push(`== ${name} ${meta.version} (${meta.license})\n\n${text}\n`);
}
writeFileSync(join(out, "assets", "LICENSES.txt"), sections.join("\n"));
console.log(`built ${out}: labkit-ar.js ${bundle.length} bytes, ${packages.size} packages`);
