#!/usr/bin/env python3
"""Writes defvol's obstacle meshes (assets/*.obj, *.stl): unions of axis-aligned boxes, and one
tube swept along a helix (the curved coil).

Each box solid is a set of cells of a rectilinear grid (cut coordinates per axis); the mesh is the
boundary between solid and empty cells, two triangles per cell face, wound counter-clockwise seen
from outside. Every face lies on the same grid, so the surface is closed with no T-junctions:
geometry/collision_world.h can tell inside from outside. Run from anywhere:

    python3 assets/make_assets.py

Dimensions (metres) are documented in assets/README.md; change them here and regenerate.
Standard library only.
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def boundary(cuts, solid):
    """Vertices and triangles of the boundary of the solid cells of a rectilinear grid.

    cuts   three increasing lists of coordinates (x, y, z cut planes)
    solid  solid(i, j, k) -> bool for cell (i, j, k) between cuts[a][c] and cuts[a][c+1]
    """
    n = [len(c) - 1 for c in cuts]

    def inside(c):
        return all(0 <= c[a] < n[a] for a in range(3)) and solid(*c)

    verts, index, tris = [], {}, []

    def vertex(g):
        if g not in index:
            index[g] = len(verts)
            verts.append(tuple(cuts[a][g[a]] for a in range(3)))
        return index[g]

    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                if not solid(i, j, k):
                    continue
                for axis in range(3):
                    for side in (0, 1):
                        nb = [i, j, k]
                        nb[axis] += 1 if side else -1
                        if inside(nb):
                            continue
                        # The face's four grid corners, ordered so the normal points outward.
                        u, v = (axis + 1) % 3, (axis + 2) % 3
                        base = [i, j, k]
                        base[axis] += side
                        corners = []
                        for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                            g = list(base)
                            g[u] += du
                            g[v] += dv
                            corners.append(vertex(tuple(g)))
                        if not side:
                            corners.reverse()
                        a, b, c, d = corners
                        tris += [(a, b, c), (a, c, d)]
    return verts, tris


def write_obj(path, verts, tris, header):
    with open(path, "w") as f:
        for line in header:
            f.write("# " + line + "\n")
        for v in verts:
            f.write("v %.6g %.6g %.6g\n" % v)
        for t in tris:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def write_stl(path, verts, tris, name):
    """ASCII STL (facet normals from the winding)."""
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            p = [verts[i] for i in t]
            e1 = [p[1][a] - p[0][a] for a in range(3)]
            e2 = [p[2][a] - p[0][a] for a in range(3)]
            nrm = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                   e1[0] * e2[1] - e1[1] * e2[0]]
            length = sum(c * c for c in nrm) ** 0.5
            nrm = [c / length for c in nrm]
            f.write("  facet normal %.6g %.6g %.6g\n    outer loop\n" % tuple(nrm))
            for q in p:
                f.write("      vertex %.6g %.6g %.6g\n" % q)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def l_hole_block():
    """Fig. 6: a cube (side 0.8, centred on the origin) under a square plate, with an L-shaped
    tunnel of square section 0.22: down from the plate's top at the centre, turning at the
    cube's centre, out through the cube's +x face. The plate (2.6 x 2.6 x 0.05, top at z = 0.45)
    makes the tunnel the only way from above the plate to the +x side below it."""
    half, w, plate_top, plate_half = 0.4, 0.11, 0.45, 1.3
    xs = [-plate_half, -half, -w, w, half, plate_half]
    zs = [-half, -w, w, half, plate_top]

    def solid(i, j, k):
        in_cube = 1 <= i <= 3 and 1 <= j <= 3 and k <= 2
        in_plate = k == 3
        vertical_leg = i == 2 and j == 2 and k >= 1
        horizontal_leg = i >= 2 and j == 2 and k == 1
        return (in_cube or in_plate) and not (vertical_leg or horizontal_leg)

    return boundary([xs, xs, zs], solid)


def window_frame():
    """Fig. 1 and 5: a rectangular window frame standing in the x-z plane, 1.0 wide (x), 0.9
    high (z), 0.06 deep (y), bars 0.08 thick except the right-hand post, 0.2 wide; the opening is
    x in [0.08, 0.8], z in [0.08, 0.82]. Local origin at the lower left front corner."""
    xs = [0.0, 0.08, 0.8, 1.0]
    ys = [0.0, 0.06]
    zs = [0.0, 0.08, 0.82, 0.9]
    return boundary([xs, ys, zs], lambda i, j, k: not (i == 1 and k == 1))


def square_hole_wall():
    """A wall in the y-z plane, 2.4 x 2.4 and 0.1 thick (x in [-0.05, 0.05], y, z in [-1.2, 1.2]),
    with a square hole of side 0.14 through its centre: the suite's end-on scene."""
    xs = [-0.05, 0.05]
    yz = [-1.2, -0.07, 0.07, 1.2]
    return boundary([xs, yz, yz], lambda i, j, k: not (j == 1 and k == 1))


