// pnpm bench: the thesis's animation sweep (Table 3.2) in headless Chromium, the
// baselines, and the report. See ../README.md.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer } from '@pointprops/test/harness';
import { REVISION } from 'three';
import { MAX_LIGHTS, VARIANTS } from './baselines.js';
import { openPage } from './browser.js';
import { runPeers } from './peers/run.js';
import { runBudgetSweep, writeBudgetCloud } from './budget.js';
import { writeReport } from './report.js';
import { cameraPath, LIGHT_DIRECTION } from './scene.js';
import { prepareSurvey, readSurvey, writeRunFiles } from './survey.js';
import { median } from './stats/descriptive.js';
import {
	conditionKey,
	errorTimes,
	frameTimes,
	parseOptions,
	sceneGroups,
	textureName,
	USAGE,
} from './sweep.js';

const BENCH_DIR = fileURLToPath(new URL('..', import.meta.url));
const REPO_DIR = fileURLToPath(new URL('../../..', import.meta.url));
/** The project's survey: Autzen, 110,000 points in international feet (its README). */
const AUTZEN = join(REPO_DIR, 'test', 'fixtures', 'binary', 'autzen', 'autzen.x3d');
const FOOT = 0.3048;
/** The sprite of the texture baseline (the thesis's raw texture). */
const BASELINE_TEXTURE = 96;

const log = (message) => process.stderr.write(`${message}\n`);

async function main() {
	const options = parseOptions(process.argv.slice(2));
	if (options.help) {
		console.log(USAGE);
		return;
	}
	const surveyFile = options.cloud ?? AUTZEN;
	if (!existsSync(surveyFile)) throw new Error(`bench: no survey at ${surveyFile}`);
	const metresPerUnit = options.cloud ? options.metresPerUnit : FOOT;
	const survey = prepareSurvey(await readSurvey(surveyFile), { metresPerUnit });
	const path = { ...cameraPath(survey.box), lightDirection: LIGHT_DIRECTION };
	const dir = await mkdtemp(join(os.tmpdir(), 'pointprops-bench-'));
	const started = new Date();
	const closers = [() => rm(dir, { recursive: true, force: true })];
	try {
		log(`bench: writing point clouds and scenes to ${dir}`);
		const files = await writeRunFiles(dir, survey, {
			grid: options.grid,
			baselinePoints: options.baselinePoints,
			seed: options.seed,
			path,
			attenuation: options.attenuation,
			textureForBaselines: BASELINE_TEXTURE,
			extraPoints: options.peers ? [options.peers.points] : [],
		});
		const server = await startServer({
			root: dir,
			scripts: { '/bench.js': new URL('./page/bench.page.js', import.meta.url) },
		});
		closers.push(server.close);
		const launched = await launchBrowser({ uncapped: true });
		closers.push(launched.close);
		const page = await openPage(launched.browser, server.url, options);
		const call = (name, ...args) =>
			page
				.evaluate((n, a) => window.harness[n](...a), name, args)
				.catch((error) => {
					throw new Error(`bench: ${name} failed in the page: ${error.message}`, { cause: error });
				});
		await call('setup', {
			width: options.width,
			height: options.height,
			attenuation: options.attenuation,
		});
		const environment = {
			...(await call('environment')),
			...nodeEnvironment(),
			chromium: await launched.browser.version(),
			executablePath: launched.executablePath,
		};
		log(`bench: ${environment.chromium}, ${environment.renderer}`);
		const run = {
			started: started.toISOString(),
			command: `pnpm bench${
				process.argv.length > 2
					? ` -- ${process.argv
							.slice(2)
							.filter((a) => a !== '--')
							.join(' ')}`
					: ''
			}`,
			options,
			environment,
			survey: { file: surveyFile, count: survey.count, box: survey.box, metresPerUnit },
			path,
			sweep: options.sweep ? await runSweep(call, files, path, options) : null,
			baselines: options.baselines ? await runBaselines(call, files, survey, path, options) : null,
			peers: options.peers
				? await runPeers({
						dir,
						cloud: files.clouds.get(options.peers.points),
						survey,
						path,
						options,
						log,
					})
				: null,
			budget: options.budget ? await budgetRun(call, dir, survey, path, options) : null,
			pageErrors: page.errors,
		};
		run.finished = new Date().toISOString();
		const out =
			options.out ?? join(BENCH_DIR, 'results', started.toISOString().replace(/[:.]/g, '-'));
		const summary = await writeReport(out, run);
		console.log(summary);
		log(`bench: report in ${out}`);
	} finally {
		for (const close of closers.reverse()) await close();
	}
}

