// The bundled samples, served by ../sample-files.js (see vite.config.js).
export const SAMPLES = [
	{ name: 'Autzen LiDAR next to meshes', url: 'scenes/default.x3d' },
	{
		name: 'X3DOM: Archimedes, PointProperties + sprite',
		url: 'scenes/x3dom/ArchimedesPointProperties.html',
	},
	{ name: 'X3DOM: two PointSets', url: 'scenes/x3dom/points.html' },
];

/** Shown when the page has no ?url=. */
export const DEFAULT_SAMPLE = SAMPLES[0].url;