def joggle_wall():
    """A wall 2.6 wide (x), 0.8 thick (y in [-0.4, 0.4]) and 2.6 high (z), centred on the origin,
    with a Z-shaped tunnel of square section 0.22 (z in [-0.11, 0.11]): in through the -y face at
    x in [-0.51, -0.29], along +x at y in [-0.11, 0.11] from x = -0.51 to 0.51, out through the +y
    face at x in [0.29, 0.51]. Two right-angled corners, 0.8 apart."""
    xs = [-1.3, -0.51, -0.29, 0.29, 0.51, 1.3]
    ys = [-0.4, -0.11, 0.11, 0.4]
    zs = [-1.3, -0.11, 0.11, 1.3]

    def solid(i, j, k):
        if k != 1:
            return True
        leg_in = i == 1 and j <= 1
        middle = j == 1 and 1 <= i <= 3
        leg_out = i == 3 and j >= 1
        return not (leg_in or middle or leg_out)

    return boundary([xs, ys, zs], solid)


def clip():
    """A square cable clip in the y-z plane: 0.2 x 0.2 outside, a 0.1 x 0.1 opening, 0.04 deep
    (x in [-0.02, 0.02]), centred on the origin."""
    xs = [-0.02, 0.02]
    yz = [-0.1, -0.05, 0.05, 0.1]
    return boundary([xs, yz, yz], lambda i, j, k: not (j == 1 and k == 1))


def u_clip():
    """An open cable clip, a U-shaped cradle the cable is pressed into from above: along x 0.04
    deep (x in [-0.02, 0.02]); across y 0.14 outside, a channel 0.09 wide (y in [-0.045, 0.045]);
    up z from -0.07 to 0.05, the channel's floor at z = -0.045 and open at the top. A 0.05 cable
    centred on the origin has 0.02 m on each side and below, and its top is 0.025 under the
    rim."""
    xs = [-0.02, 0.02]
    ys = [-0.07, -0.045, 0.045, 0.07]
    zs = [-0.07, -0.045, 0.05]
    return boundary([xs, ys, zs], lambda i, j, k: not (j == 1 and k == 1))


def apartment():
    """A three-room flat under a ceiling, one closed shell: inside x in [-2.0, 2.0], y in
    [-1.0, 1.0], z in [0, 1.2], walls, floor and ceiling 0.1 thick. Two partitions, 0.1 thick at
    x in [-0.55, -0.45] and [0.45, 0.55], split it into a west room, a hall 0.9 wide (x in
    [-0.45, 0.45]) and an east room. Each partition has one doorway 0.5 wide and 0.9 high (z in
    [0, 0.9]): the west one at the north end (y in [0.3, 0.8]), the east one at the south end
    (y in [-0.8, -0.3])."""
    xs = [-2.1, -2.0, -0.55, -0.45, 0.45, 0.55, 2.0, 2.1]
    ys = [-1.1, -1.0, -0.8, -0.3, 0.3, 0.8, 1.0, 1.1]
    zs = [-0.1, 0.0, 0.9, 1.2, 1.3]

    def solid(i, j, k):
        if i in (0, 6) or j in (0, 6) or k in (0, 3):
            return True  # the shell
        if i == 2:
            return not (j == 4 and k == 1)  # west partition, doorway at y in [0.3, 0.8]
        if i == 4:
            return not (j == 2 and k == 1)  # east partition, doorway at y in [-0.8, -0.3]
        return False

    return boundary([xs, ys, zs], solid)


