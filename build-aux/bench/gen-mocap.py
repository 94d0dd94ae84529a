#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the seeded mocap-like BVH files the benchmarks convert and reduce (figures 2, 3, 5):
# a skeleton of chains hanging from random earlier joints, in centimetres, root with 6
# channels and the others with 3, smooth motion with a little capture noise.
# Usage: gen-mocap.py OUT.bvh JOINTS FRAMES FPS SEED
import math
import random
import sys


def generate(out, n_joints, n_frames, fps, seed):
    rand = random.Random(seed)
    parents = [-1]
    for j in range(1, n_joints):
        # Chains of four (a limb, a spine, a finger), each from a random earlier joint.
        parents.append(rand.randrange(j) if j % 4 == 1 else j - 1)
    children = [[] for _ in range(n_joints)]
    for j, p in enumerate(parents[1:], 1):
        children[p].append(j)
    offsets = [(0.0, 95.0, 0.0)] + [
        (rand.uniform(-3, 3), rand.uniform(4, 12), rand.uniform(-3, 3)) for _ in range(1, n_joints)
    ]

    lines = ["HIERARCHY"]
    order = []

    def joint(j, depth):
        pad = "\t" * depth
        lines.append(f"{pad}{'ROOT' if j == 0 else 'JOINT'} joint{j}")
        lines.append(pad + "{")
        o = offsets[j]
        lines.append(f"{pad}\tOFFSET {o[0]:.4f} {o[1]:.4f} {o[2]:.4f}")
        if j == 0:
            lines.append(f"{pad}\tCHANNELS 6 Xposition Yposition Zposition "
                         "Zrotation Xrotation Yrotation")
        else:
            lines.append(f"{pad}\tCHANNELS 3 Zrotation Xrotation Yrotation")
        order.append(j)
        for c in children[j]:
            joint(c, depth + 1)
        if not children[j]:
            lines.append(f"{pad}\tEnd Site")
            lines.append(pad + "\t{")
            lines.append(f"{pad}\t\tOFFSET 0.0000 {rand.uniform(3, 8):.4f} 0.0000")
            lines.append(pad + "\t}")
        lines.append(pad + "}")

    joint(0, 0)
    # Per joint and axis: base angle, amplitude, frequency (Hz), phase; degrees.
    motion = [[(rand.uniform(-20, 20), rand.uniform(5, 60), rand.uniform(0.2, 1.5),
                rand.uniform(0, 2 * math.pi)) for _ in range(3)] for _ in range(n_joints)]
    lines.append("MOTION")
    lines.append(f"Frames: {n_frames}")
    lines.append(f"Frame Time: {1.0 / fps:.7f}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
        for i in range(n_frames):
            t = i / fps
            values = [40 * math.sin(0.3 * t), 95 + 3 * math.sin(4 * t), 120 * t / (n_frames / fps)]
            for j in order:
                for base, amp, freq, phase in motion[j]:
                    values.append(base + amp * math.sin(2 * math.pi * freq * t + phase)
                                  + rand.gauss(0, 0.05))
            f.write(" ".join(f"{v:.4f}" for v in values) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit("usage: gen-mocap.py OUT.bvh JOINTS FRAMES FPS SEED")
    generate(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]))
