// Switch (Grouping component): Shows at most one child, whichChoice (X3D 3 called the children "choice").
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Switch', {
	component: 'Grouping',
	containerField: 'children',
	fields: {
		...groupingFields,
		whichChoice: ['SFInt32', -1],
	},
	aliases: { choice: 'children' },
});
