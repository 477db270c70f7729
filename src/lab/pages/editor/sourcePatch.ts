// An edit of a shader as a short text for the URL: the one run of lines that changed
// (everything between the common first and last lines), plus a hash of the source it was
// made against, so a link made with another version of the library is refused, not misapplied.

/** 32-bit FNV-1a of the text, as 8 hex digits. */
export function sourceHash(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, '0');
}

/** '' when edited equals original, else `hash:firstLine:removedCount:insertedCount:insertedText`. */
export function makePatch(original: string, edited: string): string {
  if (original === edited) return '';
  const a = original.split('\n');
  const b = edited.split('\n');
  let start = 0;
  while (start < a.length && start < b.length && a[start] === b[start]) start++;
  let endA = a.length;
  let endB = b.length;
  while (endA > start && endB > start && a[endA - 1] === b[endB - 1]) {
    endA--;
    endB--;
  }
  return `${sourceHash(original)}:${start}:${endA - start}:${endB - start}:${b.slice(start, endB).join('\n')}`;
}

/** The edited text back from original + patch; throws an Error saying what is wrong. */
export function applyPatch(original: string, patch: string): string {
  if (patch === '') return original;
  const m = /^([0-9a-f]{8}):(\d+):(\d+):(\d+):([\s\S]*)$/.exec(patch);
  if (!m) throw new Error('it is not of the form hash:line:removed:inserted:text');
  const [hash, start, removed, count] = [m[1], Number(m[2]), Number(m[3]), Number(m[4])];
  if (hash !== sourceHash(original)) throw new Error('it was made to another version of this shader');
  const lines = original.split('\n');
  if (start + removed > lines.length) throw new Error(`it replaces lines ${start + 1}–${start + removed}, past the shader's ${lines.length}`);
  const inserted = count === 0 ? [] : m[5].split('\n');
  if (inserted.length !== count) throw new Error(`it says ${count} new lines but holds ${inserted.length}`);
  lines.splice(start, removed, ...inserted);
  return lines.join('\n');
}
