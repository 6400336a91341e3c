// Bundles the studio page for `mortar studio` (CMake runs this; the files are embedded in the
// binary): src/main.js with three.js → studio.js (one classic script, so the same file also
// works inlined in a `mortar plan --preview` HTML file), plus index.html and studio.css. The
// script is also compressed here, once (studio.js.br, studio.js.gz): the server sends those bytes
// as they are instead of compressing ~600 KB on every request.
//   node build.mjs --out DIR
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const at = process.argv.indexOf('--out');
const out = resolve(at > 0 ? process.argv[at + 1] : join(here, 'dist'));
mkdirSync(out, { recursive: true });

await esbuild.build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'iife',
  minify: !process.env.MORTAR_WEB_DEBUG,
  target: ['es2020'],
  outfile: join(out, 'studio.js'),
  legalComments: 'eof',
  logLevel: 'warning',
});
copyFileSync(join(here, 'src', 'index.html'), join(out, 'index.html'));
copyFileSync(join(here, 'src', 'studio.css'), join(out, 'studio.css'));
const script = readFileSync(join(out, 'studio.js'));
writeFileSync(join(out, 'studio.js.br'), brotliCompressSync(script, {
  params: { [constants.BROTLI_PARAM_QUALITY]: 11, [constants.BROTLI_PARAM_SIZE_HINT]: script.length } }));
writeFileSync(join(out, 'studio.js.gz'), gzipSync(script, { level: 9 }));
