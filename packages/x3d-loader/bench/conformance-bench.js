// The conformance scenes (test/fixtures/conformance, 24 real X3D files with their
// Inlines, textures and buffers) loaded over a local HTTP server, end to end.
// Prints the median time of a full pass over the corpus.
//   node packages/x3d-loader/bench/conformance-bench.js [--runs 7]
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { readFileSync } from 'node:fs';
import { join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { X3DLoader } from '../src/index.js';

const { values } = parseArgs({ options: { runs: { type: 'string', default: '7' } } });
const runs = Number(values.runs);
const root = fileURLToPath(new URL('../../../test/fixtures/conformance/', import.meta.url));
const scenes = readFileSync(join(root, 'MANIFEST.tsv'), 'utf8')
	.trim()
	.split('\n')
	.slice(1)
	.map((row) => row.split('\t')[0])
	.filter((path) => /\.(x3d|x?html)$/.test(path));

const server = createServer(async (request, response) => {
	const path = normalize(decodeURIComponent(new URL(request.url, 'http://x').pathname));
	try {
		response.end(await readFile(join(root, path)));
	} catch {
		response.statusCode = 404;
		response.end();
	}
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const base = `http://127.0.0.1:${server.address().port}/`;

const times = [];
for (let run = 0; run < runs; run++) {
	const start = performance.now();
	for (const scene of scenes) await new X3DLoader().loadAsync(base + scene);
	times.push(performance.now() - start);
}
server.close();
const warm = times.slice(1).sort((a, b) => a - b);
console.log(
	`conformance corpus (${scenes.length} scenes): warm median ${warm[warm.length >> 1].toFixed(0)} ms per pass, cold ${times[0].toFixed(0)} ms (${runs} passes)`,
);
