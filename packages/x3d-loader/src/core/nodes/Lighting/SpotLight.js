// SpotLight (Lighting component): Light from a point in a cone. Defaults are
// X3D 4.0's (beamWidth π/4, cutOffAngle π/2); X3D 3 had π/2 and π/4.
import { defineNode } from '../../node.js';
import { lightFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('SpotLight', {
	component: 'Lighting',
	containerField: 'children',
	fields: {
		...lightFields,
		attenuation: ['SFVec3f', [1, 0, 0]],
		beamWidth: ['SFFloat', Math.PI / 4, '(0,π/2]'],
		cutOffAngle: ['SFFloat', Math.PI / 2],
		direction: ['SFVec3f', [0, 0, -1]],
		location: ['SFVec3f', [0, 0, 0]],
		radius: ['SFFloat', 100],
		global: ['SFBool', true],
	},
});
