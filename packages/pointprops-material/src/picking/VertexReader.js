// One vertex's values, for picking: from the geometry's CPU arrays when they are
// there (exact, float64 where the array is), else from the GPU buffers by one
// draw of that vertex alone: a point of K px on a K × 1 float target, fragment k
// writing attribute k. The BinaryGeometry the X3D loader builds releases its CPU
// arrays after upload (unless keepBinaryData): this is how picking still reads
// it. GPU values are float32: exact for integers up to 2^24 (intensity,
// classification, …) and for float32 attributes; a normalized Int16 position
// v / 32767 comes back within 2^-24 of its value, times the quantisation box's
// size (0.03 mm on a 500 m box) once the float64 object matrix has scaled it.
import {
	FloatType,
	NearestFilter,
	NoBlending,
	OrthographicCamera,
	Points,
	RGBAFormat,
	Scene,
	ShaderMaterial,
	Vector3,
	WebGLRenderTarget,
} from 'three';

// Attributes three.js's prefix already declares for a ShaderMaterial (with these types).
const DECLARED = { position: 'vec3', normal: 'vec3', uv: 'vec2' };
const VEC = ['float', 'vec2', 'vec3', 'vec4'];

export class VertexReader {
	constructor(renderer) {
		this.renderer = renderer;
		this._target = new WebGLRenderTarget(1, 1, {
			type: FloatType,
			format: RGBAFormat,
			minFilter: NearestFilter,
			magFilter: NearestFilter,
			depthBuffer: false,
			generateMipmaps: false,
		});
		this._materials = new Map();
		this._scene = new Scene();
		this._camera = new OrthographicCamera();
	}

	/**
	 * @param {import('three').BufferGeometry} geometry
	 * @param {number} index  vertex index
	 * @returns {{ position: Vector3, attributes: Record<string, number | number[]>, source: 'cpu' | 'gpu' }}
	 */
	read(geometry, index) {
		const names = Object.keys(geometry.attributes);
		const released = names.some((name) => !attributeArray(geometry.attributes[name]));
		const values = released
			? this._readGPU(geometry, index, names)
			: readCPU(geometry, index, names);
		const [x, y, z] = values.position;
		/** @type {Record<string, number | number[]>} */
		const attributes = {};
		for (const name of names) {
			if (name === 'position') continue;
			const v = values[name];
			attributes[name] = v.length === 1 ? v[0] : v;
		}
		return { position: new Vector3(x, y, z), attributes, source: released ? 'gpu' : 'cpu' };
	}

	dispose() {
		this._target.dispose();
		for (const material of this._materials.values()) material.dispose();
	}

	_readGPU(geometry, index, allNames) {
		const names = allNames.filter(
			(name) => /^[A-Za-z_][A-Za-z0-9_]*$/.test(name) && !name.startsWith('gl_'),
		);
		const sizes = names.map((name) => geometry.attributes[name].itemSize);
		const material = this._material(names, sizes);
		const renderer = this.renderer;
		const count = names.length;
		const points = new Points(geometry, material);
		points.frustumCulled = false;
		this._scene.add(points);
		const drawRange = { ...geometry.drawRange };
		const indexAttribute = geometry.index;
		const target = renderer.getRenderTarget();
		try {
			// gl_VertexID is the index the id pass saw: draw that vertex alone, without the index.
			geometry.index = null;
			geometry.setDrawRange(index, 1);
			material.uniforms.pointSize.value = count;
			this._target.setSize(count, 1);
			renderer.setRenderTarget(this._target);
			renderer.render(this._scene, this._camera);
			const pixels = new Float32Array(count * 4);
			renderer.readRenderTargetPixels(this._target, 0, 0, count, 1, pixels);
			const values = {};
			names.forEach(
				(name, k) => (values[name] = Array.from(pixels.subarray(k * 4, k * 4 + sizes[k]))),
			);
			return values;
		} finally {
			geometry.index = indexAttribute;
			geometry.setDrawRange(drawRange.start, drawRange.count);
			renderer.setRenderTarget(target);
			this._scene.remove(points);
		}
	}

	_material(names, sizes) {
		const key = names.map((name, k) => `${name}:${sizes[k]}`).join(',');
		let material = this._materials.get(key);
		if (material) return material;
		const type = (k) => DECLARED[names[k]] ?? VEC[Math.min(sizes[k], 4) - 1];
		const declarations = names
			.map((name, k) => (DECLARED[name] ? '' : `attribute ${type(k)} ${name};`))
			.join('\n');
		const widen = (k) => {
			const t = type(k);
			return t === 'float'
				? `vec4( ${names[k]}, 0.0, 0.0, 0.0 )`
				: t === 'vec2'
					? `vec4( ${names[k]}, 0.0, 0.0 )`
					: t === 'vec3'
						? `vec4( ${names[k]}, 0.0 )`
						: names[k];
		};
		const varyings = names.map((_, k) => `flat varying vec4 vValue${k};`).join('\n');
		material = new ShaderMaterial({
			uniforms: { pointSize: { value: 1 } },
			vertexShader: `uniform float pointSize;\n${declarations}\n${varyings}\nvoid main() {\n${names.map((_, k) => `\tvValue${k} = ${widen(k)};`).join('\n')}\n\tgl_Position = vec4( 0.0, 0.0, 0.0, 1.0 );\n\tgl_PointSize = pointSize;\n}`,
			fragmentShader: `${varyings}\nvoid main() {\n\tint k = int( gl_FragCoord.x );\n\tvec4 value = vValue0;\n${names.map((_, k) => `\tif ( k == ${k} ) value = vValue${k};`).join('\n')}\n\tgl_FragColor = value;\n}`,
			blending: NoBlending,
			depthTest: false,
			depthWrite: false,
		});
		this._materials.set(key, material);
		return material;
	}
}

function attributeArray(attribute) {
	return attribute.isInterleavedBufferAttribute ? attribute.data.array : attribute.array;
}

/** getX/Y/Z/W semantics: normalized integers in [0, 1] / [−1, 1], others as stored, in float64. */
function readCPU(geometry, index, names) {
	const values = {};
	for (const name of names) {
		const attribute = geometry.attributes[name];
		const v = [];
		for (let c = 0; c < attribute.itemSize; c++) v.push(attribute.getComponent(index, c));
		values[name] = v;
	}
	return values;
}
