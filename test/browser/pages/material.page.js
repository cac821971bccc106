// Renders scenes of THREE.Points with PointPropertiesMaterial from JSON
// descriptions sent by the material tests, and reports what three.js compiled.
// Non-finite numbers travel as strings ('NaN', 'Infinity'), since JSON drops them.
import * as THREE from 'three';
import { PointPropertiesMaterial } from '@pointprops/pointprops-material';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

// three.js deletes its shader objects after linking, so the sources are kept as they are set.
const shaderSources = new WeakMap();
const shaderSource = WebGL2RenderingContext.prototype.shaderSource;
WebGL2RenderingContext.prototype.shaderSource = function (shader, source) {
	shaderSources.set(shader, source);
	return shaderSource.call(this, shader, source);
};

const warnings = [];
const consoleWarn = console.warn.bind(console);
console.warn = (...args) => {
	warnings.push(args.map(String).join(' '));
	consoleWarn(...args);
};

/**
 * @param {object} description
 *   { width, height, pixelRatio?, rendererOptions?, clearColor?, camera, fog?, lights?, ambientLight?, headlight?, clouds }
 *   camera: { type: 'orthographic', left, right, top, bottom, near, far, position?, lookAt? }
 *         | { type: 'perspective', fov, near, far, position?, lookAt? }
 *   clouds: [{ positions, colors?, colorItemSize?, normals?, position?, material? | fromX3D? | pointsMaterial?, renderOrder? }]
 */
function buildScene(description) {
	const scene = new THREE.Scene();
	if (description.fog) {
		const { color, near, far } = description.fog;
		scene.fog = new THREE.Fog(color, near, far);
	}
	const camera = buildCamera(description.camera, description.width / description.height);
	scene.add(camera);
	if (description.ambientLight) {
		const { color, intensity } = description.ambientLight;
		scene.add(new THREE.AmbientLight(color, intensity));
	}
	for (const light of description.lights ?? []) scene.add(...buildLight(light));
	if (description.headlight) {
		// The documented headlight: a DirectionalLight riding on the camera, shining along -z.
		const { color = 0xffffff, intensity = 1 } = description.headlight;
		const headlight = new THREE.DirectionalLight(color, intensity);
		headlight.position.set(0, 0, 0);
		headlight.target.position.set(0, 0, -1);
		camera.add(headlight, headlight.target);
	}
	const materials = description.clouds.map((cloud) => {
		const points = buildPoints(cloud);
		scene.add(points);
		return points.material;
	});
	return { scene, camera, materials };
}

/** { type?: 'directional' | 'point' | 'spot', color, intensity, position, target?, distance?, decay?, angle?, penumbra? } */
function buildLight({
	type = 'directional',
	color,
	intensity,
	position,
	target = [0, 0, 0],
	...spot
}) {
	const { distance = 0, decay = 2, angle = Math.PI / 3, penumbra = 0 } = spot;
	const light =
		type === 'point'
			? new THREE.PointLight(color, intensity, distance, decay)
			: type === 'spot'
				? new THREE.SpotLight(color, intensity, distance, angle, penumbra, decay)
				: new THREE.DirectionalLight(color, intensity);
	light.position.fromArray(position);
	if (!light.target) return [light];
	light.target.position.fromArray(target);
	return [light, light.target];
}

function buildCamera(spec, aspect) {
	const camera =
		spec.type === 'perspective'
			? new THREE.PerspectiveCamera(spec.fov, aspect, spec.near, spec.far)
			: new THREE.OrthographicCamera(
					spec.left,
					spec.right,
					spec.top,
					spec.bottom,
					spec.near,
					spec.far,
				);
	camera.position.fromArray((spec.position ?? [0, 0, 0]).map(Number));
	if (spec.lookAt) camera.lookAt(...spec.lookAt.map(Number));
	camera.updateMatrixWorld();
	return camera;
}

function buildPoints(cloud) {
	const geometry = new THREE.BufferGeometry();
	const positions = new Float32Array(cloud.positions.map(Number));
	geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
	if (cloud.colors) {
		const colors = new Float32Array(cloud.colors.map(Number));
		geometry.setAttribute('color', new THREE.BufferAttribute(colors, cloud.colorItemSize ?? 3));
	}
	if (cloud.normals) {
		geometry.setAttribute(
			'normal',
			new THREE.BufferAttribute(new Float32Array(cloud.normals.map(Number)), 3),
		);
	}
	// Bounds over the finite points only, as a loader should compute them: three's own
	// computeBoundingSphere turns NaN for a cloud holding one NaN point.
	geometry.boundingSphere = finiteBoundingSphere(positions);
	const points = new THREE.Points(geometry, buildMaterial(cloud));
	points.position.fromArray((cloud.position ?? [0, 0, 0]).map(Number));
	points.renderOrder = cloud.renderOrder ?? 0;
	return points;
}

