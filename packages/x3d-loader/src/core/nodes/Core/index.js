// The Core component's node types.
import MetadataBoolean from './MetadataBoolean.js';
import MetadataDouble from './MetadataDouble.js';
import MetadataFloat from './MetadataFloat.js';
import MetadataInteger from './MetadataInteger.js';
import MetadataString from './MetadataString.js';
import MetadataSet from './MetadataSet.js';
import WorldInfo from './WorldInfo.js';

export {
	MetadataBoolean,
	MetadataDouble,
	MetadataFloat,
	MetadataInteger,
	MetadataString,
	MetadataSet,
	WorldInfo,
};
export const coreNodes = [
	MetadataBoolean,
	MetadataDouble,
	MetadataFloat,
	MetadataInteger,
	MetadataString,
	MetadataSet,
	WorldInfo,
];
