// Shape component. Appearance, the materials and the properties nodes are read
// by the Shape (see ../../materials.js); they build nothing themselves.
import {
	Appearance,
	FillProperties,
	LineProperties,
	Material,
	PhysicalMaterial,
	PointProperties,
	TwoSidedMaterial,
	UnlitMaterial,
} from '../../../core/nodes/Shape/index.js';
import ShapeHandler from './Shape.js';

export const shapeHandlers = [
	ShapeHandler,
	{ type: Appearance },
	{ type: Material },
	{ type: UnlitMaterial },
	{ type: PhysicalMaterial },
	{ type: TwoSidedMaterial },
	{ type: PointProperties },
	{ type: LineProperties },
	{ type: FillProperties },
];