def cranked_duct():
    """A block x in [-0.5, 1.2], y in [-0.9, 0.5], z in [-0.5, 1.2] with a blind tunnel of square
    section 0.22 and two right-angled bends in perpendicular planes: in through the -y face at
    x, z in [-0.11, 0.11], along +y to the first bend (centre y = 0), up +z to the second
    (centre z = 0.8), then along +x (y in [-0.11, 0.11], z in [0.69, 0.91]) to a closed end at
    x = 1.0."""
    xs = [-0.5, -0.11, 0.11, 1.0, 1.2]
    ys = [-0.9, -0.11, 0.11, 0.5]
    zs = [-0.5, -0.11, 0.11, 0.69, 0.91, 1.2]

    def solid(i, j, k):
        leg_in = i == 1 and k == 1 and j <= 1
        riser = i == 1 and j == 1 and 1 <= k <= 3
        leg_out = j == 1 and k == 3 and 1 <= i <= 2
        return not (leg_in or riser or leg_out)

    return boundary([xs, ys, zs], solid)


def rack():
    """A shelving rack, 1.26 long (x in [-0.63, 0.63]), 0.66 deep (y in [-0.33, 0.33]), 1.23
    high (z in [0, 1.23]): posts 0.06 square at x = -0.6, -0.2, 0.2, 0.6 and y = -0.3, 0.3;
    beams 0.06 square along x and along y at z = 0.4, 0.8 and 1.2 (centres), joining the posts.
    Each cross frame (a pair of posts with its three y beams) leaves a window y in [-0.27, 0.27],
    z in [0.43, 0.77] at the middle level."""
    px = [-0.6, -0.2, 0.2, 0.6]
    py = [-0.3, 0.3]
    bz = [0.4, 0.8, 1.2]
    h = 0.03
    xs = sorted({c + d for c in px for d in (-h, h)})
    ys = sorted({c + d for c in py for d in (-h, h)})
    zs = sorted({0.0} | {c + d for c in bz for d in (-h, h)})

    def on(v, centres, cuts, idx):
        lo, hi = cuts[idx], cuts[idx + 1]
        return any(abs((lo + hi) / 2 - c) < h for c in centres)

    def solid(i, j, k):
        post_x, post_y, beam_z = on(0, px, xs, i), on(0, py, ys, j), on(0, bz, zs, k)
        in_x = xs[0] <= xs[i] and xs[i + 1] <= xs[-1]
        post = post_x and post_y
        beam_along_x = post_y and beam_z
        beam_along_y = post_x and beam_z
        return in_x and (post or beam_along_x or beam_along_y)

    return boundary([xs, ys, zs], solid)


def grommet_plate():
    """A plate in the y-z plane, 1.6 x 1.6 and 0.04 thick (x in [-0.02, 0.02]), centred on the
    origin, with a square hole of side 0.12 through its centre."""
    xs = [-0.02, 0.02]
    yz = [-0.8, -0.06, 0.06, 0.8]
    return boundary([xs, yz, yz], lambda i, j, k: not (j == 1 and k == 1))


def slot_wall():
    """A wall in the y-z plane, 2.4 x 2.4 and 0.1 thick (x in [-0.05, 0.05]), centred on the
    origin, with a slot 0.3 long (y in [-0.15, 0.15]) and 0.07 high (z in [-0.035, 0.035])
    through its centre."""
    xs = [-0.05, 0.05]
    ys = [-1.2, -0.15, 0.15, 1.2]
    zs = [-1.2, -0.035, 0.035, 1.2]
    return boundary([xs, ys, zs], lambda i, j, k: not (j == 1 and k == 1))


def two_rooms():
    """Two rooms side by side under a ceiling, one closed shell: inside x in [-1.2, 1.2], y in
    [-0.75, 0.75], z in [0, 0.8], walls, floor and ceiling 0.05 thick. A partition 0.3 thick
    (y in [-0.15, 0.15]) splits it into a south and a north room, each 0.6 deep (y) and 2.4 long
    (x), with one window 0.3 x 0.3 through it: x in [-0.15, 0.15], z in [0.25, 0.55]."""
    xs = [-1.25, -1.2, -0.15, 0.15, 1.2, 1.25]
    ys = [-0.8, -0.75, -0.15, 0.15, 0.75, 0.8]
    zs = [-0.05, 0.0, 0.25, 0.55, 0.8, 0.85]

    def solid(i, j, k):
        if i in (0, 4) or j in (0, 4) or k in (0, 4):
            return True  # the shell
        if j == 2:
            return not (i == 2 and k == 2)  # the partition, its window
        return False

    return boundary([xs, ys, zs], solid)


