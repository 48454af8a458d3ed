#include "io/viewer.hpp"

#include <fstream>

#include <glm/gtc/packing.hpp>
#include <zlib.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/frame_pictures.hpp"

namespace tessera::io {
namespace {

std::string base64(const void* data, std::size_t n) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (std::size_t i = 0; i < n; i += 3) {
        const unsigned v = (p[i] << 16) | (i + 1 < n ? p[i + 1] << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += i + 1 < n ? k[(v >> 6) & 63] : '=';
        out += i + 2 < n ? k[v & 63] : '=';
    }
    return out;
}

std::string file_base64(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read it back for the viewer");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return base64(bytes.data(), bytes.size());
}

// The bytes of `n` elements of `size` bytes regrouped by byte position (every element's first
// byte, then every second byte, ...), then deflated (zlib format, RFC 1950). Neighbouring
// pixels share their high bytes, so the regrouped planes compress several times better than
// the interleaved values (the "shuffle" filter of Blosc and HDF5). The page undoes both with
// the browser's DecompressionStream('deflate').
std::string packed_base64(const void* data, std::size_t n, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::vector<unsigned char> planes(n * size);
    for (std::size_t b = 0; b < size; ++b)
        for (std::size_t i = 0; i < n; ++i) planes[b * n + i] = p[i * size + b];
    uLongf len = compressBound(static_cast<uLong>(planes.size()));
    std::vector<unsigned char> z(len);
    if (compress2(z.data(), &len, planes.data(), static_cast<uLong>(planes.size()), 6) != Z_OK)
        throw InputError("viewer: zlib could not compress a buffer");
    return base64(z.data(), len);
}

// A buffer's values as JSON for the page: float32 where precision matters (depth), half
// floats elsewhere (3 significant digits), bytes for 8-bit buffers; packed as above.
std::string buffer_json(const FramePicture& p) {
    const std::size_t n = static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height) * static_cast<std::size_t>(p.channels);
    std::string type, data;
    if (p.bytes) {
        type = "u8", data = packed_base64(p.bytes, n, 1);
    } else if (p.full_precision) {
        type = "f32", data = packed_base64(p.floats, n, 4);
    } else {
        std::vector<std::uint16_t> half(n);
        for (std::size_t i = 0; i < n; ++i) half[i] = glm::packHalf1x16(p.floats[i]);
        type = "f16", data = packed_base64(half.data(), n, 2);
    }
    // Appended piece by piece: GCC 12 reports a false -Wrestrict on `"\"" + std::string` (bug 105329).
    std::string json = "\"";
    json += p.name;
    json += "\":{\"channels\":";
    json += std::to_string(p.channels);
    json += ",\"type\":\"";
    json += type;
    json += "\",\"data\":\"";
    json += data;
    json += "\"}";
    return json;
}

const char* kPage = R"HTML(<!doctype html>
<html><head><meta charset="utf-8"><title>Tessera stage viewer</title>
<style>
body { font: 14px sans-serif; margin: 0; display: flex; height: 100vh; }
#side { width: 330px; padding: 10px; background: #f3f3f3; overflow: auto; }
#main { flex: 1; overflow: auto; background: #333; }
canvas { image-rendering: pixelated; cursor: crosshair; display: block; }
button { margin: 2px; } button.on { background: #4a7; color: white; }
pre { font-size: 12px; white-space: pre-wrap; }
</style></head><body>
<div id="side">
<h3>Tessera stage viewer</h3>
<div id="meta"></div>
<div id="stages"></div>
<div>zoom <button id="zout">-</button><span id="zoom">1</span>x<button id="zin">+</button></div>
<p>Hover for a pixel's values in every buffer; click to pin it.</p>
<pre id="values">(no pixel selected)</pre>
</div>
<div id="main"><canvas id="canvas"></canvas></div>
<script>
const FRAME = %FRAME%;
const IMAGES = %IMAGES%;
const BUFFERS = {%BUFFERS%};
const W = FRAME.width, H = FRAME.height;
// base64 -> inflate -> the byte planes put back in place -> typed values (viewer.cpp,
// packed_base64). The browser decodes the base64 (a data: URL) and inflates natively; half
// floats go through a table of all 65536 values.
let HALF = null;
function halfTable() {
  const t = new Float32Array(65536);
  for (let h = 0; h < 65536; ++h) {
    const s = h >> 15, e = (h >> 10) & 31, m = h & 1023;
    t[h] = (s ? -1 : 1) * (e === 0 ? m / 1024 * Math.pow(2, -14) : e === 31 ? (m ? NaN : Infinity) : (1 + m / 1024) * Math.pow(2, e - 15));
  }
  return t;
}
async function decode(b) {
  const z = await fetch('data:application/octet-stream;base64,' + b.data);
  const planes = new Uint8Array(await new Response(z.body.pipeThrough(new DecompressionStream('deflate'))).arrayBuffer());
  const size = b.type === 'f32' ? 4 : b.type === 'f16' ? 2 : 1, n = planes.length / size;
  if (size === 1) return planes;
  const bytes = new Uint8Array(planes.length);
  for (let k = 0; k < size; ++k) for (let i = 0, o = k; i < n; ++i, o += size) bytes[o] = planes[k * n + i];
  if (b.type === 'f32') return new Float32Array(bytes.buffer);
  HALF = HALF || halfTable();
  const h = new Uint16Array(bytes.buffer), f = new Float32Array(h.length);
  for (let i = 0; i < h.length; ++i) f[i] = HALF[h[i]];
  return f;
}
const values = {};
const decoded = Promise.all(Object.keys(BUFFERS).map(async name => {
  values[name] = {channels: BUFFERS[name].channels, type: BUFFERS[name].type, data: await decode(BUFFERS[name])};
}));
const canvas = document.getElementById('canvas'), ctx = canvas.getContext('2d');
let zoom = Math.max(1, Math.floor(900 / W)), stage = Object.keys(IMAGES).includes('final.png') ? 'final.png' : Object.keys(IMAGES)[0];
let pinned = null;
const img = new Image();
function draw() {
  canvas.width = W * zoom; canvas.height = H * zoom;
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(img, 0, 0, W * zoom, H * zoom);
  if (pinned) { ctx.strokeStyle = '#ff0'; ctx.strokeRect(pinned[0] * zoom, pinned[1] * zoom, zoom, zoom); }
  document.getElementById('zoom').textContent = zoom;
}
function show(name) {
  stage = name;
  for (const b of document.querySelectorAll('#stages button')) b.className = b.dataset.name === name ? 'on' : '';
  img.onload = draw; img.src = IMAGES[name];
}
function fmt(v, type) { return type === 'u8' ? String(v) : (Number.isFinite(v) ? v.toFixed(type === 'f32' ? 6 : 4) : String(v)); }
function pixelText(x, y) {
  let t = 'pixel (' + x + ', ' + y + ')\n';
  for (const name in values) {
    const b = values[name], i = (y * W + x) * b.channels, parts = [];
    for (let c = 0; c < b.channels; ++c) parts.push(fmt(b.data[i + c], b.type));
    t += name + ': ' + (parts.length === 1 ? parts[0] : '(' + parts.join(', ') + ')') + '\n';
  }
  return t;
}
function at(ev) { return [Math.min(W - 1, Math.floor(ev.offsetX / zoom)), Math.min(H - 1, Math.floor(ev.offsetY / zoom))]; }
canvas.addEventListener('mousemove', ev => { if (!pinned) { const p = at(ev); document.getElementById('values').textContent = pixelText(p[0], p[1]); } });
canvas.addEventListener('click', ev => {
  pinned = at(ev);
  const v = document.getElementById('values');
  v.textContent = pixelText(pinned[0], pinned[1]);
  v.dataset.shownAt = performance.now().toFixed(0);  // ms since the page began to load (scripts/viewer-load-time.sh)
  draw();
});
document.getElementById('zin').onclick = () => { zoom = Math.min(64, zoom * 2); draw(); };
document.getElementById('zout').onclick = () => { zoom = Math.max(1, zoom / 2); draw(); };
const stages = document.getElementById('stages');
for (const name in IMAGES) {
  const b = document.createElement('button'); b.textContent = name.replace('.png', ''); b.dataset.name = name;
  b.onclick = () => show(name); stages.appendChild(b);
}
document.getElementById('meta').textContent = FRAME.scene + ', ' + W + 'x' + H + ', camera ' + FRAME.camera;
// The values are inflated before the first image is shown, so a hover always finds them.
decoded.then(() => {
  // #click=X,Y: click that pixel once the image is drawn (for links and for tests).
  const m = /click=(\d+),(\d+)/.exec(location.hash);
  if (m) img.addEventListener('load', () => {
    const x = +m[1], y = +m[2], r = canvas.getBoundingClientRect();
    // A quarter into the pixel: Chromium rounds offsetX to a whole CSS pixel, and at zoom 1 a
    // half would round into the next pixel.
    canvas.dispatchEvent(new MouseEvent('click', {clientX: r.left + (x + 0.25) * zoom, clientY: r.top + (y + 0.25) * zoom, bubbles: true}));
  }, {once: true});
  show(stage);
});
</script></body></html>
)HTML";

void replace(std::string& s, const std::string& key, const std::string& value) {
    const auto at = s.find(key);
    if (at != std::string::npos) s.replace(at, key.size(), value);
}

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '<') { out += "\\u003c"; continue; }
        out += c;
    }
    return out + "\"";
}

}  // namespace

std::filesystem::path write_viewer(const std::filesystem::path& dir, const FrameResult& frame) {
    const FrameReport& r = frame.report;
    // The frame's buffers as the frame writer wrote them (io/frame_pictures): each one's PNG
    // as a stage to look at, and its values to read under the mouse.
    std::string images = "{", buffers;
    for (const FramePicture& p : frame_pictures(frame)) {
        const auto png = dir / (p.name + ".png");
        if (std::filesystem::exists(png)) {
            if (images.size() > 1) images += ",";
            images += "\"";
            images += p.name;
            images += ".png\":\"data:image/png;base64,";
            images += file_base64(png);
            images += "\"";
        }
        if (!buffers.empty()) buffers += ",";
        buffers += buffer_json(p);
    }
    images += "}";
    std::string page = kPage;
    replace(page, "%FRAME%", "{\"scene\":" + json_string(r.scene) + ",\"camera\":" + json_string(r.camera) + ",\"width\":" +
                                 std::to_string(r.width) + ",\"height\":" + std::to_string(r.height) + "}");
    replace(page, "%IMAGES%", images);
    replace(page, "%BUFFERS%", buffers);
    write_text_atomically(dir / "index.html", page);
    return dir / "index.html";
}

}  // namespace tessera::io