function nodeEnvironment() {
	let commit = 'unknown';
	try {
		commit = execFileSync('git', ['rev-parse', '--short', 'HEAD'], { cwd: REPO_DIR })
			.toString()
			.trim();
		const dirty = execFileSync('git', ['status', '--porcelain', '--', 'apps', 'packages'], {
			cwd: REPO_DIR,
		}).toString();
		if (dirty.trim()) commit += ' (uncommitted changes)';
	} catch {
		// not a git checkout
	}
	return {
		cpus: os.cpus().length,
		cpuModel: os.cpus()[0]?.model ?? 'unknown',
		loadAverage: os.loadavg(),
		platform: `${os.type()} ${os.release()} ${os.arch()}`,
		node: process.version,
		three: REVISION,
		commit,
	};
}

async function runSweep(call, files, path, options) {
	const rounds = frameTimes(options);
	const comparedTimes = errorTimes(options);
	const groups = sceneGroups(options.grid);
	const reference = groups[0].points;
	const samples = [];
	const conditions = [];
	const loads = [];
	let done = 0;
	const total = groups.length * groups[0].conditions.length;
	for (const group of groups) {
		const loaded = await call('loadScene', {
			url: files.scenes.get(`${group.points}|${group.texture}`),
			count: group.points,
			path,
			texture: files.textures.get(group.texture) ?? null,
		});
		loads.push({ points: group.points, texture: group.texture, ...loaded });
		const results = new Map(group.conditions.map((c) => [c, { wall: [], gpu: [] }]));
		for (const [round, times] of rounds.entries()) {
			for (const condition of group.conditions) {
				const { wall, gpu } = await call('measure', { ...condition, times });
				const result = results.get(condition);
				wall.forEach((ms, frame) => {
					samples.push({
						points: group.points,
						texture: group.texture,
						...condition,
						round,
						frame,
						time: times[frame],
						wallMs: ms,
						gpuMs: gpu[frame],
					});
					result.wall.push(ms);
					result.gpu.push(gpu[frame]);
				});
			}
		}
		for (const condition of group.conditions) {
			const setting = { points: group.points, texture: group.texture, ...condition };
			let error = null;
			if (comparedTimes.length) {
				error = await call('imageError', {
					...condition,
					times: comparedTimes,
					referenceKey: conditionKey({ ...setting, points: 'reference' }),
					reference: group.points === reference,
					keepImage: options.images,
				});
			}
			const { wall, gpu } = results.get(condition);
			conditions.push({ ...setting, wall, gpu, error });
			done++;
			log(
				`bench: [${done}/${total}] ${group.points} points, scale ${condition.scale}, texture ${textureName(group.texture)}, light ${condition.light ? 'on' : 'off'}: median ${median(wall).toFixed(1)} ms`,
			);
		}
	}
	await call('dispose');
	return { reference, frameTimes: rounds, errorTimes: comparedTimes, loads, samples, conditions };
}

async function budgetRun(call, dir, survey, path, options) {
	log(`bench: writing the budget sweep's octree of ${options.budgetPoints} points`);
	const files = await writeBudgetCloud(join(dir, 'budget'), survey, {
		count: options.budgetPoints,
		seed: options.seed,
	});
	log(`bench: ${files.nodes} octree nodes in ${(files.packMs / 1000).toFixed(1)} s`);
	return runBudgetSweep(call, files, survey, path, options, log);
}

async function runBaselines(call, files, survey, path, options) {
	const clouds = files.clouds.get(options.baselinePoints);
	await call('prepareBaselines', {
		...clouds,
		box: survey.box,
		path,
		texture: files.textures.get(BASELINE_TEXTURE),
		maxLights: MAX_LIGHTS,
	});
	const rounds = frameTimes(options);
	const comparedTimes = errorTimes({ ...options, errorFrames: Math.max(1, options.errorFrames) });
	const results = [];
	for (const size of options.baselineSizes) {
		const bySize = new Map(VARIANTS.map((v) => [v.name, { wall: [], gpu: [] }]));
		for (const times of rounds) {
			for (const variant of VARIANTS) {
				const { wall, gpu } = await call('measureVariant', { variant, size, times });
				bySize.get(variant.name).wall.push(...wall);
				bySize.get(variant.name).gpu.push(...gpu);
			}
		}
		// Every variant's frames against PointsMaterial's: equal images mean equal work.
		for (const [i, variant] of VARIANTS.entries()) {
			const error = await call('variantError', {
				variant,
				size,
				times: comparedTimes,
				referenceKey: `baseline|${size}`,
				reference: i === 0,
				keepImage: false,
			});
			results.push({ size, variant: variant.name, ...bySize.get(variant.name), error });
		}
		log(`bench: baselines at ${size} px done`);
	}
	await call('dispose');
	return { points: options.baselinePoints, results };
}

main().catch((error) => {
	console.error(error?.stack ?? error);
	process.exitCode = 1;
});
