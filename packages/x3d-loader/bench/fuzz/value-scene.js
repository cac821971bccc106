// One scene that uses every numeric field the builders read that an attacker
// would aim at (Transform, viewpoints, lights, primitives, geometry,
// interpolators, TimeSensor, Text), each written through \`field(node, name, value)\`,
// so that a test or the fuzz script can replace any one of them.

/** Every (node, field, value) of the scene. */
export function valueSites() {
	const sites = [];
	valueScene((node, field, value) => {
		sites.push({ node, field, value });
		return '';
	});
	return sites;
}

/**
 * The scene with one field's value (or one of its numbers) replaced.
 * @param {{ node: string, field: string }} site
 * @param {(value: string) => string} replace
 */
export function sceneWith(site, replace) {
	return valueScene((node, field, value) =>
		node === site.node && field === site.field
			? `${field}='${replace(value)}'`
			: `${field}='${value}'`,
	);
}

/** @param {(node: string, field: string, value: string) => string} v */
export const valueScene = (v) => `<X3D version='4.0'><Scene>
<NavigationInfo ${v('NavigationInfo', 'avatarSize', '0.25 1.6 0.75')} ${v('NavigationInfo', 'visibilityLimit', '0')}/>
<Viewpoint ${v('Viewpoint', 'position', '0 0 10')} ${v('Viewpoint', 'orientation', '0 1 0 0.3')} ${v('Viewpoint', 'fieldOfView', '0.8')} ${v('Viewpoint', 'centerOfRotation', '0 0 0')} ${v('Viewpoint', 'nearDistance', '-1')} ${v('Viewpoint', 'farDistance', '-1')}/>
<OrthoViewpoint ${v('OrthoViewpoint', 'position', '0 0 10')} ${v('OrthoViewpoint', 'orientation', '0 0 1 0')} ${v('OrthoViewpoint', 'fieldOfView', '-2 -2 2 2')}/>
<DirectionalLight ${v('DirectionalLight', 'direction', '0 -1 0')} ${v('DirectionalLight', 'intensity', '0.8')} ${v('DirectionalLight', 'color', '1 1 1')} ${v('DirectionalLight', 'ambientIntensity', '0.1')}/>
<PointLight ${v('PointLight', 'location', '1 2 3')} ${v('PointLight', 'attenuation', '1 0 0')} ${v('PointLight', 'radius', '100')}/>
<SpotLight ${v('SpotLight', 'location', '1 2 3')} ${v('SpotLight', 'direction', '0 0 -1')} ${v('SpotLight', 'cutOffAngle', '0.7')} ${v('SpotLight', 'beamWidth', '0.5')}/>
<Background ${v('Background', 'skyColor', '0 0 1 1 1 1')} ${v('Background', 'skyAngle', '1.5')}/>
<Fog ${v('Fog', 'visibilityRange', '100')} ${v('Fog', 'color', '1 1 1')}/>
<Transform DEF='T' ${v('Transform', 'translation', '1 2 3')} ${v('Transform', 'rotation', '0 1 0 0.5')} ${v('Transform', 'scale', '1 2 1')} ${v('Transform', 'center', '1 0 0')} ${v('Transform', 'scaleOrientation', '1 0 0 0.3')}>
 <Shape><Appearance><Material ${v('Material', 'diffuseColor', '1 0 0')} ${v('Material', 'transparency', '0.2')} ${v('Material', 'shininess', '0.2')}/><TextureTransform ${v('TextureTransform', 'scale', '2 2')} ${v('TextureTransform', 'rotation', '0.2')}/></Appearance>
  <IndexedFaceSet DEF='F' ${v('IndexedFaceSet', 'creaseAngle', '0.5')} coordIndex='0 1 2 3 -1 0 2 1'><Coordinate DEF='C' ${v('Coordinate', 'point', '0 0 0 1 0 0 1 1 0 0 1 0')}/><TextureCoordinate ${v('TextureCoordinate', 'point', '0 0 1 0 1 1 0 1')}/></IndexedFaceSet></Shape>
 <Shape><Appearance><PointProperties ${v('PointProperties', 'pointSizeScaleFactor', '2')} ${v('PointProperties', 'pointSizeAttenuation', '1 0 0')} ${v('PointProperties', 'pointSizeMinValue', '1')}/></Appearance><PointSet><Coordinate ${v('PointSetCoordinate', 'point', '0 0 0 1 1 1')}/><Color ${v('Color', 'color', '1 0 0 0 1 0')}/></PointSet></Shape>
 <Shape><Box ${v('Box', 'size', '1 2 3')}/></Shape>
 <Shape><Sphere ${v('Sphere', 'radius', '1')}/></Shape>
 <Shape><Cylinder ${v('Cylinder', 'radius', '1')} ${v('Cylinder', 'height', '2')} ${v('Cylinder', 'subdivision', '16')}/></Shape>
 <Shape><Cone ${v('Cone', 'bottomRadius', '1')} ${v('Cone', 'height', '2')}/></Shape>
 <Shape><ElevationGrid ${v('ElevationGrid', 'xDimension', '2')} zDimension='2' ${v('ElevationGrid', 'xSpacing', '1')} ${v('ElevationGrid', 'height', '0 1 2 3')}/></Shape>
 <Shape><Text string='"Ab" "c"' ${v('Text', 'maxExtent', '0')} ${v('Text', 'length', '0 2')}><FontStyle ${v('FontStyle', 'size', '1')} ${v('FontStyle', 'spacing', '1')}/></Text></Shape>
 <Shape><IndexedLineSet coordIndex='0 1 2'><Coordinate ${v('LineCoordinate', 'point', '0 0 0 1 0 0 1 1 0')}/></IndexedLineSet></Shape>
</Transform>
<Transform DEF='M'><Shape><IndexedFaceSet coordIndex='0 1 2'><Coordinate DEF='MC' point='0 0 0 1 0 0 0 1 0'/></IndexedFaceSet></Shape></Transform>
<TimeSensor DEF='Clock' loop='true' ${v('TimeSensor', 'cycleInterval', '2')}/>
<PositionInterpolator DEF='P' ${v('PositionInterpolator', 'key', '0 0.5 1')} ${v('PositionInterpolator', 'keyValue', '0 0 0 1 1 1 2 2 2')}/>
<OrientationInterpolator DEF='O' ${v('OrientationInterpolator', 'key', '0 1')} ${v('OrientationInterpolator', 'keyValue', '0 1 0 0 0 1 0 3')}/>
<PositionInterpolator DEF='S' key='0 1' ${v('ScaleInterpolator', 'keyValue', '1 1 1 2 2 2')}/>
<ScalarInterpolator DEF='A' ${v('ScalarInterpolator', 'key', '0 1')} ${v('ScalarInterpolator', 'keyValue', '0 1')}/>
<ColorInterpolator DEF='K' key='0 1' ${v('ColorInterpolator', 'keyValue', '1 0 0 0 0 1')}/>
<CoordinateInterpolator DEF='CI' ${v('CoordinateInterpolator', 'key', '0 1')} ${v('CoordinateInterpolator', 'keyValue', '0 0 0 1 0 0 0 1 0  0 0 1 1 0 1 0 1 1')}/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='S' toField='set_fraction'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='A' toField='set_fraction'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='K' toField='set_fraction'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='CI' toField='set_fraction'/>
<ROUTE fromNode='P' fromField='value_changed' toNode='T' toField='set_translation'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='T' toField='set_rotation'/>
<ROUTE fromNode='S' fromField='value_changed' toNode='T' toField='set_scale'/>
<ROUTE fromNode='A' fromField='value_changed' toNode='' toField=''/>
<ROUTE fromNode='K' fromField='value_changed' toNode='' toField=''/>
<ROUTE fromNode='CI' fromField='value_changed' toNode='MC' toField='set_point'/>
</Scene></X3D>`;
