// The EnvironmentalEffects component's node types.
import Background from './Background.js';
import Fog from './Fog.js';

export { Background, Fog };
export const environmentalEffectsNodes = [Background, Fog];
