// The Text component's node types.
import Text from './Text.js';
import FontStyle from './FontStyle.js';

export { Text, FontStyle };
export const textNodes = [Text, FontStyle];
