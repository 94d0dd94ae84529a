// SPDX-License-Identifier: GPL-3.0-or-later
// The three.js peer of figure 1: AnimationMixer sampling the clip bench-sample wrote (same
// keys, same skeleton), forward at 60 Hz and random seeks: the mixer's update (each bone's
// local quaternion and position, the work bench-sample times with b_sample_clip_local), and on
// its own the scene's updateMatrixWorld (the world matrices, b_pose_compute_world's work),
// with the error of its slerp against the exact one.
// Usage: node build-aux/bench/node/three-sample.mjs CLIP.json [...]
// Prints one JSON object a clip.
import * as THREE from 'three';
import { readFileSync } from 'node:fs';

const RUNS = 9;
const PLAY_RATE = 60;

function median (values)
{
  const v = [...values].sort ((a, b) => a - b);
  const n = v.length;
  return n % 2 ? v[(n - 1) / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// CPU time in seconds (user + system) of this single-threaded process.
function cpuSeconds ()
{
  const u = process.cpuUsage ();
  return (u.user + u.system) * 1e-6;
}

// A seeded generator (mulberry32), so the seeks are the same from run to run.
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

// Exact slerp of the double keys (closed form after the hemisphere flip).
function exactSlerp (a, b, u)
{
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  let s = 1;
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
      const a = q[k] / nq, b = r[k] / nr;
      dm += (a - b) ** 2;
      ds += (a + b) ** 2;
    }
  return 4 * Math.atan2 (Math.sqrt (Math.min (dm, ds)), Math.sqrt (Math.max (dm, ds)));
}

function build (clipData, interpolation)
{
  const bones = clipData.bones.map ((b) => {
    const bone = new THREE.Bone ();
    bone.name = b.name;
    bone.position.set (...b.rest);
    return bone;
  });
  const roots = [];
  clipData.bones.forEach ((b, i) => {
    if (b.parent >= 0)
      bones[b.parent].add (bones[i]);
    else
      roots.push (bones[i]);
  });
  const scene = new THREE.Group ();
  roots.forEach ((r) => scene.add (r));
  const tracks = [];
  for (const r of clipData.rotations)
    tracks.push (new THREE.QuaternionKeyframeTrack (`${bones[r.bone].name}.quaternion`, r.times,
                                                    r.values, interpolation));
  for (const t of clipData.translations)
    tracks.push (new THREE.VectorKeyframeTrack (`${bones[t.bone].name}.position`, t.times, t.values,
                                                interpolation));
  const clip = new THREE.AnimationClip ('bench', clipData.duration, tracks);
  const mixer = new THREE.AnimationMixer (scene);
  mixer.clipAction (clip).play ();
  return { scene, bones, mixer };
}

function maxError (clipData, bones, t)
{
  let worst = 0;
  for (const r of clipData.rotations)
    {
      const times = r.times, n = times.length;
      let i = 0;
      while (i + 2 < n && times[i + 1] <= t)
        i++;
      const u = Math.min (1, Math.max (0, (t - times[i]) / (times[i + 1] - times[i])));
      const a = r.values.slice (4 * i, 4 * i + 4), b = r.values.slice (4 * i + 4, 4 * i + 8);
      const q = bones[r.bone].quaternion;
      worst = Math.max (worst, angleBetween ([q.x, q.y, q.z, q.w], exactSlerp (a, b, u)));
    }
  return worst;
}

function timePoses (scene, mixer, poses)
{
  const runs = [];
  for (let r = 0; r < RUNS; r++)
    {
      const t0 = cpuSeconds ();
      poses (mixer, scene);
      runs.push (t0);
      runs[r] = cpuSeconds () - t0;
    }
  return median (runs);
}

function run (path)
{
  const clipData = JSON.parse (readFileSync (path, 'utf8'));
  const nBones = clipData.bones.length;
  const perPass = Math.round (clipData.duration * PLAY_RATE);
  const nPoses = nBones >= 1000 ? perPass : 4 * perPass;
  const random = rng (8008 + nBones);
  const seeks = Array.from ({ length: nPoses }, () => random () * clipData.duration);
  const result = { bones: nBones };

  for (const [name, interpolation] of [['hold', THREE.InterpolateDiscrete],
                                       ['slerp', THREE.InterpolateLinear]])
    {
      const { scene, bones, mixer } = build (clipData, interpolation);
      let err = 0;
      if (name === 'slerp')
        for (let i = 0; i < perPass; i++)
          {
            mixer.setTime (i / PLAY_RATE);
            err = Math.max (err, maxError (clipData, bones, i / PLAY_RATE));
          }
      // Forward: the mixer's own clock, a 60 Hz step a pose (it loops at the end).
      mixer.setTime (0);
      const forward = timePoses (scene, mixer, (m) => {
        for (let i = 0; i < nPoses; i++)
          m.update (1 / PLAY_RATE);
      });
      const seek = timePoses (scene, mixer, (m) => {
        for (let i = 0; i < nPoses; i++)
          m.setTime (seeks[i]);
      });
      // The world matrices of the pose the mixer left, as b_pose_compute_world computes them.
      const world = timePoses (scene, mixer, (m, s) => {
        for (let i = 0; i < nPoses; i++)
          s.updateMatrixWorld (true);
      });
      result[name] = { forward_us: forward * 1e6 / nPoses, random_us: seek * 1e6 / nPoses,
                       world_us: world * 1e6 / nPoses };
      if (name === 'slerp')
        result[name].max_error_rad = err;
    }
  return result;
}

for (const path of process.argv.slice (2))
  console.log (JSON.stringify (run (path)));
