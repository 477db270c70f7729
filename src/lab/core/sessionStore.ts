// What the lab keeps for a browser tab (sessionStorage): the user's camera view per page, the
// magnifier's choice. A fresh tab — a test, a demo claim, a shared link — starts from defaults.
// Storage can be refused (privacy modes): the lab then keeps the values for this load only.
const PREFIX = 'shading-lab.';
const fallback = new Map<string, string>();

/** What the tab keeps under `key`: nothing, or text that is JSON (its value) or not (readable: false). */
export function readSessionEntry(key: string): { found: false } | { found: true; readable: boolean; value: unknown } {
  let text: string | null | undefined;
  try {
    text = sessionStorage.getItem(PREFIX + key);
  } catch {
    text = fallback.get(key);
  }
  if (text == null) return { found: false };
  try {
    return { found: true, readable: true, value: JSON.parse(text) };
  } catch {
    return { found: true, readable: false, value: undefined };
  }
}

export function readSession(key: string): unknown {
  let text: string | null | undefined;
  try {
    text = sessionStorage.getItem(PREFIX + key);
  } catch {
    text = fallback.get(key);
  }
  if (text == null) return undefined;
  try {
    return JSON.parse(text);
  } catch {
    return undefined;
  }
}

export function writeSession(key: string, value: unknown): void {
  const text = JSON.stringify(value);
  try {
    if (value === undefined) sessionStorage.removeItem(PREFIX + key);
    else sessionStorage.setItem(PREFIX + key, text);
  } catch {
    if (value === undefined) fallback.delete(key);
    else fallback.set(key, text);
  }
}
