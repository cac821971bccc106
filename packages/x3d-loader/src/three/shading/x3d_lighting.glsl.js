// X3D's lighting equation (19775-1, 17.2.2.4) for Material, as X_ITE computes it:
//   I = emissive + Σ_i on_i · attenuation_i · spot_i · colour_i ·
//       ( ambientIntensity_i · ambientIntensity_m · diffuse
//       + intensity_i · ( diffuse · max( N·L, 0 ) + specular · max( N·H, 0 )^( shininess·128 ) ) )
// with no Blinn-Phong normalisation; attenuation 1 / max( a + b·d + c·d², 1 ) for
// d ≤ radius and 0 beyond (d measured in the light's coordinates); the spot
// factor linear in the angle, 1 inside beamWidth, 0 from cutOffAngle on. Colours
// are in the material's working space (sRGB or linear, see ./color-model.js).
// The emissive term is three.js's totalEmissiveRadiance, added by the material.
export const X3D_MAX_LIGHTS = 8;

export const lightingPars = /* glsl */ `
#define X3D_MAX_LIGHTS ${X3D_MAX_LIGHTS}
struct X3DLight {
	vec3 color; // colour · intensity
	vec3 ambient; // colour · ambientIntensity
	vec3 position; // eye space (point, spot)
	vec3 direction; // eye space, unit, the way the light travels (directional, spot)
	vec3 attenuation;
	mat3 toLocal; // eye-space vectors into the light's coordinates, for d and radius
	float radius;
	float beamWidth;
	float cutOffAngle;
	int type; // 0 directional, 1 point, 2 spot
};
uniform X3DLight x3dLights[ X3D_MAX_LIGHTS ];
uniform int x3dLightCount;
uniform float x3dAmbientIntensity;

// max( N·H, 0 )^exponent; pow( 0, 0 ) is undefined in GLSL: exponent 0 gives 1
// (as X_ITE), and L = −V (no half vector) gives 0.
float x3dSpecularFactor( vec3 N, vec3 L, vec3 V, float exponent ) {
	vec3 halfSum = L + V;
	float halfLength2 = dot( halfSum, halfSum );
	if ( halfLength2 < 1e-12 ) return 0.0;
	if ( exponent <= 0.0 ) return 1.0;
	float NdotH = max( dot( N, halfSum ) * inversesqrt( halfLength2 ), 0.0 );
	return NdotH > 0.0 ? pow( NdotH, exponent ) : 0.0;
}

// 1 inside beamWidth, 0 from cutOffAngle on, linear in the angle between.
float x3dSpotFactor( float angle, float beamWidth, float cutOffAngle ) {
	if ( angle >= cutOffAngle ) return 0.0;
	if ( angle <= beamWidth ) return 1.0;
	return ( angle - cutOffAngle ) / ( beamWidth - cutOffAngle );
}

// P: the surface point, eye space; N: unit normal; V: unit vector towards the eye.
vec3 x3dLighting( vec3 P, vec3 N, vec3 V, vec3 diffuse, vec3 specular, float exponent ) {
	vec3 sum = vec3( 0.0 );
	for ( int i = 0; i < X3D_MAX_LIGHTS; i ++ ) {
		if ( i >= x3dLightCount ) break;
		X3DLight light = x3dLights[ i ];
		vec3 L;
		float factor = 1.0;
		if ( light.type == 0 ) {
			L = - light.direction;
		} else {
			vec3 toLight = light.position - P;
			float d = length( light.toLocal * toLight );
			if ( d > light.radius ) continue;
			float eyeDistance = length( toLight );
			L = eyeDistance > 0.0 ? toLight / eyeDistance : N;
			factor = 1.0 / max( dot( light.attenuation, vec3( 1.0, d, d * d ) ), 1.0 );
			if ( light.type == 2 ) {
				float angle = acos( clamp( dot( - L, light.direction ), - 1.0, 1.0 ) );
				factor *= x3dSpotFactor( angle, light.beamWidth, light.cutOffAngle );
			}
		}
		vec3 direct = diffuse * max( dot( N, L ), 0.0 ) + specular * x3dSpecularFactor( N, L, V, exponent );
		sum += factor * ( light.ambient * x3dAmbientIntensity * diffuse + light.color * direct );
	}
	return sum;
}
`;

/** Replaces three.js's Phong accumulation (lights_phong_fragment … lights_fragment_end). */
export const lightingFragment = /* glsl */ `
	// X3D's equation into indirectDiffuse, so three's aomap_fragment scales all of it
	// (X_ITE's occlusion: the lit colour mixed towards lit · occlusion by strength).
	vec3 x3dViewDirection = isOrthographic ? vec3( 0.0, 0.0, 1.0 ) : normalize( vViewPosition );
	reflectedLight.indirectDiffuse = x3dLighting( - vViewPosition, normal, x3dViewDirection, diffuseColor.rgb, specular * specularStrength, shininess );
`;
