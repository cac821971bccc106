// Density-following point sizes, the material's `densitySize` feature: each
// splat at least densitySizeScale × the spacing of the finest octree level
// drawn where the point lies (density-tree.js encodes the drawn tree as a
// texture; shaders/density_size.glsl.js walks it). The material installs this
// module's properties; with the feature off, USE_DENSITY_SIZE is not defined and
// none of its shader code is compiled.
import { DataTexture, Matrix4, NearestFilter, RGBAIntegerFormat, UnsignedIntType } from 'three';
import { encodeDensityTree } from './density-tree.js';

/** The tree texture of encodeDensityTree's texels. */
function densityTexture({ data, width, height }) {
	const texture = new DataTexture(data, width, height, RGBAIntegerFormat, UnsignedIntType);
	texture.internalFormat = 'RGBA32UI';
	texture.minFilter = texture.magFilter = NearestFilter;
	texture.generateMipmaps = false;
	texture.needsUpdate = true;
	return texture;
}

/** A number property proxying the uniform of its name. */
const uniformProperty = (name) => ({
	get() {
		return this.uniforms[name].value;
	},
	set(value) {
		this.uniforms[name].value = value;
	},
	configurable: true,
});

/** The density-size module the material installs (see PointPropertiesMaterial.js). */
export const densitySize = {
	uniforms() {
		return {
			densityTree: { value: null },
			densityCubeFromView: { value: new Matrix4() },
			densitySizeScale: { value: 2 },
			densitySizeMax: { value: 64 },
			densityGrowthScale: { value: 1 },
		};
	},

	init(material) {
		material._densitySize = { enabled: false };
		/** densitySize: from world coordinates to the octree's root cube, [0, 1]³ (see setDensityTree). */
		material.densityCubeFromWorld = new Matrix4();
	},

	copy(material, source) {
		material._densitySize = { ...source._densitySize };
		material.densityCubeFromWorld = source.densityCubeFromWorld.clone();
		// Its own tree texture: the cloned uniform would share the source's texels.
		const tree = source.uniforms.densityTree.value;
		material.uniforms.densityTree.value = tree
			? densityTexture({ ...tree.image, data: tree.image.data.slice() })
			: null;
	},

	defines(material) {
		return material._densitySize.enabled ? { USE_DENSITY_SIZE: '' } : {};
	},

	/** The camera's part of the walk: view coordinates to the root cube. */
	onBeforeRender(material, renderer, scene, camera) {
		if (material._densitySize.enabled && camera)
			material.uniforms.densityCubeFromView.value.multiplyMatrices(
				material.densityCubeFromWorld,
				camera.matrixWorld,
			);
	},

	dispose(material) {
		material.uniforms.densityTree.value?.dispose();
	},

	install(prototype) {
		Object.defineProperties(prototype, {
			/**
			 * Density-following sizes: each splat at least densitySizeScale × the spacing of
			 * the finest level drawn where it lies (setDensityTree), projected to pixels.
			 * Off by default: PointProperties' size alone, exactly as X3D says.
			 */
			densitySize: {
				get() {
					return this._densitySize.enabled;
				},
				set(value) {
					const enabled = Boolean(value);
					// Until setDensityTree: one node of spacing 0, so PointProperties' size alone.
					if (enabled && !this.uniforms.densityTree.value) this.setDensityTree({ spacing: 0 });
					if (this._densitySize.enabled === enabled) return;
					this._densitySize.enabled = enabled;
					this._updateFeatures();
				},
				configurable: true,
			},
			densitySizeScale: uniformProperty('densitySizeScale'),
			densitySizeMax: uniformProperty('densitySizeMax'),
			densityGrowthScale: uniformProperty('densityGrowthScale'),
		});

		/**
		 * The drawn octree for densitySize: `root` is `{ spacing, children: [{ octant, spacing,
		 * children }, …] }` (spacings in world units), `cubeFromWorld` maps world
		 * coordinates to its root cube [0, 1]³. A single `{ spacing }` gives every point that spacing.
		 * @param {import('./density-tree.js').DensityTreeNode} root
		 * @param {Matrix4} [cubeFromWorld]
		 */
		prototype.setDensityTree = function setDensityTree(root, cubeFromWorld) {
			const encoded = encodeDensityTree(root);
			const texture = this.uniforms.densityTree.value;
			if (
				texture &&
				texture.image.width === encoded.width &&
				texture.image.height === encoded.height
			) {
				texture.image.data.set(encoded.data);
				texture.needsUpdate = true;
			} else {
				texture?.dispose();
				this.uniforms.densityTree.value = densityTexture(encoded);
			}
			if (cubeFromWorld) this.densityCubeFromWorld.copy(cubeFromWorld);
			return this;
		};
	},
};
