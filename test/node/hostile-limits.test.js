// Hostile scenes end in a clean result: graph bombs, lying sizes, escapes and
// fetches outside the origin policy are positioned warnings (the rest loads) or
// X3DLoadErrors, never a hang, a crash or a plain Error.
import { createServer } from 'node:http';
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';

const scene = (body) => `<X3D version='4.0'><Scene>${body}</Scene></X3D>`;
const parse = (text, options = {}) =>
	new X3DLoader().setOptions(options).parse(text, '', 'hostile.x3d');
const messages = (result) => result.warnings.map(String);

/** Rejects with an X3DLoadError naming the file. */
async function loadError(promise) {
	const error = await promise.then(
		() => null,
		(caught) => caught,
	);
	expect(error?.name, String(error?.stack)).toBe('X3DLoadError');
	return error;
}

/** A server answering from `routes(path, request)`: { status, body, headers } or a never-ending wait. */
async function serve(routes) {
	const server = createServer(async (request, response) => {
		const route = await routes(request.url, request);
		if (route === 'hang') return; // never answers
		response.writeHead(route?.status ?? (route ? 200 : 404), route?.headers ?? {});
		response.end(route?.body ?? '');
	});
	await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
	const url = `http://127.0.0.1:${server.address().port}/`;
	return {
		url,
		close: () => {
			server.closeAllConnections();
			return new Promise((resolve) => server.close(resolve));
		},
	};
}

describe('escapes become X3DLoadErrors or warnings', () => {
	const gz = gzipSync(scene('<Shape><Box/></Shape>'));

	it('truncated, corrupt and mislabelled gzip', async () => {
		const corrupt = Buffer.from(gz);
		corrupt[corrupt.length - 6] ^= 0xff;
		const header = Buffer.from(gz);
		header[2] = 0;
		for (const bytes of [gz.subarray(0, gz.length - 10), corrupt, header]) {
			const error = await loadError(new X3DLoader().parse(new Uint8Array(bytes), '', 'a.x3d.gz'));
			expect(error.message).toMatch(/^THREE\.X3DLoader: a\.x3d\.gz: gzipped scene: not valid gzip/);
		}
	});

	it('a gzip bomb stops at maxInflateRatio and maxInflatedBytes', async () => {
		const bomb = gzipSync(scene(`<!--${'a'.repeat(4 << 20)}-->`));
		expect(bomb.length * 100).toBeLessThan(4 << 20);
		const ratio = await loadError(new X3DLoader().parse(new Uint8Array(bomb), '', 'bomb.x3d.gz'));
		expect(ratio.message).toMatch(/maxInflateRatio/);
		const bytes = await loadError(
			new X3DLoader()
				.setOptions({ maxInflateRatio: Infinity, maxInflatedBytes: 1 << 20 })
				.parse(new Uint8Array(bomb), '', 'bomb.x3d.gz'),
		);
		expect(bytes.message).toMatch(/more than 1048576 bytes \(maxInflatedBytes\)/);
	});

	it('character references beyond Unicode, short and long values', async () => {
		const long = 'a'.repeat(600);
		const result = await parse(
			scene(`<WorldInfo title='&#x110000;' info='"${long}&#x110000;&#0;"'/>`),
		);
		expect(result.metadata.worldInfo.info[0]).toBe(`${long}\ufffd\ufffd`);
	});

	it("an attribute value that begins with the pre-pass's own span marker", async () => {
		for (const value of ['\u0001span:0', '\u0001span:99', '&#1;span:0']) {
			const result = await parse(
				scene(
					`<WorldInfo title='${value}'/><Shape><Coordinate point='${'1 '.repeat(600)}'/></Shape>`,
				),
			);
			expect(result.metadata.worldInfo.title).toBe('\u0001span:' + value.split(':')[1]);
		}
	});

	it('USE of an unknown node type that has children', async () => {
		const result = await parse(
			scene(`<Foo DEF='a'><Shape><Box/></Shape></Foo><Foo USE='a'><Shape><Box/></Shape></Foo>`),
		);
		expect(result.stats.drawCalls).toBe(2);
	});

	it('nesting of any depth: deeper than maxDepth is left out with a positioned error', async () => {
		for (const depth of [300, 1500, 9999, 100_000]) {
			const text = scene(
				`${'<Group>'.repeat(depth)}<Shape><Box/></Shape>${'</Group>'.repeat(depth)}<Shape><Sphere/></Shape>`,
			);
			const result = await parse(text);
			expect(messages(result)).toEqual([
				expect.stringMatching(
					/^hostile\.x3d:1:\d+: an element nested deeper than 256 levels \(maxDepth\) left out/,
				),
			]);
			expect(result.stats.drawCalls).toBe(1); // the Sphere after the deep subtree
		}
		const shallow = await parse(
			scene('<Group><Group><Group><Shape><Box/></Shape></Group></Group></Group>'),
			{
				maxDepth: 4,
			},
		);
		expect(shallow.stats.drawCalls).toBe(0);
	});

	it('elements past maxElements are left out before parsing, with what they hold, in one positioned warning', async () => {
		// X3D, Scene, then Shape + Box pairs: elements 3–12 are the first five Shapes.
		const body =
			'<Shape><Box/></Shape>'.repeat(5) +
			'<Transform><Shape><Sphere/></Shape></Transform>'.repeat(3);
		const result = await parse(scene(body), { maxElements: 13 });
		expect(messages(result)).toEqual([
			expect.stringMatching(
				/^hostile\.x3d:1:\d+: more than 13 elements \(maxElements\): the last 3 left out, with what they hold/,
			),
		]);
		// Five Boxes and the first Transform, which lost its Shape (element 14).
		expect(result.stats.drawCalls).toBe(5);
		expect(result.scene.children).toHaveLength(6);
		const all = await parse(scene(body));
		expect(all.warnings).toEqual([]);
		expect(all.stats.drawCalls).toBe(8);
	});

	it('a failed fetch of the scene itself rejects with an X3DLoadError', async () => {
		const site = await serve(() => null);
		try {
			const error = await loadError(new X3DLoader().loadAsync(`${site.url}missing.x3d`));
			expect(error.message).toMatch(/missing\.x3d: .*404/);
		} finally {
			await site.close();
		}
	});
});

