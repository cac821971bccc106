// Inline: loads the referenced X3D file relative to the file that references
// it, once per URL (later Inlines of the same URL get a clone), and builds its
// scene with its own DEF names. URLs are tried in order; load="false" builds an
// empty group.
//
// Limits (loader options): maxInlines files in all, maxInlineDepth levels. A
// cycle is an Inline that reaches a file already open above it, by its
// resolved URL (the one fetched) or by the content (servers that answer every path with the same file,
// `a/x.x3d` → `a/a/x.x3d`), and also one that would wait on a load that waits on
// it: each is an error on the Inline, and the rest of the scene loads.
import { Group, LoaderUtils } from 'three';
import InlineType from '../../../core/nodes/Networking/Inline.js';
import { BuildContext } from '../../BuildContext.js';
import { contentKey } from '../../content-key.js';
import { limitOf } from '../../limits.js';
import { moveChildren } from '../../scene-graph.js';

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
	const chain = context.inlineChain ?? []; // the open files, the root scene first
	const maxDepth = limitOf(context.options, 'maxInlineDepth');
	if (chain.length > maxDepth) {
		context.error(node, `Inlines nested deeper than ${maxDepth} (maxInlineDepth); left out`, {
			field: 'url',
		});
		return group;
	}
	const shared = context.shared;
	const failures = [];
	for (const url of urls) {
		const resolved = context.resolveURL(url);
		if (chain.some((link) => link.url === resolved)) {
			reportCycle(node, context, chain, resolved);
			return group;
		}
		let pending = shared.inlines.get(resolved);
		const first = !pending;
		if (first) {
			shared.inlineCount = (shared.inlineCount ?? 0) + 1;
			const maxInlines = limitOf(context.options, 'maxInlines');
			if (shared.inlineCount > maxInlines) {
				context.error(node, `more than ${maxInlines} Inline files (maxInlines); left out`, {
					field: 'url',
				});
				return group;
			}
			pending = loadInline(node, resolved, context, chain);
			shared.inlines.set(resolved, pending);
		} else if (wouldWaitOnItself(shared, chain, resolved)) {
			reportCycle(node, context, chain, resolved);
			return group;
		}
		const { root, failure, cycle } = await waitFor(shared, chain, resolved, pending);
		if (cycle) return group; // reported as the error it is
		if (root) {
			const copy = first ? root : context.copyWithinLimit(node, root);
			if (copy) group.add(copy);
			return group;
		}
		failures.push(`${url}: ${failure}`);
	}
	context.warn(node, `could not load ${failures.join('; ')}`, { field: 'url' });
	return group;
}

function reportCycle(node, context, chain, url, sameContentAs) {
	const path = [...chain.map((link) => link.url), url].join(' → ');
	const why = sameContentAs ? ` (${url} has the content of ${sameContentAs})` : '';
	context.error(node, `Inline cycle: ${path}${why}; left out`, { field: 'url' });
}

/**
 * The Inline loads in progress wait on each other (the file being built above
 * waits on the one it inlines): waiting on a load that, through others, waits on
 * this one would never end. Such a wait is an Inline cycle.
 */
function wouldWaitOnItself(shared, chain, url) {
	const self = chain.at(-1)?.url;
	if (self === undefined) return false; // the root scene: nothing waits on it
	const waits = shared.inlineWaits ?? new Map();
	const seen = new Set();
	const stack = [url];
	while (stack.length) {
		const at = stack.pop();
		if (at === self) return true;
		if (seen.has(at)) continue;
		seen.add(at);
		for (const next of waits.get(at) ?? []) stack.push(next);
	}
	return false;
}

async function waitFor(shared, chain, url, pending) {
	const self = chain.at(-1)?.url;
	if (self === undefined) return pending;
	const waits = (shared.inlineWaits ??= new Map());
	if (!waits.has(self)) waits.set(self, new Set());
	waits.get(self).add(url);
	try {
		return await pending;
	} finally {
		waits.get(self)?.delete(url);
	}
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
	// Cycles again, by the content (servers that answer every path with the same file).
	const content = contentKey(file.data);
	const same = chain.find((link) => link.content === content);
	if (same) {
		reportCycle(node, context, chain, file.url, same.url);
		return { cycle: true };
	}
	// The same file under another URL of the same folder (a query string): a copy of the
	// one built, as for a repeated URL, instead of another parse and build.
	const baseURL = LoaderUtils.extractUrlBase(file.url);
	const built = (context.shared.inlineContents ??= new Map());
	const key = `${baseURL}\n${content}`;
	const twin = built.get(key);
	if (twin) {
		const self = [...chain, { url, content }];
		if (!wouldWaitOnItself(context.shared, self, twin.url)) {
			const { root } = await waitFor(context.shared, self, twin.url, twin.pending);
			return { root: root ? (context.copyWithinLimit(node, root) ?? new Group()) : null };
		}
	}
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
	/** @type {((value: { root: import('three').Object3D }) => void) | undefined} */
	let done;
	if (!twin) built.set(key, { url, pending: new Promise((resolve) => (done = resolve)) });
	try {
		for (const scene of document.scenes) {
			const inner = new BuildContext({
				loader,
				diagnostics: context.diagnostics,
				scene,
				baseURL,
				shared: context.shared,
			});
			inner.inlineChain = [...chain, { url, content }];
			moveChildren(await loader.buildScene(inner), root);
		}
	} finally {
		done?.({ root }); // never leave a twin waiting, whatever happened
	}
	return { root };
}

export default { type: InlineType, build };