def weave_rack():
    """A rack of three posts between two rails, in the x-z plane, 0.04 thick (y in [-0.02, 0.02]):
    rails along x in [-0.6, 0.6] at z in [0, 0.04] and [0.8, 0.84], posts 0.04 square centred at
    x = -0.33, 0 and 0.37. Its two windows between the posts (z in [0.04, 0.8]) are the way a
    cable weaves behind the middle post. They are tall because the loop a cable held at z = 0.3
    makes in front while its end threads the first window rises to z = 0.57: windows 0.48 tall
    (rails at 0.52) left it no way through."""
    xs = [-0.6, -0.35, -0.31, -0.02, 0.02, 0.35, 0.39, 0.6]
    ys = [-0.02, 0.02]
    zs = [0.0, 0.04, 0.8, 0.84]

    def solid(i, j, k):
        return k != 1 or i in (1, 3, 5)

    return boundary([xs, ys, zs], solid)


def u_bend_duct():
    """A block x in [0, 0.9], y in [-0.3, 0.8], z in [0.1, 0.5] with a U-shaped duct of square
    section 0.16 (z in [0.22, 0.38]): in through the -x face at y in [-0.08, 0.08], along +x to a
    chamber x in [0.52, 0.75] across y in [-0.08, 0.58], and back along -x at y in [0.42, 0.58],
    out through the -x face again. Between the legs a septum y in [0.08, 0.42], x < 0.52."""
    xs = [0.0, 0.52, 0.75, 0.9]
    ys = [-0.3, -0.08, 0.08, 0.42, 0.58, 0.8]
    zs = [0.1, 0.22, 0.38, 0.5]

    def solid(i, j, k):
        duct = k == 1 and ((i == 0 and j in (1, 3)) or (i == 1 and j in (1, 2, 3)))
        return not duct

    return boundary([xs, ys, zs], solid)


def swept_tube(centre, count, radius, around):
    """The closed surface of a tube of the given radius around a curve: centre(u) for u in
    [0, 1] at count + 1 rings of `around` vertices, capped at both ends by a fan round the end
    centre; the rings turn with the curve (each ring's first direction is the previous one's,
    less its part along the tangent), so the tube does not twist."""
    def sub(a, b):
        return tuple(x - y for x, y in zip(a, b))

    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    def unit(a):
        n = math.sqrt(dot(a, a))
        return tuple(x / n for x in a)

    points = [centre(i / count) for i in range(count + 1)]
    verts, tris = [], []
    first = None
    for i, c in enumerate(points):
        t = unit(sub(points[min(i + 1, count)], points[max(i - 1, 0)]))
        if first is None:
            first = unit(cross(t, (0.0, 0.0, 1.0) if abs(t[2]) < 0.9 else (1.0, 0.0, 0.0)))
        first = unit(sub(first, tuple(dot(first, t) * x for x in t)))
        second = cross(t, first)
        for k in range(around):
            a = 2 * math.pi * k / around
            verts.append(tuple(c[m] + radius * (math.cos(a) * first[m] + math.sin(a) * second[m])
                               for m in range(3)))
    for i in range(count):
        for k in range(around):
            a, b = i * around + k, i * around + (k + 1) % around
            tris += [(a, b, b + around), (a, b + around, a + around)]
    for end, ring in ((0, 0), (1, count)):
        verts.append(points[ring])
        hub = len(verts) - 1
        for k in range(around):
            a, b = ring * around + k, ring * around + (k + 1) % around
            tris.append((hub, b, a) if end == 0 else (hub, a, b))
    return verts, tris


def curved_coil():
    """A coil spring wound round a circular arc: its axis the arc of radius 0.5 about the origin
    in the x-y plane from 0 to 130 degrees (from +x towards +y), the wire's centre 0.07 from the
    axis, turning once every 0.03 along it (37.8 turns), the wire 0.012 in radius, capped at both
    ends. Between the turns the gap is 0.006 on the arc's outer side (less on its inner side), so
    the coil's core (0.058 in radius about the axis) is a curved tube to anything thicker."""
    R, span, r_h, pitch, r_w = 0.5, math.radians(130.0), 0.07, 0.03, 0.012
    turns = R * span / pitch

    def centre(u):
        phi, psi = u * span, 2 * math.pi * turns * u
        n = (math.cos(phi), math.sin(phi), 0.0)
        return tuple(R * n[m] + r_h * (math.cos(psi) * n[m] + math.sin(psi) * (0.0, 0.0, 1.0)[m])
                     for m in range(3))

    return swept_tube(centre, int(round(24 * turns)), r_w, 10)


