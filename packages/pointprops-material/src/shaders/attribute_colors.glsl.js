// Attribute colours (attribute-colors.js): computed once per point in the vertex
// stage (a point's colour is constant across its splat) and handed to the
// fragment stage, which blends them with the point colour. Palette and gradients
// are sRGB, decoded here with the material's sRGB decode.
//
// One of CLASSIFICATION_COLOR, INTENSITY_COLOR, ELEVATION_COLOR, SCALAR_COLOR with
// USE_ATTRIBUTE_COLOR; CLASSIFICATION_ATTRIBUTE / SCALAR_ATTRIBUTE are the
// BufferAttributes' names (the identifiers the shader declares).

export const vertexPars = /* glsl */ `
#if defined( CLASSIFICATION_ATTRIBUTE )
	attribute float CLASSIFICATION_ATTRIBUTE;
	uniform sampler2D classificationPalette;
#endif

#if defined( SCALAR_ATTRIBUTE ) && ! defined( SCALAR_IS_CLASSIFICATION )
	attribute float SCALAR_ATTRIBUTE;
#endif

#ifdef USE_ATTRIBUTE_COLOR
	flat varying vec3 vAttributeColor;
#endif

#if defined( GRADIENT_STOPS )
	uniform vec2 scalarRange; // ( min, 1 / ( max - min ) )
	uniform float scalarGamma;
	uniform vec3 gradientColors[ GRADIENT_STOPS ];
	uniform float gradientPositions[ GRADIENT_STOPS ];

	// Piecewise linear in sRGB between the stops (matplotlib's rule); constant
	// outside them. Even stops are looked up directly, others searched.
	vec3 gradientColor( float t ) {
		#if GRADIENT_STOPS == 1
			return gradientColors[ 0 ];
		#elif defined( GRADIENT_EVEN )
			float first = gradientPositions[ 0 ];
			float last = gradientPositions[ GRADIENT_STOPS - 1 ];
			float x = clamp( ( t - first ) / ( last - first ), 0.0, 1.0 ) * float( GRADIENT_STOPS - 1 );
			int i = min( int( x ), GRADIENT_STOPS - 2 );
			return mix( gradientColors[ i ], gradientColors[ i + 1 ], x - float( i ) );
		#else
			vec3 color = gradientColors[ 0 ];
			for ( int i = 1; i < GRADIENT_STOPS; i ++ ) {
				float a = gradientPositions[ i - 1 ];
				float b = gradientPositions[ i ];
				if ( t > a ) color = mix( gradientColors[ i - 1 ], gradientColors[ i ], clamp( ( t - a ) / max( b - a, 1e-30 ), 0.0, 1.0 ) );
			}
			return color;
		#endif
	}
#endif

#ifdef ELEVATION_COLOR
	uniform vec3 elevationAxisView; // the world elevation axis in eye space
	uniform float elevationOffset; // axis · camera position − min, in float64 on the CPU
#endif
`;

// After project_vertex: mvPosition is known. Hidden classes leave the clip volume.
export const vertexMain = /* glsl */ `
#if defined( CLASSIFICATION_ATTRIBUTE )
	vec4 classEntry = texelFetch( classificationPalette, ivec2( clamp( int( CLASSIFICATION_ATTRIBUTE + 0.5 ), 0, 255 ), 0 ), 0 );
	#ifdef USE_CLASS_FILTER
		if ( classEntry.a < 0.5 ) {
			gl_Position = vec4( 2.0, 2.0, 2.0, 1.0 );
			gl_PointSize = devicePointSizeRange.x;
			return;
		}
	#endif
#endif

#if defined( CLASSIFICATION_COLOR )
	vAttributeColor = x3dSRGBToLinear( classEntry.rgb );
#elif defined( GRADIENT_STOPS )
	#ifdef ELEVATION_COLOR
		float scalarValue = dot( elevationAxisView, mvPosition.xyz ) + elevationOffset;
	#else
		float scalarValue = SCALAR_ATTRIBUTE;
	#endif
	float rampT = clamp( ( scalarValue - scalarRange.x ) * scalarRange.y, 0.0, 1.0 );
	if ( scalarGamma != 1.0 ) rampT = pow( rampT, scalarGamma );
	vAttributeColor = x3dSRGBToLinear( gradientColor( rampT ) );
#endif
`;

export const fragmentPars = /* glsl */ `
#ifdef USE_ATTRIBUTE_COLOR
	flat varying vec3 vAttributeColor;
	uniform float attributeColorWeight;
#endif
`;

// After the point colour is known: the blend with the RGB colour (linear).
export const fragmentMain = /* glsl */ `
#ifdef USE_ATTRIBUTE_COLOR
	pointColor.rgb = mix( pointColor.rgb, vAttributeColor, attributeColorWeight );
#endif
`;
