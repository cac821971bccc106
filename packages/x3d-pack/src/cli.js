#!/usr/bin/env node
// x3d-pack on the command line: `x3d-pack survey.laz -o out/`.
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { pack } from './pack.js';

const USAGE = `usage: x3d-pack <input.las|.laz|.copc.laz|.ply|.xyz|.csv|.txt> -o <folder> [options]

  -o, --output <folder>     where to write <name>.x3d, n/ and h/ (empty, or an earlier x3d-pack output)
  --layout octree|single    an octree of BinaryGeometry chunks (default), or one level-ordered buffer
  --html                    also write <name>.html, an X3DOM page showing the scene
  --name <name>             file name of the root scene (default: the input's)
  --title <text>            the scene's title
  --hierarchy-step <n>      octree levels per X3D file (default 4)
  --attributes <a,b,…>      extra attributes to keep (default: all); --no-attributes for none
  --columns <x,y,z,…>       text input: what each column is (x y z r g b intensity classification,
                            any other name for an attribute, - to skip); default from a header line
  --delimiter <c>           text input: the column separator (default: commas, semicolons, tabs or spaces)
  --skip-lines <n>          text input: lines to skip before the points
  --workers <n>             worker threads (default: one per core)
  --temp <folder>           where the spill files go (default: the system's temp folder)
  -q, --quiet               no progress bar
  -h, --help`;

async function main() {
	let args;
	try {
		args = parseArgs({
			allowPositionals: true,
			options: {
				output: { type: 'string', short: 'o' },
				layout: { type: 'string' },
				html: { type: 'boolean' },
				name: { type: 'string' },
				title: { type: 'string' },
				'hierarchy-step': { type: 'string' },
				attributes: { type: 'string' },
				'no-attributes': { type: 'boolean' },
				columns: { type: 'string' },
				delimiter: { type: 'string' },
				'skip-lines': { type: 'string' },
				workers: { type: 'string' },
				temp: { type: 'string' },
				quiet: { type: 'boolean', short: 'q' },
				help: { type: 'boolean', short: 'h' },
			},
		});
	} catch (error) {
		console.error(`x3d-pack: ${error.message}\n\n${USAGE}`);
		return 2;
	}
	const { values: v, positionals } = args;
	if (v.help) {
		console.log(USAGE);
		return 0;
	}
	if (positionals.length !== 1 || !v.output) {
		console.error(USAGE);
		return 2;
	}
	// `pnpm x3d-pack` (the workspace's script) runs in the workspace root: paths are the caller's.
	const base =
		process.env.npm_lifecycle_event === 'x3d-pack' && process.env.INIT_CWD
			? process.env.INIT_CWD
			: process.cwd();
	const controller = new AbortController();
	process.once('SIGINT', () => controller.abort());
	process.once('SIGTERM', () => controller.abort());
	const number = (s) => (s === undefined ? undefined : Number(s));
	try {
		const result = await pack(resolve(base, positionals[0]), {
			output: resolve(base, v.output),
			layout: v.layout,
			html: v.html,
			name: v.name,
			title: v.title,
			hierarchyStep: number(v['hierarchy-step']),
			attributes: v['no-attributes'] ? 'none' : v.attributes?.split(',').map((s) => s.trim()),
			columns: v.columns?.split(',').map((s) => s.trim()),
			delimiter: v.delimiter,
			skipLines: number(v['skip-lines']),
			workers: number(v.workers),
			tempDir: v.temp ? resolve(base, v.temp) : undefined,
			progress: !v.quiet && process.stderr.isTTY ? true : false,
			signal: controller.signal,
		});
		printSummary(result);
		return 0;
	} catch (error) {
		if (error?.name === 'AbortError') {
			console.error('\nx3d-pack: stopped; nothing was written');
			return 130;
		}
		console.error(
			error?.name === 'InputError' || error instanceof TypeError
				? error.message
				: (error?.stack ?? error),
		);
		return 1;
	}
}

function printSummary(r) {
	const lines = [
		`${r.scene}${r.html ? ` (and ${r.html})` : ''}`,
		`  ${r.points.toLocaleString('en-US')} points in ${r.nodes.toLocaleString('en-US')} nodes, depth ${r.depth}, ${r.chunks} hierarchy chunks`,
		`  root spacing ${r.spacing.toPrecision(6)}, offset ${r.origin.join(' ')} (a float64 Transform)`,
		`  max quantisation error ${r.quantizationError.toPrecision(3)} (input units)`,
	];
	if (r.colorRule) lines.push(`  colours: ${COLOR_RULE_TEXT[r.colorRule]}`);
	if (r.attributes.length)
		lines.push(
			`  attributes: ${r.attributes.map((a) => `${a.name} (${a.type}${a.components > 1 ? `×${a.components}` : ''})`).join(', ')}`,
		);
	if (r.crs.wkt || r.crs.geoKeys)
		lines.push(
			`  CRS kept as metadata (${[r.crs.wkt && 'WKT', r.crs.geoKeys && 'GeoTIFF keys'].filter(Boolean).join(', ')})`,
		);
	for (const note of r.notes) lines.push(`  note: ${note}`);
	lines.push(
		`  ${r.seconds.total.toFixed(1)} s (decode ${r.seconds.decode.toFixed(1)} s, build ${r.seconds.build.toFixed(1)} s)`,
	);
	console.log(lines.join('\n'));
}

const COLOR_RULE_TEXT = {
	byte: 'values 0–255 (8-bit, as stored)',
	high: '16-bit fields holding byte · 256: the high byte',
	scale: '16-bit, scaled to bytes (v · 255 / 65535, rounded)',
};

process.exitCode = await main();
