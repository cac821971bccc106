// The X3DOM component's node types.
import BinaryGeometry from './BinaryGeometry.js';

export { BinaryGeometry };
export const x3domNodes = [BinaryGeometry];
