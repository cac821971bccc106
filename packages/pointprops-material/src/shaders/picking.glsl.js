// The id pass of GPU picking (picking/PointPicker.js): with POINT_PICKING the
// material writes, instead of a colour, ( object number, vertex index / 65536,
// vertex index % 65536, eye depth ) into a float target: every value an exact
// float32 integer (up to 2^24 objects and 2^32 points per object). Everything
// else — size, shape, clipping, hidden classes, alpha test, sphere depth — is
// the material's own, so exactly the fragments drawn on screen are picked.

export const vertexPars = /* glsl */ `
#ifdef POINT_PICKING
	uniform float pickObjectId;
	flat varying vec4 vPickId;
#endif
`;

export const vertexMain = /* glsl */ `
#ifdef POINT_PICKING
	vPickId = vec4( pickObjectId, float( gl_VertexID / 65536 ), float( gl_VertexID - ( gl_VertexID / 65536 ) * 65536 ), - mvPosition.z );
#endif
`;

export const fragmentPars = /* glsl */ `
#ifdef POINT_PICKING
	flat varying vec4 vPickId;
#endif
`;

// Last: replaces the colour.
export const fragmentMain = /* glsl */ `
#ifdef POINT_PICKING
	gl_FragColor = vPickId;
#endif
`;
