// Compiled by `pnpm typecheck` (tsc): the packages' declarations must resolve and type-check.
import { REVISION as loaderRevision } from '@pointprops/x3d-loader';
import { REVISION as materialRevision } from '@pointprops/pointprops-material';

const revisions: string[] = [loaderRevision, materialRevision];
export default revisions;
