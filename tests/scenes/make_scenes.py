#!/usr/bin/env python3
"""Writes the small glTF scenes the test suite owns (committed; re-run only to change them).

  blocks.gltf          floor, two boxes (one mesh shared by two nodes, TRS and matrix
                       transforms), a point light, a perspective camera; float accessors,
                       UNSIGNED_SHORT indices.
  textured_ortho.gltf  a checker-textured quad and a tilted plane without normals (flat
                       normals), an orthographic camera, a spot light, a directional light;
                       normalized UNSIGNED_BYTE texture coordinates, a sparse accessor,
                       a non-indexed primitive, an embedded PNG texture with a sampler.
  crevices.gltf        the AO test scene of docs/error-vs-runtime.md: slabs with gaps of
                       1 to 8 cm, a staircase, a box against a wall, on a floor in a corner;
                       everything in metres at the scale of the 0.1 m SSAO radius.
  thin.gltf            thin geometry for AO's thickness errors: fins 2 mm thick, a shelf
                       2 mm thick floating 4 cm above the floor, poles 1 cm across, and a
                       sheet leaning on the wall, on a floor in a corner.

Standard library only. Run: python3 tests/scenes/make_scenes.py
"""
import base64, json, math, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


class Builder:
    def __init__(self):
        self.data = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "tessera tests/scenes/make_scenes.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                     "scenes": [{"nodes": []}], "scene": 0, "materials": []}

    def view(self, payload, target=None):
        while len(self.data) % 4:
            self.data.append(0)
        v = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if target:
            v["target"] = target
        self.data += payload
        self.gltf["bufferViews"].append(v)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, fmt, ctype, atype, rows, normalized=False, minmax=False, target=34962):
        payload = b"".join(struct.pack("<" + fmt, *r) for r in rows)
        a = {"bufferView": self.view(payload, target), "componentType": ctype, "count": len(rows), "type": atype}
        if normalized:
            a["normalized"] = True
        if minmax:
            a["min"] = [min(r[i] for r in rows) for i in range(len(rows[0]))]
            a["max"] = [max(r[i] for r in rows) for i in range(len(rows[0]))]
        self.gltf["accessors"].append(a)
        return len(self.gltf["accessors"]) - 1

    def vec3(self, rows, minmax=False):
        return self.accessor("3f", 5126, "VEC3", rows, minmax=minmax)

    def indices(self, idx):
        return self.accessor("H", 5123, "SCALAR", [(i,) for i in idx], target=34963)

    def material(self, name, rgba, **extra):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": rgba, "metallicFactor": 0.0}}
        m.update(extra)
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def mesh(self, name, prims):
        self.gltf["meshes"].append({"name": name, "primitives": prims})
        return len(self.gltf["meshes"]) - 1

    def node(self, root=True, **n):
        self.gltf["nodes"].append(n)
        i = len(self.gltf["nodes"]) - 1
        if root:
            self.gltf["scenes"][0]["nodes"].append(i)
        return i

    def document(self):
        """The glTF document, its one buffer embedded (scripts/make-bench-scenes.py uses this builder too)."""
        self.gltf["buffers"] = [{"byteLength": len(self.data),
                                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()}]
        return {k: v for k, v in self.gltf.items() if v != []}

    def write(self, name):
        g = self.document()
        with open(os.path.join(HERE, name), "w") as f:
            json.dump(g, f, indent=1)
            f.write("\n")


def box(b, half):
    """24 vertices (flat faces), 36 indices, CCW seen from outside."""
    pos, nrm, idx = [], [], []
    hx, hy, hz = half
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
    for n, u, v in faces:
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [n[k] + su * u[k] + sv * v[k] for k in range(3)]
            pos.append((p[0] * hx, p[1] * hy, p[2] * hz))
            nrm.append(n)
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return b.vec3(pos, minmax=True), b.vec3(nrm), b.indices(idx)


def blocks():
    b = Builder()
    white = b.material("white", [0.8, 0.8, 0.8, 1.0])
    orange = b.material("orange", [0.9, 0.45, 0.1, 1.0])
    fp, fn, fi = b.vec3([(-2, 0, -2), (2, 0, -2), (2, 0, 2), (-2, 0, 2)], True), b.vec3([(0, 1, 0)] * 4), b.indices([0, 2, 1, 0, 3, 2])
    floor = b.mesh("floor", [{"attributes": {"POSITION": fp, "NORMAL": fn}, "indices": fi, "material": white}])
    bp, bn, bi = box(b, (0.4, 0.4, 0.4))
    cube = b.mesh("cube", [{"attributes": {"POSITION": bp, "NORMAL": bn}, "indices": bi, "material": orange}])
    b.node(name="floor", mesh=floor)
    b.node(name="cube_trs", mesh=cube, translation=[-0.6, 0.4, 0.0], rotation=[0, math.sin(0.3), 0, math.cos(0.3)])
    # The same mesh again, placed by a column-major matrix: scaled 0.5 and moved.
    b.node(name="cube_matrix", mesh=cube, matrix=[0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.7, 0.2, 0.5, 1])
    b.gltf["cameras"] = [{"name": "main", "type": "perspective",
                          "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 50.0, "aspectRatio": 1.5}}]
    # Camera at (0, 2, 4) looking at the origin: rotation about X by -atan(2/4).
    a = -math.atan2(2.0, 4.0)
    b.node(name="camera", camera=0, translation=[0, 2, 4], rotation=[math.sin(a / 2), 0, 0, math.cos(a / 2)])
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "bulb", "type": "point", "color": [1.0, 0.95, 0.9], "intensity": 2000.0}]}}
    b.node(name="bulb", translation=[0.5, 2.0, 1.0], extensions={"KHR_lights_punctual": {"light": 0}})
    b.write("blocks.gltf")