def narrow_slot_wall():
    """A wall standing in the x-z plane, 4.0 wide (x in [-2, 2]), 2.0 high (z in [0, 2]) and 0.05
    thick (y in [-0.025, 0.025]), with a slot 0.476 x 0.125 through it: x in [-0.238, 0.238],
    z in [0.3375, 0.4625]. Its diagonal, 0.492, is shorter than a 0.5 plate is wide."""
    xs = [-2.0, -0.238, 0.238, 2.0]
    ys = [-0.025, 0.025]
    zs = [0.0, 0.3375, 0.4625, 2.0]

    def solid(i, j, k):
        return not (i == 1 and k == 1)

    return boundary([xs, ys, zs], solid)


def low_wall():
    """A wall standing on z = 0, 4.0 long (x in [-2, 2]), 0.3 thick (y in [-0.15, 0.15]) and
    0.55 high."""
    return boundary([[-2.0, 2.0], [-0.15, 0.15], [0.0, 0.55]], lambda i, j, k: True)


def main():
    verts, tris = l_hole_block()
    write_obj(os.path.join(HERE, "l_hole_block.obj"), verts, tris,
              ["defvol: cube with an L-shaped tunnel under a plate (assets/make_assets.py)",
               "cube 0.8 centred on the origin; tunnel section 0.22 x 0.22; plate 2.6 x 2.6 x 0.05,"
               " top at z = 0.45; metres"])
    verts, tris = window_frame()
    write_stl(os.path.join(HERE, "window_frame.stl"), verts, tris, "window_frame")
    for name, make, header in [
            ("square_hole_wall.obj", square_hole_wall,
             "wall 0.1 x 2.4 x 2.4 centred on the origin, normal along x; square hole 0.14"),
            ("joggle_wall.obj", joggle_wall,
             "wall 2.6 x 0.8 x 2.6 centred on the origin; Z-shaped tunnel of section 0.22"),
            ("clip.obj", clip, "square clip 0.04 x 0.2 x 0.2, opening 0.1 x 0.1, normal along x"),
            ("u_clip.obj", u_clip,
             "open clip 0.04 x 0.14 x 0.12, channel 0.09 wide along x, open towards +z"),
            ("apartment.obj", apartment,
             "three rooms inside 4.0 x 2.0 x 1.2 under a ceiling; two doorways 0.5 x 0.9"),
            ("cranked_duct.obj", cranked_duct,
             "block 1.7 x 1.4 x 1.7 with a blind tunnel of section 0.22, two bends"),
            ("rack.obj", rack, "shelving rack 1.26 x 0.66 x 1.23 of posts and beams 0.06 square"),
            ("grommet_plate.obj", grommet_plate,
             "plate 0.04 x 1.6 x 1.6 centred on the origin, normal along x; square hole 0.12"),
            ("slot_wall.obj", slot_wall,
             "wall 0.1 x 2.4 x 2.4 centred on the origin, normal along x; slot 0.3 x 0.07"),
            ("two_rooms.obj", two_rooms,
             "two rooms 2.4 x 0.6 x 0.8 inside a shell; a partition 0.3 thick, window 0.3 x 0.3"),
            ("weave_rack.obj", weave_rack,
             "rack 1.2 x 0.04 x 0.84 of three posts between two rails, in the x-z plane"),
            ("u_bend_duct.obj", u_bend_duct,
             "block 0.9 x 1.1 x 0.4 with a U-shaped duct of section 0.16, both mouths on -x"),
            ("curved_coil.obj", curved_coil,
             "coil spring round an arc of radius 0.5 and 130 degrees; core radius 0.058"),
            ("narrow_slot_wall.obj", narrow_slot_wall,
             "wall 4.0 x 0.05 x 2.0 standing on z = 0, normal along y; slot 0.476 x 0.125"),
            ("low_wall.obj", low_wall, "wall 4.0 x 0.3 x 0.55 standing on z = 0, normal along y")]:
        verts, tris = make()
        write_obj(os.path.join(HERE, name), verts, tris,
                  ["defvol: %s (assets/make_assets.py)" % header.split(";")[0], header + "; metres"])


if __name__ == "__main__":
    main()
