// The Shape component's node types.
import Shape from './Shape.js';
import Appearance from './Appearance.js';
import Material from './Material.js';
import UnlitMaterial from './UnlitMaterial.js';
import PhysicalMaterial from './PhysicalMaterial.js';
import TwoSidedMaterial from './TwoSidedMaterial.js';
import PointProperties from './PointProperties.js';
import LineProperties from './LineProperties.js';
import FillProperties from './FillProperties.js';

export {
	Shape,
	Appearance,
	Material,
	UnlitMaterial,
	PhysicalMaterial,
	TwoSidedMaterial,
	PointProperties,
	LineProperties,
	FillProperties,
};
export const shapeNodes = [
	Shape,
	Appearance,
	Material,
	UnlitMaterial,
	PhysicalMaterial,
	TwoSidedMaterial,
	PointProperties,
	LineProperties,
	FillProperties,
];
