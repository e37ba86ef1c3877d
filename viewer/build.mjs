// Bundles the viewer (src/main.js and the parts of three.js it imports) into one minified classic
// script, so that the page needs no module loader, import map or network: `topomap view` inlines it.
// Usage: node viewer/build.mjs OUT.js   (run by the build, viewer/embed_assets.cmake)
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT.js');
  process.exit(2);
}
const here = path.dirname(fileURLToPath(import.meta.url));
await build({
  entryPoints: [path.join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'inline', // three.js's MIT licence notice stays in the page
  outfile: out,
  logLevel: 'warning',
});
