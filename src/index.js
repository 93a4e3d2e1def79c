// gyrogl: everything. The math alone is also available as 'gyrogl/math'.
export * from './math/index.js';
