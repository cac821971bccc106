// The "Point budget" folder, for scenes with streaming point clouds (x3d-pack
// octrees): the point budget, density-following sizes and the memory budget,
// applied to every cloud of the scene.

const MILLION = 1e6;
const MiB = 2 ** 20;

/**
 * @param {import('lil-gui').GUI} gui
 * @param {import('@pointprops/x3d-loader').StreamingPointCloud[]} clouds
 * @returns {import('lil-gui').GUI[]} the folder, or none without clouds
 */
export function addStreamingControls(gui, clouds) {
	if (clouds.length === 0) return [];
	const first = clouds[0];
	const params = {
		budget: first.pointBudget / MILLION,
		densitySize: first.densitySize,
		memory: first.memoryBudget / MiB,
	};
	const folder = gui.addFolder('Point budget');
	folder
		.add(params, 'budget', 0.001, 10, 0.001)
		.name('points (millions)')
		.onChange((value) => clouds.forEach((cloud) => (cloud.pointBudget = value * MILLION)));
	folder
		.add(params, 'densitySize')
		.name('sizes follow density')
		.onChange((on) => clouds.forEach((cloud) => (cloud.densitySize = on)))
		.disable(!clouds.some((cloud) => cloud.material.isPointPropertiesMaterial));
	folder
		.add(params, 'memory', 16, 4096, 16)
		.name('GPU memory (MiB)')
		.onChange((value) => clouds.forEach((cloud) => (cloud.memoryBudget = value * MiB)));
	return [folder];
}

/** The status line's part for the clouds: shown / loaded / total, bytes, and what is on its way. */
export function streamingStatus(clouds) {
	if (clouds.length === 0) return '';
	let shown = 0;
	let loaded = 0;
	let total = 0;
	let gpuBytes = 0;
	let requests = 0;
	let failed = 0;
	let loading = false;
	for (const cloud of clouds) {
		const stats = cloud.stats;
		shown += stats.shown;
		loaded += stats.loaded;
		total += stats.total;
		gpuBytes += stats.gpuBytes;
		requests += stats.requests;
		failed += stats.nodesFailed;
		loading ||= stats.loading;
	}
	const percent = total > 0 ? Math.round((100 * loaded) / total) : 0;
	return [
		`points ${count(shown)} shown / ${count(loaded)} loaded (${percent} %) / ${count(total)} total`,
		`${(gpuBytes / MiB).toFixed(1)} MB`,
		loading
			? `loading${requests ? ` ${requests} node${requests === 1 ? '' : 's'}` : ''}…`
			: 'loaded for this view',
		failed ? `${failed} node${failed === 1 ? '' : 's'} skipped` : '',
	]
		.filter(Boolean)
		.join(' · ');
}

function count(n) {
	return n >= MILLION ? `${(n / MILLION).toFixed(2)} M` : n.toLocaleString('en-US');
}
