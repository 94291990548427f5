#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes the classification models in config/models/ from the scanned meshes in
../shared/data/object-models/: 3000 points sampled uniformly over each mesh surface
(area-weighted triangles, fixed seed), in metres, written as ASCII PCD (x y z).

    python3 config/models/make_models.py [DATA_DIR]
"""
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "../../../shared/data/object-models")
POINTS = 3000  # ~1 point per 0.3 cm^2 on a soup can: denser than a Kinect view at 1 m

# (output name, mesh, scale to metres)
MODELS = [
    ("soup_can", "ycb_pybullet/YcbTomatoSoupCan/textured_simple_reoriented.obj", 1.0),
    ("coffee_can", "ycb_pybullet/YcbMasterChefCan/textured_simple_reoriented.obj", 1.0),
    ("mustard_bottle", "ycb_pybullet/YcbMustardBottle/textured_simple_reoriented.obj", 1.0),
    ("cracker_box", "ycb_pybullet/YcbCrackerBox/textured_simple_reoriented.obj", 1.0),
    ("mug", "mujoco_mug/mug.obj", 0.01),  # mug.xml scales the cm mesh by 0.01
]


def read_obj(path, scale):
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) * scale for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) for t in line.split()[1:]]
                for k in range(1, len(idx) - 1):  # fan-triangulate polygons
                    faces.append((idx[0] - 1, idx[k] - 1, idx[k + 1] - 1))
    return verts, faces


def area(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    cx = u[1] * v[2] - u[2] * v[1]
    cy = u[2] * v[0] - u[0] * v[2]
    cz = u[0] * v[1] - u[1] * v[0]
    return 0.5 * (cx * cx + cy * cy + cz * cz) ** 0.5


def sample(verts, faces, n, rng):
    weights = [area(verts[a], verts[b], verts[c]) for a, b, c in faces]
    picks = rng.choices(range(len(faces)), weights=weights, k=n)
    pts = []
    for f in picks:
        a, b, c = (verts[i] for i in faces[f])
        r1, r2 = rng.random(), rng.random()
        if r1 + r2 > 1:
            r1, r2 = 1 - r1, 1 - r2
        pts.append([a[i] + r1 * (b[i] - a[i]) + r2 * (c[i] - a[i]) for i in range(3)])
    return pts


def write_pcd(path, pts):
    with open(path, "w") as f:
        f.write("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
                "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
        f.write(f"WIDTH {len(pts)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(pts)}\n"
                "DATA ascii\n")
        for p in pts:
            f.write(f"{p[0]:.5f} {p[1]:.5f} {p[2]:.5f}\n")


def main():
    for name, mesh, scale in MODELS:
        verts, faces = read_obj(os.path.join(DATA, mesh), scale)
        pts = sample(verts, faces, POINTS, random.Random(12345))
        write_pcd(os.path.join(HERE, name + ".pcd"), pts)
        ext = [max(p[i] for p in pts) - min(p[i] for p in pts) for i in range(3)]
        print(f"{name}: {len(faces)} triangles -> {len(pts)} points, extent "
              f"{ext[0]:.3f} x {ext[1]:.3f} x {ext[2]:.3f} m")


if __name__ == "__main__":
    main()
