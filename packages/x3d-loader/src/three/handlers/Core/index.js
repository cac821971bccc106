// Core component: metadata (kept in userData by the build context) and WorldInfo.
import {
	MetadataBoolean,
	MetadataDouble,
	MetadataFloat,
	MetadataInteger,
	MetadataSet,
	MetadataString,
	WorldInfo,
} from '../../../core/nodes/Core/index.js';

const WorldInfoHandler = {
	type: WorldInfo,
	async build(node, context) {
		context.shared.worldInfo ??= { title: node.fields.title, info: Array.from(node.fields.info) };
		return null;
	},
};

export const coreHandlers = [
	{ type: MetadataBoolean },
	{ type: MetadataDouble },
	{ type: MetadataFloat },
	{ type: MetadataInteger },
	{ type: MetadataString },
	{ type: MetadataSet },
	WorldInfoHandler,
];
