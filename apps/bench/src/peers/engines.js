// The engines of the peers block, in the order of the first round (later rounds
// rotate it). `ours` names the engine of this project a peer is compared with:
// the same geometry where this project has it (text with text, BinaryGeometry
// with BinaryGeometry), the text PointSet for three.js's Float32 points.
// `antialias`: true = the engine's default, which for X3DOM and X_ITE is on;
// this project and three.js's WebGLRenderer default to off.

export const PEERS = Object.freeze([
	{ id: 'ours-text', name: 'this project, PointSet text', engine: 'ours', geometry: 'text' },
	{
		id: 'ours-binary',
		name: 'this project, BinaryGeometry',
		engine: 'ours',
		geometry: 'binary',
		ours: 'ours-text',
	},
	{
		id: 'three',
		name: 'three.js PointsMaterial, Float32',
		engine: 'three',
		geometry: 'float32',
		ours: 'ours-text',
	},
	{
		id: 'x3dom-text',
		name: 'X3DOM, PointSet text',
		engine: 'x3dom',
		geometry: 'text',
		antialias: true,
		ours: 'ours-text',
	},
	{
		id: 'x3dom-text-aa-off',
		name: 'X3DOM, PointSet text, AA off',
		engine: 'x3dom',
		geometry: 'text',
		antialias: false,
		ours: 'ours-text',
	},
	{
		id: 'x3dom-binary',
		name: 'X3DOM, BinaryGeometry',
		engine: 'x3dom',
		geometry: 'binary',
		antialias: true,
		ours: 'ours-binary',
	},
	{
		id: 'x3dom-binary-aa-off',
		name: 'X3DOM, BinaryGeometry, AA off',
		engine: 'x3dom',
		geometry: 'binary',
		antialias: false,
		ours: 'ours-binary',
	},
	{
		id: 'x_ite-text',
		name: 'X_ITE, PointSet text',
		engine: 'x_ite',
		geometry: 'text',
		antialias: true,
		ours: 'ours-text',
	},
	{
		id: 'x_ite-text-aa-off',
		name: 'X_ITE, PointSet text, AA off',
		engine: 'x_ite',
		geometry: 'text',
		antialias: false,
		ours: 'ours-text',
	},
]);

/** The engines of round `round`: the list rotated by `round`, so no engine is always first. */
export function roundOrder(peers, round) {
	const shift = round % peers.length;
	return [...peers.slice(shift), ...peers.slice(0, shift)];
}