describe('sizes that lie and work that explodes are bounded', () => {
	it('tessellation per primitive (maxPrimitiveVertices)', async () => {
		const result = await parse(
			scene(`<Shape><Cylinder subdivision='1e7'/></Shape><Shape><Cone subdivision='1e9'/></Shape>
<Shape><Sphere subdivision='100000 100000'/></Shape>`),
		);
		expect(result.warnings.filter((w) => /maxPrimitiveVertices/.test(w.message)).length).toBe(3);
		expect(result.stats.triangles).toBeLessThan(3 * 100_000 * 2);
		expect(result.stats.drawCalls).toBe(3);
	});

	it(
		'a concave polygon of 200,000 vertices (maxConcavePolygonVertices)',
		{ timeout: 60_000 },
		async () => {
			const n = 200_000;
			const points = new Array(n);
			for (let i = 0; i < n / 2; i++) points[i] = `${i} ${i % 2 ? 10 : 1} 0`;
			for (let i = 0; i < n / 2; i++) points[n / 2 + i] = `${n / 2 - 1 - i} 0 0`;
			const index = Array.from({ length: n }, (_, i) => i).join(' ');
			const result = await parse(
				scene(
					`<Shape><IndexedFaceSet coordIndex='${index}'><Coordinate point='${points.join(' ')}'/></IndexedFaceSet></Shape>`,
				),
			);
			expect(messages(result)).toEqual([
				expect.stringMatching(
					/1 concave polygon of more than 10000 vertices \(maxConcavePolygonVertices\) left out/,
				),
			]);
		},
	);

	it('an ElevationGrid of 3000 × 3000 with one height', async () => {
		const result = await parse(
			scene(`<Shape><ElevationGrid xDimension='3000' zDimension='3000' height='1'/></Shape>`),
		);
		expect(messages(result)[0]).toMatch(/1 heights for a 3000 × 3000 grid .*left out/);
	});

	it('a PixelTexture declaring 65535 × 65535, and maxTexturePixels', async () => {
		const lie = await parse(
			scene(
				`<Shape><Appearance><PixelTexture image='65535 65535 4 0xFF'/></Appearance><Box/></Shape>`,
			),
		);
		expect(messages(lie)[0]).toMatch(/SFImage 65535×65535 needs 4294836225 pixels, found 1/);
		const big = await parse(
			scene(`<Shape><Appearance><PixelTexture image='2 2 1 0 0 0 0'/></Appearance><Box/></Shape>`),
			{ maxTexturePixels: 3 },
		);
		expect(messages(big)[0]).toMatch(/2×2 pixels is more than 3 \(maxTexturePixels\)/);
	});

	it('DEF/USE fan-out stops at maxObjects, USEs sharing geometry', async () => {
		let fan = `<Group DEF='L0'><Shape><Box/></Shape></Group>`;
		for (let i = 1; i <= 7; i++)
			fan += `<Group DEF='L${i}'>${`<Group USE='L${i - 1}'/>`.repeat(5)}</Group>`;
		const result = await parse(scene(fan), { maxObjects: 5000 });
		let objects = 0;
		const geometries = new Set();
		result.scene.traverse((object) => {
			objects++;
			if (object.geometry) geometries.add(object.geometry);
		});
		expect(objects).toBeLessThanOrEqual(5000 + 1);
		expect(geometries.size).toBe(1);
		expect(messages(result)[0]).toMatch(/would take the scene past 5000 objects \(maxObjects\)/);
	});
});

