// Seeded hostile scenes in six families, each case a small site of files that
// the worker serves over HTTP: { family, name, entry, files, options }.
// Families: values (non-finite and extreme numbers in real and generated
// scenes), graphs (DEF/USE bombs, nesting, siblings), inlines (cycles, fan-out,
// URLs outside the origin policy), binary (BinaryGeometry sizes that lie, gzip
// bombs), xml (corrupted markup and encodings), textures (images that lie).
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { sceneWith, valueSites } from './value-scene.js';

export const FAMILIES = ['values', 'graphs', 'inlines', 'binary', 'xml', 'textures'];

const conformanceRoot = fileURLToPath(
	new URL('../../../../test/fixtures/conformance/', import.meta.url),
);
let corpus;
/** The conformance scenes' texts (read once). */
function conformance() {
	corpus ??= readFileSync(`${conformanceRoot}MANIFEST.tsv`, 'utf8')
		.trim()
		.split('\n')
		.slice(1)
		.map((row) => row.split('\t')[0])
		.filter((path) => /\.(x3d|x?html)$/.test(path))
		.map((path) => ({ path, text: readFileSync(conformanceRoot + path, 'utf8') }));
	return corpus;
}

/** A small seeded generator (mulberry32). */
export function random(seed) {
	let state = seed >>> 0;
	const next = () => {
		state = (state + 0x6d2b79f5) >>> 0;
		let t = state;
		t = Math.imul(t ^ (t >>> 15), t | 1);
		t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
		return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
	};
	next.int = (n) => Math.floor(next() * n);
	next.pick = (list) => list[next.int(list.length)];
	next.range = (lo, hi) => lo + next.int(hi - lo + 1);
	return next;
}

const scene = (body, head = '') => `<X3D version='4.0'>${head}<Scene>${body}</Scene></X3D>`;

const HOSTILE_NUMBERS = [
	'NaN',
	'nan',
	'inf',
	'-inf',
	'Infinity',
	'-Infinity',
	'1e400',
	'-1e400',
	'1e308',
	'-1e308',
	'3.5e38',
	'3e38',
	'-3e38',
	'1e39',
	'1e-320',
	'1e-45',
	'5e-324',
	'0',
	'-0',
	'-1',
	'1e30',
	'99999999999',
	'-2147483649',
	'0x',
	'0xFFFFFFFFFF',
	'x',
	'--1',
	'1e',
	'.',
	'+',
	'1..2',
	'',
];