def png_rgb(width, height, pixel):
    raw = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def textured_ortho():
    b = Builder()
    checker = png_rgb(8, 8, lambda x, y: (230, 230, 230) if (x + y) % 2 == 0 else (40, 90, 200))
    b.gltf["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(checker).decode()}]
    b.gltf["samplers"] = [{"magFilter": 9728, "minFilter": 9728, "wrapS": 10497, "wrapT": 33071}]
    b.gltf["textures"] = [{"source": 0, "sampler": 0}]
    tex = b.material("checker", [1, 1, 1, 1], pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1],
                                                                   "baseColorTexture": {"index": 0}, "metallicFactor": 0.0})
    grey = b.material("grey", [0.5, 0.5, 0.5, 1.0], doubleSided=True)
    qp = b.vec3([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], True)
    qn = b.vec3([(0, 0, 1)] * 4)
    # uv as normalized UNSIGNED_BYTE: 255 = 1.0; wraps twice across the quad horizontally
    # through a sparse substitution of vertices 1 and 2 (u = 1 -> 2 is outside a byte's
    # normalized range, so the sparse values are floats in a FLOAT accessor instead).
    uv = b.accessor("2B", 5121, "VEC2", [(0, 255), (255, 255), (255, 0), (0, 0)], normalized=True)
    uv_sparse = b.accessor("2f", 5126, "VEC2", [(0, 1), (1, 1), (1, 0), (0, 0)])
    idx_view = b.view(struct.pack("<2B", 1, 2))
    val_view = b.view(struct.pack("<4f", 2.0, 1.0, 2.0, 0.0))
    b.gltf["accessors"][uv_sparse]["sparse"] = {"count": 2, "indices": {"bufferView": idx_view, "componentType": 5121},
                                                "values": {"bufferView": val_view}}
    qi = b.indices([0, 1, 2, 0, 2, 3])
    quad = b.mesh("quad", [{"attributes": {"POSITION": qp, "NORMAL": qn, "TEXCOORD_0": uv_sparse}, "indices": qi,
                            "material": tex}])
    del uv
    # A non-indexed plane without normals: the loader must make flat normals.
    pp = b.vec3([(-1.5, -1.2, -0.5), (1.5, -1.2, -0.5), (1.5, -0.6, -1.5),
                 (-1.5, -1.2, -0.5), (1.5, -0.6, -1.5), (-1.5, -0.6, -1.5)], True)
    plane = b.mesh("ramp", [{"attributes": {"POSITION": pp}, "material": grey}])
    b.node(name="quad", mesh=quad, scale=[0.8, 0.8, 0.8])
    b.node(name="ramp", mesh=plane)
    b.gltf["cameras"] = [{"name": "ortho", "type": "orthographic",
                          "orthographic": {"xmag": 1.8, "ymag": 1.2, "znear": 0.1, "zfar": 10.0}}]
    b.node(name="camera", camera=0, translation=[0, 0, 3])
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "spot", "type": "spot", "intensity": 3000.0, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        {"name": "sun", "type": "directional", "color": [0.6, 0.7, 1.0], "intensity": 700.0}]}}
    b.node(name="spot", translation=[0, 0, 2.5], extensions={"KHR_lights_punctual": {"light": 0}})
    s = math.sin(-0.4)
    b.node(name="sun", rotation=[s, 0, 0, math.cos(-0.4)], extensions={"KHR_lights_punctual": {"light": 1}})
    b.write("textured_ortho.gltf")


def corner_room(b):
    """The floor and back wall of the AO scenes, with their two materials (white, clay)."""
    white = b.material("white", [0.75, 0.75, 0.75, 1.0])
    clay = b.material("clay", [0.7, 0.45, 0.3, 1.0])
    fp = b.vec3([(-0.8, 0, -0.6), (0.8, 0, -0.6), (0.8, 0, 0.8), (-0.8, 0, 0.8)], True)
    floor = b.mesh("floor", [{"attributes": {"POSITION": fp, "NORMAL": b.vec3([(0, 1, 0)] * 4)},
                              "indices": b.indices([0, 2, 1, 0, 3, 2]), "material": white}])
    wp = b.vec3([(-0.8, 0, -0.6), (0.8, 0, -0.6), (0.8, 0.6, -0.6), (-0.8, 0.6, -0.6)], True)
    wall = b.mesh("back_wall", [{"attributes": {"POSITION": wp, "NORMAL": b.vec3([(0, 0, 1)] * 4)},
                                 "indices": b.indices([0, 1, 2, 0, 2, 3]), "material": white}])
    b.node(name="floor", mesh=floor)
    b.node(name="back_wall", mesh=wall)
    return white, clay


