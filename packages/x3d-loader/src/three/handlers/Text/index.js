// Text component: Text, and FontStyle (read by Text).
import FontStyleType from '../../../core/nodes/Text/FontStyle.js';
import TextHandler from './Text.js';

export const textHandlers = [TextHandler, { type: FontStyleType }];
