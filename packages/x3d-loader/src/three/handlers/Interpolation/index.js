// Interpolation component: interpolators give key frames (`keyframes(node,
// context)`) that the ROUTE pass (../../animation/routes.js) turns into tracks.
import ColorInterpolatorHandler from './ColorInterpolator.js';
import CoordinateInterpolatorHandler from './CoordinateInterpolator.js';
import NormalInterpolatorHandler from './NormalInterpolator.js';
import OrientationInterpolatorHandler from './OrientationInterpolator.js';
import PositionInterpolator2DHandler from './PositionInterpolator2D.js';
import PositionInterpolatorHandler from './PositionInterpolator.js';
import ScalarInterpolatorHandler from './ScalarInterpolator.js';

export const interpolatorHandlers = [
	PositionInterpolatorHandler,
	PositionInterpolator2DHandler,
	OrientationInterpolatorHandler,
	ScalarInterpolatorHandler,
	ColorInterpolatorHandler,
	CoordinateInterpolatorHandler,
	NormalInterpolatorHandler,
];
