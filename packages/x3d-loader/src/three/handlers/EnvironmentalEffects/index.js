// EnvironmentalEffects component: Background and Fog, as result entries the
// loader applies to the scene (they build no objects).
import BackgroundHandler from './Background.js';
import FogHandler from './Fog.js';

export const environmentHandlers = [BackgroundHandler, FogHandler];
