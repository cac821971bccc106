// The X3D scene of one bench condition: the thesis's BinaryGeometry point cloud
// (Listing 3.2), its camera animation (Listing 3.3: a Viewpoint in a Transform
// moved along the bounding box's diagonal by TimeSensor → PositionInterpolator /
// OrientationInterpolator → ROUTE) and one DirectionalLight (Listing 3.1).

/** Listing 3.2's BinaryGeometry box and Listing 3.3's Viewpoint and travel. */
const THESIS = {
	center: [247.080001831, 126.869995117, -19.8899993896],
	size: [563.619995117, 505.299987793, 84.7600021362],
	viewpoint: [387.5, 357.91, 20.45],
	travel: [-352.4, -454.98, -9.74],
	orientation: [0.36959, 0.57356, 0.73105, 2.35696],
	cycleInterval: 10,
};

/**
 * The thesis's camera path moved onto another box: the start and end points at
 * the same fractions of the box (from 75 %, 96 %, 98 % of x, y, z to 12 %, 6 %,
 * 86 %), and the same orientation (looking south-west, 12° down, z up; both
 * surveys are z-up with x east and y north).
 * @param {{ center: number[], size: number[] }} box
 */
export function cameraPath({ center, size }) {
	const fraction = (point) =>
		point.map((value, k) => (value - (THESIS.center[k] - THESIS.size[k] / 2)) / THESIS.size[k]);
	const at = (fractions) => fractions.map((f, k) => center[k] - size[k] / 2 + f * size[k]);
	const start = at(fraction(THESIS.viewpoint));
	const end = at(fraction(THESIS.viewpoint.map((value, k) => value + THESIS.travel[k])));
	return {
		position: start,
		travel: end.map((value, k) => value - start[k]),
		orientation: THESIS.orientation,
		cycleInterval: THESIS.cycleInterval,
	};
}

/**
 * The Viewpoint's Transform translation at animation time `time` (s): what
 * Listing 3.3's looping TimeSensor → PositionInterpolator (key 0 1, keyValue
 * 0 → travel) ROUTE gives. The peers block sets it directly in every engine.
 * @param {ReturnType<typeof cameraPath>} path
 */
export function translationAt({ travel, cycleInterval }, time) {
	const fraction = (((time / cycleInterval) % 1) + 1) % 1;
	return travel.map((value) => value * fraction);
}

/**
 * The thesis's light comes from `-0.5 1 0.5`; seen from this camera that lights
 * the far side of the splats' hemispheres, so the bench's light shines from
 * above and behind the camera instead. The cost per fragment is the same.
 */
export const LIGHT_DIRECTION = [-0.5, -0.5, -1];

const numbers = (values) => values.map((value) => Number(value.toPrecision(9))).join(' ');

/**
 * @param {object} options
 * @param {number} options.count  points
 * @param {{ center: number[], size: number[] }} options.box  BinaryGeometry position and size
 * @param {string} options.coord  URL of the Int16 coordinates (3 a point)
 * @param {string} options.color  URL of the Uint8 colours (3 a point)
 * @param {string | null} options.texture  URL of the sprite, or null
 * @param {number} options.scale  pointSizeScaleFactor and pointSizeMaxValue
 * @param {number[]} [options.attenuation]  PointProperties attenuation (the thesis's 1 0 0.01)
 * @param {ReturnType<typeof cameraPath>} options.path
 * @returns {string} X3D XML
 */
export function benchScene({
	count,
	box,
	coord,
	color,
	texture,
	scale,
	attenuation = [1, 0, 0.01],
	path,
}) {
	const end = numbers(path.travel);
	return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Immersive" version="4.0">
	<head>
		<meta name="title" content="pointprops bench: ${count} points, scale ${scale}, ${texture ? `texture ${texture}` : 'no texture'}"/>
		<meta name="description" content="The animation of Table 3.2's experiment (Listings 3.1-3.3)"/>
	</head>
	<Scene>
		<NavigationInfo headlight="false" type='"NONE"'/>
		<Transform DEF="vp0Trans">
			<Viewpoint DEF="vp0" description="perspective" position="${numbers(path.position)}" orientation="${numbers(path.orientation)}"/>
		</Transform>
		<DirectionalLight DEF="light" direction="${numbers(LIGHT_DIRECTION)}" intensity="1" ambientIntensity="0.5"/>
		<Shape>
			<Appearance>
				<Material diffuseColor="0.8 0.8 0.8" specularColor="0.3 0.3 0.3" shininess="0.2"/>${
					texture ? `\n\t\t\t\t<ImageTexture url='"${texture}"'/>` : ''
				}
				<PointProperties pointSizeScaleFactor="${scale}" pointSizeMinValue="1" pointSizeMaxValue="${scale}" attenuation="${numbers(attenuation)}"/>
			</Appearance>
			<BinaryGeometry DEF="cloud" vertexCount="${count}" primType='"POINTS"' position="${numbers(box.center)}" size="${numbers(box.size)}" coord="${coord}" color="${color}" coordType="Int16" colorType="Uint8"/>
		</Shape>
		<TimeSensor DEF="time" cycleInterval="${path.cycleInterval}" loop="true"/>
		<PositionInterpolator DEF="trans" key="0 1" keyValue="0 0 0 ${end}"/>
		<OrientationInterpolator DEF="rotate" key="0 1" keyValue="0 0 1 0 0 0 1 0"/>
		<ROUTE fromNode="time" fromField="fraction_changed" toNode="trans" toField="set_fraction"/>
		<ROUTE fromNode="trans" fromField="value_changed" toNode="vp0Trans" toField="translation"/>
		<ROUTE fromNode="time" fromField="fraction_changed" toNode="rotate" toField="set_fraction"/>
		<ROUTE fromNode="rotate" fromField="value_changed" toNode="vp0Trans" toField="rotation"/>
	</Scene>
</X3D>
`;
}
