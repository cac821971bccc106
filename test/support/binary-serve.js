// Node helpers for BinaryGeometry tests: write generated files to a temporary
// folder, serve it over http (three.js loaders in Node fetch, file:// is not
// supported), and read the decoded values back from the loaded three.js objects.
import { mkdtemp, mkdir, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { Matrix3, Vector3 } from 'three';
import { startServer } from '@pointprops/test/harness';

/** A served temporary folder: `await site.write({ 'a.x3d': text, 'b.bin': bytes })`, then `site.url + 'a.x3d'`. */
export async function openSite() {
	const root = await mkdtemp(join(tmpdir(), 'binary-geometry-'));
	const server = await startServer({ root });
	return {
		root,
		url: server.url,
		async write(files) {
			for (const [name, data] of Object.entries(files)) {
				const path = join(root, name);
				await mkdir(dirname(path), { recursive: true });
				await writeFile(path, data);
			}
		},
		async close() {
			await server.close();
			await rm(root, { recursive: true, force: true });
		},
	};
}

/** A scene of Shapes around BinaryGeometry elements (or any geometry markup). */
export function sceneWith(...shapes) {
	return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
${shapes.map((s) => (s.startsWith('<Shape') ? s : `<Shape><Appearance><Material/></Appearance>${s}</Shape>`)).join('\n')}
</Scene></X3D>`;
}

/** Files as the reference decoder wants them: inflated when compressed. */
export function inflated(files, compressed) {
	return Object.fromEntries(
		Object.entries(files).map(([name, bytes]) => [
			name,
			compressed ? new Uint8Array(gunzipSync(bytes)) : bytes,
		]),
	);
}

/** The drawn objects (Points, LineSegments, Mesh) under `root`. */
export function drawables(root) {
	const found = [];
	root.traverse((object) => {
		if (object.isPoints || object.isLine || object.isMesh) found.push(object);
	});
	return found;
}

/**
 * Decoded positions of an object in its parent's space: the attribute's
 * (denormalized) values through the object's matrix, in float64.
 */
export function decodedPositions(object) {
	const position = object.geometry.attributes.position;
	const out = new Float64Array(position.count * 3);
	const e = object.matrix.elements;
	for (let i = 0; i < position.count; i++) {
		const x = position.getX(i);
		const y = position.getY(i);
		const z = position.getZ(i);
		out[i * 3] = e[0] * x + e[4] * y + e[8] * z + e[12];
		out[i * 3 + 1] = e[1] * x + e[5] * y + e[9] * z + e[13];
		out[i * 3 + 2] = e[2] * x + e[6] * y + e[10] * z + e[14];
	}
	return out;
}

/** Normals as three.js lights them: through the inverse transpose of the object's matrix, unit length. */
export function decodedNormals(object) {
	const normal = object.geometry.attributes.normal;
	const normalMatrix = new Matrix3().getNormalMatrix(object.matrix);
	const out = new Float64Array(normal.count * 3);
	const n = new Vector3();
	for (let i = 0; i < normal.count; i++) {
		n.fromBufferAttribute(normal, i).applyMatrix3(normalMatrix).normalize();
		out.set([n.x, n.y, n.z], i * 3);
	}
	return out;
}

/** Largest |a[i] − b[i]| over component `k` of every `stride` values (all components without k). */
export function maxDifference(a, b, stride = 1, k) {
	let worst = 0;
	for (let i = 0; i < Math.min(a.length, b.length); i++) {
		if (k !== undefined && i % stride !== k) continue;
		worst = Math.max(worst, Math.abs(a[i] - b[i]));
	}
	return worst;
}
