// How the bench times a frame, for any engine that draws into a WebGL context
// (DESIGN §5): the engine's render call, then a 1×1 readPixels, the only call
// that waits until the frame is drawn; an EXT_disjoint_timer_query_webgl2 query
// around the same frame gives its GPU time. Both read the default framebuffer,
// whatever framebuffer the engine left bound (X_ITE draws into its own and blits).

/** @param {WebGL2RenderingContext} gl */
export function createFrameTimer(gl) {
	const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2');
	const pixel = new Uint8Array(4);

	/** readPixels from the default framebuffer, restoring the engine's binding. */
	function readDefault(x, y, width, height, out) {
		const bound = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING);
		if (bound) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
		gl.readPixels(x, y, width, height, gl.RGBA, gl.UNSIGNED_BYTE, out);
		if (bound) gl.bindFramebuffer(gl.READ_FRAMEBUFFER, bound);
		return out;
	}

	const waitForFrame = () => readDefault(0, 0, 1, 1, pixel);

	/** The whole frame, RGBA8, bottom row first (as readPixels gives it). */
	const readFrame = () =>
		readDefault(
			0,
			0,
			gl.drawingBufferWidth,
			gl.drawingBufferHeight,
			new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4),
		);

	/** Timer query results in ms (null where unavailable or disjoint); they arrive after a task ends. */
	async function queryResults(queries) {
		if (!timer) return queries.map(() => null);
		const ready = (q) => gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE);
		for (let attempt = 0; attempt < 200 && !queries.every(ready); attempt++) {
			await new Promise((resolve) => setTimeout(resolve, 5));
		}
		const disjoint = gl.getParameter(timer.GPU_DISJOINT_EXT);
		return queries.map((query) => {
			const value =
				!disjoint && ready(query) ? gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6 : null;
			gl.deleteQuery(query);
			return value;
		});
	}

	/**
	 * Renders one frame at times[0] (dropped: it compiles shaders and uploads
	 * buffers), then one per time. Wall ms is renderAt(time) + the readPixels wait.
	 * @param {(time: number) => void} renderAt  draws the frame at animation time `time` (s)
	 * @param {number[]} times
	 */
	async function timeFrames(renderAt, times) {
		renderAt(times[0]);
		waitForFrame();
		const wall = [];
		const queries = [];
		for (const time of times) {
			const query = timer ? gl.createQuery() : null;
			const start = performance.now();
			if (query) gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
			renderAt(time);
			if (query) gl.endQuery(timer.TIME_ELAPSED_EXT);
			waitForFrame();
			wall.push(performance.now() - start);
			queries.push(query);
		}
		return { wall, gpu: await queryResults(queries) };
	}

	return { timer, waitForFrame, readFrame, timeFrames };
}
