// A pool of worker threads, one task per worker at a time.
import { Worker } from 'node:worker_threads';
import { InputError } from './inputs/errors.js';

export class WorkerPool {
	constructor(size) {
		this.workers = [];
		this.idle = [];
		this.queue = [];
		this.pending = new Map();
		this.nextId = 1;
		this.failed = null;
		for (let index = 0; index < size; index++) {
			const worker = new Worker(new URL('./worker.js', import.meta.url), { workerData: { index } });
			worker.on('message', ({ id, result, error }) => {
				const task = this.pending.get(id);
				this.pending.delete(id);
				if (error) task.reject(toError(error));
				else task.resolve(result);
				this.release(worker);
			});
			worker.on('error', (error) => this.fail(error));
			worker.on('exit', (code) => {
				if (code !== 0 && !this.closing)
					this.fail(new Error(`x3d-pack: a worker stopped (exit code ${code})`));
			});
			this.workers.push(worker);
			this.idle.push(worker);
		}
	}

	get size() {
		return this.workers.length;
	}

	/** Runs a task on the next free worker. */
	run(type, args, transfer = []) {
		if (this.failed) return Promise.reject(this.failed);
		return new Promise((resolve, reject) => {
			this.queue.push({ type, args, transfer, resolve, reject });
			this.dispatch();
		});
	}

	/** Runs a task on every worker (after the tasks queued before it). */
	async broadcast(type, args) {
		await this.drain();
		return Promise.all(
			this.workers.map(
				(worker) =>
					new Promise((resolve, reject) => {
						const id = this.nextId++;
						this.pending.set(id, { resolve, reject });
						this.idle = this.idle.filter((w) => w !== worker);
						worker.postMessage({ id, type, args });
					}),
			),
		);
	}

	async drain() {
		while (this.queue.length || this.pending.size) await new Promise((r) => setTimeout(r, 5));
	}

	dispatch() {
		while (this.idle.length && this.queue.length) {
			const worker = this.idle.shift();
			const task = this.queue.shift();
			const id = this.nextId++;
			this.pending.set(id, task);
			worker.postMessage({ id, type: task.type, args: task.args }, task.transfer);
		}
	}

	release(worker) {
		if (!this.idle.includes(worker)) this.idle.push(worker);
		this.dispatch();
	}

	fail(error) {
		this.failed ??= error;
		for (const task of this.pending.values()) task.reject(error);
		for (const task of this.queue) task.reject(error);
		this.pending.clear();
		this.queue = [];
	}

	async close() {
		this.closing = true;
		await Promise.all(this.workers.map((w) => w.terminate()));
	}
}

function toError({ message, name, stack, byte, line }) {
	const error = name === 'InputError' ? Object.create(InputError.prototype) : new Error(message);
	if (name === 'InputError') {
		error.message = message;
		error.name = name;
		error.byte = byte;
		error.line = line;
	}
	error.stack = stack ?? message;
	return error;
}
