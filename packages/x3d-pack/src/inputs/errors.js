// Errors about the input: what is wrong and where (file, byte offset or line).

export class InputError extends Error {
	/**
	 * @param {string} file
	 * @param {string} message
	 * @param {{ byte?: number, line?: number }} [where]
	 */
	constructor(file, message, where = {}) {
		const at =
			where.line !== undefined
				? `:${where.line}`
				: where.byte !== undefined
					? ` at byte ${where.byte}`
					: '';
		super(`x3d-pack: ${file}${at}: ${message}`);
		this.name = 'InputError';
		this.file = file;
		this.byte = where.byte;
		this.line = where.line;
	}
}
