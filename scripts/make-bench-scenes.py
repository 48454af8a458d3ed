#!/usr/bin/env python3
"""Writes the large benchmark scenes of docs/performance.md as self-contained glTF 2.0 files
(every buffer and texture embedded), generated here from fixed seeds: nothing is downloaded.
Both Tessera and ../shared/tools/glref load them (glref ignores textures).

  instances_5m.gltf  5 M triangles: 15 625 instances of 8 small meshes (rocks of 320 triangles,
                     each its own perturbation of a twice-subdivided icosahedron) on a 2 m
                     ground, seen from above at an angle. Most triangles cover less than a pixel
                     at 1280x720: the front end's work, not the pixels'.
  city.gltf          ~1 M triangles: a procedural city block, 100 buildings instanced from 6
                     prototypes whose facades have recessed windows, on streets; 5 materials
                     with 5 procedural textures (brick, concrete, glass, roof gravel, asphalt),
                     texture coordinates in metres (REPEAT).

The 1 M-triangle sphere grid is built into Tessera (`spheres_grid`) and into glref's
scenes/make_scenes.py; `tessera growth` uses its sizes spheres_grid:N.

Usage: scripts/make-bench-scenes.py OUTDIR [--rocks-per-side 125] [--buildings-per-side 10]
"""
import argparse
import base64
import json
import math
import os
import random
import sys

# The glTF writer and PNG encoder of the test suite's scenes: one source for both generators.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "scenes"))
from make_scenes import Builder, png_rgb  # noqa: E402


class SceneBuilder(Builder):
    """The test scenes' Builder, with what large scenes add: 32-bit indices, textures, a camera
    aimed at a point, a point light, and a compact file written atomically."""

    def __init__(self, name):
        super().__init__()
        self.gltf["asset"]["generator"] = "tessera scripts/make-bench-scenes.py"
        self.gltf["asset"]["extras"] = {"scene": name}

    def texture(self, name, png):
        g = self.gltf
        g.setdefault("images", []).append({"name": name, "uri": "data:image/png;base64," + base64.b64encode(png).decode()})
        g.setdefault("samplers", [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}])
        g.setdefault("textures", []).append({"source": len(g["images"]) - 1, "sampler": 0})
        return len(g["textures"]) - 1

    def rough_material(self, name, color, texture=None):
        m = self.material(name, list(color) + [1.0])
        pbr = self.gltf["materials"][m]["pbrMetallicRoughness"]
        pbr["roughnessFactor"] = 1.0
        if texture is not None:
            pbr["baseColorTexture"] = {"index": texture}
        return m

    def primitives_mesh(self, name, primitives):
        """primitives: [(positions, normals, uvs or None, indices, material)]"""
        prims = []
        for pos, nrm, uv, idx, mat in primitives:
            attrs = {"POSITION": self.vec3(pos, minmax=True), "NORMAL": self.vec3(nrm)}
            if uv is not None:
                attrs["TEXCOORD_0"] = self.accessor("2f", 5126, "VEC2", uv)
            indices = self.accessor("I", 5125, "SCALAR", [(i,) for i in idx], target=34963)  # 32-bit: prototypes pass 65 536 vertices
            prims.append({"attributes": attrs, "indices": indices, "material": mat})
        return self.mesh(name, prims)

    def camera(self, eye, target, yfov=0.9):
        # A rotation that turns the camera's -Z toward the target, +Y up (glTF cameras look down -Z).
        f = norm(sub(target, eye))
        r = norm(cross(f, (0.0, 1.0, 0.0)))
        u = cross(r, f)
        m = [[r[0], u[0], -f[0]], [r[1], u[1], -f[1]], [r[2], u[2], -f[2]]]  # columns r, u, -f
        self.gltf["cameras"] = [{"name": "overview", "type": "perspective", "perspective": {"yfov": yfov, "znear": 0.01, "zfar": 20.0}}]
        self.node(name="overview_camera", camera=0, translation=list(eye), rotation=quaternion(m))

    def light(self, position, intensity):
        self.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
        self.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [{"name": "key", "type": "point", "color": [1.0, 1.0, 1.0],
                                                                       "intensity": intensity}]}}
        self.node(name="key_light", translation=list(position), extensions={"KHR_lights_punctual": {"light": 0}})

    def write_to(self, path, triangles):
        self.gltf["asset"]["extras"]["triangles"] = triangles
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.document(), f, separators=(",", ":"))
        os.replace(tmp, path)  # atomically: a reader never sees half a scene


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a):
    n = math.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
    return (a[0] / n, a[1] / n, a[2] / n)


