/** Bad binary data: the message names the URL and the numbers that disagree; the shape is left out. */
export class BinaryDataError extends Error {
	/** @param {string} message @param {string} [field] */
	constructor(message, field) {
		super(message);
		this.name = 'BinaryDataError';
		this.field = field;
	}
}
