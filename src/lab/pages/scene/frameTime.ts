/** Frames the readout takes its median over. */
export const FRAME_WINDOW = 30;

/**
 * Frame time as the user feels it: the interval between consecutive animation frames (which
 * includes the GPU's work, unlike timing renderer.render), the median of the last
 * FRAME_WINDOW, so one slow frame (a compile) does not swing the number.
 */
export function createFrameTime(host: HTMLElement) {
  const line = document.createElement('div');
  line.className = 'scene-frame-time';
  const value = document.createElement('b');
  const over = document.createElement('span');
  line.append('frame time ', value, over);
  host.append(line);
  const intervals: number[] = [];
  let last: number | null = null;
  value.textContent = '…';
  return {
    /** Called once a frame with the animation frame's timestamp (ms). */
    tick(timeMs: number): void {
      if (last !== null) intervals.push(timeMs - last);
      last = timeMs;
      if (intervals.length > FRAME_WINDOW) intervals.shift();
      if (!intervals.length) return;
      const sorted = [...intervals].sort((a, b) => a - b);
      const median = sorted[sorted.length >> 1];
      value.textContent = `${median.toFixed(1)} ms`;
      over.textContent = ` (median of the last ${intervals.length} frames)`;
      line.dataset.ms = median.toFixed(2);
    },
    /** Forgets the frames so far (the scene changed: old intervals would mix two costs). */
    reset(): void {
      intervals.length = 0;
      last = null;
      value.textContent = '…';
      over.textContent = '';
      delete line.dataset.ms;
    },
  };
}
