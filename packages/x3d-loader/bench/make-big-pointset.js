// Writes the benchmark scene: one PointSet of N points (Coordinate + Color as
// MF attributes), about 45 bytes per point. Deterministic (a fixed LCG).

/** @returns {string} the X3D text */
export function bigPointSetX3D(points = 1_000_000) {
	let seed = 12345;
	const random = () => (seed = (seed * 1103515245 + 12345) >>> 0) / 4294967296;
	const coords = new Array(points);
	const colors = new Array(points);
	for (let i = 0; i < points; i++) {
		const x = (random() * 2000 - 1000).toFixed(3);
		const y = (random() * 2000 - 1000).toFixed(3);
		const z = (random() * 200 - 100).toFixed(3);
		coords[i] = `${x} ${y} ${z}`;
		colors[i] = `${random().toFixed(3)} ${random().toFixed(3)} ${random().toFixed(3)}`;
	}
	return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="4.0">
<Scene>
<Viewpoint position="0 0 3000"/>
<Shape>
<Appearance><Material emissiveColor="1 1 1"/><PointProperties pointSizeScaleFactor="2" pointSizeMaxValue="2"/></Appearance>
<PointSet>
<Coordinate point="${coords.join(', ')}"/>
<Color color="${colors.join(', ')}"/>
</PointSet>
</Shape>
</Scene>
</X3D>
`;
}
