// three.js's clipping planes tested once per point, in the vertex stage: a
// point is kept or dropped whole (three's fragment test would give the same
// answer for every fragment of a splat, since vClipPosition is the centre's),
// and dropped points cost no fragments. three.js replaces NUM_CLIPPING_PLANES and
// UNION_CLIPPING_PLANES in both stages and uploads `clippingPlanes` (eye space,
// transformed in float64 on the CPU) to both; the rule is clipping_planes_fragment's:
// the first UNION_CLIPPING_PLANES planes each clip their negative side, the rest
// (material.clipIntersection) clip only what lies on the negative side of all.

export const vertexPars = /* glsl */ `
#if NUM_CLIPPING_PLANES > 0
	uniform vec4 clippingPlanes[ NUM_CLIPPING_PLANES ];

	bool isClippedPoint( vec3 clipPosition ) {
		for ( int i = 0; i < UNION_CLIPPING_PLANES; i ++ ) {
			if ( dot( clipPosition, clippingPlanes[ i ].xyz ) > clippingPlanes[ i ].w ) return true;
		}
		#if UNION_CLIPPING_PLANES < NUM_CLIPPING_PLANES
			bool clipped = true;
			for ( int i = UNION_CLIPPING_PLANES; i < NUM_CLIPPING_PLANES; i ++ ) {
				clipped = clipped && dot( clipPosition, clippingPlanes[ i ].xyz ) > clippingPlanes[ i ].w;
			}
			if ( clipped ) return true;
		#endif
		return false;
	}
#endif
`;

// After project_vertex: clipped points leave the clip volume.
export const vertexMain = /* glsl */ `
#if NUM_CLIPPING_PLANES > 0
	if ( isClippedPoint( - mvPosition.xyz ) ) {
		gl_Position = vec4( 2.0, 2.0, 2.0, 1.0 );
		gl_PointSize = devicePointSizeRange.x;
		return;
	}
#endif
`;
