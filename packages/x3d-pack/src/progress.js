// A progress bar on a terminal: phase, done/total, rate and ETA.

const si = (n) =>
	n >= 1e9
		? `${(n / 1e9).toFixed(2)} G`
		: n >= 1e6
			? `${(n / 1e6).toFixed(1)} M`
			: n >= 1e3
				? `${(n / 1e3).toFixed(1)} k`
				: `${Math.round(n)} `;
const clock = (s) => {
	if (!Number.isFinite(s)) return '--:--';
	s = Math.round(s);
	const m = Math.floor(s / 60);
	return `${m}:${String(s % 60).padStart(2, '0')}`;
};

export class ProgressBar {
	/** @param {NodeJS.WriteStream} stream */
	constructor(stream) {
		this.stream = stream;
		this.width = 28;
		this.lastDraw = 0;
	}

	start(phase, total, unit = 'pts') {
		this.phase = phase;
		this.total = total;
		this.unit = unit;
		this.done = 0;
		this.started = performance.now();
		this.draw(true);
	}

	update(done) {
		this.done = done;
		this.draw(false);
	}

	draw(force) {
		const now = performance.now();
		if (!force && now - this.lastDraw < 100) return;
		this.lastDraw = now;
		const fraction = this.total > 0 ? Math.min(1, this.done / this.total) : 0;
		const filled = Math.round(fraction * this.width);
		const seconds = (now - this.started) / 1000;
		const rate = seconds > 0 ? this.done / seconds : 0;
		const eta = rate > 0 ? (this.total - this.done) / rate : Infinity;
		const line = `${this.phase.padEnd(7)} [${'#'.repeat(filled)}${'-'.repeat(this.width - filled)}] ${(fraction * 100).toFixed(0).padStart(3)}%  ${si(this.done)}/${si(this.total)}${this.unit}  ${si(rate)}${this.unit}/s  ETA ${clock(eta)}`;
		this.stream.write(`\r${line}\x1b[K`);
	}

	end() {
		this.done = this.total;
		this.draw(true);
		const seconds = (performance.now() - this.started) / 1000;
		this.stream.write(`  ${seconds.toFixed(1)} s\n`);
	}
}
