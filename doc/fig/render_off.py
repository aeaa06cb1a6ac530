#!/usr/bin/env python3
# Tiny orthographic flat-shading rasteriser for closed, outward-oriented OFF triangle meshes (numpy only).
#
#   render_off.py OUT.png COLUMNS TILE_PIXELS FILE.off[:LABEL[:COLOUR_INDEX[:VIEW]]] ...
#
# VIEW: 0 = the two principal axes of largest variance (default), 1 and 2 = other PCA pairs,
# 3 / 4 / 5 = the x-z / x-y / y-z planes of the file's own frame. Labels use a built-in 5x7 font.
#
# doc/fig/synthetic_dataset.png was made from the default synthetic set
# (bof_make_dataset OUT --seed 1, release preset) with
#   render_off.py synthetic_dataset.png 3 260 "OUT/meshes/S0.off:QUADRUPED (S0):0" \
#     "OUT/meshes/S6.off:HUMANOID (S6):1" "OUT/meshes/S12.off:SNAKE (S12):2" "OUT/meshes/S18.off:PLIERS (S18):3" \
#     "OUT/meshes/S24.off:OCTOPUS (S24):4" "OUT/meshes/S30.off:HAND (S30):5" "OUT/meshes/S36.off:BIRD (S36):6" \
#     "P4.off:S6 IN POSE 4:1" "P5.off:S6 IN POSE 5:1"
# where P4.off / P5.off are CGAL_bof::make_synthetic_model(HUMANOID, 0, 1, tm, pose_index(4 / 5)).
import sys, zlib, struct
import numpy as np

FONT = {  # 5x7 glyphs, rows top to bottom, bits left to right
 'A':"01110 10001 10001 11111 10001 10001 10001", 'B':"11110 10001 10001 11110 10001 10001 11110",
 'C':"01110 10001 10000 10000 10000 10001 01110", 'D':"11110 10001 10001 10001 10001 10001 11110",
 'E':"11111 10000 10000 11110 10000 10000 11111", 'F':"11111 10000 10000 11110 10000 10000 10000",
 'G':"01110 10001 10000 10111 10001 10001 01111", 'H':"10001 10001 10001 11111 10001 10001 10001",
 'I':"01110 00100 00100 00100 00100 00100 01110", 'J':"00111 00010 00010 00010 00010 10010 01100",
 'K':"10001 10010 10100 11000 10100 10010 10001", 'L':"10000 10000 10000 10000 10000 10000 11111",
 'M':"10001 11011 10101 10101 10001 10001 10001", 'N':"10001 10001 11001 10101 10011 10001 10001",
 'O':"01110 10001 10001 10001 10001 10001 01110", 'P':"11110 10001 10001 11110 10000 10000 10000",
 'Q':"01110 10001 10001 10001 10101 10010 01101", 'R':"11110 10001 10001 11110 10100 10010 10001",
 'S':"01111 10000 10000 01110 00001 00001 11110", 'T':"11111 00100 00100 00100 00100 00100 00100",
 'U':"10001 10001 10001 10001 10001 10001 01110", 'V':"10001 10001 10001 10001 10001 01010 00100",
 'W':"10001 10001 10001 10101 10101 10101 01010", 'X':"10001 10001 01010 00100 01010 10001 10001",
 'Y':"10001 10001 01010 00100 00100 00100 00100", 'Z':"11111 00001 00010 00100 01000 10000 11111",
 '0':"01110 10001 10011 10101 11001 10001 01110", '1':"00100 01100 00100 00100 00100 00100 01110",
 '2':"01110 10001 00001 00010 00100 01000 11111", '3':"11110 00001 00001 01110 00001 00001 11110",
 '4':"00010 00110 01010 10010 11111 00010 00010", '5':"11111 10000 11110 00001 00001 10001 01110",
 '6':"00110 01000 10000 11110 10001 10001 01110", '7':"11111 00001 00010 00100 01000 01000 01000",
 '8':"01110 10001 10001 01110 10001 10001 01110", '9':"01110 10001 10001 01111 00001 00010 01100",
 ' ':"00000 00000 00000 00000 00000 00000 00000", ',':"00000 00000 00000 00000 00110 00100 01000",
 '(':"00010 00100 01000 01000 01000 00100 00010", ')':"01000 00100 00010 00010 00010 00100 01000",
 '-':"00000 00000 00000 11111 00000 00000 00000", '.':"00000 00000 00000 00000 00000 01100 01100",
}

