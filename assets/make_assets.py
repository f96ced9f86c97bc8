#!/usr/bin/env python3
"""Writes defvol's obstacle meshes (assets/*.obj, *.stl) from unions of axis-aligned boxes.

Each solid is a set of cells of a rectilinear grid (cut coordinates per axis); the mesh is the
boundary between solid and empty cells, two triangles per cell face, wound counter-clockwise seen
from outside. Every face lies on the same grid, so the surface is closed with no T-junctions:
sim/collision_world.h can tell inside from outside. Run from anywhere:

    python3 assets/make_assets.py

Dimensions (metres) are documented in assets/README.md; change them here and regenerate.
Standard library only.
"""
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


def main():
    verts, tris = l_hole_block()
    write_obj(os.path.join(HERE, "l_hole_block.obj"), verts, tris,
              ["defvol: cube with an L-shaped tunnel under a plate (assets/make_assets.py)",
               "cube 0.8 centred on the origin; tunnel section 0.22 x 0.22; plate 2.6 x 2.6 x 0.05,"
               " top at z = 0.45; metres"])
    verts, tris = window_frame()
    write_stl(os.path.join(HERE, "window_frame.stl"), verts, tris, "window_frame")


if __name__ == "__main__":
    main()
