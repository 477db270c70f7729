// Round trips, as three's own materials make them: material.clone(), new X().copy(material),
// new MaterialLoader().setTextures(…).parse(material.toJSON()) and new ObjectLoader() on
// mesh.toJSON(). MaterialLoader.registerMaterial(type, X) is called first — three's way for a
// custom material; whether the type was known without it is reported. Each copy is drawn on
// the same sphere in the same scene as the original: the pictures must be identical.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type HarnessPage } from './harness/page';
import type { RoundTripResult as RoundTrip } from './page/scenes/citizenshipRoundTrips';
import { pixelStats } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());


const SUBJECTS = [
  ['PhongModelMaterial, brdf three: colour, specular, emissive, a map, side DoubleSide, transparent, opacity', 'phongThree'],
  ['PhongModelMaterial, classic: its own ambient, Phong highlights, world space, a fixed light, a map, DoubleSide, transparent', 'phongClassic'],
  ['TextureMaterial: lit (brdf three), own ambient, nearest, mirror, bias, DoubleSide, transparent', 'texture'],
  ['PatternMaterial: dots, box filter, lit, own ambient, DoubleSide, transparent', 'pattern'],
] as const;

describe('clone, copy and JSON round trips draw the same picture', () => {
  for (const [title, subject] of SUBJECTS) {
    it(title, async () => {
      const out = await h.call<RoundTrip>('citizenshipRoundTrip', { subject });
      const original = decodePixels(out.original);
      const report = (['clone', 'copy', 'materialLoader', 'objectLoader'] as const).map((via) => {
        const s = pixelStats(original, decodePixels(out[via]));
        return { via, max: s.max, differing: s.fractionOver(0), type: out.types[via] };
      });
      console.log(`[citizenship] round trip ${subject} (${out.types.original}; MaterialLoader knew the type before registering: ${out.knownBeforeRegistering}): ${report.map((r) => `${r.via} → ${r.type}: max ${r.max}/255, ${(r.differing * 100).toFixed(2)}% differ`).join('; ')}`);
      expect(pixelStats(original, original).coverage, 'the sphere and backdrop were drawn').toBeGreaterThan(0.5);
      expect(pixelStats(original, decodePixels(out.originalAgain)).max, 'the original drawn again, after the copies: the same picture').toBe(0);
      for (const r of report) {
        expect(r.type, `${r.via}: same material type`).toBe(out.types.original);
        expect(r.max, `${r.via}: identical picture (max difference /255)`).toBe(0);
      }
    });
  }
});