/** values: hostile numbers in the fields of the value scene and of real scenes. */
function values(rng) {
	if (rng() < 0.5) {
		const sites = valueSites();
		const chosen = new Map();
		const count = rng.range(1, 4);
		for (let i = 0; i < count; i++) chosen.set(rng.pick(sites), rng.pick(HOSTILE_NUMBERS));
		const replacer = (token) => (value) => {
			const words = value.split(' ');
			const mode = rng.int(3);
			if (mode === 0) return token;
			if (mode === 1) return words.map(() => token).join(' ');
			words[rng.int(words.length)] = token;
			return words.join(' ');
		};
		const entries = [...chosen];
		let text = sceneWith(entries[0][0], replacer(entries[0][1]));
		for (const [site, token] of entries.slice(1)) text = replaceSite(text, site, replacer(token));
		return {
			name: [...chosen].map(([s, t]) => `${s.node}.${s.field}=${t}`).join(','),
			entry: 'scene.x3d',
			files: { 'scene.x3d': text },
		};
	}
	const { path, text } = rng.pick(conformance());
	// Replace numbers inside attribute values at random.
	let mutated = text;
	const numbers = [...text.matchAll(/(?<=[\s'"])-?\d+(\.\d+)?(e-?\d+)?(?=[\s'",])/g)];
	const count = Math.min(numbers.length, rng.range(1, 12));
	const picks = Array.from({ length: count }, () => rng.pick(numbers)).sort(
		(a, b) => b.index - a.index,
	);
	const tokens = [];
	for (const match of picks) {
		const token = rng.pick(HOSTILE_NUMBERS.filter(Boolean));
		tokens.push(token);
		mutated = mutated.slice(0, match.index) + token + mutated.slice(match.index + match[0].length);
	}
	return {
		name: `${path.split('/').pop()} ×${count} ${tokens.slice(0, 3).join(' ')}`,
		entry: 'scene.x3d',
		files: { 'scene.x3d': mutated },
	};
}

function replaceSite(text, site, replace) {
	// The value scene writes `field='value'` once per site: find the node's element and its field.
	const at = text.indexOf(
		`<${site.node.replace(/^(PointSet|Line)Coordinate$/, 'Coordinate').replace('ScaleInterpolator', 'PositionInterpolator')}`,
	);
	if (at < 0) return text;
	const field = new RegExp(`${site.field}='([^']*)'`);
	const tail = text.slice(at);
	return text.slice(0, at) + tail.replace(field, (_, value) => `${site.field}='${replace(value)}'`);
}

const GROUPS = [
	'Group',
	'Transform',
	'Switch whichChoice="-1"',
	'Anchor',
	'Collision',
	'StaticGroup',
	'Billboard',
	'Foo',
	'LOD',
];

/** graphs: DEF/USE fan-out, nesting, siblings, cycles and USE oddities. */
function graphs(rng) {
	const kind = rng.int(7);
	if (kind === 0) {
		const branching = rng.range(2, 9);
		const depth = rng.range(2, 10);
		let body = `<Group DEF='L0'><Shape><Box/></Shape><Shape><Sphere/></Shape></Group>`;
		for (let i = 1; i <= depth; i++)
			body += `<Transform DEF='L${i}' translation='${i} 0 0'>${`<Group USE='L${i - 1}'/>`.repeat(branching)}</Transform>`;
		return {
			name: `fan-out ${branching}^${depth}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': scene(body) },
		};
	}
	if (kind === 1) {
		const depth = rng.pick([100, 255, 256, 257, 300, 1000, 1500, 5000, 9999, 10001, 50000, 200000]);
		const group = rng.pick(GROUPS);
		const name = group.split(' ')[0];
		const body = `<${group}>`.repeat(depth) + `<Shape><Box/></Shape>` + `</${name}>`.repeat(depth);
		return {
			name: `nesting ${depth} ${name}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': scene(body) },
		};
	}
	if (kind === 2) {
		const count = rng.pick([1000, 10000, 50000, 100000]);
		const element = rng.pick([
			'<Group/>',
			'<Shape><Box/></Shape>',
			"<Transform translation='1 0 0'/>",
			'<WorldInfo/>',
		]);
		return {
			name: `${count} siblings ${element}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': scene(element.repeat(count)) },
		};
	}
	if (kind === 3) {
		const body = rng.pick([
			`<Group DEF='a'><Group USE='a'/></Group>`,
			`<Group USE='nothing'/><Shape USE='x'><Box/></Shape>`,
			`<Foo DEF='f'><Shape><Box/></Shape></Foo><Foo USE='f'><Shape><Sphere/></Shape></Foo>`,
			`<Group DEF='g'/><Foo USE='g'><Shape><Box/></Shape></Foo>`,
			`<Shape DEF='s'><Box DEF='b'/></Shape><Transform><Shape USE='b'/><Box USE='s'/></Transform>`,
			`<Group DEF='x'/><Group DEF='x'><Group USE='x'/></Group>`,
			`<Coordinate DEF='c' point='0 0 0'/><Shape><PointSet><Coordinate USE='c'/><Coordinate USE='c'/></PointSet></Shape>`,
			`<Shape><Appearance DEF='ap'><Material USE='ap'/></Appearance><Box/></Shape>`,
		]);
		return {
			name: `USE oddity ${rng.int(1e6)}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': scene(body) },
		};
	}
	if (kind === 4) {
		// Deep and wide: nested USE of a nested DEF.
		const depth = rng.range(10, 250);
		const inner = `<Group>`.repeat(depth) + `<Shape><Box/></Shape>` + `</Group>`.repeat(depth);
		const uses = rng.range(10, 2000);
		return {
			name: `deep DEF ${depth} × ${uses} USE`,
			entry: 'scene.x3d',
			files: {
				'scene.x3d': scene(`<Group DEF='d'>${inner}</Group>${`<Group USE='d'/>`.repeat(uses)}`),
			},
		};
	}
	if (kind === 5) {
		// A real scene inside heavy DEF/USE fan-out.
		const { text } = rng.pick(conformance().filter((s) => s.path.endsWith('.x3d')));
		const body = /<Scene[^>]*>([\s\S]*)<\/Scene>/i.exec(text)?.[1] ?? '';
		const copies = rng.range(2, 6);
		let fan = `<Group DEF='R0'>${body}</Group>`;
		for (let i = 1; i <= copies; i++)
			fan += `<Group DEF='R${i}'>${`<Group USE='R${i - 1}'/>`.repeat(4)}</Group>`;
		return {
			name: `conformance fan-out 4^${copies}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': scene(fan) },
		};
	}
	// Random trees mixing everything.
	let body = '';
	const defs = [];
	const node = (depth) => {
		if (depth > 6 || rng() < 0.2) {
			if (defs.length && rng() < 0.4) return `<Group USE='${rng.pick(defs)}'/>`;
			return rng.pick([
				'<Shape><Box/></Shape>',
				'<Shape><Cone/></Shape>',
				'<Viewpoint/>',
				'<PointLight/>',
				'<Group/>',
			]);
		}
		const group = rng.pick(GROUPS);
		const def = rng() < 0.3 ? `D${defs.length}` : '';
		const children = Array.from({ length: rng.range(1, 6) }, () => node(depth + 1)).join('');
		if (def) defs.push(def);
		return `<${group}${def ? ` DEF='${def}'` : ''}>${children}</${group.split(' ')[0]}>`;
	};
	for (let i = 0; i < rng.range(1, 8); i++) body += node(0);
	return {
		name: `random tree ${body.length}`,
		entry: 'scene.x3d',
		files: { 'scene.x3d': scene(body) },
	};
}

const inline = (url) => `<Inline url='"${url}"'/>`;

/** inlines: cycles, fan-out, depth, and URLs outside the origin policy. */
function inlines(rng) {
	const kind = rng.int(8);
	const box = '<Shape><Box/></Shape>';
	if (kind === 0)
		return { name: 'self', entry: 'a.x3d', files: { 'a.x3d': scene(inline('a.x3d') + box) } };
	if (kind === 1)
		return {
			name: 'mutual, side by side',
			entry: 'top.x3d',
			files: {
				'top.x3d': scene(inline('a.x3d') + inline('b.x3d') + inline('a.x3d?1')),
				'a.x3d': scene(inline('b.x3d') + box),
				'b.x3d': scene(inline('a.x3d') + inline('./a.x3d') + box),
			},
		};
	if (kind === 2) {
		const url = rng.pick(['a/x.x3d', 'x.x3d?again', '../x.x3d', './a/../a/x.x3d', 'b/c/x.x3d?q=1']);
		return {
			name: `same file for every path (${url})`,
			entry: 'same/x.x3d',
			same: scene(inline(url) + inline(`${url}#2`) + box),
			files: {},
		};
	}
	if (kind === 3) {
		const width = rng.range(2, 12);
		const depth = rng.range(2, 8);
		const files = {};
		for (let level = 0; level < depth; level++)
			files[`l${level}.x3d`] = scene(
				Array.from({ length: width }, (_, i) => inline(`l${level + 1}.x3d?${i}`)).join('') + box,
			);
		files[`l${depth}.x3d`] = scene(box);
		return {
			name: `fan-out ${width}^${depth}`,
			entry: 'l0.x3d',
			files,
			options: rng() < 0.3 ? { maxInlines: 20 } : undefined,
		};
	}
	if (kind === 4) {
		const depth = rng.range(30, 60);
		const files = {};
		for (let i = 0; i < depth; i++)
			files[`d${i}.x3d`] = scene(
				inline(`d${i + 1}.x3d`) + `<Shape><Sphere radius='${i + 1}'/></Shape>`,
			);
		files[`d${depth}.x3d`] = scene(box);
		return { name: `depth ${depth}`, entry: 'd0.x3d', files };
	}
	if (kind === 5) {
		const urls = Array.from({ length: rng.range(1, 6) }, () =>
			rng.pick([
				'http://169.254.169.254/latest/meta-data/',
				'http://127.0.0.1:1/',
				'http://[::1]/x.x3d',
				'http://localhost:{port}/leaf.x3d',
				'http://user:pw@127.0.0.1:{port}/leaf.x3d',
				'file:///etc/passwd',
				'javascript:alert(1)',
				'gopher://127.0.0.1:70/',
				'ftp://example.org/x.x3d',
				'//localhost:{port}/leaf.x3d',
				'redirect.x3d',
				'data:model/x3d+xml,%3CX3D%3E%3CScene%3E%3CShape%3E%3CBox%2F%3E%3C%2FShape%3E%3C%2FScene%3E%3C%2FX3D%3E',
				'leaf.x3d',
			]),
		);
		const texture = `<Shape><Appearance><ImageTexture url='"${rng.pick(urls)}"'/></Appearance><Box/></Shape>`;
		const binary = `<Shape><BinaryGeometry vertexCount='3' primType='"POINTS"' coord='${rng.pick(urls)}' position='0 0 0' size='1 1 1'/></Shape>`;
		return {
			name: `outside the policy: ${urls.join(' ')}`,
			entry: 'root.x3d',
			files: {
				'root.x3d': scene(urls.map(inline).join('') + texture + binary),
				'leaf.x3d': scene(box),
			},
			redirect: 'http://localhost:{port}/leaf.x3d',
		};
	}
	if (kind === 6)
		return {
			name: 'a hanging server and a big file',
			entry: 'root.x3d',
			files: {
				'root.x3d': scene(inline('hang.x3d') + inline('big.x3d') + box),
				'big.x3d': scene(`<!--${'x'.repeat(200_000)}-->`),
			},
			options: { fetchTimeout: 400, maxFileBytes: 100_000 },
		};
	// Unreadable Inline content.
	const content = rng.pick([
		'not xml at all',
		'<X3D><Scene><Shape>',
		'#VRML V2.0 utf8\nShape {}',
		'<html><body>no x3d</body></html>',
		scene(`${'<Group>'.repeat(20000)}`),
		'\u0000\u0001\u0002',
	]);
	return {
		name: 'unreadable Inline',
		entry: 'root.x3d',
		files: { 'root.x3d': scene(inline('bad.x3d') + box), 'bad.x3d': content },
	};
}

/** BinaryGeometry buffers: Int16 xyz (w 0) per vertex. */
function binaryBuffer(count, rng, kind = 'int16') {
	if (kind === 'float') {
		const values = new Float32Array(count * 3);
		for (let i = 0; i < values.length; i++)
			values[i] = rng() < 0.05 ? rng.pick([NaN, Infinity, -Infinity, 3e38]) : rng() * 10 - 5;
		return new Uint8Array(values.buffer);
	}
	const values = new Int16Array(count * 3);
	for (let i = 0; i < values.length; i++) values[i] = rng.int(65536) - 32768;
	return new Uint8Array(values.buffer);
}

/** binary: BinaryGeometry counts that lie, bad buffers, gzip bombs. */
function binary(rng) {
	const count = rng.range(1, 2000);
	const declared = rng.pick([
		count,
		count + 1,
		count * 2,
		1e6,
		1e9,
		2 ** 31,
		4294967295,
		-1,
		0,
		'NaN',
		'1e40',
	]);
	const kind = rng.int(7);
	const files = {};
	const float = rng() < 0.3;
	files['c.bin'] = binaryBuffer(count, rng, float ? 'float' : 'int16');
	let attributes = `vertexCount='${declared}' primType='"${rng.pick(['POINTS', 'TRIANGLES', 'TRIANGLESTRIP', 'LINES', 'BOGUS'])}"' coord='c.bin' coordType='${float ? 'Float32' : 'Int16'}' position='${rng.pick(['0 0 0', '1e30 0 0', 'NaN 0 0'])}' size='${rng.pick(['10 10 10', '0 0 0', '-1 2 3', '1e39 1 1'])}'`;
	let name = `count ${count} declared ${declared}`;
	if (kind === 1) {
		files['i.bin'] = new Uint8Array(
			new Uint16Array(Array.from({ length: rng.range(0, 3000) }, () => rng.int(70000))).buffer,
		);
		attributes += ` index='i.bin' indexType='${rng.pick(['Uint16', 'Uint32', 'Int8', 'Float32'])}'`;
		name += ' indexed';
	}
	if (kind === 2) {
		// A gzip bomb, or gzip that is cut or corrupt.
		const inflated = new Uint8Array(rng.pick([1 << 20, 16 << 20, 64 << 20]));
		let gz = gzipSync(inflated, { level: 9 });
		if (rng() < 0.5) gz = gz.subarray(0, rng.range(10, gz.length - 1));
		files['c.bin'] = new Uint8Array(gz);
		attributes += ` compressed='true'`;
		name += ` gzip ${inflated.length} → ${gz.length}`;
	}
	if (kind === 3) {
		files['c.bin'] = files['c.bin'].subarray(0, rng.int(files['c.bin'].length));
		name += ' truncated';
	}
	if (kind === 4) {
		files['n.bin'] = new Uint8Array(rng.int(5000)).map(() => rng.int(256));
		files['col.bin'] = new Uint8Array(rng.int(5000)).map(() => rng.int(256));
		attributes += ` normal='n.bin' normalType='${rng.pick(['Int8', 'Float32', 'Uint16'])}' color='col.bin' colorType='${rng.pick(['Uint8', 'Float32'])}' normalAsSphericalCoordinates='${rng() < 0.5}'`;
		name += ' normals and colours';
	}
	if (kind === 5) {
		attributes = attributes.replace(
			`vertexCount='${declared}'`,
			`vertexCount='${Array.from({ length: rng.range(1, 40) }, () => rng.pick([1, 3, 1e6, -5, 2 ** 30])).join(' ')}'`,
		);
		attributes = attributes.replace(
			/primType='[^']*'/,
			`primType='${Array.from({ length: rng.range(1, 40) }, () => `"${rng.pick(['TRIANGLES', 'POINTS', 'LINESTRIP'])}"`).join(' ')}'`,
		);
		name += ' primType list';
	}
	if (kind === 6) {
		files['c.bin'] = new Uint8Array(rng.range(0, 64)).map(() => rng.int(256));
		attributes += ` coord='+stride=8' texCoord='c.bin#stride=12' idsPerVertex='true'`;
		name += ' garbage';
	}
	return {
		name,
		entry: 'scene.x3d',
		files: {
			...files,
			'scene.x3d': scene(
				`<Shape><Appearance><Material/></Appearance><BinaryGeometry ${attributes}/></Shape>`,
			),
		},
	};
}

const INSERTS = [
	'<',
	'>',
	'"',
	"'",
	'&',
	'&#x110000;',
	'&#0;',
	'&#1;span:0',
	'\u0001span:0',
	'\u0001span:999',
	'</Shape>',
	'<Shape>',
	'<!--',
	']]>',
	'<![CDATA[',
	'&unknown;',
	'\u0000',
	'\uFFFF',
	'\uD800',
	'<?xml ?>',
	'<!DOCTYPE x [',
	`${'<Group>'.repeat(3000)}`,
	'USE="x"',
	"DEF='x'",
	'containerField="geometry"',
];

/** xml: conformance scenes cut, corrupted, re-encoded. */
function xml(rng) {
	const { path, text } = rng.pick(conformance());
	const kind = rng.int(5);
	const at = rng.int(text.length);
	const short = path.split('/').pop();
	if (kind === 0)
		return {
			name: `${short} cut at ${at}`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': text.slice(0, at) },
		};
	if (kind === 1) {
		let mutated = text;
		const inserts = [];
		for (let i = 0, n = rng.range(1, 6); i < n; i++) {
			const insert = rng.pick(INSERTS);
			inserts.push(JSON.stringify(insert.slice(0, 20)));
			const where = rng.int(mutated.length);
			mutated = mutated.slice(0, where) + insert + mutated.slice(where);
		}
		return {
			name: `${short} + ${inserts.join(' ')}`,
			entry: short.endsWith('html') ? 'scene.html' : 'scene.x3d',
			files: { [short.endsWith('html') ? 'scene.html' : 'scene.x3d']: mutated },
		};
	}
	if (kind === 2) {
		// gzipped: whole, cut, or with flipped bytes.
		let gz = new Uint8Array(gzipSync(text));
		const how = rng.int(3);
		if (how === 1) gz = gz.subarray(0, rng.int(gz.length));
		if (how === 2) for (let i = 0; i < 3; i++) gz[rng.int(gz.length)] ^= 1 << rng.int(8);
		return {
			name: `${short} gzipped ${['whole', 'cut', 'flipped'][how]}`,
			entry: 'scene.x3d.gz',
			files: { 'scene.x3d.gz': gz },
		};
	}
	if (kind === 3) {
		// Random bytes in the text, as UTF-8 bytes.
		const bytes = new TextEncoder().encode(text);
		for (let i = 0, n = rng.range(1, 20); i < n; i++) bytes[rng.int(bytes.length)] = rng.int(256);
		return {
			name: `${short} with random bytes`,
			entry: 'scene.x3d',
			files: { 'scene.x3d': bytes },
		};
	}
	// Long values holding markup-like and marker text.
	const value = rng
		.pick(['\u0001span:0 ', '&#x110000;', '&amp;#1;', '"', '&lt;X3D&gt;'])
		.repeat(rng.range(1, 400));
	return {
		name: `long attribute values ${JSON.stringify(value.slice(0, 12))}`,
		entry: 'scene.x3d',
		files: {
			'scene.x3d': scene(
				`<WorldInfo title='${value.replaceAll("'", '&apos;')}' info='"${value.replaceAll("'", '&apos;').replaceAll('"', '&quot;')}"'/><Shape><Box/></Shape>`,
			),
		},
	};
}

/** textures: PixelTextures whose declared sizes lie, and odd image URLs. */
function textures(rng) {
	const width = rng.pick([0, 1, 2, 16, 256, 4096, 65535, 100000, -1, 1.5, 'NaN', 1e10]);
	const height = rng.pick([0, 1, 2, 16, 256, 4096, 65535, -3, 1e10]);
	const components = rng.pick([0, 1, 2, 3, 4, 5, -1, 'x']);
	const given = rng.pick([0, 1, 3, 16, 256, 1000]);
	const pixels = Array.from({ length: given }, () =>
		rng.pick(['0xFF00FF', '0xFFFFFFFFFF', '-1', 'zz', '255', '1e30']),
	).join(' ');
	const urls = rng.pick([
		'"a.png"',
		'"data:image/png;base64,AAAA"',
		'"http://169.254.169.254/x.png"',
		'"file:///etc/shadow"',
		'',
		'"missing.png" "a.png"',
	]);
	const transform = `<TextureTransform scale='${rng.pick(['1 1', 'NaN 1', '0 0', '1e39 1'])}' rotation='${rng.pick(['0', 'inf', '1e30'])}'/>`;
	const body = `<Shape><Appearance><PixelTexture image='${width} ${height} ${components} ${pixels}'/>${transform}</Appearance><Box/></Shape>
<Shape><Appearance><ImageTexture url='${urls}'/></Appearance><Sphere/></Shape>
<Background skyColor='0 0 1' frontUrl='${urls}' backUrl='${urls}'/>`;
	return {
		name: `PixelTexture ${width}×${height}×${components} with ${given} pixels, ${urls}`,
		entry: 'scene.x3d',
		files: { 'scene.x3d': scene(body), 'a.png': new Uint8Array([0x89, 0x50, 0x4e, 0x47, 1, 2, 3]) },
	};
}

const MAKERS = { values, graphs, inlines, binary, xml, textures };

/** Case number `index` of a run with `seed`: the same case every time. */
export function makeCase(index, seed = 1) {
	const family = FAMILIES[index % FAMILIES.length];
	const rng = random(seed * 1_000_003 + index);
	const made = MAKERS[family](rng);
	return { index, family, options: undefined, ...made };
}

/** Bytes of a case's files (for its memory bound). */
export function inputBytes(made) {
	let total = made.same ? made.same.length : 0;
	for (const data of Object.values(made.files))
		total += typeof data === 'string' ? data.length : data.byteLength;
	return total;
}