it('siblings of equal primitives share one geometry; other values and DEFs keep their own', async () => {
	const body =
		`<Shape><Box/></Shape>`.repeat(3000) +
		`<Shape><Box size='1 2 3'/></Shape><Shape><Box DEF='own'/></Shape>` +
		`<Shape><Sphere/></Shape><Shape><Sphere/></Shape><Shape><Sphere radius='2'/></Shape>`;
	const result = await parse(scene(body));
	const geometries = result.scene.children.map((object) => object.geometry);
	expect(geometries).toHaveLength(3005);
	expect(new Set(geometries.slice(0, 3000)).size).toBe(1);
	const [box, sized, own, sphere, sphere2, big] = geometries.slice(2999);
	expect(new Set([box, sized, own]).size).toBe(3);
	expect(sized.parameters).toMatchObject({ width: 1, height: 2, depth: 3 });
	expect(sphere2).toBe(sphere);
	expect(big).not.toBe(sphere);
	expect(big.parameters.radius).toBe(2);
	expect(result.warnings).toEqual([]);
});

describe('Inlines: cycles by URL and by content, counts and depth', () => {
	let site;
	const files = new Map();
	beforeAll(async () => {
		site = await serve((path) => {
			if (path.startsWith('/same/'))
				return { body: scene(`<Inline url='"a/x.x3d"'/><Shape><Box/></Shape>`) };
			if (path.startsWith('/query')) return { body: scene(`<Inline url='"query.x3d?again"'/>`) };
			const deep = /^\/deep(\d+)\.x3d/.exec(path);
			if (deep)
				return {
					body: scene(`<Inline url='"deep${Number(deep[1]) + 1}.x3d"'/><Shape><Box/></Shape>`),
				};
			const body = files.get(path);
			return body ? { body } : null;
		});
		files.set('/a.x3d', scene(`<Inline url='"b.x3d"'/><Shape><Box/></Shape>`));
		files.set('/b.x3d', scene(`<Inline url='"a.x3d"'/><Shape><Sphere/></Shape>`));
		files.set('/both.x3d', scene(`<Inline url='"a.x3d"'/><Inline url='"b.x3d"'/>`));
		files.set(
			'/fan.x3d',
			scene(Array.from({ length: 20 }, (_, i) => `<Inline url='"deep${i * 100}.x3d"'/>`).join('')),
		);
	});
	afterAll(() => site?.close());

	it('a server answering every path with the same file (a/x.x3d → a/a/x.x3d …)', async () => {
		const result = await new X3DLoader().loadAsync(`${site.url}same/x.x3d`);
		expect(messages(result)).toEqual([
			expect.stringMatching(
				/same\/x\.x3d:1:\d+: Inline .*Inline cycle: .*same\/x\.x3d → .*same\/a\/x\.x3d \(.*same\/a\/x\.x3d has the content of .*same\/x\.x3d\); left out/,
			),
		]);
		expect(result.stats.drawCalls).toBe(1);
	});

	it('the same file under ever new query strings', async () => {
		const result = await new X3DLoader().loadAsync(`${site.url}query.x3d`);
		expect(messages(result)).toEqual([expect.stringMatching(/Inline cycle: .*has the content of/)]);
	});

	it('two files inlining each other, loaded side by side, do not wait on each other forever', async () => {
		const result = await new X3DLoader().loadAsync(`${site.url}both.x3d`);
		expect(result.warnings.length).toBeGreaterThan(0);
		expect(result.warnings.every((w) => /Inline cycle/.test(w.message))).toBe(true);
		// a holds its Box and b (a Sphere, b's own Inline of a being the cycle), and b its Sphere.
		expect(result.stats.drawCalls).toBe(3);
	});

	it('maxInlineDepth and maxInlines', async () => {
		const deep = await new X3DLoader().loadAsync(`${site.url}deep0.x3d`);
		expect(messages(deep)).toEqual([
			expect.stringMatching(/Inlines nested deeper than 32 \(maxInlineDepth\)/),
		]);
		expect(deep.stats.drawCalls).toBe(33);
		const fan = await new X3DLoader()
			.setOptions({ maxInlines: 30, maxInlineDepth: 3 })
			.loadAsync(`${site.url}fan.x3d`);
		expect(messages(fan).filter((m) => /maxInlines/.test(m)).length).toBeGreaterThan(0);
		expect(fan.stats.drawCalls).toBe(30);
	});
});

