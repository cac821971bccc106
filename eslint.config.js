import js from '@eslint/js';
import globals from 'globals';

export default [
	{
		ignores: [
			'**/node_modules/**',
			'**/dist/**',
			'test/fixtures/**',
			'test/output/**',
			'apps/bench/results/**',
			'packages/x3d-loader/src/three/text/fonts/*.js', // generated font data (tools/make-fonts.js)
		],
	},
	js.configs.recommended,
	{
		languageOptions: {
			ecmaVersion: 2023,
			sourceType: 'module',
			globals: { ...globals.browser, ...globals.node },
		},
		rules: {
			'no-unused-vars': [
				'error',
				{ argsIgnorePattern: '^_', varsIgnorePattern: '^_', caughtErrors: 'none' },
			],
			'prefer-const': 'error',
			eqeqeq: ['error', 'smart'],
		},
	},
	// The layers stay apart: the loader's core knows no three.js (it parses X3D in
	// Node or a worker), and the point material knows no loader (it is used alone).
	{
		files: ['packages/x3d-loader/src/core/**/*.js'],
		rules: {
			'no-restricted-imports': [
				'error',
				{
					patterns: [
						{
							group: ['three', 'three/*', '**/three/**', '@pointprops/*'],
							message:
								'src/core is the three.js-free core: X3D text to a node tree (ARCHITECTURE.md).',
						},
					],
				},
			],
		},
	},
	{
		files: ['packages/pointprops-material/src/**/*.js'],
		rules: {
			'no-restricted-imports': [
				'error',
				{
					patterns: [
						{
							group: ['@pointprops/x3d-loader', '@pointprops/x3d-loader/*', '**/x3d-loader/**'],
							message:
								'The point material stands alone: it takes X3D values, it does not import the loader.',
						},
					],
				},
			],
		},
	},
];
