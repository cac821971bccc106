// The loader's side of a point octree: from the Transform or Group that carries
// the `x3d-pack` MetadataSet to a StreamingPointCloud in its place, with the
// root node's points in (docs/point-octree.md, "What the loader does with it").
import { BuildContext } from '../BuildContext.js';
import { createFetcher } from '../fetch.js';
import { shapeMaterial } from '../materials.js';
import {
	FORMAT_VERSIONS,
	LAYOUTS,
	NODE_SET,
	metadataSet,
	readNodeMetadata,
	readOctreeNode,
	readPackInfo,
	readGeometry,
} from './format.js';
import { StreamingPointCloud } from './StreamingPointCloud.js';

/**
 * @returns {Promise<StreamingPointCloud | null>} null (after a warning) when the
 *   cloud cannot be streamed; the caller then builds the plain scene graph
 */
export async function buildStreamingCloud(node, context) {
	const info = readPackInfo(node);
	const fail = (message) => {
		context.warn(
			node,
			`x3d-pack point cloud not streamed (${message}); its X3D scene graph is built instead`,
		);
		return null;
	};
	if (!FORMAT_VERSIONS.includes(info.version))
		return fail(
			`version ${info.version}, this loader reads versions ${FORMAT_VERSIONS.join(' and ')}`,
		);
	if (!LAYOUTS.includes(info.layout))
		return fail(`layout '${info.layout}' is not ${LAYOUTS.join(' or ')}`);
	if (!info.cube || !(info.cube.size > 0)) return fail('no cube');
	const resolve = (url) => context.resolveURL(url);
	let root;
	try {
		root =
			info.layout === 'single' ? singleRoot(node, info, resolve) : octreeRoot(node, info, resolve);
	} catch (error) {
		return fail(error.message);
	}
	if (!root.geometry) return fail('the root node has no Shape with a BinaryGeometry');
	const options = context.options;
	const densitySize = Boolean(options.densitySize);
	const material = (
		await shapeMaterial(
			root.geometry.appearance,
			{
				primitive: 'points',
				vertexColors: Boolean(root.geometry.color),
				colorSpace: 'srgb',
				densitySize,
			},
			context,
		)
	).clone(); // the cloud's own: its density tree is per cloud
	const cloud = new StreamingPointCloud({
		info,
		root,
		material,
		fetcher: createFetcher(context.manager, {
			requestHeader: context.loader.requestHeader,
			withCredentials: context.loader.withCredentials,
			policy: context.shared.policy,
		}),
		warn: (x3dNode, message) => {
			try {
				context.warn(x3dNode, message);
			} catch {
				// strict mode throws; a node that fails while streaming is skipped all the same
			}
		},
		readChunk: (text, url) => {
			const document = context.loader.parseDocument(text, url, context.diagnostics);
			const children = document.scenes[0]?.root.nodes('children') ?? [];
			return (
				children.find((child) => child.type === 'Group' && metadataSet(child, NODE_SET)) ?? null
			);
		},
		resolve: (url, chunkURL) => chunkContext(context, chunkURL).resolveURL(url),
		options: {
			...options.streaming,
			...(options.pointBudget !== undefined ? { pointBudget: options.pointBudget } : {}),
			...(options.pointMemoryBudget !== undefined
				? { memoryBudget: options.pointMemoryBudget }
				: {}),
			densitySize,
		},
		keepData: options.keepBinaryData,
	});
	cloud.name = node.def ? `${node.def} (streaming)` : 'x3d-pack cloud';
	cloud.userData.x3d = { type: 'StreamingPointCloud', layout: info.layout, points: info.points };
	context.shared.pointClouds.push(cloud);
	await cloud.loadRoot();
	return cloud;
}

function octreeRoot(node, info, resolve) {
	const group = node
		.nodes('children')
		.find((child) => child.type === 'Group' && metadataSet(child, NODE_SET));
	if (!group) throw new Error(`no Group with ${NODE_SET} metadata`);
	return readOctreeNode(group, { resolve, parent: null, cube: info.cube });
}

/** The single layout: one Shape, its level-ordered BinaryGeometry the whole cloud. */
function singleRoot(node, info, resolve) {
	const shape = node.nodes('children').find((child) => child.type === 'Shape');
	if (!shape) throw new Error('no Shape');
	const meta = readNodeMetadata(shape) ?? readNodeMetadata(shape.fields.geometry);
	if (!meta) throw new Error(`no ${NODE_SET} metadata on the Shape or its BinaryGeometry`);
	const geometry = readGeometry(shape, resolve);
	const cubeMax = info.cube.min.map((v) => v + info.cube.size);
	return {
		name: 'r',
		depth: 0,
		octant: -1,
		parent: null,
		cube: info.cube,
		box: { min: [...info.cube.min], max: cubeMax },
		...meta,
		count: meta.levelCounts[meta.levelCounts.length - 1],
		element: shape,
		chunk: null,
		geometry,
		children: [],
	};
}

/** Resolving a chunk's URLs: against the chunk's own URL. */
function chunkContext(context, chunkURL) {
	const cache = (context.shared.chunkContexts ??= new Map());
	const base = chunkURL.slice(0, chunkURL.lastIndexOf('/') + 1);
	if (!cache.has(base))
		cache.set(
			base,
			new BuildContext({
				loader: context.loader,
				diagnostics: context.diagnostics,
				scene: null,
				baseURL: base,
				shared: context.shared,
			}),
		);
	return cache.get(base);
}
