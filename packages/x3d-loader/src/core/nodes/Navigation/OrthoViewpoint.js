// OrthoViewpoint (Navigation component): An orthographic camera; fieldOfView is minX minY maxX maxY.
import { defineNode } from '../../node.js';
import { viewpointAliases, viewpointFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('OrthoViewpoint', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		...viewpointFields,
		fieldOfView: ['MFFloat', [-1, -1, 1, 1]],
	},
	aliases: viewpointAliases,
});
