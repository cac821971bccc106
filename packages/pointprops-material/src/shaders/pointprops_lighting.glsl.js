// X3D's lighting equation (ISO/IEC 19775-1, 17.2.2.4) for three.js's directional,
// point and spot lights, split so that a splat's colour is
//   specularLight + surface * diffuseLight, where
//   diffuseLight  = ambientLightColor * ambientIntensity + sum_i light_i * max( N.L_i, 0 )
//   specularLight = emissive + sum_i light_i * specular * max( N.H_i, 0 )^( shininess * 128 )
// light_i is three's colour * intensity, times three's distance and cone falloff for
// point and spot lights (X3D's own attenuation and beamWidth have no three.js
// uniforms). Directions are in eye space, towards the light. X3D's per-light
// ambientIntensity has no uniform either: ambientLightColor (the scene's
// AmbientLights) stands for the sum of ambientIntensity_i * colour_i.
export default /* glsl */ `
uniform vec3 emissive;
uniform vec3 specular;
uniform float shininess;
uniform float ambientIntensity;
uniform vec3 ambientLightColor;

#if NUM_DIR_LIGHTS > 0
	struct DirectionalLight {
		vec3 direction;
		vec3 color;
	};
	uniform DirectionalLight directionalLights[ NUM_DIR_LIGHTS ];
#endif

#if NUM_POINT_LIGHTS > 0
	struct PointLight {
		vec3 position;
		vec3 color;
		float distance;
		float decay;
	};
	uniform PointLight pointLights[ NUM_POINT_LIGHTS ];
#endif

#if NUM_SPOT_LIGHTS > 0
	struct SpotLight {
		vec3 position;
		vec3 direction;
		vec3 color;
		float distance;
		float decay;
		float coneCos;
		float penumbraCos;
	};
	uniform SpotLight spotLights[ NUM_SPOT_LIGHTS ];
#endif

#if NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0
	// three.js's getDistanceAttenuation (lights_pars_begin).
	// Decay 0 is no falloff (pow( 0, 0 ) is undefined).
	float distanceFalloff( float lightDistance, float cutoffDistance, float decayExponent ) {
		float falloff = 1.0 / max( decayExponent > 0.0 ? pow( lightDistance, decayExponent ) : 1.0, 0.01 );
		if ( cutoffDistance > 0.0 ) {
			float fade = clamp( 1.0 - pow( lightDistance / cutoffDistance, 4.0 ), 0.0, 1.0 );
			falloff *= fade * fade;
		}
		return falloff;
	}

	// three.js's smoothstep cone; a step for penumbra 0, where smoothstep's edges meet.
	float coneFalloff( float coneCos, float penumbraCos, float angleCos ) {
		return penumbraCos > coneCos ? smoothstep( coneCos, penumbraCos, angleCos ) : step( coneCos, angleCos );
	}

	// Unit vector towards a light at lightPosition; +z when the light sits on the point.
	vec3 directionTo( vec3 lightPosition, vec3 viewPosition, out float lightDistance ) {
		vec3 toLight = lightPosition - viewPosition;
		lightDistance = length( toLight );
		return lightDistance > 0.0 ? toLight / lightDistance : vec3( 0.0, 0.0, 1.0 );
	}
#endif

// max( N.H, 0 )^( shininess * 128 ); pow( 0, 0 ) is undefined in GLSL, so shininess 0
// gives 1, and L = -V (no half vector) gives 0.
float specularFactor( vec3 N, vec3 L, vec3 V ) {
	vec3 halfSum = L + V;
	float halfLength2 = dot( halfSum, halfSum );
	if ( halfLength2 < 1e-12 ) return 0.0;
	float NdotH = max( dot( N, halfSum ) * inversesqrt( halfLength2 ), 0.0 );
	if ( shininess <= 0.0 ) return 1.0;
	return NdotH > 0.0 ? pow( NdotH, shininess * 128.0 ) : 0.0;
}

void addLight( vec3 N, vec3 V, vec3 L, vec3 lightColor, bool hasSpecular, inout vec3 diffuseLight, inout vec3 specularLight ) {
	diffuseLight += lightColor * max( dot( N, L ), 0.0 );
	if ( hasSpecular ) specularLight += lightColor * specular * specularFactor( N, L, V );
}

// N: unit normal; V: unit vector towards the eye; viewPosition: the point, eye space.
// Light colours are in three.js's units, where a Lambert surface shows albedo·E/π
// (a three.js light of intensity π is X3D's intensity 1): the sums are divided by
// π, so points match the meshes the same lights light beside them.
void pointLighting( vec3 N, vec3 V, vec3 viewPosition, out vec3 diffuseLight, out vec3 specularLight ) {
	diffuseLight = ambientLightColor * ambientIntensity;
	specularLight = vec3( 0.0 );
	// X3D's default specularColor is black: skip the pow() then (a uniform, so coherent).
	bool hasSpecular = any( greaterThan( specular, vec3( 0.0 ) ) );
	#if NUM_DIR_LIGHTS > 0
		for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
			addLight( N, V, directionalLights[ i ].direction, directionalLights[ i ].color, hasSpecular, diffuseLight, specularLight );
		}
	#endif
	#if NUM_POINT_LIGHTS > 0
		for ( int i = 0; i < NUM_POINT_LIGHTS; i ++ ) {
			float lightDistance;
			vec3 L = directionTo( pointLights[ i ].position, viewPosition, lightDistance );
			vec3 lightColor = pointLights[ i ].color * distanceFalloff( lightDistance, pointLights[ i ].distance, pointLights[ i ].decay );
			addLight( N, V, L, lightColor, hasSpecular, diffuseLight, specularLight );
		}
	#endif
	#if NUM_SPOT_LIGHTS > 0
		for ( int i = 0; i < NUM_SPOT_LIGHTS; i ++ ) {
			float lightDistance;
			vec3 L = directionTo( spotLights[ i ].position, viewPosition, lightDistance );
			float cone = coneFalloff( spotLights[ i ].coneCos, spotLights[ i ].penumbraCos, dot( L, spotLights[ i ].direction ) );
			vec3 lightColor = spotLights[ i ].color * cone * distanceFalloff( lightDistance, spotLights[ i ].distance, spotLights[ i ].decay );
			addLight( N, V, L, lightColor, hasSpecular, diffuseLight, specularLight );
		}
	#endif
	// 1/π as a literal: this chunk comes before three.js's <common> (RECIPROCAL_PI).
	diffuseLight *= 0.3183098861837907;
	specularLight = emissive + specularLight * 0.3183098861837907;
}
`;
