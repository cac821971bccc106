// Vertex stage: PointProperties' attenuated size, and for lighting 'normals' the
// whole lighting equation (N, L and V are constant across a splat, so per-vertex
// lighting is exact for points and saves the per-fragment work).
import common from './pointprops_common.glsl.js';
import lighting from './pointprops_lighting.glsl.js';
import * as attributeColors from './attribute_colors.glsl.js';
import * as clipping from './clipping.glsl.js';
import * as picking from './picking.glsl.js';
import * as densitySize from './density_size.glsl.js';
import { srgbTransferFunctions } from './srgb.glsl.js';

export default /* glsl */ `
${common}

uniform float pointSizeScaleFactor;
uniform float pointSizeMinValue;
uniform float pointSizeMaxValue;
uniform vec3 attenuation;
uniform float pixelRatio;
uniform vec2 devicePointSizeRange;

#if defined( USE_SRGB_VERTEX_COLORS ) || defined( USE_LINEAR_VERTEX_COLORS ) || defined( USE_ATTRIBUTE_COLOR )
${srgbTransferFunctions}
#endif

#ifdef USE_SPHERE_LIGHTING
	flat varying vec3 vViewDirection;
#endif

#ifdef USE_NORMAL_LIGHTING
	${lighting}
	flat varying vec3 vDiffuseLight;
	flat varying vec3 vSpecularLight;
#endif

#if defined( USE_SPHERE_LIGHTING ) || defined( USE_SPHERE_DEPTH )
	flat varying vec3 vViewPosition;
#endif

#ifdef USE_SPHERE_DEPTH
	uniform float viewportHeight;
	flat varying float vSplatRadius;
#endif

#ifdef USE_ROUND_POINTS
	flat varying float vRoundLimit2;
#endif

${densitySize.vertexPars}

#include <common>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
${attributeColors.vertexPars}
${clipping.vertexPars}
${picking.vertexPars}

// Non-finite positions (NaN, ±Inf, or huge ones that overflow) make every clip
// coordinate suspect; test the bits, which fast-math cannot fold away like isnan().
bool isFiniteVec4( vec4 v ) {
	uvec4 exponent = floatBitsToUint( v ) & 0x7f800000u;
	return all( notEqual( exponent, uvec4( 0x7f800000u ) ) );
}

// clamp( scale / ( a + b r + c r^2 ), min, max ) in CSS pixels; see reference.js.
float attenuatedPointSize( float r ) {
	vec3 k = max( attenuation, 0.0 );
	float denominator = max( k.x + k.y * r + k.z * r * r, MIN_DENOMINATOR );
	float size = pointSizeScaleFactor / denominator;
	return min( max( size, pointSizeMinValue ), pointSizeMaxValue );
}

// Unit vector from the point towards the eye; +z for orthographic cameras and for
// a point at the eye. Scaled by its largest component first so that huge
// distances cannot overflow the squared length.
vec3 directionToEye( vec3 viewPosition ) {
	vec3 toEye = - viewPosition;
	float largest = max( max( abs( toEye.x ), abs( toEye.y ) ), abs( toEye.z ) );
	if ( isOrthographic || largest == 0.0 ) return vec3( 0.0, 0.0, 1.0 );
	return normalize( toEye / largest );
}

void main() {

	#include <color_vertex>
	#ifdef USE_SRGB_VERTEX_COLORS
		vColor.rgb = x3dSRGBToLinear( vColor.rgb );
	#endif
	#ifdef USE_LINEAR_VERTEX_COLORS
		vColor.rgb = x3dLinearToSRGB( vColor.rgb );
	#endif
	#include <begin_vertex>
	#include <project_vertex>

	if ( ! isFiniteVec4( gl_Position ) ) {
		// Outside the clip volume: the point is dropped and nothing else is touched.
		gl_Position = vec4( 2.0, 2.0, 2.0, 1.0 );
		gl_PointSize = devicePointSizeRange.x;
		return;
	}
	${clipping.vertexMain}
	${attributeColors.vertexMain}
	${picking.vertexMain}

	float distanceToEye = min( length( mvPosition.xyz ), MAX_DISTANCE );
	// GLES leaves sizes <= 0 undefined: clamp to the device's range ourselves.
	gl_PointSize = clamp( attenuatedPointSize( distanceToEye ) * pixelRatio, devicePointSizeRange.x, devicePointSizeRange.y );
	${densitySize.vertexMain}

	#if defined( USE_SPHERE_LIGHTING ) || defined( USE_NORMAL_LIGHTING )
		vec3 viewDirection = directionToEye( mvPosition.xyz );
	#endif

	#ifdef USE_SPHERE_LIGHTING
		vViewDirection = viewDirection;
	#endif

	#if defined( USE_SPHERE_LIGHTING ) || defined( USE_SPHERE_DEPTH )
		vViewPosition = mvPosition.xyz;
	#endif

	#ifdef USE_NORMAL_LIGHTING
		vec3 viewNormal = normalMatrix * normal;
		float normalLength2 = dot( viewNormal, viewNormal );
		// A zero normal faces the viewer rather than becoming NaN.
		viewNormal = normalLength2 > 1e-38 ? viewNormal * inversesqrt( normalLength2 ) : viewDirection;
		pointLighting( viewNormal, viewDirection, mvPosition.xyz, vDiffuseLight, vSpecularLight );
	#endif

	#ifdef USE_ROUND_POINTS
		// Splats under √2 px keep the fragment nearest their centre (see reference.js, roundLimit2).
		vRoundLimit2 = max( 1.0, 2.0 / ( gl_PointSize * gl_PointSize ) );
	#endif

	#ifdef USE_SPHERE_DEPTH
		// Half the splat's size times one pixel's eye-space height at this depth.
		vSplatRadius = gl_PointSize * gl_Position.w / ( viewportHeight * projectionMatrix[ 1 ][ 1 ] );
	#endif

	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>

}
`;
