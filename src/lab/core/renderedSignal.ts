/**
 * A page's "rendered" signal, which tests and tools wait on instead of a fixed time:
 * document.body.dataset.rendered = the page's id, raised once per mount when its first
 * complete frame is drawn, and cleared when the page goes.
 */
export function renderedSignal(id: string): { raise(): void; clear(): void } {
  delete document.body.dataset.rendered;
  let raised = false;
  return {
    raise() {
      // A compile pass (viewport.ts) draws nothing: the frame that raises is the one after it.
      if (raised || compiling > 0) return;
      raised = true;
      document.body.dataset.rendered = id;
    },
    clear() {
      if (raised) delete document.body.dataset.rendered;
      raised = false;
    },
  };
}

let compiling = 0;

/** While held, no page raises its rendered signal (its frame compiled programs and drew nothing). Returns the release. */
export function holdRendered(): () => void {
  compiling++;
  let held = true;
  return () => {
    if (held) compiling--;
    held = false;
  };
}
