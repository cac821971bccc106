// Vertex-stage code of densitySize (density-size.js, density-tree.js): the
// spacing of the finest level drawn at the point, projected to pixels.
import { DENSITY_TREE_MAX_DEPTH } from '../density-tree.js';

export const vertexPars = /* glsl */ `
#ifdef USE_DENSITY_SIZE
	uniform highp usampler2D densityTree;
	uniform mat4 densityCubeFromView;
	uniform float densitySizeScale;
	uniform float densitySizeMax;
	uniform float densityGrowthScale;
	#ifndef USE_SPHERE_DEPTH
		uniform float viewportHeight;
	#endif

	uvec4 densityTreeEntry( uint index ) {
		uint width = uint( textureSize( densityTree, 0 ).x );
		return texelFetch( densityTree, ivec2( index % width, index / width ), 0 );
	}

	// Walks the drawn nodes from the root down the octants that hold the point: its entry.
	uvec4 drawnEntry( vec3 viewPosition ) {
		vec3 t = clamp( ( densityCubeFromView * vec4( viewPosition, 1.0 ) ).xyz, 0.0, 0.9999999 );
		uvec4 entry = densityTreeEntry( 0u );
		for ( int depth = 0; depth < ${DENSITY_TREE_MAX_DEPTH}; depth ++ ) {
			if ( entry.x == 0u ) break;
			t *= 2.0;
			vec3 upper = step( 1.0, t );
			t -= upper;
			uint bit = 1u << ( uint( upper.x ) * 4u + uint( upper.y ) * 2u + uint( upper.z ) );
			if ( ( entry.x & bit ) == 0u ) break;
			// The child's index: the first child's plus the children of lower octants (a popcount).
			uint below = entry.x & ( bit - 1u );
			below = below - ( ( below >> 1u ) & 0x55u );
			below = ( below & 0x33u ) + ( ( below >> 2u ) & 0x33u );
			below = ( below + ( below >> 4u ) ) & 0x0fu;
			entry = densityTreeEntry( entry.y + below );
		}
		return entry;
	}

	// densitySizeScale spacings (B) at this point's depth, in device pixels (clipW is 1 for
	// orthographic cameras), at most densitySizeMax CSS pixels and, where the tree gives a growth
	// g (A, > 0), at most 1 + densityGrowthScale · (g − 1) times PointProperties' size.
	float densityPointSize( vec3 viewPosition, float clipW, float pointSize ) {
		uvec4 entry = drawnEntry( viewPosition );
		float size = densitySizeScale * uintBitsToFloat( entry.z ) * projectionMatrix[ 1 ][ 1 ] * 0.5 * viewportHeight / clipW;
		float growth = uintBitsToFloat( entry.w );
		if ( growth > 0.0 ) size = min( size, ( 1.0 + densityGrowthScale * ( growth - 1.0 ) ) * pointSize );
		return min( size, densitySizeMax * pixelRatio );
	}
#endif
`;

// After PointProperties' gl_PointSize: never smaller than it, large enough to close the drawn level's gaps.
export const vertexMain = /* glsl */ `
#ifdef USE_DENSITY_SIZE
	gl_PointSize = min( max( gl_PointSize, densityPointSize( mvPosition.xyz, gl_Position.w, gl_PointSize ) ), devicePointSizeRange.y );
#endif
`;
