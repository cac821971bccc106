// The Networking component's node types.
import Inline from './Inline.js';
import Anchor from './Anchor.js';

export { Inline, Anchor };
export const networkingNodes = [Inline, Anchor];
