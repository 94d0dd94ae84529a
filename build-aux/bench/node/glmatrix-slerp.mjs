// SPDX-License-Identifier: GPL-3.0-or-later
// The gl-matrix peer of the slerp figure: ns per quat.slerp call over 1M calls (inputs from a
// pool that stays in cache, as bench-rotation does), median of 7 runs of process CPU time,
// and its largest error
// against the exact slerp. Prints one JSON object.
import { glMatrix, quat } from 'gl-matrix';

const CALLS = 1000000, POOL = 4096, RUNS = 7;

function rng (seed)
{
  return () => {
    seed |= 0;
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul (seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul (t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomQuat (r)
{
  const u1 = r (), u2 = r (), u3 = r ();
  const r1 = Math.sqrt (1 - u1), r2 = Math.sqrt (u1);
  return [r1 * Math.sin (2 * Math.PI * u2), r1 * Math.cos (2 * Math.PI * u2),
          r2 * Math.sin (2 * Math.PI * u3), r2 * Math.cos (2 * Math.PI * u3)];
}

function exactSlerp (a, b, u)
{
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], s = 1;
  if (d < 0)
    {
      d = -d;
      s = -1;
    }
  const p = [0, 1, 2, 3].map ((k) => s * b[k] - d * a[k]);
  const theta = Math.atan2 (Math.hypot (...p), d);
  const wa = theta > 0 ? Math.sin ((1 - u) * theta) / Math.sin (theta) : 1 - u;
  const wb = theta > 0 ? Math.sin (u * theta) / Math.sin (theta) : u;
  return [0, 1, 2, 3].map ((k) => wa * a[k] + wb * s * b[k]);
}

function angleBetween (q, r)
{
  const nq = Math.hypot (...q), nr = Math.hypot (...r);
  let dm = 0, ds = 0;
  for (let k = 0; k < 4; k++)
    {
      dm += (q[k] / nq - r[k] / nr) ** 2;
      ds += (q[k] / nq + r[k] / nr) ** 2;
    }
  return 4 * Math.atan2 (Math.sqrt (Math.min (dm, ds)), Math.sqrt (Math.max (dm, ds)));
}

const r = rng (1998);
const qa = [], qb = [], ts = new Float64Array (POOL);
for (let i = 0; i < POOL; i++)
  {
    const a = randomQuat (r), b = randomQuat (r);
    qa.push (quat.fromValues (...a));
    qb.push (quat.fromValues (...b));
    ts[i] = r ();
  }

let maxErr = 0;
const out = quat.create ();
for (let i = 0; i < 200000; i++)
  {
    const a = qa[i % POOL], b = qb[(i * 7) % POOL], t = ts[i % POOL];
    quat.slerp (out, a, b, t);
    maxErr = Math.max (maxErr, angleBetween (Array.from (out), exactSlerp (Array.from (a),
                                                                           Array.from (b), t)));
  }

const runs = [];
let sink = 0;
for (let k = 0; k <= RUNS; k++)
  {
    const t0 = process.cpuUsage ();
    for (let i = 0; i < CALLS; i++)
      {
        quat.slerp (out, qa[i % POOL], qb[(i * 7) % POOL], ts[i % POOL]);
        sink += out[0];
      }
    const u = process.cpuUsage (t0);
    const ns = (u.user + u.system) * 1e3 / CALLS;
    if (k > 0) // the first run warms the JIT up
      runs.push (ns);
  }
runs.sort ((a, b) => a - b);
console.log (JSON.stringify ({ slerp_ns: runs[RUNS >> 1], max_error_rad: maxErr,
                               array_type: glMatrix.ARRAY_TYPE.name, sink: sink !== 0 }));