def camera_and_lamp(b, eye, pitch):
    """A perspective camera at `eye`, pitched down by -`pitch` radians, and the AO scenes' lamp."""
    b.gltf["cameras"] = [{"name": "main", "type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.05, "zfar": 20.0}}]
    b.node(name="camera", camera=0, translation=eye, rotation=[math.sin(pitch / 2), 0, 0, math.cos(pitch / 2)])
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "lamp", "type": "point", "color": [1.0, 0.95, 0.85], "intensity": 3000.0}]}}
    b.node(name="lamp", translation=[-0.6, 1.0, 0.8], extensions={"KHR_lights_punctual": {"light": 0}})


def crevices():
    b = Builder()
    white, clay = corner_room(b)
    sp, sn, si = box(b, (0.03, 0.15, 0.2))
    slab = b.mesh("slab", [{"attributes": {"POSITION": sp, "NORMAL": sn}, "indices": si, "material": clay}])
    x = -0.7
    for gap in (0.01, 0.02, 0.04, 0.08):  # the crevices between neighbouring slabs
        b.node(name="slab_gap_%d_mm" % int(gap * 1000), mesh=slab, translation=[x, 0.15, 0.0])
        x += 0.06 + gap
    b.node(name="slab_last", mesh=slab, translation=[x, 0.15, 0.0])
    tp, tn, ti = box(b, (0.06, 0.03, 0.15))
    tread = b.mesh("step", [{"attributes": {"POSITION": tp, "NORMAL": tn}, "indices": ti, "material": white}])
    for i in range(5):  # a staircase: every riser meets a tread in a concave edge
        b.node(name="step_%d" % i, mesh=tread, translation=[0.15 + 0.12 * i, 0.03 + 0.06 * i, 0.25], scale=[1, 1 + 2 * i, 1])
    cp, cn, ci = box(b, (0.1, 0.1, 0.1))
    cube = b.mesh("cube", [{"attributes": {"POSITION": cp, "NORMAL": cn}, "indices": ci, "material": clay}])
    b.node(name="cube_in_corner", mesh=cube, translation=[0.45, 0.1, -0.495], rotation=[0, math.sin(0.2), 0, math.cos(0.2)])
    camera_and_lamp(b, [0.05, 0.95, 1.75], -math.atan2(0.8, 1.6))
    b.write("crevices.gltf")


def thin():
    b = Builder()
    white, clay = corner_room(b)
    # Fins seen edge-on and at an angle: a depth buffer sees a sliver of each, and a thick
    # surface model takes the space behind it for solid.
    fin_p, fin_n, fin_i = box(b, (0.001, 0.06, 0.1))
    fin = b.mesh("fin", [{"attributes": {"POSITION": fin_p, "NORMAL": fin_n}, "indices": fin_i, "material": clay}])
    for i in range(6):
        b.node(name="fin_%d" % i, mesh=fin, translation=[-0.65 + 0.05 * i, 0.06, 0.05],
               rotation=[0, math.sin(0.3), 0, math.cos(0.3)])
    # A shelf 2 mm thick floating 4 cm above the floor: the floor under it is occluded by a
    # surface the camera cannot see (its underside).
    shelf_p, shelf_n, shelf_i = box(b, (0.15, 0.001, 0.1))
    shelf = b.mesh("shelf", [{"attributes": {"POSITION": shelf_p, "NORMAL": shelf_n}, "indices": shelf_i, "material": white}])
    b.node(name="shelf", mesh=shelf, translation=[0.0, 0.041, 0.1])
    # Poles 1 cm across: thin occluders that a thickness model fattens into walls.
    pole_p, pole_n, pole_i = box(b, (0.005, 0.15, 0.005))
    pole = b.mesh("pole", [{"attributes": {"POSITION": pole_p, "NORMAL": pole_n}, "indices": pole_i, "material": clay}])
    for i in range(4):
        b.node(name="pole_%d" % i, mesh=pole, translation=[0.12 + 0.08 * i, 0.15, 0.25 - 0.1 * i])
    # A sheet 2 mm thick leaning on the back wall: a narrow wedge of space behind it.
    sheet_p, sheet_n, sheet_i = box(b, (0.12, 0.2, 0.001))
    sheet = b.mesh("sheet", [{"attributes": {"POSITION": sheet_p, "NORMAL": sheet_n}, "indices": sheet_i, "material": clay}])
    tilt = 0.25
    b.node(name="sheet", mesh=sheet, translation=[-0.35, 0.2 * math.cos(tilt), -0.6 + 0.2 * math.sin(tilt) + 0.002],
           rotation=[math.sin(tilt / 2), 0, 0, math.cos(tilt / 2)])
    camera_and_lamp(b, [-0.1, 0.5, 0.95], -math.atan2(0.45, 0.95))
    b.write("thin.gltf")


if __name__ == "__main__":
    blocks()
    textured_ortho()
    crevices()
    thin()
