import type { Controller } from 'lil-gui';
import { allowedText, type ParamSpec } from '../../params/schema';

/** An option name as words, for schema entries without a `label`: 'dir.intensity' → 'intensity', 'specularModel' → 'specular model'. */
export function readableName(name: string): string {
  const last = name.split('.').pop() ?? name;
  return last
    .replace(/([a-z0-9])([A-Z])/g, '$1 $2')
    .replace(/([A-Z]+)([A-Z][a-z])/g, '$1 $2')
    .toLowerCase();
}

/** The lecture's symbol as DOM: 'c_d' → c with a subscript d (built from text nodes, never HTML). */
export function symbolElement(symbol: string): HTMLElement {
  const span = document.createElement('span');
  span.className = 'lab-symbol';
  const [base, ...sub] = symbol.split('_');
  span.append(base);
  if (sub.length) {
    const s = document.createElement('sub');
    s.textContent = sub.join('_');
    span.append(s);
  }
  return span;
}

/**
 * Names a control in the lecture's words with its symbol ("diffuse colour c_d"); the API name,
 * the schema's doc and what is allowed go in the tooltip, so the label never hides the name a
 * script or URL uses.
 */
export function labelControl(c: Controller, name: string, spec: ParamSpec): void {
  c.name(spec.label ?? readableName(name));
  if (spec.symbol) c.$name.append(' ', symbolElement(spec.symbol));
  c.domElement.title = `${name} — ${spec.doc}\nAllowed: ${allowedText(spec)}.`;
  c.domElement.dataset.option = name;
}
