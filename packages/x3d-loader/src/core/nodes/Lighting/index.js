// The Lighting component's node types.
import DirectionalLight from './DirectionalLight.js';
import PointLight from './PointLight.js';
import SpotLight from './SpotLight.js';

export { DirectionalLight, PointLight, SpotLight };
export const lightingNodes = [DirectionalLight, PointLight, SpotLight];
