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
 * The Exercises page (src/lab/pages/exercises, or src/course once moved) is integrated here
 * only for its share links (shareLink.ts decodes through inflateLimited/checkSourceSize).
 * Its grader's integration point is Grader.shaderPictures(ex, code):
 *   1. refuse `guardLoops(code.vertex|fragment).unguarded` (reason in words);
 *   2. build the ShaderMaterial from `guardStage(code.vertex, 'vertex', { numberLines: withLineNumbers }).text`
 *      (and the fragment likewise) instead of `withLineNumbers(code…)`, with
 *      `uniforms.slGuardCheck = { value: false }`;
 *   3. before drawing the views at GRADE_SIZE, draw the first view at 32×32 with
 *      slGuardCheck.value = true, readGuardPicture() the pixels, and if guardVerdict() says
 *      something, show it as the verdict (not a picture); a 128×128 draw of a loop that
 *      spends its whole budget takes 0.3–2.3 s on SwiftShader, the 32×32 check 25–200 ms
 *      (test/browser/guard.solutions.test.ts draws every solution guarded: 0/255);
 *   4. wrap the check in inFlight: begin(ex.id, code) before, end(ex.id) after; on load,
 *      left(ex.id, draft) !== null → show the draft and the message with a Run button.
 * Measured figures and why a single small check draw and not tiles: see guardShader.ts
 * and src/lab/pages/editor/guardCheck.ts.
 */
export { GUARD_BUDGET, GUARD_CHECK_UNIFORM, guardStage, type GuardedStage, type GuardOptions, type GuardStage } from './guardShader';
export { guardVerdict, readGuardPicture, type GuardReading } from './checkPicture';
export { GUARD_DISCARD, GUARD_STEP, guardLoops, type LoopRewrite, type Unguarded } from './loopGuard';
export { checkSourceSize, inflateLimited, InflateLimitError, MAX_INFLATED_BYTES, MAX_SOURCE_CHARS } from './sourceSize';
export { inFlight, type InFlight, type MarkStore } from './inFlight';