function buildMaterial(cloud) {
	// three.js's own point material, as a yardstick.
	if (cloud.pointsMaterial) return new THREE.PointsMaterial(cloud.pointsMaterial);
	if (cloud.fromX3D) {
		const [pointProperties, material, texture, options] = cloud.fromX3D;
		return PointPropertiesMaterial.fromX3D(
			pointProperties,
			material,
			texture ? buildTexture(texture) : null,
			options,
		);
	}
	const { map, clippingPlanes, ...parameters } = cloud.material ?? {};
	if (clippingPlanes) {
		parameters.clippingPlanes = clippingPlanes.map(
			([x, y, z, constant]) => new THREE.Plane(new THREE.Vector3(x, y, z), constant),
		);
	}
	if (parameters.attenuation) parameters.attenuation = parameters.attenuation.map(Number);
	for (const key of ['pointSizeScaleFactor', 'pointSizeMinValue', 'pointSizeMaxValue']) {
		if (key in parameters) parameters[key] = Number(parameters[key]);
	}
	return new PointPropertiesMaterial({ ...parameters, map: map ? buildTexture(map) : null });
}

/** { width, height, data: RGBA8 bytes in upload order, srgb?, flipY? } → a nearest-filtered DataTexture. */
function buildTexture(spec) {
	const texture = new THREE.DataTexture(
		new Uint8Array(spec.data),
		spec.width,
		spec.height,
		THREE.RGBAFormat,
	);
	texture.colorSpace = spec.srgb ? THREE.SRGBColorSpace : THREE.NoColorSpace;
	texture.magFilter = THREE.NearestFilter;
	texture.minFilter = THREE.NearestFilter;
	texture.flipY = !!spec.flipY;
	texture.needsUpdate = true;
	return texture;
}

function finiteBoundingSphere(positions) {
	const box = new THREE.Box3();
	const point = new THREE.Vector3();
	for (let i = 0; i < positions.length; i += 3) {
		point.fromArray(positions, i);
		if (Number.isFinite(point.x) && Number.isFinite(point.y) && Number.isFinite(point.z)) {
			box.expandByPoint(point);
		}
	}
	const sphere = new THREE.Sphere();
	return box.isEmpty() ? sphere : box.getBoundingSphere(sphere);
}

const dedicatedRenderers = new Map();

/** The shared harness renderer, or one made for `rendererOptions` (e.g. a logarithmic depth buffer). */
function prepareRenderer(description) {
	const { width, height, pixelRatio = 1, rendererOptions } = description;
	let renderer;
	if (rendererOptions) {
		const key = JSON.stringify(rendererOptions);
		if (!dedicatedRenderers.has(key)) {
			const options = { antialias: false, preserveDrawingBuffer: true, alpha: false };
			dedicatedRenderers.set(key, new THREE.WebGLRenderer({ ...options, ...rendererOptions }));
		}
		renderer = dedicatedRenderers.get(key);
		renderer.setPixelRatio(pixelRatio);
		renderer.setSize(width, height, false);
	} else {
		renderer = getRenderer({ width, height, pixelRatio });
	}
	renderer.setClearColor(description.clearColor ?? 0x000000, 1);
	renderer.localClippingEnabled = true;
	return renderer;
}

function render(description) {
	const renderer = prepareRenderer(description);
	const { scene, camera, materials } = buildScene(description);
	warnings.length = 0;
	const events = [];
	for (const material of materials) {
		material.addEventListener('clampedToDeviceRange', (event) =>
			events.push({ size: event.size, range: event.range }),
		);
	}
	renderer.render(scene, camera);
	const image = readPixels(renderer);
	const result = {
		image,
		warnings: [...warnings],
		events,
		clampedToDeviceRange: materials.map((m) => m.clampedToDeviceRange),
		projectionMatrix: camera.projectionMatrix.toArray(),
		viewMatrix: camera.matrixWorldInverse.toArray(),
	};
	dispose(scene);
	return result;
}

