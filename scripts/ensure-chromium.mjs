// Makes sure a Chromium is there before browser tests or benchmarks run. On Debian as
// root it installs one with apt-get; anywhere else it says exactly what is missing.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { findChromium } from './chromium.mjs';

let found;
try {
  found = findChromium();
} catch (e) {
  console.error(`shading-lab: ${e.message}`);
  process.exit(1);
}
if (found) process.exit(0);

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (isRoot && existsSync('/usr/bin/apt-get')) {
  console.log('shading-lab: no Chromium found; installing Debian\'s chromium with apt-get (once)…');
  execSync('apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium', { stdio: 'inherit' });
  if (findChromium()) process.exit(0);
}
console.error(
  'shading-lab: the browser tests need Chromium and none was found.\n' +
    '  Debian/Ubuntu: sudo apt-get update && sudo apt-get install -y chromium\n' +
    '  Or point CHROME_PATH at a Chromium or Chrome binary: CHROME_PATH=/path/to/chrome npm test',
);
process.exit(1);
