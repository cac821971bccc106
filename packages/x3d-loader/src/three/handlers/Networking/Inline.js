// Inline: loads the referenced X3D file relative to the file that references
// it, once per URL (later Inlines of the same URL get a clone), and builds its
// scene with its own DEF names. load="false" builds an empty group.
import { Group, LoaderUtils } from 'three';
import InlineType from '../../../core/nodes/Networking/Inline.js';
import { BuildContext } from '../../BuildContext.js';

const MAX_DEPTH = 32;

async function build(node, context) {
	const group = new Group();
	group.visible = node.fields.visible !== false;
	const urls = Array.from(node.fields.url);
	group.userData.x3d = { url: urls };
	if (!node.fields.load) return group;
	if (urls.length === 0) {
		context.warn(node, 'Inline without url', { field: 'url' });
		return group;
	}
	const chain = context.inlineChain ?? [];
	const key = urls.map((url) => context.resolveURL(url)).join(' ');
	if (chain.includes(key) || chain.length >= MAX_DEPTH) {
		context.error(node, `Inline cycle: ${[...chain, key].join(' → ')}`, { field: 'url' });
		return group;
	}
	const inlines = context.shared.inlines;
	let pending = inlines.get(key);
	const first = !pending;
	if (first) {
		pending = loadInline(node, urls, context, [...chain, key]);
		inlines.set(key, pending);
	}
	const built = await pending;
	if (built) group.add(first ? built : built.clone(true));
	return group;
}

async function loadInline(node, urls, context, chain) {
	const file = await context.loadFile(urls, node, { responseType: 'text' });
	if (!file) return null;
	const loader = context.loader;
	let document;
	try {
		document = loader.parseDocument(file.data, file.url, context.diagnostics);
	} catch (error) {
		if (context.diagnostics.strict) throw error;
		context.error(
			node,
			`Inline ${file.url} could not be read: ${error.message.replace(/^THREE\.X3DLoader: /, '')}`,
			{ field: 'url' },
		);
		return null;
	}
	const root = new Group();
	for (const scene of document.scenes) {
		const inner = new BuildContext({
			loader,
			diagnostics: context.diagnostics,
			scene,
			baseURL: LoaderUtils.extractUrlBase(file.url),
			shared: context.shared,
		});
		inner.inlineChain = chain;
		const built = await loader.buildScene(inner);
		for (const child of [...built.children]) root.add(child);
	}
	return root;
}

export default { type: InlineType, build };
