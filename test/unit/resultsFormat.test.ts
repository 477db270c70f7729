// The results file's checks (src/course/resultsFormat.ts): a good file reads back as written;
// each kind of bad file is refused with the path of the field at fault, its value and what is
// allowed. The expected messages are written out here, not built from the module's text.
import { describe, expect, it } from 'vitest';
import { parseResults, ResultsFormatError, validateResults } from '../../src/course/resultsFormat';

const attempt = { code: { vertex: 'void main() {}', fragment: 'void main() {}' }, status: 'fail', at: '2026-12-21T23:10:00Z' };
const good = {
  format: 'shading-lab-results/1',
  exercises: [
    { set: 'Lecture 22', id: 'diffuse', status: 'pass', attempts: [attempt, { ...attempt, status: 'pass' }] },
    { set: 'Lecture 22', id: 'phong', status: 'untried', attempts: [] },
  ],
};
const withExercise = (e: object) => ({ ...good, exercises: [{ set: 'S', id: 'a', status: 'fail', attempts: [], ...e }] });
const refusal = (v: unknown) => {
  try {
    validateResults(v);
  } catch (e) {
    expect(e).toBeInstanceOf(ResultsFormatError);
    return [(e as ResultsFormatError).field, (e as Error).message];
  }
  throw new Error('accepted');
};

describe('shading-lab-results/1', () => {
  it('reads a good file back as written', () => {
    expect(parseResults(JSON.stringify(good))).toEqual(good);
  });

  it('refuses what is not a results file, naming the field', () => {
    expect(() => parseResults('{ "format": ')).toThrow(/^not JSON/);
    expect(refusal([])).toEqual(['', 'a results file is a JSON object; got a list']);
    expect(refusal({ ...good, format: 'shading-lab-results/2' })).toEqual(['format', 'format: got "shading-lab-results/2"; allowed: "shading-lab-results/1"']);
    expect(refusal({ format: good.format })).toEqual(['exercises', 'exercises: got nothing; allowed: a list of exercise results']);
    expect(refusal(withExercise({ status: 'done' }))[1]).toBe('exercises[0].status: got "done"; allowed: one of "pass", "fail", "untried"');
    expect(refusal(withExercise({ id: '' }))[1]).toBe('exercises[0].id: got an empty string; allowed: a non-empty string');
    expect(refusal(withExercise({ set: 7 }))[1]).toBe('exercises[0].set: got 7; allowed: a string');
    expect(refusal(withExercise({ attempts: {} }))[1]).toBe('exercises[0].attempts: got an object; allowed: a list of attempts (empty when untried)');
    expect(refusal(withExercise({ attempts: [{ ...attempt, code: { vertex: '' } }] }))[1]).toBe('exercises[0].attempts[0].code.fragment: got nothing; allowed: a string');
    expect(refusal(withExercise({ attempts: [{ ...attempt, status: 'untried' }] }))[1]).toBe('exercises[0].attempts[0].status: got "untried"; allowed: one of "pass", "fail"');
    expect(refusal(withExercise({ attempts: [{ ...attempt, at: 'yesterday' }] }))[1]).toMatch(/^exercises\[0\]\.attempts\[0\]\.at: got "yesterday"; allowed: a date/);
    expect(refusal(withExercise({ status: 'untried', attempts: [attempt] }))[1]).toBe('exercises[0].status: got "untried" with 1 attempt(s); allowed: "untried" only with no attempts');
    expect(refusal({ ...good, exercises: [good.exercises[0], good.exercises[0]] })[1]).toBe('exercises[1]: repeats set "Lecture 22", id "diffuse" of exercises[0]; allowed: each exercise once');
  });

  it('shows a long value cut short, as text', () => {
    const [, message] = refusal(withExercise({ status: `<b>${'x'.repeat(200)}</b>` }));
    expect(message.length).toBeLessThan(160);
    expect(message).toContain('"<b>xxx');
  });
});
