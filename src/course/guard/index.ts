/**
 * Bounded student shaders: nothing a student types, a link carries or a file holds may keep
 * a page from answering. Pure (no DOM, no three); the pages draw and read back.
 *
 * - guardStage(source, stage, { budget, numberLines }) — a stage with every for / while /
 *   do…while loop guarded: one counter per invocation, shared by all loops, breaks past the
 *   budget (GUARD_BUDGET iterations a pixel). Each user line keeps its number, so the
 *   driver's errors stay at the user's lines. Guard BOTH stages of a program (the vertex
 *   stage hands its flag to the fragment stage). The program needs a uniform
 *   `slGuardCheck` (GUARD_CHECK_UNIFORM, { value: false }); while it is true the fragment
 *   stage writes the guard's flags instead of its colour.
 * - readGuardPicture(rgba) / guardVerdict(reading, …) — the check: draw the program small
 *   (32 px wide is enough) with slGuardCheck true into a cleared RGBA8 target, read it,
 *   and get what was too long, in words, or null.
 * - guardLoops(source).unguarded — loops the guard could not rewrite (a loop in a
 *   #define, a body whose end was not found): refuse to run those, saying the reason.
 * - checkSourceSize(what, text) / inflateLimited(bytes) — limits after inflating, for
 *   share links and exercise files, refused in words with the size and the limit.
 * - inFlight(localStorage, prefix) — the "checking" mark: begin(id, code) before a check,
 *   end(id) after; on load, left(id, code) gives the message for a draft that was being
 *   checked when the page died (show it with a Run button instead of running it).
 *
 * The Exercises grader (src/course/grader.ts, Grader.shaderPictures) guards every shader it
 * draws (the student's, a link's, a draft's, a file's solution and mistakes): both stages,
 * each view drawn 32×32 with slGuardCheck on before its GRADE_SIZE draw, what guardVerdict
 * says (or a full draw estimated too long) being the result in words; guardHook.ts refuses
 * what the guard cannot bound or what is too long, before anything compiles; the page's
 * checker (src/lab/pages/exercises/checker.ts) runs the grading's steps a task each (a
 * compile or a draw a task: Grader.shaderSteps, paced()), marks each check with inFlight and
 * holds code whose mark survived the page. Figures: test/browser/guard.exercises.test.ts.
 * Measured figures and why a single small check draw and not tiles: see guardShader.ts
 * and src/lab/pages/editor/guardCheck.ts.
 */
export { GUARD_BUDGET, GUARD_CHECK_UNIFORM, guardStage, type GuardedStage, type GuardOptions, type GuardStage } from './guardShader';
export { guardVerdict, readGuardPicture, type GuardReading } from './checkPicture';
export { GUARD_DISCARD, GUARD_STEP, guardLoops, type LoopRewrite, type Unguarded } from './loopGuard';
export { checkSourceSize, inflateLimited, InflateLimitError, MAX_INFLATED_BYTES, MAX_SOURCE_CHARS } from './sourceSize';
export { inFlight, type InFlight, type MarkStore } from './inFlight';
