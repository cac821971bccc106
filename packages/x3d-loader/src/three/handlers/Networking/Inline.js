// Inline: loads the referenced X3D file relative to the file that references
// it, once per URL (later Inlines of the same URL get a clone), and builds its
// scene with its own DEF names. URLs are tried in order; load="false" builds an
// empty group.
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
	const failures = [];
	for (const url of urls) {
		const resolved = context.resolveURL(url);
		if (chain.includes(resolved) || chain.length >= MAX_DEPTH) {
			context.error(node, `Inline cycle: ${[...chain, resolved].join(' → ')}`, { field: 'url' });
			return group;
		}
		let pending = context.shared.inlines.get(resolved);
		const first = !pending;
		if (first) {
			pending = loadInline(node, resolved, context, [...chain, resolved]);
			context.shared.inlines.set(resolved, pending);
		}
		const { root, failure } = await pending;
		if (root) {
			group.add(first ? root : root.clone(true));
			return group;
		}
		failures.push(`${url}: ${failure}`);
	}
	context.warn(node, `could not load ${failures.join('; ')}`, { field: 'url' });
	return group;
}

/** Fetches (`url` is resolved already: not again), parses and builds one Inline file: { root } or { failure }. */
async function loadInline(node, url, context, chain) {
	let text;
	try {
		text = await context.fetchURL(url, 'text');
	} catch (error) {
		return { failure: error?.message ?? String(error) };
	}
	const file = { data: text, url };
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
		return { failure: 'unreadable' };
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
	return { root };
}

export default { type: InlineType, build };
