# gdb pretty-printers for Tessera: GLM vectors and matrices, images, and the rasterizer's
# tile and triangle types. Loaded by scripts/gdb/tessera.gdb (docs/debugging.md):
#   gdb -x scripts/gdb/tessera.gdb --args build/debug/engine/tessera render ...
import re

import gdb
import gdb.printing


def _num(v):
    t = v.type.strip_typedefs()
    if t.code == gdb.TYPE_CODE_FLT:
        return "%.6g" % float(v)
    if t.code == gdb.TYPE_CODE_BOOL:
        return "true" if bool(v) else "false"
    return str(int(v))


class VecPrinter:
    """glm::vec<N, T>: vec3(0.25, 0.5, 1)."""
    names = "xyzw"

    def __init__(self, val, n):
        self.val, self.n = val, n

    def to_string(self):
        comps = ", ".join(_num(self.val[self.names[i]]) for i in range(self.n))
        return "vec%d(%s)" % (self.n, comps)


class MatPrinter:
    """glm::mat<C, R, T>: its rows, as a matrix is written on paper (GLM stores columns)."""

    def __init__(self, val, cols, rows):
        self.val, self.cols, self.rows = val, cols, rows

    def to_string(self):
        cols = [self.val["value"][c] for c in range(self.cols)]
        rows = []
        for r in range(self.rows):
            rows.append("[" + ", ".join(_num(cols[c]["xyzw"[r]]) for c in range(self.cols)) + "]")
        return "mat%s%s" % (self.cols, "" if self.cols == self.rows else "x%d" % self.rows) + "[" + ", ".join(rows) + "]"


class ImagePrinter:
    """tessera::Image<T>: size, texel type, and where its texels are."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        w, h = int(self.val["width_"]), int(self.val["height_"])
        texel = self.val.type.strip_typedefs().template_argument(0)
        start = self.val["texels_"]["_M_impl"]["_M_start"]
        return "Image<%s> %dx%d (%d texels at %s); .at(x, y) = texels_[y * %d + x]" % (
            re.sub(r"glm::vec<(\d), float, \(glm::qualifier\)0>", r"vec\1", str(texel)), w, h, w * h, start, w)


class Fixed2Printer:
    """tessera::raster::Fixed2: 16.8 fixed point, shown in pixels too."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        x, y = int(self.val["x"]), int(self.val["y"])
        return "(%d, %d) = (%.4f, %.4f) px" % (x, y, x / 256.0, y / 256.0)


class SetupTrianglePrinter:
    """tessera::raster::SetupTriangle: its vertices in pixels, area, fill-rule bias, bounds."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        verts = ", ".join("(%.3f, %.3f)" % (int(v["x"][i]) / 256.0, int(v["y"][i]) / 256.0) for i in range(3))
        bias = ", ".join(str(int(v["bias"][i])) for i in range(3))
        return "triangle %s px, 2*area %d sub-px^2, bias [%s] (0 = top/left edge), pixels x %d..%d y %d..%d, %s" % (
            verts, int(v["area"]), bias, int(v["min_x"]), int(v["max_x"]), int(v["min_y"]), int(v["max_y"]),
            "front" if bool(v["front_facing"]) else "back")


class TileGridPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        w, h = int(self.val["width"]), int(self.val["height"])
        tw, th = int(self.val["tile"]["width"]), int(self.val["tile"]["height"])
        return "%dx%d px in %dx%d tiles of %dx%d px" % (w, h, (w + tw - 1) // tw, (h + th - 1) // th, tw, th)


class FragmentPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        b = ", ".join("%.4f" % float(v["barycentric"][i]) for i in range(3))
        return "fragment at pixel (%d, %d), depth %.9g, barycentrics (%s), draw %d primitive %d" % (
            int(v["x"]), int(v["y"]), float(v["depth"]), b, int(v["draw"]), int(v["primitive"]))


class ShaderMatPrinter:
    """tessera::shaders::mat3<float> (the shader library's, column-major like GLSL): its rows."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        cols = [self.val["col"][c] for c in range(3)]
        rows = ["[" + ", ".join(_num(cols[c]["xyz"[r]]) for c in range(3)) + "]" for r in range(3)]
        return "mat3[" + ", ".join(rows) + "]"


class InvocationPrinter:
    """tessera::shaders::Invocation<float>: the pixel a scalar shader invocation shades."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        step, i, j = int(self.val["step"]), int(self.val["i0"]), int(self.val["j"])
        return "pixel (%d, %d)" % (i * step, j * step) + ("" if step == 1 else ", cell (%d, %d) of a 1/%d grid" % (i, j, step))


def _lookup(val):
    t = val.type.strip_typedefs()
    if t.code == gdb.TYPE_CODE_REF:
        t = t.target().strip_typedefs()
    name = t.tag or t.name
    if not name:
        return None
    m = re.match(r"^glm::vec<(\d), ", name)
    if m:
        return VecPrinter(val, int(m.group(1)))
    m = re.match(r"^glm::mat<(\d), (\d), ", name)
    if m:
        return MatPrinter(val, int(m.group(1)), int(m.group(2)))
    # The shader library's GLSL types, one pixel's instantiation (tessera::shaders::isa_base::vec3<float>).
    m = re.match(r"^tessera::shaders::(?:isa_\w+::)?vec([234])<float>$", name)
    if m:
        return VecPrinter(val, int(m.group(1)))
    if re.match(r"^tessera::shaders::(?:isa_\w+::)?mat3<float>$", name):
        return ShaderMatPrinter(val)
    if name == "tessera::shaders::Invocation<float>":
        return InvocationPrinter(val)
    if re.match(r"^tessera::Image<", name):
        return ImagePrinter(val)
    simple = {"tessera::raster::Fixed2": Fixed2Printer, "tessera::raster::SetupTriangle": SetupTrianglePrinter,
              "tessera::raster::TileGrid": TileGridPrinter, "tessera::raster::Fragment": FragmentPrinter}
    if name in simple:
        return simple[name](val)
    return None


gdb.pretty_printers.append(_lookup)
