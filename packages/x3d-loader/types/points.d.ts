import type { NodeHandler } from './index.js';
import { X3DLoaderBase } from './index.js';

export { X3DLoaderBase } from './index.js';

/** The handlers point-cloud scenes need: grouping, Inline, Shape, PointSet, BinaryGeometry, Viewpoints, lights. */
export const pointHandlers: NodeHandler[];

/** A loader for point-cloud scenes only; other nodes are named in warnings and skipped. */
export class X3DPointsLoader extends X3DLoaderBase {}
