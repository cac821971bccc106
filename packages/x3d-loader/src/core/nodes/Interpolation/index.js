// The Interpolation component's node types.
import PositionInterpolator from './PositionInterpolator.js';
import PositionInterpolator2D from './PositionInterpolator2D.js';
import OrientationInterpolator from './OrientationInterpolator.js';
import ScalarInterpolator from './ScalarInterpolator.js';
import ColorInterpolator from './ColorInterpolator.js';
import CoordinateInterpolator from './CoordinateInterpolator.js';
import NormalInterpolator from './NormalInterpolator.js';

export {
	PositionInterpolator,
	PositionInterpolator2D,
	OrientationInterpolator,
	ScalarInterpolator,
	ColorInterpolator,
	CoordinateInterpolator,
	NormalInterpolator,
};
export const interpolationNodes = [
	PositionInterpolator,
	PositionInterpolator2D,
	OrientationInterpolator,
	ScalarInterpolator,
	ColorInterpolator,
	CoordinateInterpolator,
	NormalInterpolator,
];