def quaternion(m):
    """Unit quaternion (x, y, z, w) of a rotation matrix given as rows."""
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s]
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + m[i][i] - m[j][j] - m[k][k]) * 2
    q = [0.0, 0.0, 0.0, (m[k][j] - m[j][k]) / s]
    q[i] = 0.25 * s
    q[j] = (m[j][i] + m[i][j]) / s
    q[k] = (m[k][i] + m[i][k]) / s
    return q


def y_rotation(angle):
    return [0.0, math.sin(angle / 2), 0.0, math.cos(angle / 2)]


def png(width, height, pixel):
    """An 8-bit RGB PNG of pixel(x, y) -> (r, g, b) in [0, 1]."""
    return png_rgb(width, height, lambda x, y: tuple(max(0, min(255, int(c * 255 + 0.5))) for c in pixel(x, y)))


def hash_noise(x, y, seed):
    h = (x * 374761393 + y * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65535.0


def quad(pos, nrm, uv, idx, corners, normal, uvs):
    """Appends quad a, b, c, d (counter-clockwise seen from where `normal` points)."""
    base = len(pos)
    pos += corners
    nrm += [normal] * 4
    uv += uvs
    idx += [base, base + 1, base + 2, base, base + 2, base + 3]


# --- instances_5m ------------------------------------------------------------------------------

def icosphere(subdivisions):
    t = (1.0 + math.sqrt(5.0)) / 2.0
    verts = [norm(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
                                (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache, out = {}, []
        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                cache[key] = len(verts)
                verts.append(norm(tuple((verts[a][i] + verts[b][i]) / 2 for i in range(3))))
            return cache[key]
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return verts, faces


def rock(rng):
    verts, faces = icosphere(2)  # 320 triangles
    bumps = [(norm((rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))), rng.uniform(0.1, 0.25)) for _ in range(5)]
    pos = []
    for v in verts:
        r = 1.0 + sum(a * max(0.0, v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) ** 3 for d, a in bumps)
        pos.append((v[0] * r, v[1] * r * 0.7, v[2] * r))
    # Smooth normals: the area-weighted face normals around each vertex.
    acc = [[0.0, 0.0, 0.0] for _ in pos]
    for a, b, c in faces:
        n = cross(sub(pos[b], pos[a]), sub(pos[c], pos[a]))
        for i in (a, b, c):
            for k in range(3):
                acc[i][k] += n[k]
    return pos, [norm(tuple(n)) for n in acc], [i for f in faces for i in f]


def instances_5m(out, per_side):
    rng = random.Random(5)
    g = SceneBuilder("instances_5m")
    colors = [(0.55, 0.52, 0.48), (0.45, 0.40, 0.35), (0.62, 0.60, 0.56), (0.38, 0.42, 0.36)]
    materials = [g.rough_material(f"stone_{i}", c) for i, c in enumerate(colors)]
    ground_mat = g.rough_material("ground", (0.30, 0.34, 0.22))
    rocks, per_rock = [], 0
    for i in range(8):
        pos, nrm, idx = rock(rng)
        per_rock = len(idx) // 3
        rocks.append(g.primitives_mesh(f"rock_{i}", [(pos, nrm, None, idx, materials[i % len(materials)])]))
    half = 1.0
    pos, nrm, uv, idx = [], [], [], []
    quad(pos, nrm, uv, idx, [(-half, 0, half), (half, 0, half), (half, 0, -half), (-half, 0, -half)], (0, 1, 0), [(0, 0)] * 4)
    g.node(name="ground", mesh=g.primitives_mesh("ground", [(pos, nrm, None, idx, ground_mat)]))
    cell = 2 * half / per_side
    for i in range(per_side):
        for j in range(per_side):
            s = cell * rng.uniform(0.3, 0.45)
            x = -half + (i + 0.5 + rng.uniform(-0.2, 0.2)) * cell
            z = -half + (j + 0.5 + rng.uniform(-0.2, 0.2)) * cell
            g.node(name=f"rock_{i}_{j}", mesh=rocks[rng.randrange(len(rocks))], translation=[x, s * 0.4, z],
                   rotation=y_rotation(rng.uniform(0, 2 * math.pi)), scale=[s, s * rng.uniform(0.7, 1.3), s])
    g.camera((0.0, 1.35, 1.55), (0.0, 0.0, 0.15))
    g.light((0.3, 1.6, 0.4), 4.0)
    triangles = per_side * per_side * per_rock + 2
    g.write_to(os.path.join(out, "instances_5m.gltf"), triangles)
    return triangles


# --- city --------------------------------------------------------------------------------------

def facade(pos, nrm, uv, idx, glass, width, height, floors, columns, depth, origin, right, normal):
    """One wall of `columns` x `floors` cells, each with a window recessed by `depth`, into the
    wall lists (pos, nrm, uv, idx) and the glass lists; texture coordinates in metres / 0.25."""
    cw, ch = width / columns, height / floors
    mx, my = cw * 0.22, ch * 0.2  # the wall around each window
    up = (0.0, 1.0, 0.0)
    at = lambda u, v, d=0.0: tuple(origin[k] + right[k] * u + up[k] * v - normal[k] * d for k in range(3))
    tex = lambda u, v: (u / 0.25, v / 0.25)
    for f in range(floors):
        for c in range(columns):
            u0, v0, u1, v1 = c * cw, f * ch, (c + 1) * cw, (f + 1) * ch
            a0, b0, a1, b1 = u0 + mx, v0 + my, u1 - mx, v1 - my
            for (p, q, r, s) in (((u0, v0), (u1, v0), (u1, b0), (u0, b0)), ((u0, b1), (u1, b1), (u1, v1), (u0, v1)),
                                 ((u0, b0), (a0, b0), (a0, b1), (u0, b1)), ((a1, b0), (u1, b0), (u1, b1), (a1, b1))):
                quad(pos, nrm, uv, idx, [at(*p), at(*q), at(*r), at(*s)], normal, [tex(*p), tex(*q), tex(*r), tex(*s)])
            # The recess: four reveal quads facing inwards, then the glass at its back.
            reveal = [((a0, b0), (a1, b0), up), ((a1, b0), (a1, b1), tuple(-x for x in right)),
                      ((a1, b1), (a0, b1), tuple(-x for x in up)), ((a0, b1), (a0, b0), right)]
            for (p, q, n) in reveal:
                quad(pos, nrm, uv, idx, [at(*p), at(*p, depth), at(*q, depth), at(*q)][::-1], n,
                     [tex(p[0], 0), tex(p[0], depth), tex(q[0], depth), tex(q[0], 0)])
            gp, gn, gu, gi = glass
            quad(gp, gn, gu, gi, [at(a0, b0, depth), at(a1, b0, depth), at(a1, b1, depth), at(a0, b1, depth)], normal,
                 [(0, 0), (1, 0), (1, 1), (0, 1)])


def building(g, name, w, d, floors, columns, wall_mat, glass_mat, roof_mat):
    wall, glass = ([], [], [], []), ([], [], [], [])
    h = floors * 0.022
    hw, hd = w / 2, d / 2
    # Four walls, counter-clockwise seen from outside: origin at the wall's left bottom corner.
    for origin, right, normal, width in (((-hw, 0, hd), (1, 0, 0), (0, 0, 1), w), ((hw, 0, hd), (0, 0, -1), (1, 0, 0), d),
                                         ((hw, 0, -hd), (-1, 0, 0), (0, 0, -1), w), ((-hw, 0, -hd), (0, 0, 1), (-1, 0, 0), d)):
        cols = max(1, round(columns * width / w))
        facade(*wall, glass, width, h, floors, cols, 0.004, origin, right, normal)
    roof = ([], [], [], [])
    quad(*roof, [(-hw, h, hd), (hw, h, hd), (hw, h, -hd), (-hw, h, -hd)], (0, 1, 0),
         [(-hw / 0.25, hd / 0.25), (hw / 0.25, hd / 0.25), (hw / 0.25, -hd / 0.25), (-hw / 0.25, -hd / 0.25)])
    prims = [(wall[0], wall[1], wall[2], wall[3], wall_mat), (glass[0], glass[1], glass[2], glass[3], glass_mat),
             (roof[0], roof[1], roof[2], roof[3], roof_mat)]
    return g.primitives_mesh(name, prims), sum(len(p[3]) for p in prims) // 3


def city(out, per_side):
    rng = random.Random(7)
    g = SceneBuilder("city")
    n = 64
    brick = g.texture("brick", png(n, n, lambda x, y: (lambda m, v: (0.55 * m + v, 0.27 * m + v * 0.6, 0.2 * m + v * 0.5))(
        0.35 if (y % 16 < 2 or (x + (8 if (y // 16) % 2 else 0)) % 32 < 2) else 1.0, 0.08 * hash_noise(x, y, 1))))
    concrete = g.texture("concrete", png(n, n, lambda x, y: (0.6 + 0.1 * hash_noise(x // 2, y // 2, 2),) * 3))
    glass = g.texture("glass", png(n, n, lambda x, y: (0.25 + 0.2 * y / n, 0.35 + 0.25 * y / n, 0.5 + 0.3 * y / n)))
    gravel = g.texture("gravel", png(n, n, lambda x, y: (0.35 + 0.25 * hash_noise(x, y, 3),) * 3))
    asphalt = g.texture("asphalt", png(n, n, lambda x, y: (0.9, 0.85, 0.3) if (n // 2 - 1 <= x <= n // 2 and y % 16 < 8) else
                                       (0.18 + 0.08 * hash_noise(x, y, 4),) * 3))
    m_brick = g.rough_material("brick", (1, 1, 1), brick)
    m_concrete = g.rough_material("concrete", (1, 1, 1), concrete)
    m_glass = g.rough_material("glass", (1, 1, 1), glass)
    m_roof = g.rough_material("roof", (1, 1, 1), gravel)
    m_street = g.rough_material("street", (1, 1, 1), asphalt)
    # Six prototypes: footprint (w, d) in metres, floors, window columns on the wide side.
    specs = [(0.12, 0.12, 12, 6), (0.16, 0.12, 20, 8), (0.12, 0.18, 28, 6), (0.16, 0.16, 36, 8), (0.14, 0.10, 16, 7), (0.18, 0.14, 44, 9)]
    protos = []
    for i, (w, d, floors, cols) in enumerate(specs):
        mesh, tris = building(g, f"building_{i}", w, d, floors, cols, m_brick if i % 2 == 0 else m_concrete, m_glass, m_roof)
        protos.append((mesh, tris))
    half = 1.0
    pos, nrm, uv, idx = [], [], [], []
    quad(pos, nrm, uv, idx, [(-half, 0, half), (half, 0, half), (half, 0, -half), (-half, 0, -half)], (0, 1, 0),
         [(-half / 0.1, half / 0.1), (half / 0.1, half / 0.1), (half / 0.1, -half / 0.1), (-half / 0.1, -half / 0.1)])
    g.node(name="streets", mesh=g.primitives_mesh("streets", [(pos, nrm, uv, idx, m_street)]))
    triangles = 2
    cell = 2 * half / per_side
    for i in range(per_side):
        for j in range(per_side):
            mesh, tris = protos[rng.randrange(len(protos))]
            x, z = -half + (i + 0.5) * cell, -half + (j + 0.5) * cell
            g.node(name=f"building_{i}_{j}", mesh=mesh, translation=[x, 0.0, z], rotation=y_rotation(rng.randrange(4) * math.pi / 2))
            triangles += tris
    g.camera((1.75, 1.25, 1.75), (0.0, 0.1, 0.0), 0.8)
    g.light((0.2, 1.8, 0.3), 4.0)
    g.write_to(os.path.join(out, "city.gltf"), triangles)
    return triangles


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--rocks-per-side", type=int, default=125)
    ap.add_argument("--buildings-per-side", type=int, default=10)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print(f"{a.out}/instances_5m.gltf: {instances_5m(a.out, a.rocks_per_side)} triangles", file=sys.stderr)
    print(f"{a.out}/city.gltf: {city(a.out, a.buildings_per_side)} triangles", file=sys.stderr)


if __name__ == "__main__":
    main()
