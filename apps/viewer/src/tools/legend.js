// The legend: the classification palette (a checkbox per class shows or hides
// it) or the gradient with its range, for the colour mode on screen.
import { className, resolveGradient } from '@pointprops/pointprops-material';
import { addToolStyles } from './style.js';

const css = (rgb) => `rgb(${rgb.map((c) => Math.round(c * 255)).join(' ')})`;

export class Legend {
	constructor() {
		addToolStyles();
		this.element = document.createElement('div');
		this.element.className = 'tools-legend';
		document.body.append(this.element);
	}

	clear() {
		this.element.replaceChildren();
	}

	/**
	 * @param {import('@pointprops/pointprops-material').ClassificationPalette} palette
	 * @param {number[]} classes  the classes to list
	 * @param {() => void} onChange  after a class is shown or hidden
	 */
	showClasses(palette, classes, onChange) {
		this.clear();
		const title = document.createElement('div');
		title.textContent = 'classification';
		this.element.append(title);
		for (const c of classes) {
			const label = document.createElement('label');
			const box = document.createElement('input');
			box.type = 'checkbox';
			box.checked = palette.isVisible(c);
			box.dataset.class = String(c);
			box.addEventListener('change', () => {
				palette.setVisible(c, box.checked);
				onChange();
			});
			const swatch = document.createElement('span');
			swatch.className = 'swatch';
			swatch.style.background = css(palette.getColor(c).map((b) => b / 255));
			label.append(box, swatch, `${c} ${className(c)}`);
			this.element.append(label);
		}
	}

	/** A gradient bar from `min` to `max` (scene units or attribute values). */
	showGradient(title, gradient, [min, max], digits = 2) {
		this.clear();
		const { stops } = resolveGradient(gradient);
		const head = document.createElement('div');
		head.textContent = title;
		const ramp = document.createElement('div');
		ramp.className = 'ramp';
		const first = stops[0][0];
		const span = stops[stops.length - 1][0] - first || 1;
		ramp.style.background = `linear-gradient(to right, ${stops
			.map(([t, rgb]) => `${css(rgb)} ${(((t - first) / span) * 100).toFixed(2)}%`)
			.join(', ')})`;
		const labels = document.createElement('div');
		labels.className = 'ramp-labels';
		labels.append(
			...[min, max].map((v) =>
				Object.assign(document.createElement('span'), { textContent: v.toFixed(digits) }),
			),
		);
		this.element.append(head, ramp, labels);
	}
}
