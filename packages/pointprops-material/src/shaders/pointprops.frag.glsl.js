// Fragment stage: round splats, the sprite texture and colour mode, sphere
// lighting, sphere depth. Each is compiled in only when its define is set.
import lighting from './pointprops_lighting.glsl.js';
import * as attributeColors from './attribute_colors.glsl.js';
import * as picking from './picking.glsl.js';

export default /* glsl */ `
#if defined( USE_SPHERE_LIGHTING ) || defined( USE_NORMAL_LIGHTING )
	#define POINT_LIT
#endif

uniform float opacity;

// The point colour: vertex colours, else the diffuse colour when lit, else the
// emissive colour (X3D 4's rule for unlit points).
#if ! defined( USE_COLOR )
	#ifdef POINT_LIT
		uniform vec3 diffuse;
		#define POINT_COLOR_UNIFORM diffuse
	#else
		uniform vec3 emissive;
		#define POINT_COLOR_UNIFORM emissive
	#endif
#endif

#ifdef USE_POINT_MAP
	uniform sampler2D map;
#endif

#ifdef USE_SPHERE_LIGHTING
	${lighting}
	flat varying vec3 vViewDirection;
#endif

#ifdef USE_NORMAL_LIGHTING
	flat varying vec3 vDiffuseLight;
	flat varying vec3 vSpecularLight;
#endif

#if defined( USE_SPHERE_LIGHTING ) || defined( USE_SPHERE_DEPTH )
	flat varying vec3 vViewPosition;
#endif

#ifdef USE_SPHERE_DEPTH
	uniform mat4 projectionMatrix;
	flat varying float vSplatRadius;
#endif

#ifdef USE_ROUND_POINTS
	flat varying float vRoundLimit2;
#endif

#include <common>
#include <color_pars_fragment>
#include <alphatest_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
${attributeColors.fragmentPars}
${picking.fragmentPars}

void main() {

	#include <clipping_planes_fragment>

	#if defined( USE_ROUND_POINTS ) || defined( USE_SPHERE_LIGHTING ) || defined( USE_SPHERE_DEPTH )
		// gl_PointCoord in [-1, 1], y up like eye space.
		vec2 disc = vec2( gl_PointCoord.x * 2.0 - 1.0, 1.0 - gl_PointCoord.y * 2.0 );
		float discRadius2 = dot( disc, disc );
		// The hemisphere's height; clamped so a square splat's corners never take sqrt( < 0 ).
		float discHeight = sqrt( max( 1.0 - discRadius2, 0.0 ) );
	#endif

	#ifdef USE_ROUND_POINTS
		if ( discRadius2 > vRoundLimit2 ) discard;
	#endif

	#ifdef USE_COLOR
		vec4 pointColor = vec4( vColor.rgb, vColor.a * opacity );
	#else
		vec4 pointColor = vec4( POINT_COLOR_UNIFORM, opacity );
	#endif
	${attributeColors.fragmentMain}

	#ifdef USE_POINT_MAP
		// The whole texture on every splat, upright: v = 1 (the image's top in
		// three.js's flipY convention) at the splat's top.
		vec4 texel = texture2D( map, vec2( gl_PointCoord.x, 1.0 - gl_PointCoord.y ) );
		#ifdef USE_SRGB_WORKING_SPACE
			texel = sRGBTransferOETF( texel ); // mixed as sRGB values, as X3D browsers do
		#endif
		#if POINT_COLOR_MODE == 0
			// POINT_COLOR: RGB from the point, alpha from the texture.
			vec4 diffuseColor = vec4( pointColor.rgb, pointColor.a * texel.a );
		#elif POINT_COLOR_MODE == 1
			// TEXTURE_COLOR: the texture alone; the material's opacity still applies.
			vec4 diffuseColor = vec4( texel.rgb, texel.a * opacity );
		#elif POINT_COLOR_MODE == 2
			// TEXTURE_AND_POINT_COLOR: modulate, as final X3D 4 and the thesis do.
			vec4 diffuseColor = pointColor * texel;
		#else
			// TEXTURE_AND_POINT_COLOR with the draft's additive rule.
			vec4 diffuseColor = vec4( min( pointColor.rgb + texel.rgb, 1.0 ), pointColor.a * texel.a );
		#endif
	#else
		vec4 diffuseColor = pointColor;
	#endif

	#include <alphatest_fragment>

	#if defined( USE_SPHERE_LIGHTING )
		// The thesis's normal: each splat is a hemisphere facing the viewer. Inside the
		// disc it has unit length; outside (square corners) it lies in the screen plane
		// and needs normalizing, its length being > 1, never 0.
		vec3 normal = vec3( disc, discHeight );
		#ifndef USE_ROUND_POINTS
			normal = normalize( normal );
		#endif
		vec3 diffuseLight, specularLight;
		pointLighting( normal, vViewDirection, vViewPosition, diffuseLight, specularLight );
		vec3 outgoingLight = specularLight + diffuseColor.rgb * diffuseLight;
	#elif defined( USE_NORMAL_LIGHTING )
		vec3 outgoingLight = vSpecularLight + diffuseColor.rgb * vDiffuseLight;
	#else
		vec3 outgoingLight = diffuseColor.rgb;
	#endif

	#ifdef USE_SPHERE_DEPTH
		// The depth of the sphere's front surface under this fragment. Writing
		// gl_FragDepth turns off early depth testing for the whole draw.
		vec4 sphereClip = projectionMatrix * vec4( vViewPosition + vSplatRadius * vec3( disc, discHeight ), 1.0 );
		#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
			gl_FragDepth = isOrthographic ? 0.5 * sphereClip.z / sphereClip.w + 0.5 : log2( 1.0 + sphereClip.w ) * logDepthBufFC * 0.5;
		#elif defined( USE_REVERSED_DEPTH_BUFFER )
			gl_FragDepth = sphereClip.z / sphereClip.w;
		#else
			gl_FragDepth = 0.5 * sphereClip.z / sphereClip.w + 0.5;
		#endif
	#else
		#include <logdepthbuf_fragment>
	#endif

	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#if defined( OUTPUT_IS_WORKING_SPACE )
		// sRGB working space on an sRGB canvas: already display values.
	#elif defined( USE_SRGB_WORKING_SPACE )
		gl_FragColor = linearToOutputTexel( sRGBTransferEOTF( gl_FragColor ) );
	#else
		#include <colorspace_fragment>
	#endif
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	${picking.fragmentMain}

}
`;
