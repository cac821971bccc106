// Shape component. The material nodes make the three.js material of the parts
// they appear with (their `material` hooks; ../../materials.js dispatches) and
// say where their animated fields go (`targets`); Appearance and the properties
// nodes are read by the Shape and build nothing themselves.
import { Appearance, FillProperties, LineProperties } from '../../../core/nodes/Shape/index.js';
import ShapeHandler from './Shape.js';
import MaterialHandler from './Material.js';
import UnlitMaterialHandler from './UnlitMaterial.js';
import PhysicalMaterialHandler from './PhysicalMaterial.js';
import TwoSidedMaterialHandler from './TwoSidedMaterial.js';
import PointPropertiesHandler from './PointProperties.js';

export const shapeHandlers = [
	ShapeHandler,
	{ type: Appearance },
	MaterialHandler,
	UnlitMaterialHandler,
	PhysicalMaterialHandler,
	TwoSidedMaterialHandler,
	PointPropertiesHandler,
	{ type: LineProperties },
	{ type: FillProperties },
];
