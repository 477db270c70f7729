import { watchShaderErrors } from '../editor/shaderErrors';
import type { WebGLRenderer } from 'three';

/**
 * Everything the page has to say in the lab's status line, by source (the URL, the models,
 * the conversion, the renderer): each source's list replaces its last, and the status line
 * shows them all. A message repeated every frame is shown once.
 */
export class Problems {
  private readonly sources = new Map<string, string[]>();
  private shown = '';

  constructor(private readonly report: (messages: string[]) => void) {}

  set(source: string, messages: string[]): void {
    this.sources.set(source, messages);
    this.flush();
  }

  /** Adds one message to a source, unless it is there already. */
  add(source: string, message: string): void {
    const list = this.sources.get(source) ?? [];
    if (list.includes(message)) return;
    this.set(source, [...list, message]);
  }

  private flush(): void {
    const all = [...this.sources.values()].flat();
    const key = all.join('\n');
    if (key === this.shown) return;
    this.shown = key;
    this.report(all);
  }

  /** Shader compile and link errors, which three would only log, go to the status line. */
  watchShaders(renderer: WebGLRenderer): () => void {
    return watchShaderErrors(renderer, (message) => {
      this.add('shaders', `A shader did not compile; its meshes are not drawn — ${message.split('\n')[0].trim()}`);
    });
  }
}
