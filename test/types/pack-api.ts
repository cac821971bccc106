// Compiled by `pnpm typecheck` (tsc): x3d-pack's declarations describe the API as its README uses it.
import { pack, InputError, type PackResult } from '@pointprops/x3d-pack';

async function packFile(): Promise<PackResult> {
	const controller = new AbortController();
	const result = await pack('survey.laz', {
		output: 'out/',
		html: true,
		hierarchyStep: 4,
		attributes: ['intensity', 'classification'],
		progress: true,
		signal: controller.signal,
		onProgress: ({ phase, done, total }) => console.log(phase, done / total),
	});
	console.log(result.quantizationError, result.origin[0], result.colorRule);
	return result;
}

async function packMemory(): Promise<number> {
	const positions = new Float64Array([636000.5, 849000.25, 410, 636001, 849001, 411]);
	const result = await pack(
		{
			positions,
			colors: new Uint8Array([255, 0, 0, 0, 255, 0]),
			attributes: {
				intensity: new Uint16Array([10, 20]),
				pair: { array: new Int8Array(4), components: 2 },
			},
		},
		{ output: 'out/', layout: 'single', name: 'generated' },
	);
	return result.points;
}

function describe(error: unknown): string {
	return error instanceof InputError ? `${error.file} ${error.byte ?? error.line}` : String(error);
}

void packFile;
void packMemory;
void describe;
