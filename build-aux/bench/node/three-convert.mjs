// SPDX-License-Identifier: GPL-3.0-or-later
// The three.js peer of figure 2: BVH -> GLB in Node with three's BVHLoader and GLTFExporter,
// the whole process timed by the caller. Usage: node three-convert.mjs IN.bvh OUT.glb
import { readFileSync, writeFileSync } from 'node:fs';

import * as THREE from 'three';
import { BVHLoader } from 'three/addons/loaders/BVHLoader.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

// Node has Blob but not the browser's FileReader, which GLTFExporter reads its buffers with.
if (typeof globalThis.FileReader === 'undefined')
  globalThis.FileReader = class FileReader
  {
    readAsArrayBuffer (blob)
    {
      blob.arrayBuffer ().then ((buffer) => {
        this.result = buffer;
        this.onloadend?.({ target: this });
        this.onload?.({ target: this });
      });
    }

    readAsDataURL (blob)
    {
      blob.arrayBuffer ().then ((buffer) => {
        this.result = `data:${blob.type || 'application/octet-stream'};base64,`
                      + Buffer.from (buffer).toString ('base64');
        this.onloadend?.({ target: this });
        this.onload?.({ target: this });
      });
    }
  };

const [src, dst] = process.argv.slice (2);
const result = new BVHLoader ().parse (readFileSync (src, 'utf8'));
const root = result.skeleton.bones[0];
const scene = new THREE.Scene ();
scene.add (root);
// The exporter animates the nodes its tracks name: the loader names tracks after the bones.
new GLTFExporter ().parse (
  scene,
  (glb) => writeFileSync (dst, Buffer.from (glb)),
  (error) => {
    console.error (error);
    process.exit (1);
  },
  { binary: true, animations: [result.clip] });
