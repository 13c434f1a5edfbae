#!/usr/bin/env python3
"""Writes the low-poly machine meshes of assets/meshes/ (OBJ + MTL, one file per URDF
link, each in its link's frame as the URDF places it): a ZX200-class excavator and an
MST110CR-class crawler carrier. Run from the repository root; the output is checked in,
so the renderer needs no Python. Sizes follow the collision boxes of
assets/machines/*.urdf, shaped as the machines are (rounded track frames, a house with
its counterweight, a cab with a raked windscreen, a bent boom, a tapered arm, a bucket
with its curl, a tray bed)."""

import math
import os

ORANGE = (0.93, 0.47, 0.05)
DARK = (0.18, 0.18, 0.2)
STEEL = (0.45, 0.45, 0.48)
GLASS = (0.2, 0.3, 0.4)
YELLOW = (0.85, 0.72, 0.12)
GREY = (0.62, 0.62, 0.6)


class Mesh:
    def __init__(self):
        self.vertices = []
        self.faces = []  # (material, [vertex indices], normal)
        self.materials = {}

    def material(self, name, colour):
        self.materials[name] = colour
        return name

    def polygon(self, material, points):
        base = len(self.vertices)
        self.vertices.extend(points)
        a, b, c = points[0], points[1], points[2]
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        self.faces.append((material, list(range(base, base + len(points))),
                           [x / length for x in n]))

    def prism_xz(self, material, profile, y0, y1):
        """A profile in the x-z plane (counter-clockwise seen from +y) extruded from y0 to y1."""
        front = [(x, y0, z) for x, z in profile]
        back = [(x, y1, z) for x, z in profile]
        self.polygon(material, front)             # faces -y
        self.polygon(material, list(reversed(back)))  # faces +y
        n = len(profile)
        for k in range(n):
            a, b = k, (k + 1) % n
            self.polygon(material, [front[b], front[a], back[a], back[b]])

    def box(self, material, centre, size):
        cx, cy, cz = centre
        sx, sy, sz = (s / 2 for s in size)
        profile = [(cx - sx, cz - sz), (cx + sx, cz - sz), (cx + sx, cz + sz), (cx - sx, cz + sz)]
        self.prism_xz(material, profile, cy - sy, cy + sy)

    def write(self, path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        stem = os.path.splitext(os.path.basename(path))[0]
        with open(os.path.splitext(path)[0] + ".mtl", "w") as m:
            m.write("# written by scripts/make-machine-meshes.py\n")
            for name, (r, g, b) in sorted(self.materials.items()):
                m.write(f"newmtl {name}\nKd {r:.3f} {g:.3f} {b:.3f}\nKa 0 0 0\nKs 0.1 0.1 0.1\n\n")
        with open(path, "w") as f:
            f.write("# written by scripts/make-machine-meshes.py\n")
            f.write(f"mtllib {stem}.mtl\n")
            for x, y, z in self.vertices:
                f.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
            for _, _, n in self.faces:
                f.write(f"vn {n[0]:.4f} {n[1]:.4f} {n[2]:.4f}\n")
            current = None
            for k, (material, idx, _) in enumerate(self.faces):
                if material != current:
                    f.write(f"usemtl {material}\n")
                    current = material
                f.write("f " + " ".join(f"{i + 1}//{k + 1}" for i in idx) + "\n")


def stadium(length, height, z0, segments=6):
    """A track frame's side profile: a rectangle with half-round ends, in x-z."""
    r = height / 2
    cx0, cx1, cz = -length / 2 + r, length / 2 - r, z0 + r
    pts = []
    for k in range(segments + 1):  # front end, bottom to top
        a = -math.pi / 2 + math.pi * k / segments
        pts.append((cx1 + r * math.cos(a), cz + r * math.sin(a)))
    for k in range(segments + 1):  # rear end, top to bottom
        a = math.pi / 2 + math.pi * k / segments
        pts.append((cx0 + r * math.cos(a), cz + r * math.sin(a)))
    return pts


def tracks(mesh, length, height, width, gauge, frame_size):
    t = mesh.material("track", DARK)
    for side in (-1, 1):
        y = side * gauge / 2
        mesh.prism_xz(t, stadium(length, height, 0.0), y - width / 2, y + width / 2)
    mesh.box(mesh.material("frame", STEEL), (0, 0, height / 2), frame_size)


def cab(mesh, size, body, glass):
    sx, sy, sz = size
    b = mesh.material("cab", body)
    g = mesh.material("glass", glass)
    # Raked windscreen: the front leans back over the top third.
    profile = [(-sx / 2, 0), (sx / 2, 0), (sx / 2, sz * 0.55), (sx / 2 - 0.25 * sx, sz),
               (-sx / 2, sz)]
    mesh.prism_xz(b, profile, -sy / 2, sy / 2)
    mesh.polygon(g, [(sx / 2 + 0.01, -sy / 2 + 0.08, sz * 0.58), (sx / 2 + 0.01, sy / 2 - 0.08, sz * 0.58),
                     (sx / 2 - 0.25 * sx + 0.02, sy / 2 - 0.08, sz * 0.95),
                     (sx / 2 - 0.25 * sx + 0.02, -sy / 2 + 0.08, sz * 0.95)])


def excavator(root):
    m = Mesh()
    tracks(m, 4.45, 0.95, 0.6, 2.2, (2.2, 1.6, 0.5))
    m.write(f"{root}/zx200/base_link.obj")

    m = Mesh()
    body = m.material("body", ORANGE)
    m.box(body, (-0.45, 0, 0.45), (2.6, 2.6, 0.9))
    # Counterweight: lower and rounded at the back.
    cw = [(-2.05, 0.0), (-1.7, 0.0), (-1.7, 1.05), (-1.95, 0.95), (-2.1, 0.6), (-2.1, 0.2)]
    m.prism_xz(m.material("counterweight", DARK), cw, -1.35, 1.35)
    m.box(body, (0.2, 0, 1.0), (0.5, 0.8, 0.3))  # boom foot housing
    m.write(f"{root}/zx200/upper_body.obj")

    m = Mesh()
    cab(m, (1.0, 1.0, 1.6), ORANGE, GLASS)
    m.write(f"{root}/zx200/cab.obj")

    m = Mesh()
    # The boom bends up in its middle, as a ZX200's does.
    boom = [(0.0, -0.3), (2.6, 0.25), (5.65, -0.2), (5.65, 0.2), (2.8, 0.75), (0.0, 0.3)]
    m.prism_xz(m.material("boom", ORANGE), boom, -0.3, 0.3)
    m.write(f"{root}/zx200/boom.obj")

    m = Mesh()
    arm = [(-0.2, -0.3), (2.89, -0.15), (2.89, 0.15), (0.4, 0.35), (-0.2, 0.25)]
    m.prism_xz(m.material("arm", ORANGE), arm, -0.2, 0.2)
    m.write(f"{root}/zx200/arm.obj")

    m = Mesh()
    # Side view of the bucket: the back curls round to the cutting edge at the tip.
    bucket = [(0.0, 0.25), (0.1, -0.2), (0.5, -0.42), (1.0, -0.38), (1.56, 0.0), (1.2, 0.08),
              (0.8, 0.1), (0.35, 0.35)]
    m.prism_xz(m.material("bucket", STEEL), bucket, -0.5, 0.5)
    m.write(f"{root}/zx200/bucket.obj")


def carrier(root):
    m = Mesh()
    tracks(m, 4.1, 0.65, 0.5, 2.0, (2.6, 1.5, 0.35))
    m.write(f"{root}/mst110cr/base_link.obj")

    m = Mesh()
    m.box(m.material("deck", GREY), (-0.3, 0, 0.3), (4.8, 2.3, 0.6))
    m.write(f"{root}/mst110cr/upper_body.obj")

    m = Mesh()
    cab(m, (1.3, 2.2, 1.6), YELLOW, GLASS)
    m.write(f"{root}/mst110cr/cab.obj")

    m = Mesh()
    bed = m.material("bed", YELLOW)
    m.box(bed, (1.8, 0, -0.05), (3.6, 2.1, 0.1))
    m.box(bed, (1.8, 1.1, 0.425), (3.6, 0.1, 0.85))
    m.box(bed, (1.8, -1.1, 0.425), (3.6, 0.1, 0.85))
    m.box(bed, (3.65, 0, 0.5), (0.1, 2.3, 1.0))  # the front wall stands higher, as a guard
    m.box(bed, (-0.05, 0, 0.425), (0.1, 2.3, 0.85))
    m.write(f"{root}/mst110cr/vessel.obj")


if __name__ == "__main__":
    excavator("assets/meshes")
    carrier("assets/meshes")
    print("wrote assets/meshes/zx200 and assets/meshes/mst110cr")
