// LOD (Navigation component): Shows one of its children by the viewer's distance to `center` (X3D 3's `level` is an alias of `children`).
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('LOD', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		...groupingFields,
		center: ['SFVec3f', [0, 0, 0]],
		forceTransitions: ['SFBool', false],
		range: ['MFFloat'],
	},
	aliases: { level: 'children' },
});
