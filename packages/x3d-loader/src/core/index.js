export const REVISION = '0.1.0';