def read_off(f):
    tok = open(f).read().split()
    assert tok[0] == 'OFF'
    nv, nf = int(tok[1]), int(tok[2])
    v = np.array(tok[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
    t = np.array(tok[4 + 3 * nv:4 + 3 * nv + 4 * nf], dtype=int).reshape(nf, 4)[:, 1:]
    return v, t

def text(img, s, x, y, scale=2, col=(30, 30, 30)):
    for ch in s.upper():
        g = FONT.get(ch, FONT[' ']).split()
        for r, row in enumerate(g):
            for c, b in enumerate(row):
                if b == '1':
                    img[y + r * scale:y + (r + 1) * scale, x + c * scale:x + (c + 1) * scale] = col
        x += 6 * scale

def render(v, t, size, color, view=0):
    c = v.mean(0)
    w, U = np.linalg.eigh(np.cov((v - c).T))
    U = U[:, ::-1]                      # largest variance first
    if view == 1: U = U[:, [0, 2, 1]]
    if view == 3: U = np.array([[1., 0, 0], [0, 0, -1], [0, 1, 0]])
    if view == 4: U = np.eye(3)
    if view == 5: U = np.array([[0., 0, 1], [1, 0, 0], [0, 1, 0]])
    if view == 2: U = U[:, [1, 2, 0]]
    if np.linalg.det(U) < 0: U[:, 2] *= -1
    p = (v - c) @ U                     # x, y in the view plane, z towards the viewer
    ext = np.abs(p[:, :2]).max() * 1.08
    s = (size / 2) / ext
    X = size / 2 + p[:, 0] * s
    Y = size / 2 - p[:, 1] * s
    Z = p[:, 2]
    img = np.full((size, size, 3), 255, dtype=np.uint8)
    zb = np.full((size, size), -np.inf)
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    n /= np.linalg.norm(n, axis=1, keepdims=True) + 1e-30
    L = np.array([-0.35, 0.45, 0.82]); L /= np.linalg.norm(L)
    shade = np.clip(n @ L, 0, 1)
    col = np.array(color, dtype=float)
    for f in range(len(t)):
        if n[f, 2] <= 0: continue        # back face (mesh is closed and outward oriented)
        i, j, k = t[f]
        xs = np.array([X[i], X[j], X[k]]); ys = np.array([Y[i], Y[j], Y[k]])
        x0, x1 = int(max(0, np.floor(xs.min()))), int(min(size - 1, np.ceil(xs.max())))
        y0, y1 = int(max(0, np.floor(ys.min()))), int(min(size - 1, np.ceil(ys.max())))
        if x1 < x0 or y1 < y0: continue
        gx, gy = np.meshgrid(np.arange(x0, x1 + 1) + 0.5, np.arange(y0, y1 + 1) + 0.5)
        d = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0])
        if abs(d) < 1e-12: continue
        a = ((xs[1] - gx) * (ys[2] - gy) - (xs[2] - gx) * (ys[1] - gy)) / d
        b = ((xs[2] - gx) * (ys[0] - gy) - (xs[0] - gx) * (ys[2] - gy)) / d
        cc = 1 - a - b
        m = (a >= -1e-9) & (b >= -1e-9) & (cc >= -1e-9)
        z = a * Z[i] + b * Z[j] + cc * Z[k]
        sub = zb[y0:y1 + 1, x0:x1 + 1]
        m &= z > sub
        sub[m] = z[m]
        intensity = 0.25 + 0.75 * shade[f]
        img[y0:y1 + 1, x0:x1 + 1][m] = np.clip(col * intensity, 0, 255).astype(np.uint8)
    return img

def write_png(f, img):
    h, w, _ = img.shape
    raw = b''.join(b'\x00' + img[y].tobytes() for y in range(h))
    def chunk(tag, data):
        c = struct.pack('>I', len(data)) + tag + data
        return c + struct.pack('>I', zlib.crc32(tag + data) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(f, 'wb').write(png)

COLORS = [(200, 120, 70), (90, 140, 210), (110, 170, 90), (170, 170, 180), (200, 90, 150), (220, 170, 120), (120, 190, 200), (160, 120, 200)]
if __name__ == '__main__':
    out, cols, tile = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    items = sys.argv[4:]
    rows = (len(items) + cols - 1) // cols
    lab = 22
    canvas = np.full((rows * (tile + lab), cols * tile, 3), 255, dtype=np.uint8)
    for idx, it in enumerate(items):
        parts = it.split(':')
        f = parts[0]; label = parts[1] if len(parts) > 1 else ''
        ci = int(parts[2]) if len(parts) > 2 and parts[2] else idx
        view = int(parts[3]) if len(parts) > 3 else 0
        v, t = read_off(f)
        img = render(v, t, tile, COLORS[ci % len(COLORS)], view)
        r, c = divmod(idx, cols)
        canvas[r * (tile + lab) + lab:(r + 1) * (tile + lab), c * tile:(c + 1) * tile] = img
        text(canvas, label, c * tile + 6, r * (tile + lab) + 4)
    write_png(out, canvas)
