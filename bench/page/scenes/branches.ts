import { renderer } from '../../../tools/page/gl';
import { lectureCases, measureCosts, type CostTable } from '../../../src/lab/pages/branches/timing';

export interface BranchesBenchArgs {
  work: number;
  size: number;
  rounds: number;
  wallClock: boolean;
}

/** The Branches page's cost table (the same cases and measurement), for `npm run bench -- branches`. */
export function branchesCosts(args: BranchesBenchArgs): Promise<CostTable> {
  return measureCosts(renderer(64, 64), lectureCases(args.work), { size: args.size, rounds: args.rounds, wallClock: args.wallClock });
}
