// Viewpoint (Navigation component): A perspective camera; fieldOfView spans the smaller side of the viewport.
import { defineNode } from '../../node.js';
import { viewpointAliases, viewpointFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Viewpoint', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		...viewpointFields,
		fieldOfView: ['SFFloat', Math.PI / 4, '(0,π)'],
	},
	aliases: viewpointAliases,
});
