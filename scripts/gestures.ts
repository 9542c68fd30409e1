// `npm run gestures`: rewrites the README's gesture table (between <!-- gestures:begin --> and
// <!-- gestures:end -->) from the keymap (web/app/keys/keymap.ts). The rest of the README is
// left as it is; without the markers nothing is written and the command fails.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { GESTURES_BEGIN, GESTURES_END, withGestureTable } from '../web/app/keys/gesture_table';

const path = fileURLToPath(new URL('../README.md', import.meta.url));
const readme = readFileSync(path, 'utf8');
const next = withGestureTable(readme);
if (next === null) {
  console.error(`README.md has no ${GESTURES_BEGIN} … ${GESTURES_END} block: add the two markers where the gesture table goes.`);
  process.exit(1);
}
if (next === readme) console.log('README.md: the gesture table is up to date.');
else {
  writeFileSync(path, next);
  console.log('README.md: gesture table rewritten from the keymap.');
}
