// The core's public entry, plus constants the tests need.
export * from '@pointprops/x3d-loader/core';
export { LONG_VALUE as LONG_VALUE_FOR_TESTS } from '../../../packages/x3d-loader/src/core/source.js';
