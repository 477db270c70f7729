import './lightCost.css';
import { CLUSTER_THRESHOLD } from '../../../index';
import { LIGHT_COST_TEXT } from './explanation';

// The bench's plot, drawn by scripts/lightsPlot.ts from bench/results/lights.json; absent until someone runs them.
const plots = import.meta.glob<string>('../../assets/lights-cost.svg', { query: '?url', import: 'default', eager: true });

/** The Lighting page's "cost against light count" section, under the controls: the text and the plot, or how to make it. */
export function addLightCostSection(host: HTMLElement): () => void {
  const section = document.createElement('details');
  section.className = 'lighting-cost';
  const summary = document.createElement('summary');
  summary.textContent = 'Cost against light count';
  section.append(summary);
  for (const text of LIGHT_COST_TEXT) section.append(Object.assign(document.createElement('p'), { textContent: text }));
  const url = Object.values(plots)[0];
  if (url) {
    const img = Object.assign(document.createElement('img'), {
      src: url,
      alt: `Milliseconds per frame against the number of lights, from npm run bench -- lights: ours with clustered culling, ours with culling off (every pixel loops over every light), and three's MeshPhongMaterial. Clustering starts at ${CLUSTER_THRESHOLD} lights.`,
    });
    img.className = 'lighting-cost-plot';
    section.append(img);
  } else {
    section.append(Object.assign(document.createElement('p'), { className: 'lighting-cost-missing', textContent: 'Run npm run bench -- lights to draw this plot (then npx tsx scripts/lightsPlot.ts).' }));
  }
  host.append(section);
  return () => section.remove();
}
