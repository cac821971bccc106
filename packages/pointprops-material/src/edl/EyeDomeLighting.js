// Eye-dome lighting as a post-process: the scene is drawn once into a render
// target with a depth texture (points and meshes share its depth), then one
// full-screen pass shades it (edl.glsl.js) onto the canvas or a target. One line
// in an app's loop: `edl.render(scene, camera)` in place of `renderer.render`.
import {
	DepthTexture,
	FloatType,
	NearestFilter,
	NoBlending,
	RGBAFormat,
	SRGBColorSpace,
	ShaderMaterial,
	UnsignedByteType,
	Vector2,
	WebGLRenderTarget,
} from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import { fragmentShader, vertexShader } from './edl.glsl.js';

const _size = /*@__PURE__*/ new Vector2();

export class EyeDomeLighting {
	/**
	 * @param {import('three').WebGLRenderer} renderer
	 * @param {{ strength?: number, radius?: number, neighbours?: 4 | 8, samples?: number }} [options]
	 *   strength: how dark edges get (1: Potree's default look); radius: neighbour distance in device pixels;
	 *   neighbours: 4 (the axes, the faster) or 8 (also the diagonals); samples: MSAA samples of the scene target (0: none)
	 */
	constructor(renderer, { strength = 1, radius = 1.4, neighbours = 4, samples = 0 } = {}) {
		if (neighbours !== 4 && neighbours !== 8)
			throw new RangeError(`EyeDomeLighting: neighbours must be 4 or 8, got ${neighbours}`);
		this.renderer = renderer;
		this.enabled = true;
		this.target = new WebGLRenderTarget(1, 1, {
			// 8-bit sRGB: the GPU decodes on read, so dark tones keep their precision at a
			// quarter of a float target's bandwidth (SwiftShader pays for every byte).
			type: UnsignedByteType,
			colorSpace: SRGBColorSpace,
			format: RGBAFormat,
			samples,
			depthTexture: new DepthTexture(1, 1, FloatType),
		});
		this.target.depthTexture.minFilter = NearestFilter;
		this.target.depthTexture.magFilter = NearestFilter;
		this.material = new ShaderMaterial({
			name: 'EyeDomeLighting',
			uniforms: {
				tColor: { value: this.target.texture },
				tDepth: { value: this.target.depthTexture },
				texelSize: { value: new Vector2() },
				radius: { value: radius },
				strength: { value: strength },
				cameraNear: { value: 0.1 },
				cameraFar: { value: 1000 },
			},
			defines: { EDL_NEIGHBOURS: String(neighbours) },
			vertexShader,
			fragmentShader,
			blending: NoBlending,
			depthTest: false,
			depthWrite: false,
		});
		this._quad = new FullScreenQuad(this.material);
	}

	get strength() {
		return this.material.uniforms.strength.value;
	}
	set strength(value) {
		this.material.uniforms.strength.value = value;
	}

	/** Neighbour distance in device pixels. */
	get radius() {
		return this.material.uniforms.radius.value;
	}
	set radius(value) {
		this.material.uniforms.radius.value = value;
	}

	/**
	 * Draws `scene` with eye-dome lighting into `output` (null: the canvas). With
	 * `enabled` false it is a plain renderer.render into `output`.
	 */
	render(scene, camera, output = null) {
		const renderer = this.renderer;
		const previous = renderer.getRenderTarget();
		if (!this.enabled) {
			renderer.setRenderTarget(output);
			renderer.render(scene, camera);
			renderer.setRenderTarget(previous);
			return;
		}
		if (output) _size.set(output.width, output.height);
		else renderer.getDrawingBufferSize(_size);
		if (this.target.width !== _size.x || this.target.height !== _size.y)
			this.target.setSize(_size.x, _size.y);

		renderer.setRenderTarget(this.target);
		renderer.render(scene, camera);

		const uniforms = this.material.uniforms;
		uniforms.texelSize.value.set(1 / _size.x, 1 / _size.y);
		uniforms.cameraNear.value = camera.near;
		uniforms.cameraFar.value = camera.far;
		const orthographic = !!camera.isOrthographicCamera;
		if (orthographic !== 'EDL_ORTHOGRAPHIC' in this.material.defines) {
			if (orthographic) this.material.defines.EDL_ORTHOGRAPHIC = '';
			else delete this.material.defines.EDL_ORTHOGRAPHIC;
			this.material.needsUpdate = true;
		}
		renderer.setRenderTarget(output);
		this._quad.render(renderer);
		renderer.setRenderTarget(previous);
	}

	dispose() {
		this.target.depthTexture.dispose();
		this.target.dispose();
		this.material.dispose();
		this._quad.dispose();
	}
}