describe('the origin policy', () => {
	let site;
	let other;
	const requests = [];
	beforeAll(async () => {
		other = await serve((path) => {
			requests.push(`other${path}`);
			return { body: scene(`<Shape><Box/></Shape>`) };
		});
		const otherURL = other.url.replace('127.0.0.1', 'localhost');
		site = await serve((path) => {
			requests.push(path);
			if (path === '/redirect.x3d')
				return { status: 302, headers: { location: `${otherURL}x.x3d` } };
			if (path === '/local-redirect.x3d')
				return { status: 301, headers: { location: '/leaf.x3d' } };
			if (path === '/leaf.x3d') return { body: scene(`<Shape><Sphere/></Shape>`) };
			if (path === '/hang.x3d') return 'hang';
			if (path === '/big.x3d') return { body: scene(`<!--${'x'.repeat(5000)}-->`) };
			return null;
		});
	});
	afterAll(async () => {
		await site?.close();
		await other?.close();
	});

	const inlines = (...urls) => urls.map((url) => `<Inline url='"${url}"'/>`).join('');

	it('in Node: only the root scene’s origin, http(s)/data/blob schemes, no credentials; redirects checked', async () => {
		requests.length = 0;
		const dataURL = `data:model/x3d+xml,${encodeURIComponent(scene('<Shape><Cone/></Shape>')).replaceAll("'", '%27')}`;
		const text = scene(
			inlines(
				'http://169.254.169.254/latest/meta-data',
				'file:///etc/passwd',
				'javascript:alert(1)',
				'gopher://127.0.0.1/',
				`http://user:secret@${site.url.slice(7)}leaf.x3d`,
				`${other.url}x.x3d`,
				'redirect.x3d',
				'local-redirect.x3d',
				dataURL,
			),
		);
		const result = await new X3DLoader().parse(text, site.url, `${site.url}root.x3d`);
		const refused = messages(result);
		expect(refused).toEqual([
			expect.stringMatching(
				/^.*root\.x3d:1:\d+: Inline .*field url: could not load .*169\.254\.169\.254.*not the scene's origin/,
			),
			expect.stringMatching(/file:\/\/\/etc\/passwd: not fetched: the scheme file: is not fetched/),
			expect.stringMatching(/javascript:alert\(1\): not fetched: the scheme javascript:/),
			expect.stringMatching(/gopher:.*the scheme gopher:/),
			expect.stringMatching(/URLs with credentials are not fetched/),
			expect.stringMatching(/not the scene's origin/),
			expect.stringMatching(/redirected to http:\/\/localhost:\d+\/x\.x3d, not fetched/),
		]);
		expect(result.stats.drawCalls).toBe(2); // the same-origin redirect (Sphere) and the data: URL (Cone)
		expect(requests.filter((r) => r.startsWith('other'))).toEqual([]);
	});

	it('allowedOrigins: a list, or a function', async () => {
		const text = scene(inlines(`${other.url}x.x3d`, 'http://169.254.169.254/'));
		const listed = await new X3DLoader()
			.setOptions({ allowedOrigins: [other.url] })
			.parse(text, site.url, `${site.url}root.x3d`);
		expect(listed.stats.drawCalls).toBe(1);
		expect(messages(listed)).toEqual([expect.stringMatching(/is not in allowedOrigins/)]);
		const judged = await new X3DLoader()
			.setOptions({ allowedOrigins: (url) => url.port === new URL(other.url).port })
			.parse(text, site.url, `${site.url}root.x3d`);
		expect(judged.stats.drawCalls).toBe(1);
		expect(messages(judged)).toEqual([expect.stringMatching(/is not allowed by allowedOrigins/)]);
	});

	it('fetchTimeout and maxFileBytes', async () => {
		const started = performance.now();
		const result = await new X3DLoader()
			.setOptions({ fetchTimeout: 300, maxFileBytes: 1000 })
			.parse(scene(inlines('hang.x3d', 'big.x3d')), site.url, `${site.url}root.x3d`);
		expect(performance.now() - started).toBeLessThan(5000);
		expect(messages(result).sort()).toEqual([
			expect.stringMatching(/hang\.x3d: no answer within 300 ms \(fetchTimeout\)/),
			expect.stringMatching(/big\.x3d is larger than 1000 bytes \(maxFileBytes\)/),
		]);
	});
});
