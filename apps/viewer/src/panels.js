// The page around the canvas: an info line (what is shown, result.stats), a
// collapsible list of the loading warnings, and errors, which never leave the
// page blank: the last scene stays and the message says what went wrong.
import { formatDiagnostic } from '@pointprops/x3d-loader';
import { displayURL } from './loading.js';

export class StatusPanels {
	constructor() {
		this.info = document.getElementById('info');
		this.warnings = document.getElementById('warnings');
		this.error = document.getElementById('error');
	}

	loading(name) {
		this.result = null;
		this.info.textContent = `Loading ${name}…`;
		this.error.hidden = true;
	}

	/** @param {{ result: import('@pointprops/x3d-loader').X3DResult, name: string }} loaded */
	showResult({ result, name }) {
		const { points, triangles, lines, drawCalls, gpuBytes } = result.stats;
		const counts = [
			plural(points, 'point'),
			plural(triangles, 'triangle'),
			lines ? plural(lines, 'line') : '',
			plural(drawCalls, 'draw call'),
			`${bytes(gpuBytes)} on the GPU`,
		].filter(Boolean);
		const title = result.scene.name
			? `${result.scene.name} (${displayURL(name)})`
			: displayURL(name);
		this.baseInfo = `${title}: ${counts.join(' · ')}`;
		this.info.textContent = this.baseInfo;
		this.#showWarnings(result.warnings);
		this.shownWarnings = result.warnings.length;
		this.result = result;
	}

	/** The streaming clouds' line (points shown / loaded / total, loading); new warnings from streaming too. */
	showStreaming(text) {
		if (!this.result) return;
		this.info.textContent = text ? `${this.result.scene.name || 'scene'}: ${text}` : this.baseInfo;
		if (this.result.warnings.length !== this.shownWarnings) {
			this.#showWarnings(this.result.warnings);
			this.shownWarnings = this.result.warnings.length;
		}
	}

	showError(name, error) {
		// A loader error names its file (and line) itself.
		const message = error?.diagnostic
			? formatDiagnostic(located(error.diagnostic))
			: `${name ? `${displayURL(name)}: ` : ''}${error?.message ?? error}`;
		this.error.querySelector('.message').textContent = message;
		this.error.hidden = false;
		this.info.textContent = name ? `Could not load ${displayURL(name)}` : this.info.textContent;
	}

	#showWarnings(diagnostics) {
		const list = this.warnings.querySelector('ol');
		list.replaceChildren();
		for (const diagnostic of diagnostics) {
			const text = formatDiagnostic(located(diagnostic));
			(diagnostic.severity === 'error' ? console.error : console.warn)(text);
			const item = document.createElement('li');
			item.className = diagnostic.severity;
			item.textContent = text;
			list.append(item);
		}
		const errors = diagnostics.filter((d) => d.severity === 'error').length;
		this.warnings.querySelector('summary').textContent =
			`${diagnostics.length} loading warning${diagnostics.length === 1 ? '' : 's'}` +
			(errors ? ` (${errors} error${errors === 1 ? '' : 's'})` : '');
		this.warnings.hidden = diagnostics.length === 0;
	}
}

function located(diagnostic) {
	return { ...diagnostic, url: displayURL(diagnostic.url ?? '') };
}

function bytes(n) {
	return n < 2 ** 20 ? `${(n / 2 ** 10).toFixed(1)} KB` : `${(n / 2 ** 20).toFixed(1)} MB`;
}

function plural(n, noun) {
	return `${n.toLocaleString('en-US')} ${noun}${n === 1 ? '' : 's'}`;
}
