// IndexedLineSet and LineSet through the real loader, against 19775-1 11.4.4 and 11.4.6.
import { describe, expect, it } from 'vitest';
import { drawables, linear, load, messages, segments } from './support/geometry.js';

const shape = (type, attributes, children) =>
	`<Shape><Appearance><Material emissiveColor="1 1 0"/></Appearance><${type} ${attributes}>${children}</${type}></Shape>`;
const COORDS = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0  2 2 2"/>';

async function loadLines(x3d) {
	const result = await load(x3d);
	const lines = drawables(result).filter((o) => o.isLineSegments);
	return { result, lines, geometry: lines[0]?.geometry };
}

describe('IndexedLineSet', () => {
	it('draws each polyline as segments between consecutive vertices, unlit', async () => {
		const { result, lines, geometry } = await loadLines(
			shape('IndexedLineSet', 'coordIndex="0 1 2 -1 3 4"', COORDS),
		);
		expect(result.warnings).toEqual([]);
		expect(lines.length).toBe(1);
		expect(result.stats.lines).toBe(3);
		expect(segments(geometry).map((s) => s.p)).toEqual([
			[
				[0, 0, 0],
				[1, 0, 0],
			],
			[
				[1, 0, 0],
				[1, 1, 0],
			],
			[
				[0, 1, 0],
				[2, 2, 2],
			],
		]);
		expect(geometry.attributes.normal).toBeUndefined();
		expect(lines[0].material.type).toBe('LineBasicMaterial');
		expect(lines[0].material.color.toArray()).toEqual([1, 1, 0]);
	});

	it('colours per polyline with colorPerVertex FALSE (colorIndex, or polyline order)', async () => {
		const colors = '<Color color="1 0 0  0 0 1  0.5 0.5 0.5"/>';
		const ordered = await loadLines(
			shape('IndexedLineSet', 'colorPerVertex="false" coordIndex="0 1 2 -1 3 4"', COORDS + colors),
		);
		const [a, b, c] = segments(ordered.geometry);
		expect([a.color, b.color, c.color]).toEqual([
			[
				[1, 0, 0],
				[1, 0, 0],
			],
			[
				[1, 0, 0],
				[1, 0, 0],
			],
			[
				[0, 0, 1],
				[0, 0, 1],
			],
		]);
		expect(ordered.lines[0].material.vertexColors).toBe(true);
		const indexed = await loadLines(
			shape(
				'IndexedLineSet',
				'colorPerVertex="false" colorIndex="2 0" coordIndex="0 1 2 -1 3 4"',
				COORDS + colors,
			),
		);
		const grey = linear(0.5);
		const first = segments(indexed.geometry)[0].color[0];
		first.forEach((v) => expect(v).toBeCloseTo(grey, 6));
		expect(segments(indexed.geometry)[2].color[0]).toEqual([1, 0, 0]);
	});

	it('colours per vertex: colorIndex per vertex, or coordIndex', async () => {
		const colors = '<Color color="1 0 0  0 1 0  0 0 1  1 1 0  0 1 1"/>';
		const byCoord = await loadLines(
			shape('IndexedLineSet', 'coordIndex="4 3 -1 0 1"', COORDS + colors),
		);
		expect(segments(byCoord.geometry).map((s) => s.color)).toEqual([
			[
				[0, 1, 1],
				[1, 1, 0],
			],
			[
				[1, 0, 0],
				[0, 1, 0],
			],
		]);
		const byIndex = await loadLines(
			shape('IndexedLineSet', 'colorIndex="0 0 -1 2 1" coordIndex="4 3 -1 0 1"', COORDS + colors),
		);
		expect(segments(byIndex.geometry).map((s) => s.color)).toEqual([
			[
				[1, 0, 0],
				[1, 0, 0],
			],
			[
				[0, 0, 1],
				[0, 1, 0],
			],
		]);
	});

	it('skips polylines of one vertex and leaves out those with bad indices, with warnings', async () => {
		const { result } = await loadLines(
			shape('IndexedLineSet', 'coordIndex="0 -1 1 2 -1 3 7 -1 4 0"', COORDS),
		);
		const text = messages(result).join('\n');
		expect(text).toMatch(
			/IndexedLineSet .*field coordIndex: 1 polyline of a single vertex skipped/,
		);
		expect(text).toMatch(
			/field coordIndex: index 7 at position 6 is out of range \(5 coordinates\); 1 polyline with bad indices left out, 2 kept/,
		);
		expect(result.stats.lines).toBe(2);
		const colors = await loadLines(
			shape(
				'IndexedLineSet',
				'colorPerVertex="false" coordIndex="0 1 -1 1 2"',
				`${COORDS}<Color color="1 0 0"/>`,
			),
		);
		expect(messages(colors.result)[0]).toMatch(/field color: 1 colours for more polylines/);
		expect(colors.result.stats.lines).toBe(1);
	});
});

describe('LineSet', () => {
	it('draws vertexCount polylines of consecutive coordinates, colours per vertex', async () => {
		const { result, geometry } = await loadLines(
			shape(
				'LineSet',
				'vertexCount="3 2"',
				`${COORDS}<Color color="1 0 0  0 1 0  0 0 1  1 1 0  0 1 1"/>`,
			),
		);
		expect(result.warnings).toEqual([]);
		expect(result.stats.lines).toBe(3);
		const segs = segments(geometry);
		expect(segs.map((s) => s.p)).toEqual([
			[
				[0, 0, 0],
				[1, 0, 0],
			],
			[
				[1, 0, 0],
				[1, 1, 0],
			],
			[
				[0, 1, 0],
				[2, 2, 2],
			],
		]);
		expect(segs[2].color).toEqual([
			[1, 1, 0],
			[0, 1, 1],
		]);
	});

	it('warns about counts below 2 and polylines beyond the coordinates', async () => {
		const { result } = await loadLines(shape('LineSet', 'vertexCount="1 2 4"', COORDS));
		const text = messages(result).join('\n');
		expect(text).toMatch(
			/field vertexCount: polyline 2 needs coordinates up to 7, there are 5; it and the 0 polylines after it left out/,
		);
		expect(text).toMatch(/field vertexCount: 1 polyline of fewer than 2 vertices skipped/);
		expect(result.stats.lines).toBe(1);
		const none = await load(shape('LineSet', 'vertexCount="1"', COORDS));
		expect(drawables(none)).toEqual([]);
	});
});
