// The three.js-free core: X3D text (XML and HTML pages) to typed node trees.
import { describe, expect, it } from 'vitest';
import { allNodeTypes, LONG_VALUE_FOR_TESTS, NodeRegistry, parseX3D } from './support/core.js';

const registry = new NodeRegistry(allNodeTypes);
const parse = (text, options = {}) => parseX3D(text, { registry, url: 'test.x3d', ...options });
const children = (doc, i = 0) => doc.scenes[i].root.nodes('children');

describe('parseX3D: XML encoding', () => {
	it('reads the head and types every field by its declaration, defaults included', () => {
		const doc = parse(`<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 4.0//EN" "https://www.web3d.org/specifications/x3d-4.0.dtd">
<X3D profile='Interchange' version='4.0'>
  <head><meta name='title' content='Test'/><component name='Shape' level='4'/></head>
  <Scene>
    <Transform translation='1 2 3' rotation='0 1 0 1.5'>
      <Shape><Appearance><Material diffuseColor='1 0 0' transparency='0.5'/></Appearance><Box size='1 2 3'/></Shape>
    </Transform>
  </Scene>
</X3D>`);
		expect(doc.version).toBe('4.0');
		expect(doc.profile).toBe('Interchange');
		expect(doc.meta).toEqual({ title: 'Test' });
		expect(doc.components).toEqual([{ name: 'Shape', level: 4 }]);
		const [transform] = children(doc);
		expect(transform.type).toBe('Transform');
		expect(transform.fields.translation).toEqual([1, 2, 3]);
		expect(transform.fields.scale).toEqual([1, 1, 1]); // the default
		expect(transform.has('translation')).toBe(true);
		expect(transform.has('scale')).toBe(false);
		const [shape] = transform.nodes('children');
		const material = shape.fields.appearance.fields.material;
		expect(material.fields.diffuseColor).toEqual([1, 0, 0]);
		expect(material.fields.shininess).toBeCloseTo(0.2);
		expect(shape.fields.geometry.fields.size).toEqual([1, 2, 3]);
		expect(doc.diagnostics.list).toEqual([]);
	});

	it('places children by containerField: the type default, or the one written', () => {
		const doc = parse(`<X3D><Scene>
  <Collision><Shape containerField='proxy'><Box/></Shape><Group/></Collision>
  <Shape><Appearance><ImageTexture url='"a.png"'/><TextureTransform scale='2 2'/><PointProperties/></Appearance><PointSet/></Shape>
</Scene></X3D>`);
		const [collision, shape] = children(doc);
		expect(collision.fields.proxy.type).toBe('Shape');
		expect(collision.nodes('children').map((n) => n.type)).toEqual(['Group']);
		const appearance = shape.fields.appearance;
		expect(appearance.fields.texture.fields.url).toEqual(['a.png']);
		expect(appearance.fields.textureTransform.fields.scale).toEqual([2, 2]);
		expect(appearance.fields.pointProperties.type).toBe('PointProperties');
	});

	it('puts metadata nodes inside a MetadataSet in its value field (X3D 4), unless they say otherwise', () => {
		const doc = parse(`<X3D version='4.0'><Scene><Group>
<MetadataSet containerField='metadata' name='set'>
<MetadataString name='a' value='"x"'/><MetadataDouble name='b' value='1.5 2'/>
<MetadataInteger containerField='metadata' name='about'/>
</MetadataSet></Group></Scene></X3D>`);
		const set = children(doc)[0].fields.metadata;
		expect(set.type).toBe('MetadataSet');
		expect(set.nodes('value').map((n) => [n.fields.name, Array.from(n.fields.value)])).toEqual([
			['a', ['x']],
			['b', [1.5, 2]],
		]);
		expect(set.fields.metadata.fields.name).toBe('about');
		expect(doc.diagnostics.list).toEqual([]);
	});

	it('shares the node for USE and keeps ROUTEs with their source position', () => {
		const doc = parse(`<X3D><Scene>
<Shape DEF='S'><Box/></Shape>
<Transform><Shape USE='S'/></Transform>
<TimeSensor DEF='T' cycleInterval='10'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
</Scene></X3D>`);
		const [shape, transform] = children(doc);
		expect(transform.nodes('children')[0]).toBe(shape);
		expect(doc.scenes[0].defs.get('S')).toBe(shape);
		expect(doc.scenes[0].routes).toEqual([
			{
				fromNode: 'T',
				fromField: 'fraction_changed',
				toNode: 'P',
				toField: 'set_fraction',
				source: { url: 'test.x3d', line: 5, column: 1 },
			},
		]);
	});

	it('reports a USE before its DEF and a USE cycle as errors, and keeps the rest', () => {
		const doc = parse(`<X3D><Scene>
<Group USE='Later'/>
<Group DEF='Later'><Transform DEF='Loop'><Transform USE='Loop'/></Transform></Group>
<Shape><Box/></Shape>
</Scene></X3D>`);
		const errors = doc.diagnostics.list.filter((d) => d.severity === 'error');
		expect(errors.map((d) => [d.line, d.message])).toEqual([
			[2, 'USE "Later" before its DEF (or no DEF "Later"); <Group> left out'],
			[3, 'USE "Loop" inside its own DEF makes a cycle; left out'],
		]);
		expect(children(doc).map((n) => n.type)).toEqual(['Group', 'Shape']);
	});

	it('warns about unknown fields and bad values with node path, line and column', () => {
		const doc = parse(`<X3D><Scene>
  <Transform DEF='Arm'>
    <Shape>
      <PointSet><Coordinate point='0 0 0 1 x 1' bogus='1'/></PointSet>
    </Shape>
  </Transform>
</Scene></X3D>`);
		const [bad, bogus] = doc.diagnostics.list;
		expect(String(bogus)).toBe(
			'test.x3d:4:17: Coordinate (Scene/Transform "Arm"/Shape/PointSet/Coordinate): unknown field "bogus" ignored',
		);
		expect(bad).toMatchObject({
			line: 4,
			column: 17,
			node: 'Coordinate',
			field: 'point',
			message: "'x' is not a number; the default (empty) is used",
		});
	});

	it('throws on malformed XML with the line and column of the problem', () => {
		const text = `<X3D><Scene>\n  <Shape>\n    <Box/>\n  </Group>\n</Scene></X3D>`;
		expect(() => parse(text)).toThrow(/test\.x3d:4:\d+: malformed XML: .*Shape.*Group/);
		expect(() => parse('<X3D><Scene><Shape></X3D>')).toThrow(
			/^THREE\.X3DLoader: test\.x3d:1:\d+: malformed XML/,
		);
	});

	it('errors with strict: true on the first warning', () => {
		expect(() =>
			parse(`<X3D><Scene><Transform nonsense='1'/></Scene></X3D>`, { strict: true }),
		).toThrow(/test\.x3d:1:13: Transform \(Scene\/Transform\): unknown field "nonsense" ignored/);
	});

	it('reads long values in place, decoding entities when they hold any', () => {
		const n = Math.ceil(LONG_VALUE_FOR_TESTS / 6) + 10;
		const points = Array.from({ length: n * 3 }, (_, i) => (i % 7) * 0.5);
		const strings = Array.from({ length: 200 }, (_, i) => `"a&amp;b${i}"`).join(' ');
		const doc =
			parse(`<X3D><Scene><Shape><PointSet><Coordinate point='${points.join(' ')}'/></PointSet></Shape>
<WorldInfo info='${strings}'/></Scene></X3D>`);
		const [shape, info] = children(doc);
		const parsed = shape.fields.geometry.fields.coord.fields.point;
		expect(parsed.length).toBe(points.length);
		expect(Array.from(parsed.subarray(0, 7))).toEqual(points.slice(0, 7));
		expect(info.fields.info[199]).toBe('a&b199');
	});

	it('accepts the legacy and X3DOM field spellings through aliases', () => {
		const doc = parse(
			`<X3D><Scene><Viewpoint zNear='0.5' zFar='900'/><Switch whichChoice='0'><Group/></Switch></Scene></X3D>`,
		);
		const [viewpoint, switchNode] = children(doc);
		expect(viewpoint.fields.nearDistance).toBe(0.5);
		expect(viewpoint.fields.farDistance).toBe(900);
		expect(switchNode.nodes('children').length).toBe(1);
	});

	it("resolves the draft's pointSizeAttenuation into attenuation, once, where the file is parsed", () => {
		const read = (attributes) => {
			const doc = parse(
				`<X3D><Scene><Shape><Appearance>\n<PointProperties ${attributes}/></Appearance><PointSet/></Shape></Scene></X3D>`,
			);
			const node = children(doc)[0].fields.appearance.fields.pointProperties;
			const warnings = doc.diagnostics.list.map(({ line, field, message }) => ({
				line,
				field,
				message,
			}));
			return { attenuation: Array.from(node.fields.attenuation), node, warnings };
		};
		// The draft's MFFloat: its first three values, missing ones from attenuation's default.
		const f = Math.fround;
		expect(read(`pointSizeAttenuation='2'`).attenuation).toEqual([2, 0, 0]);
		expect(read(`pointSizeAttenuation='1 0.5'`).attenuation).toEqual([1, 0.5, 0]);
		expect(read(`pointsizeattenuation=''`).attenuation).toEqual([1, 0, 0]);
		const long = read(`pointSizeAttenuation='1 0 0.01 7'`);
		expect(long.attenuation).toEqual([1, 0, f(0.01)]);
		expect(long.warnings).toEqual([
			{
				line: 2,
				field: 'pointSizeAttenuation',
				message: '4 numbers; attenuation takes the first 3',
			},
		]);
		// One typed field: the draft name is no field of its own.
		const draft = read(`pointSizeAttenuation='1 0 0.01'`);
		expect(draft.node.has('attenuation')).toBe(true);
		expect('pointSizeAttenuation' in draft.node.fields).toBe(false);
		expect(draft.warnings).toEqual([]);
		// attenuation wins when both are set, in either order; a warning when they differ.
		expect(read(`attenuation='1 0 0.01' pointSizeAttenuation='1 0 0.01'`).warnings).toEqual([]);
		for (const attributes of [
			`pointSizeAttenuation='1 0 0.01' attenuation='1 0 0'`,
			`attenuation='1 0 0' pointSizeAttenuation='1 0 0.01'`,
		]) {
			const both = read(attributes);
			expect(both.attenuation).toEqual([1, 0, 0]);
			expect(both.warnings).toEqual([
				{
					line: 2,
					field: 'pointSizeAttenuation',
					message: "'1 0 0.01' differs from attenuation 1 0 0, which is used",
				},
			]);
		}
		// A malformed draft value is reported and ignored.
		const bad = read(`pointSizeAttenuation='1 abc' attenuation='3 2 1'`);
		expect(bad.attenuation).toEqual([3, 2, 1]);
		expect(bad.warnings).toEqual([
			{
				line: 2,
				field: 'pointSizeAttenuation',
				message: "'abc' is not a number; ignored (attenuation 3 2 1 is used)",
			},
		]);
		expect(read(`pointSizeAttenuation='1e39'`).attenuation).toEqual([1, 0, 0]);
		expect(() =>
			parse(`<X3D><Scene><PointProperties pointSizeAttenuation='x'/></Scene></X3D>`, {
				strict: true,
			}),
		).toThrow(/pointSizeAttenuation/);
	});

	it('keeps unknown nodes with their attributes as text and reads their children', () => {
		const doc = parse(`<X3D><Scene><Foo bar='1 2'><Shape><Box/></Shape></Foo></Scene></X3D>`);
		const [foo] = children(doc);
		expect(foo.known).toBe(false);
		expect(foo.attributes).toEqual({ bar: '1 2' });
		expect(foo.nodes('children')[0].type).toBe('Shape');
	});
});

