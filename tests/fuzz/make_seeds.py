#!/usr/bin/env python3
"""Writes the hand-made seed inputs of the fuzz targets into tests/fuzz/corpus/<target>/.

Each seed follows the byte layout described at the top of the target's .cpp file, so the
fuzzer starts from meaningful cases (closed boxes, points on vertices, edges and faces, thin,
open, disconnected and non-manifold meshes, tiny and huge scales) instead of zeros.
Run by scripts/fuzz.sh when a corpus folder is empty; safe to run again (same names).
"""
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent


def i8(*values):
    return bytes(v & 0xFF for v in values)


def write(target, name, data):
    # green_fuzz decodes mvc_fuzz's layout (coordinate_cases.h): it starts from the same seeds.
    for t in (['mvc', 'green'] if target == 'mvc' else [target]):
        folder = HERE / 'corpus' / t
        folder.mkdir(parents=True, exist_ok=True)
        (folder / ('seed-' + name)).write_bytes(data)


# ---- mvc_fuzz: [mode] [scale] cage [#points] points ----------------------------------------
# mode: bits 0-1 kind (1 octahedron, 2 box, 0 soup), bits 2-3 encoding (1 lattice, 2 scaled).
def mvc_points():
    return i8(
        12,
        0, 0, 0, 0,            # free point at the centre
        0, 4, -8, 12,          # free point (1, -2, 3), inside
        0, 127, 100, -128,     # free point far outside
        1, 3,                  # on cage vertex 3
        2, 5, 128,             # on an edge of triangle 5, halfway
        3, 2, 80, 80,          # on triangle 2
        4, 1, 64, 64,          # in triangle 1's plane, outside it
        4, 0, -32, 16,         # in triangle 0's plane, outside it
        5, 0, 3,               # vertex 0 times 1e4
        5, 4, 19,              # vertex 4 times 1e20
        2, 0, 0,               # on a corner via an edge (u = 0)
        3, 7, 255, 255,        # on a corner via a face (u = 1)
    )


write('mvc', 'octahedron', i8(1 | 1 << 2, 12) + bytes(18) + i8(0) + mvc_points())
write('mvc', 'octahedron-jittered', i8(1 | 1 << 2, 12) + i8(*range(-40, 50, 5)) + i8(0) + mvc_points())
write('mvc', 'box-tiny', i8(2 | 2 << 2, 6) + bytes(24) + i8(0) + mvc_points())
write('mvc', 'box-huge', i8(2 | 2 << 2, 18) + bytes(24) + i8(0) + mvc_points())
write('mvc', 'box-duplicate-degenerate', i8(2 | 1 << 2, 12) + bytes(24) + i8(3, 0, 4, 1, 7, 1, 2) + mvc_points())
tetra_v = i8(0, 0, 0, 16, 0, 0, 0, 16, 0, 0, 0, 16)
tetra_f = i8(0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2)
write('mvc', 'soup-tetrahedron', i8(0 | 1 << 2, 12, 4, 4) + tetra_v + tetra_f + mvc_points())
write('mvc', 'soup-bad-index', i8(0 | 1 << 2, 12, 4, 4) + tetra_v + tetra_f[:-1] + i8(254) + mvc_points())
raw = b''.join(struct.pack('<d', x) for x in (0, 0, 0, 1e300, 0, 0, 0, 1e-300, 0, 0, 0, float('nan')))
write('mvc', 'soup-raw', i8(0, 12, 4, 4) + raw + tetra_f + i8(1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0))

# ---- cage_fuzz: [mode] [scale] [sparseness] [target] [smoothing] [lambda] mesh ---------------
# mode: bit 0 soup, bits 1-2 encoding, bit 7 determinism; params are table indices.
LATTICE = 1 << 1


def part(box=True, centre=(0, 0, 0), size=(64, 64, 64), drop=None, fin=False, jitter=None):
    out = i8(1 if box else 0, *centre, *size)
    out += jitter if jitter is not None else bytes(24 if box else 18)
    out += i8(200, drop & 0xFF, drop >> 8) if drop is not None else i8(0)
    return out + i8(3 if fin else 0)


def cage_seed(name, parts, mode=LATTICE, scale=12, params=(0, 0, 0, 0)):
    write('cage', name, i8(mode, scale, *params, len(parts) - 1) + b''.join(parts))


cage_seed('box', [part()], mode=LATTICE | 0x80)
cage_seed('octahedron-target', [part(box=False)], params=(0, 5, 0, 0))
cage_seed('two-boxes', [part(), part(centre=(48, 0, 0))])
cage_seed('three-overlapping', [part(), part(box=False, centre=(8, 8, 0)), part(centre=(0, -8, 8), size=(20, 90, 30))])
cage_seed('thin-slab', [part(size=(64, 64, 5))])
cage_seed('thin-needle', [part(size=(100, 3, 4))])
cage_seed('open-box', [part(drop=0x0003)])
cage_seed('open-box-two-holes', [part(drop=0x0303)], params=(4, 0, 1, 2))
cage_seed('fin', [part(fin=True)])
cage_seed('huge', [part(), part(box=False, centre=(40, 0, 0))], mode=2 << 1, scale=24)
cage_seed('tiny', [part()], mode=2 << 1, scale=0)
cage_seed('jittered', [part(jitter=i8(*range(-60, 60, 5)))], params=(2, 6, 3, 3))
cage_seed('bad-params', [part()], params=(6, 0, 4, 5))
write('cage', 'soup-tetrahedron', i8(1 | LATTICE, 12, 0, 0, 0, 0, 4, 4) + tetra_v + tetra_f)
write('cage', 'soup-single-triangle', i8(1 | LATTICE, 12, 0, 0, 0, 0, 3, 1) + tetra_v[:9] + i8(0, 1, 2))
write('cage', 'soup-all-coincident', i8(1 | LATTICE, 12, 0, 0, 0, 0, 3, 1) + bytes(9) + i8(0, 1, 2))

# ---- topology_fuzz: [mode] [scale] [#V] [#T] coordinates indices [seed] ---------------------
box_v = i8(0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0, 0, 0, 4, 4, 0, 4, 4, 4, 4, 0, 4, 4)
box_f = [0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7]
seed = i8(1, 2, 3, 4)
write('topology', 'box', i8(1, 12, 8, 12) + box_v + i8(*box_f) + seed)
flipped = box_f[:]
flipped[1], flipped[2] = flipped[2], flipped[1]
write('topology', 'box-one-flipped', i8(1, 12, 8, 12) + box_v + i8(*flipped) + seed)
write('topology', 'box-open-fin-degenerate', i8(1, 12, 9, 13) + box_v + i8(0, 0, 8) + i8(*box_f[3:], 0, 1, 8, 2, 2, 5) + seed)
write('topology', 'two-boxes-pinched', i8(1, 12, 15, 24) + box_v + i8(4, 4, 4) * 7 + i8(*box_f) +
      i8(*[[6, 8, 9, 10, 11, 12, 13, 14][i] for i in box_f]) + seed)
