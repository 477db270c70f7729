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
      if (raised) return;
      raised = true;
      document.body.dataset.rendered = id;
    },
    clear() {
      if (raised) delete document.body.dataset.rendered;
      raised = false;
    },
  };
}
