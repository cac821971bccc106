// Warnings and errors with where they come from: file, line, column, node path.

/** An error of the loader; `diagnostic` says where. */
export class X3DLoadError extends Error {
	constructor(diagnostic) {
		super(`THREE.X3DLoader: ${formatDiagnostic(diagnostic)}`);
		this.name = 'X3DLoadError';
		this.diagnostic = diagnostic;
	}
}

/**
 * One problem found while loading.
 * @typedef {{ severity: 'warning' | 'error', message: string, url: string, line?: number, column?: number,
 *   node?: string, path?: string, field?: string }} Diagnostic
 */

/** `scene.x3d:12:5: IndexedFaceSet (Scene/Shape/IndexedFaceSet) field coordIndex: message` */
export function formatDiagnostic(d) {
	const where = [d.url || '(text)', d.line, d.column]
		.filter((part) => part !== undefined && part !== '')
		.join(':');
	const what = d.node ? `${d.node}${d.path && d.path !== d.node ? ` (${d.path})` : ''}` : '';
	const field = d.field ? ` field ${d.field}` : '';
	return `${where}: ${what}${field}${what || field ? ': ' : ''}${d.message}`;
}

/**
 * Collects diagnostics. With `strict`, every warning is thrown as an X3DLoadError.
 */
export class Diagnostics {
	/** @param {{ strict?: boolean, onWarning?: (d: Diagnostic) => void }} [options] */
	constructor({ strict = false, onWarning } = {}) {
		this.strict = strict;
		this.onWarning = onWarning;
		/** @type {Diagnostic[]} */
		this.list = [];
	}

	/**
	 * @param {import('./node.js').X3DNode | null} node
	 * @param {string} message
	 * @param {{ field?: string, severity?: 'warning' | 'error', url?: string, line?: number, column?: number }} [where]
	 */
	report(node, message, where = {}) {
		const source = node?.source;
		const diagnostic = {
			severity: where.severity ?? 'warning',
			message,
			url: where.url ?? source?.url ?? '',
			line: where.line ?? source?.line,
			column: where.column ?? source?.column,
		};
		if (node) {
			diagnostic.node = node.label;
			diagnostic.path = node.path;
		}
		if (where.field) diagnostic.field = where.field;
		diagnostic.toString = () => formatDiagnostic(diagnostic);
		if (this.strict) throw new X3DLoadError(diagnostic);
		this.list.push(diagnostic);
		this.onWarning?.(diagnostic);
		return diagnostic;
	}

	warn(node, message, where) {
		return this.report(node, message, where);
	}

	error(node, message, where = {}) {
		return this.report(node, message, { ...where, severity: 'error' });
	}
}
