// A draft that was being checked when the page died is not run again on load. Before a
// check a page marks the code it is about to run; after the verdict it clears the mark. On
// load, a draft whose mark is still there (the page froze or crashed during its check) is
// shown with a message and a button to run it, instead of being run.
//
//   const flight = inFlight(localStorage, 'sl-exercises');
//   const left = flight.left(id, code);   // on load: a message, or null
//   flight.begin(id, code); …check…; flight.end(id);

/** What inFlight needs of Storage (localStorage, or a Map-backed stand-in in tests). */
export interface MarkStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

export interface InFlight {
  /** Marks `code` of `id` as being checked (before the check; the mark is its hash). */
  begin(id: string, code: string): void;
  /** Clears the mark of `id` (after the verdict, whatever it was). */
  end(id: string): void;
  /** On load: the message to show when `code` of `id` was being checked when the page last stopped, else null. */
  left(id: string, code: string): string | null;
}

/** 32-bit FNV-1a, 8 hex digits: the mark names the code, so that a changed draft is not held back. */
const hash = (text: string) => {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193) >>> 0;
  return h.toString(16).padStart(8, '0');
};

export function inFlight(store: MarkStore, prefix: string): InFlight {
  const key = (id: string) => `${prefix}:checking:${id}`;
  // Storage can throw (quota, privacy modes): a mark that cannot be kept is no reason to stop a check.
  const safely = (f: () => void) => {
    try {
      f();
    } catch {
      /* the mark is a safety net only */
    }
  };
  return {
    begin: (id, code) => safely(() => store.setItem(key(id), hash(code))),
    end: (id) => safely(() => store.removeItem(key(id))),
    left(id, code) {
      let mark: string | null = null;
      safely(() => (mark = store.getItem(key(id))));
      if (mark === null) return null;
      return mark === hash(code)
        ? 'This code was being checked when the page last stopped (it may loop for too long), so it was not run again. Press Run to check it.'
        : null;
    },
  };
}