describe('parseX3D: X3D in HTML pages', () => {
	const page = `<!DOCTYPE html>
<html><head><title>t</title><script>if (a < b && c > d) { document.write("<x3d>"); }</script></head>
<body>
<!-- <x3d><scene><shape></shape></scene></x3d> -->
<p>Some text & a <b>bold</b> word<br></p>
<X3D id=viewer width='400px' showStat=true>
  <scene>
    <transform def='T' translation=1,2,3>
      <shape><appearance><material diffusecolor='0 1 0'></material></appearance><box></box></shape>
    </transform>
    <transform use='T'></transform>
    <Script><![CDATA[ecmascript: function f() { return 1 < 2; }]]></Script>
    <timeSensor DEF='time' cycleInterval='10'></timeSensor>
    <Route fromNode='time' fromField='fraction_changed' toNode='x' toField='set_fraction'></Route>
  </scene>
</X3D>
<x3d><scene><group DEF='second'></group></scene></x3d>
<script>var s = "</x3d>";</script>
</body></html>`;

	it('reads the first <x3d> element, names in any case, unquoted attributes', () => {
		const doc = parseX3D(page, { registry, url: 'page.html' });
		expect(doc.isPage).toBe(true);
		expect(doc.scenes.length).toBe(1);
		const nodes = children(doc);
		expect(nodes.map((n) => n.type)).toEqual(['Transform', 'Transform', 'Script', 'TimeSensor']);
		expect(nodes[0].def).toBe('T');
		expect(nodes[0].fields.translation).toEqual([1, 2, 3]);
		expect(nodes[1]).toBe(nodes[0]);
		const material = nodes[0].nodes('children')[0].fields.appearance.fields.material;
		expect(material.fields.diffuseColor).toEqual([0, 1, 0]);
		expect(nodes[3].fields.cycleInterval).toBe(10);
		expect(doc.scenes[0].routes[0]).toMatchObject({ fromNode: 'time', source: { line: 14 } });
		// HTML attributes of <X3D> (id, width, showStat) are not X3D fields: no warnings for them.
		expect(doc.diagnostics.list).toEqual([]);
		expect(nodes[0].source).toEqual({ url: 'page.html', line: 8, column: 5 });
	});

	it('reads every <x3d> element with allScenes', () => {
		const doc = parseX3D(page, { registry, url: 'page.html', allScenes: true });
		expect(doc.scenes.length).toBe(2);
		expect(children(doc, 1)[0].def).toBe('second');
	});

	it('reads XHTML pages with an X3D namespace', () => {
		const xhtml = `<?xml version="1.0" encoding="utf-8"?>
<html xmlns="http://www.w3.org/1999/xhtml"><body>
<X3D xmlns="http://www.web3d.org/specifications/x3d-namespace"><Scene><Shape><Box/></Shape></Scene></X3D>
</body></html>`;
		const doc = parseX3D(xhtml, { registry, url: 'hello.xhtml' });
		expect(children(doc)[0].fields.geometry.type).toBe('Box');
	});

	it('fails clearly when a page holds no X3D', () => {
		expect(() =>
			parseX3D('<html><body><p>nothing</p></body></html>', { registry, url: 'none.html' }),
		).toThrow(/none\.html: the page holds no <x3d> element/);
	});

	it('repairs the markup of pages as HTML parsers do: stray end tags dropped, open elements closed', () => {
		const doc = parseX3D(
			'<html><body><x3d><scene>\n<shape><appearance><material></material></Texture></appearance><box></box></shape>\n<transform><shape><sphere></sphere></transform><group></group></scene></x3d></body></html>',
			{ registry, url: 'stray.html' },
		);
		const [shape, transform, group] = children(doc);
		expect(shape.fields.geometry.type).toBe('Box');
		expect(shape.fields.appearance.fields.material.type).toBe('Material');
		expect(transform.nodes('children')[0].fields.geometry.type).toBe('Sphere');
		expect(group.type).toBe('Group');
		expect(doc.diagnostics.list.map(String)).toEqual([
			'stray.html:2:41: HTML markup repaired: stray </Texture> ignored (no <Texture> is open)',
			'stray.html:3:36: HTML markup repaired: </transform> also closes <shape>',
		]);
	});
});

describe('parseX3D: broken text', () => {
	it('fails with a position, and does not hang, on a prolog cut inside a comment or a PI', () => {
		for (const text of [
			'<?xml version="1.0"?>\n<!-- a comment that never ends',
			'<?xml version="1.0"',
			'<!DOCTYPE X3D [ <!ENTITY',
		]) {
			expect(() => parse(text)).toThrow(/^THREE\.X3DLoader: test\.x3d(:\d+:\d+)?: /);
		}
	});

	it('reads a page whose script never closes its CDATA section', () => {
		const page =
			'<html><body><x3d><scene><script><![CDATA[ f() </script><transform translation=1,2,3 render></transform></scene></x3d></body></html>';
		const doc = parseX3D(page, { registry, url: 'cdata.html' });
		expect(children(doc).map((n) => n.type)).toEqual(['script', 'Transform']);
		expect(children(doc)[1].fields.translation).toEqual([1, 2, 3]);
	});
});
