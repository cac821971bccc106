// One onBeforeCompile patch for the loader's three.js materials (Phong, Basic,
// Line, Points), built from three choices made once per material:
// - space 'srgb' (./color-model.js): colour uniforms hold the file's sRGB numbers;
//   texels are sampled as sRGB (the GPU's decode undone, as X_ITE does); the
//   result is already display sRGB, so three's output encoding is skipped (or, when
//   drawing into a linear render target, the result is decoded instead).
// - vertex colours: the geometry's colour attribute is 'srgb' (the file's values)
//   or 'linear'; the vertex shader converts it to the material's space, so colours
//   are interpolated in that space.
// - lit: X3D's lighting equation (./x3d_lighting.glsl.js) replaces three's
//   Blinn-Phong in MeshPhongMaterial, with the lights of ./x3d-lights.js.
import { SRGBColorSpace } from 'three';
import { srgbTransferFunctions } from '@pointprops/pointprops-material/shaders/srgb';
import { lightingFragment, lightingPars } from './x3d_lighting.glsl.js';
import { updateX3DLights, x3dLightUniforms } from './x3d-lights.js';

const PHONG_ACCUMULATION =
	/#include <lights_phong_fragment>\s*#include <lights_fragment_begin>\s*#include <lights_fragment_maps>\s*#include <lights_fragment_end>/;

/**
 * @param {import('three').Material} material
 * @param {{ space: 'srgb' | 'linear', vertexColorSpace?: 'srgb' | 'linear', lit?: boolean, ambientIntensity?: number }} options
 *   lit only for MeshPhongMaterial; ambientIntensity is the Material's.
 */
export function shadeAsX3D(
	material,
	{ space, vertexColorSpace = space, lit = false, ambientIntensity = 0.2 },
) {
	const convertVertexColors = material.vertexColors && vertexColorSpace !== space;
	if (space === 'linear' && !convertVertexColors && !lit) return material; // three's own shading
	const ambient = { value: ambientIntensity };
	material.userData.x3dShading = { space, lit };
	material.onBeforeCompile = (shader) => {
		if (convertVertexColors) {
			const convert = space === 'srgb' ? 'x3dLinearToSRGB' : 'x3dSRGBToLinear';
			shader.vertexShader = shader.vertexShader
				.replace('#include <common>', `#include <common>\n${srgbTransferFunctions}`)
				.replace(
					'#include <color_vertex>',
					`#include <color_vertex>\n#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )\n\tvColor.rgb = ${convert}( vColor.rgb );\n#endif`,
				);
		}
		let fragment = shader.fragmentShader;
		if (space === 'srgb') {
			fragment = fragment
				.replace(
					'#include <map_fragment>',
					'#ifdef USE_MAP\n\tdiffuseColor *= sRGBTransferOETF( texture2D( map, vMapUv ) );\n#endif',
				)
				.replace(
					'#include <emissivemap_fragment>',
					'#ifdef USE_EMISSIVEMAP\n\ttotalEmissiveRadiance *= sRGBTransferOETF( texture2D( emissiveMap, vEmissiveMapUv ) ).rgb;\n#endif',
				)
				.replace(
					'#include <colorspace_fragment>',
					shader.outputColorSpace === SRGBColorSpace
						? '// already display sRGB'
						: 'gl_FragColor = sRGBTransferEOTF( gl_FragColor );\n#include <colorspace_fragment>',
				);
		}
		if (lit) {
			Object.assign(shader.uniforms, x3dLightUniforms(space), { x3dAmbientIntensity: ambient });
			fragment = fragment
				.replace('#include <common>', `#include <common>\n${lightingPars}`)
				.replace(PHONG_ACCUMULATION, lightingFragment);
		}
		shader.fragmentShader = fragment;
	};
	material.customProgramCacheKey = () =>
		`x3d|${space}|${convertVertexColors ? vertexColorSpace : ''}|${lit ? 'lit' : ''}`;
	if (lit)
		material.onBeforeRender = (renderer, scene, camera) =>
			updateX3DLights(space, renderer, scene, camera);
	return material;
}
