// Eye-dome lighting (Boucheny, "Interactive scientific visualization of large
// datasets", 2009; the form CloudCompare and Potree use): each pixel is darkened
// by how much nearer its neighbours at `radius` pixels are, in log2 of eye
// depth, so shape shows without normals or lights. Depth is the scene's one
// depth buffer (points and meshes together): a pixel whose neighbours lie behind
// it is never darkened, so a nearer mesh stays as it was drawn. A background
// pixel next to geometry is darkened fully: the silhouette line.

export const vertexShader = /* glsl */ `
varying vec2 vUv;
void main() {
	vUv = uv;
	gl_Position = vec4( position.xy, 0.0, 1.0 );
}
`;

export const fragmentShader = /* glsl */ `
uniform sampler2D tColor;
uniform sampler2D tDepth;
uniform vec2 texelSize;
uniform float radius;
uniform float strength;
uniform float cameraNear;
uniform float cameraFar;
varying vec2 vUv;

#include <packing>

// Eye depth (> 0) at uv; 0 for the background (the cleared depth).
float eyeDepth( vec2 uv ) {
	float depth = texture2D( tDepth, uv ).x;
	#ifdef USE_REVERSED_DEPTH_BUFFER
		if ( depth <= 0.0 ) return 0.0;
	#else
		if ( depth >= 1.0 ) return 0.0;
	#endif
	#if defined( USE_LOGARITHMIC_DEPTH_BUFFER ) && ! defined( EDL_ORTHOGRAPHIC )
		// logdepthbuf_fragment: depth = log2( 1 + w ) / log2( far + 1 ).
		return exp2( depth * log2( cameraFar + 1.0 ) ) - 1.0;
	#elif defined( EDL_ORTHOGRAPHIC )
		return - orthographicDepthToViewZ( depth, cameraNear, cameraFar );
	#else
		return - perspectiveDepthToViewZ( depth, cameraNear, cameraFar );
	#endif
}

// EDL_NEIGHBOURS 4: the axes; 8: the axes and the diagonals.
#if EDL_NEIGHBOURS == 4
	const vec2 NEIGHBOURS[ 4 ] = vec2[ 4 ]( vec2( 1.0, 0.0 ), vec2( 0.0, 1.0 ), vec2( - 1.0, 0.0 ), vec2( 0.0, - 1.0 ) );
#else
	const vec2 NEIGHBOURS[ 8 ] = vec2[ 8 ](
		vec2( 1.0, 0.0 ), vec2( 0.70710678, 0.70710678 ), vec2( 0.0, 1.0 ), vec2( - 0.70710678, 0.70710678 ),
		vec2( - 1.0, 0.0 ), vec2( - 0.70710678, - 0.70710678 ), vec2( 0.0, - 1.0 ), vec2( 0.70710678, - 0.70710678 )
	);
#endif

void main() {
	vec4 color = texture2D( tColor, vUv );
	float depth = eyeDepth( vUv );
	float response = 0.0;
	for ( int i = 0; i < EDL_NEIGHBOURS; i ++ ) {
		float neighbour = eyeDepth( vUv + NEIGHBOURS[ i ] * radius * texelSize );
		if ( neighbour == 0.0 ) continue;
		// Only nearer neighbours darken (log2 d − log2 n = log2( d / n ) > 0); a background
		// pixel beside geometry goes dark.
		response += depth > 0.0 ? max( 0.0, log2( depth / neighbour ) ) : 100.0;
	}
	float shade = exp( - response / float( EDL_NEIGHBOURS ) * 300.0 * strength );
	gl_FragColor = vec4( color.rgb * shade, color.a );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}
`;
