export declare const REVISION: string;
