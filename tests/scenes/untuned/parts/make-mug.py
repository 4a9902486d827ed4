#!/usr/bin/env python3
"""Writes mug.obj: a 0.35 l mug (82 mm across, 95 mm tall, 4 mm wall, 6 mm floor) with a loop
handle (12 x 10 mm bar) on its +x side, in millimetres. Two closed, outward-wound shells: the
cup (a solid of revolution) and the handle (a bar swept along a half ellipse whose ends sink
2 mm into the wall). Written for the untuned-part tests; nothing was tuned on it."""
import math, sys

out = []
verts = []
faces = []

def v(p):
    verts.append(p)
    return len(verts)

# the cup: a profile (r, y) revolved about y, outer wall up, rim, inner wall down, floor
R, r_in, H, floor = 41.0, 37.0, 95.0, 6.0
profile = [(0.0, 0.0), (R - 3, 0.0), (R, 3.0), (R, H), (r_in, H), (r_in, floor), (0.0, floor)]
n = 48
rings = []
for (pr, py) in profile:
    if pr == 0.0:
        rings.append([v((0.0, py, 0.0))])
    else:
        rings.append([v((pr * math.cos(2 * math.pi * k / n), py, pr * math.sin(2 * math.pi * k / n)))
                      for k in range(n)])
for a, b in zip(rings, rings[1:]):
    for k in range(n):
        k1 = (k + 1) % n
        if len(a) == 1:
            faces.append((a[0], b[k1], b[k]))
        elif len(b) == 1:
            faces.append((a[k], a[k1], b[0]))
        else:
            faces.append((a[k], a[k1], b[k1]))
            faces.append((a[k], b[k1], b[k]))

# the handle: a bar 12 mm deep (in the path's plane) and 10 mm thick (z) swept on a half ellipse
# in the x-y plane from (R - 2, 25) out to x = R + 32 and back to (R - 2, 80)
m = 24
cy, ay, ax = 52.5, 27.5, 34.0
sec = []
for i in range(m + 1):
    t = -math.pi / 2 + math.pi * i / m
    c = (R - 2 + ax * math.cos(t), cy + ay * math.sin(t))
    # the path's outward normal in the x-y plane
    dx, dy = -ax * math.sin(t), ay * math.cos(t)
    l = math.hypot(dx, dy)
    nx, ny = dy / l, -dx / l
    half_n, half_z = 6.0, 5.0
    ring = []
    for (s, zz) in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        ring.append(v((c[0] + s * half_n * nx, c[1] + s * half_n * ny, zz * half_z)))
    sec.append(ring)
for a, b in zip(sec, sec[1:]):
    for k in range(4):
        k1 = (k + 1) % 4
        faces.append((a[k], b[k], b[k1]))
        faces.append((a[k], b[k1], a[k1]))
# caps
a = sec[0]
faces.append((a[0], a[1], a[2]))
faces.append((a[0], a[2], a[3]))
b = sec[-1]
faces.append((b[0], b[2], b[1]))
faces.append((b[0], b[3], b[2]))

# wind every shell outward: flip a shell whose signed volume is negative
def volume(fs):
    s = 0.0
    for (i, j, k) in fs:
        p, q, w = verts[i - 1], verts[j - 1], verts[k - 1]
        s += (p[0] * (q[1] * w[2] - q[2] * w[1]) - p[1] * (q[0] * w[2] - q[2] * w[0]) +
              p[2] * (q[0] * w[1] - q[1] * w[0])) / 6.0
    return s
cup = faces[:len(faces) - (m * 8 + 4)]
handle = faces[len(cup):]
if volume(cup) < 0: cup = [(i, k, j) for (i, j, k) in cup]
if volume(handle) < 0: handle = [(i, k, j) for (i, j, k) in handle]
o = sys.stdout
o.write("# mug: 82 mm across, 95 mm tall, loop handle on +x (mm); tests/scenes/untuned/parts/make-mug.py\n")
for p in verts:
    o.write("v %.3f %.3f %.3f\n" % p)
for f in cup + handle:
    o.write("f %d %d %d\n" % f)
