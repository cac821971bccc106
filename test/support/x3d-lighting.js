// A float64 reference of X3D's lighting equation for Material (19775-1, 17.2.2.4),
// as X_ITE computes it, for checking rendered pixels. Everything in eye space;
// colours in the working space (sRGB numbers for the 'x3d' colour model, linear
// for 'linear'); returns the working-space colour, unclamped.
//   I = emissive + Σ_i attenuation_i · spot_i · colour_i · ( ambientIntensity_i · ambientIntensity · diffuse
//       + intensity_i · ( diffuse · max(N·L, 0) + specular · max(N·H, 0)^(shininess·128) ) )
// attenuation_i = 1 / max(a + b·d + c·d², 1) for d ≤ radius, else 0 (directional: 1);
// spot_i = 1 for angle ≤ beamWidth, 0 for angle ≥ cutOffAngle, linear in the angle between.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const length = (a) => Math.sqrt(dot(a, a));
const normalize = (a) => scale(a, 1 / length(a));

/** X3D's spot factor (linear in the angle). */
export function spotFactor(angle, beamWidth, cutOffAngle) {
	if (angle >= cutOffAngle) return 0;
	if (angle <= beamWidth) return 1;
	return (angle - cutOffAngle) / (beamWidth - cutOffAngle);
}

/**
 * @param {{ P: number[], N: number[], V: number[] }} surface  point, unit normal, unit vector to the eye
 * @param {{ diffuse: number[], specular: number[], emissive: number[], shininess: number, ambientIntensity: number }} material
 * @param {Array<{ type: 'directional' | 'point' | 'spot', color: number[], intensity: number, ambientIntensity?: number,
 *   position?: number[], direction?: number[], attenuation?: number[], radius?: number, beamWidth?: number, cutOffAngle?: number }>} lights
 */
export function x3dLighting({ P, N, V }, material, lights) {
	const sum = [...material.emissive];
	for (const light of lights) {
		let L;
		let factor = 1;
		if (light.type === 'directional') {
			L = scale(normalize(light.direction), -1);
		} else {
			const toLight = sub(light.position, P);
			const d = length(toLight);
			if (d > light.radius) continue;
			L = normalize(toLight);
			const [a, b, c] = light.attenuation ?? [1, 0, 0];
			factor = 1 / Math.max(a + b * d + c * d * d, 1);
			if (light.type === 'spot') {
				const cos = Math.min(1, Math.max(-1, -dot(L, normalize(light.direction))));
				factor *= spotFactor(Math.acos(cos), light.beamWidth, light.cutOffAngle);
			}
		}
		const H = normalize(add(L, V));
		const exponent = material.shininess * 128;
		const specularFactor = exponent > 0 ? Math.max(dot(N, H), 0) ** exponent : 1;
		const diffuseFactor = Math.max(dot(N, L), 0);
		for (let k = 0; k < 3; k++) {
			const ambient =
				(light.ambientIntensity ?? 0) * material.ambientIntensity * material.diffuse[k];
			const direct =
				light.intensity *
				(material.diffuse[k] * diffuseFactor + material.specular[k] * specularFactor);
			sum[k] += factor * light.color[k] * (ambient + direct);
		}
	}
	return sum;
}

export const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
export const linearToSRGB = (c) => (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055);
/** A working-space colour as the 8-bit sRGB canvas shows it. */
export const toCanvas = (rgb, space) =>
	rgb.map((c) => {
		const clamped = Math.min(1, Math.max(0, c));
		return Math.round(255 * (space === 'linear' ? linearToSRGB(clamped) : clamped));
	});
