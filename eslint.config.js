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
];
