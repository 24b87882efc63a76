// Everything the web app takes from npm, bundled into static/vendor.js by `npm run vendor`.
export * as THREE from 'three';
export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
export { default as URDFLoader } from 'urdf-loader/src/URDFLoader.js';
