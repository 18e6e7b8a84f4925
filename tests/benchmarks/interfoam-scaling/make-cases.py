#!/usr/bin/env python3
"""Writes the interFoam case and the numels settings of one size of the 3-D
dam break for tests/benchmarks/interfoam-scaling.sh.

The blockMeshDict is cases/damBreak3D's block mesh, block by block: the same
corners, each block's cells scaled by the refinement factor as numels'
block mesh source does (lround(cells * factor), a single cell kept), no
grading, the same patches (walls, box, atmosphere). setFields fills the cells
whose centre lies in the case's water box; numels gets that box moved to the
cell faces, which its box region fills exactly, so both start from the same
cells of water.
  make-cases.py CASE_JSON FACTOR DELTA_T TEMPLATE_DIR OUT_DIR
Writes OUT_DIR/interFoam (system, constant, 0) and prints one line:
  WATER_MIN_X WATER_MAX_Z WATER_VOLUME
"""
import json
import math
import os
import shutil
import sys

case_json, factor, delta_t, template, out = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
case = json.load(open(case_json))
blocks = case['mesh']['blocks']
patch_types = {name: spec['type'] for name, spec in case['mesh']['patches'].items()}


def cells(n):
    # numels' HexBlock: lround(n * refinement), at least 1; a single cell stays one.
    return 1 if n == 1 else max(1, int(math.floor(n * factor + 0.5)))


for b in blocks:
    if b.get('grading', [1, 1, 1]) != [1, 1, 1] or 'vertices' in b:
        sys.exit('make-cases: only {"min", "max"} blocks without grading are reproduced')

# The lattice of block corners: one vertex per distinct (x, y, z).
axes = [sorted({b[k][d] for b in blocks for k in ('min', 'max')}) for d in range(3)]
index = {}
vertices = []
for z in axes[2]:
    for y in axes[1]:
        for x in axes[0]:
            index[(x, y, z)] = len(vertices)
            vertices.append((x, y, z))

# OpenFOAM's hex order and each side's face, its normal out of the block.
sides = {'x-': (0, 4, 7, 3), 'x+': (1, 2, 6, 5), 'y-': (0, 1, 5, 4),
         'y+': (3, 7, 6, 2), 'z-': (0, 3, 2, 1), 'z+': (4, 5, 6, 7)}
hexes, faces = [], {name: [] for name in patch_types}
for b in blocks:
    (x0, y0, z0), (x1, y1, z1) = b['min'], b['max']
    corners = [index[p] for p in ((x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
                                  (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1))]
    n = [cells(c) for c in b['cells']]
    hexes.append(f"    hex ({' '.join(map(str, corners))}) ({n[0]} {n[1]} {n[2]}) simpleGrading (1 1 1)")
    for side, patch in b.get('patches', {}).items():
        faces[patch].append('(' + ' '.join(str(corners[i]) for i in sides[side]) + ')')

header = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      {};
}}
"""
of = os.path.join(out, 'interFoam')
shutil.copytree(template, of)
with open(os.path.join(of, 'system', 'blockMeshDict'), 'w') as f:
    f.write(header.format('blockMeshDict'))
    f.write('// cases/damBreak3D at mesh.refinement %s, written by make-cases.py\n' % sys.argv[2])
    f.write('scale 1;\n\nvertices\n(\n')
    f.write(''.join(f'    ({x!r} {y!r} {z!r})\n' for x, y, z in vertices))
    f.write(');\n\nblocks\n(\n' + '\n'.join(hexes) + '\n);\n\nedges ();\n\nboundary\n(\n')
    for name, kind in patch_types.items():
        f.write(f'    {name}\n    {{\n        type {kind};\n        faces\n        (\n')
        f.write(''.join(f'            {face}\n' for face in faces[name]))
        f.write('        );\n    }\n')
    f.write(');\n\nmergePatchPairs ();\n')

# The water: the case's one box region of alpha = 1.
region = case['initial']['alpha']['regions'][0]
lo, hi = region['min'], region['max']
with open(os.path.join(of, 'system', 'setFieldsDict'), 'w') as f:
    f.write(header.format('setFieldsDict'))
    f.write('defaultFieldValues (volScalarFieldValue alpha.water 0);\n\nregions\n(\n'
            f'    boxToCell {{ box ({lo[0]!r} {lo[1]!r} {lo[2]!r}) ({hi[0]!r} {hi[1]!r} {hi[2]!r}); '
            'fieldValues (volScalarFieldValue alpha.water 1); }\n);\n')


def faces_along(d):
    """Cell faces along axis d of the lattice (every block's cells are uniform)."""
    out = []
    for a, b in zip(axes[d], axes[d][1:]):
        n = {cells(blk['cells'][d]) for blk in blocks if blk['min'][d] == a and blk['max'][d] == b}
        if len(n) != 1:
            sys.exit(f'make-cases: blocks between {a} and {b} along axis {d} differ in cells')
        n = n.pop()
        out += [a + (b - a) * i / n for i in range(n)]
    return out + [axes[d][-1]]


def snap(d):
    # The first and last faces of the cells whose centre is inside [lo, hi].
    f = faces_along(d)
    inside = [i for i in range(len(f) - 1) if lo[d] <= 0.5 * (f[i] + f[i + 1]) <= hi[d]]
    return f[inside[0]], f[inside[-1] + 1]


(x_min, x_max), (y_min, y_max), (z_min, z_max) = snap(0), snap(1), snap(2)
for path in ('controlDict',):
    p = os.path.join(of, 'system', path)
    text = open(p).read().replace('@DELTA_T@', delta_t)
    open(p, 'w').write(text)
print(repr(x_min), repr(z_max), repr((x_max - x_min) * (y_max - y_min) * (z_max - z_min)))
