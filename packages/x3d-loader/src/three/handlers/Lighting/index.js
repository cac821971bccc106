// Lighting component: X3D's lights as three.js lights, and one AmbientLight for
// their ambient terms (see ./lights.js).
import DirectionalLightHandler from './DirectionalLight.js';
import PointLightHandler from './PointLight.js';
import SpotLightHandler from './SpotLight.js';

export const lightingHandlers = [DirectionalLightHandler, PointLightHandler, SpotLightHandler];
