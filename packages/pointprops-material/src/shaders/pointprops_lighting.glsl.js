// X3D's lighting equation (ISO/IEC 19775-1, 17.2.2.4) for three.js's directional
// lights, split so that a splat's colour is  specularLight + surface * diffuseLight:
//   diffuseLight  = ambientLightColor * ambientIntensity + sum_i colour_i * max( N.L_i, 0 )
//   specularLight = emissive + sum_i colour_i * specular * max( N.H_i, 0 )^( shininess * 128 )
// three.js puts colour * intensity in directionalLights[ i ].color and the light
// direction (towards the light, eye space) in .direction. X3D's per-light
// ambientIntensity has no three.js uniform: ambientLightColor (the scene's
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

void directionalLighting( vec3 N, vec3 V, out vec3 diffuseLight, out vec3 specularLight ) {
	diffuseLight = ambientLightColor * ambientIntensity;
	specularLight = emissive;
	// X3D's default specularColor is black: skip the pow() then (a uniform, so coherent).
	bool hasSpecular = any( greaterThan( specular, vec3( 0.0 ) ) );
	#if NUM_DIR_LIGHTS > 0
		for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
			vec3 L = directionalLights[ i ].direction;
			vec3 lightColor = directionalLights[ i ].color;
			diffuseLight += lightColor * max( dot( N, L ), 0.0 );
			if ( hasSpecular ) specularLight += lightColor * specular * specularFactor( N, L, V );
		}
	#endif
}
`;
