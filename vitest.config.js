import { defineConfig } from 'vitest/config';

export default defineConfig({
	test: {
		projects: [
			{
				test: {
					name: 'node',
					include: ['test/node/**/*.test.js'],
					environment: 'node',
				},
			},
			{
				test: {
					name: 'browser',
					include: ['test/browser/**/*.test.js'],
					environment: 'node',
					// Each file launches one Chromium; SwiftShader is CPU-bound on two cores.
					fileParallelism: false,
					testTimeout: 120_000,
					hookTimeout: 120_000,
				},
			},
		],
	},
});