/**
 * Renders each description once and reports every program three.js holds: its
 * source after the preprocessor (only the lines that are compiled), and the
 * attributes and uniforms the GLSL compiler kept active.
 */
function programs(descriptions) {
	const renderer = prepareRenderer(descriptions[0]);
	const before = renderer.info.programs.length;
	// Everything stays alive until the report is taken: disposing a material releases its program.
	const built = descriptions.map(buildScene);
	for (const { scene, camera } of built) renderer.render(scene, camera);
	const gl = renderer.getContext();
	const list = renderer.info.programs;
	// The program three.js drew each material with (its per-material state).
	const programOf = (material) => list.indexOf(renderer.properties.get(material).currentProgram);
	const report = {
		newPrograms: list.length - before,
		materialPrograms: built.map(({ materials }) => materials.map(programOf)),
		programs: list.map((program) => ({
			usedTimes: program.usedTimes,
			vertex: preprocess(shaderSources.get(program.vertexShader)),
			fragment: preprocess(shaderSources.get(program.fragmentShader)),
			attributes: activeNames(gl, program.program, gl.ACTIVE_ATTRIBUTES, 'getActiveAttrib'),
			uniforms: activeNames(gl, program.program, gl.ACTIVE_UNIFORMS, 'getActiveUniform'),
		})),
	};
	for (const { scene } of built) dispose(scene);
	return report;
}

function activeNames(gl, program, parameter, getter) {
	const count = gl.getProgramParameter(program, parameter);
	const names = [];
	for (let i = 0; i < count; i++) names.push(gl[getter](program, i).name);
	return names;
}

/**
 * A small GLSL preprocessor: keeps the lines inside taken #if/#ifdef branches.
 * Enough for three's generated sources (object-like defines, defined(), integer
 * comparisons, && || !); function-like macros are recorded but never expanded.
 */
function preprocess(source) {
	const defines = new Map();
	const stack = []; // { active, taken } per open #if
	const output = [];
	const isActive = () => stack.every((frame) => frame.active);
	for (const line of source.split('\n')) {
		const directive = line.trim().match(/^#\s*(\w+)\s*(.*)$/);
		if (!directive) {
			if (isActive()) output.push(line);
			continue;
		}
		const [, keyword, rest] = directive;
		const parentActive = () => stack.slice(0, -1).every((frame) => frame.active);
		if (keyword === 'if' || keyword === 'ifdef' || keyword === 'ifndef') {
			const value =
				keyword === 'ifdef'
					? defines.has(rest.trim())
					: keyword === 'ifndef'
						? !defines.has(rest.trim())
						: evaluate(rest, defines);
			const active = isActive() && value;
			stack.push({ active, taken: value });
		} else if (keyword === 'elif') {
			const frame = stack[stack.length - 1];
			const value = !frame.taken && evaluate(rest, defines);
			frame.active = parentActive() && value;
			frame.taken ||= value;
		} else if (keyword === 'else') {
			const frame = stack[stack.length - 1];
			frame.active = parentActive() && !frame.taken;
			frame.taken = true;
		} else if (keyword === 'endif') {
			stack.pop();
		} else if (isActive()) {
			if (keyword === 'define') {
				const match = rest.match(/^(\w+)(\([^)]*\))?\s*(.*)$/);
				defines.set(match[1], match[2] ? '' : match[3].trim());
			} else if (keyword === 'undef') {
				defines.delete(rest.trim());
			}
			output.push(line);
		}
	}
	return output.join('\n');
}

function evaluate(expression, defines) {
	let text = expression.replace(/\/\/.*$/, '');
	text = text.replace(/defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)/g, (_, a, b) =>
		defines.has(a ?? b) ? '1' : '0',
	);
	for (let i = 0; i < 8; i++) {
		text = text.replace(/[A-Za-z_]\w*/g, (name) => {
			const value = defines.get(name);
			return value === undefined || value === '' ? '0' : value;
		});
	}
	if (!/^[\d\s()!<>=&|+\-*/.]*$/.test(text)) throw new Error(`cannot evaluate #if ${expression}`);
	return !!Function(`"use strict"; return (${text});`)();
}

function dispose(scene) {
	scene.traverse((object) => {
		if (object.isPoints) {
			object.geometry.dispose();
			object.material.map?.dispose();
			object.material.dispose();
		}
	});
}

expose({ render, programs });
