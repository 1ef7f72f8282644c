// Loads a BVH with three.js's BVHLoader, poses its skeleton frame by frame from the loaded clip,
// and checks the fingertip end site's world position against the session's path (x 100, cm).
// Usage: node bvh_fingertip.mjs THREE_DIR FILE.bvh SESSION_motion.tsv; exit 0 when every valid
// frame is within 1 mm, printing "frames N max_error_mm E".
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [threeDir, bvhPath, motionPath] = process.argv.slice(2);
const { BVHLoader } = await import(
  pathToFileURL(`${threeDir}/examples/jsm/loaders/BVHLoader.js`).href);

const { skeleton, clip } = new BVHLoader().parse(readFileSync(bvhPath, 'utf8'));
const bones = Object.fromEntries(skeleton.bones.map((b) => [b.name, b]));
const tip = bones.ENDSITE;
const root = bones.Shoulder;
if (!tip || !root) throw new Error('no Shoulder root or end site in the skeleton');

// The session's columns, by name from its channels.tsv.
const channels = readFileSync(motionPath.replace(/_motion\.tsv$/, '_channels.tsv'), 'utf8')
  .trim().split('\n').slice(1).map((line) => line.split('\t')[0]);
const col = (name) => channels.indexOf(name);
const rows = readFileSync(motionPath, 'utf8').trim().split('\n').map((l) => l.split('\t'));

const times = clip.tracks[0].times;
if (times.length !== rows.length) {
  throw new Error(`${times.length} frames for ${rows.length} samples`);
}
let worst = 0;
let checked = 0;
for (let i = 0; i < times.length; ++i) {
  for (const track of clip.tracks) {
    const [name, property] = track.name.split('.');
    if (property === 'position') bones[name].position.fromArray(track.values, 3 * i);
    else bones[name].quaternion.fromArray(track.values, 4 * i);
  }
  root.updateMatrixWorld(true);
  const row = rows[i];
  // Clip times are float32: 8 us apart at 100 s, far below a frame period.
  if (Math.abs(Number(row[col('latency')]) - times[i]) > 1e-4) {
    throw new Error(`frame ${i} at ${times[i]} s, sample at ${row[col('latency')]} s`);
  }
  if (row[col('finger_x')] === 'n/a') continue;
  const p = tip.getWorldPosition(tip.position.clone());
  const dx = p.x - 100 * Number(row[col('finger_x')]);
  const dy = p.y - 100 * Number(row[col('finger_y')]);
  const dz = p.z - 100 * Number(row[col('finger_z')]);
  worst = Math.max(worst, 10 * Math.hypot(dx, dy, dz));  // cm to mm
  ++checked;
}
console.log(`frames ${times.length} checked ${checked} max_error_mm ${worst.toFixed(6)}`);
process.exit(worst <= 1.0 && checked > 0 ? 0 : 1);
