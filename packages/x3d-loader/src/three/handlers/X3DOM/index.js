// X3DOM's own nodes: BinaryGeometry.
import BinaryGeometryHandler from './BinaryGeometry.js';

export const x3domHandlers = [BinaryGeometryHandler];
