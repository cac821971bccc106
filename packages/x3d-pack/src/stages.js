// Where a worker's time goes, step by step (PackOptions.stageTimes). A step is
// timed from the end of the one before it (or from the start of the task), so
// that steps interleaved across JavaScript and WebAssembly (the sampling hands
// each node to JavaScript to write) are each counted once. Off, a lap is one
// branch.

/** @type {Record<string, number> | null} milliseconds per step, this worker's */
let totals = null;
let last = 0;

/** Turns the timing on (it stays on for the worker's life: both passes add to it). */
export function timeStages() {
	totals ??= {};
}

/** A task starts: the time before it is no step's. */
export function startTask() {
	if (totals) last = performance.now();
}

/** The time since the last lap (or the task's start) is step `name`'s. */
export function lap(name) {
	if (!totals) return;
	const now = performance.now();
	totals[name] = (totals[name] ?? 0) + now - last;
	last = now;
}

/** This worker's milliseconds per step (empty when timing is off). */
export const stageTimes = () => totals ?? {};
