#!/usr/bin/python3
"""Writes tests/data/corpus/extra/genus2_voxels.obj: usage genus2_voxels.py OUT.obj."""
# Boundary of a voxel set as a closed quad mesh (outward faces, shared vertices).
import sys
def voxel_mesh(cells):
    cells=set(cells); verts={}; faces=[]
    def vid(p):
        if p not in verts: verts[p]=len(verts)
        return verts[p]
    dirs=[((1,0,0),[(1,0,0),(1,1,0),(1,1,1),(1,0,1)]),((-1,0,0),[(0,0,0),(0,0,1),(0,1,1),(0,1,0)]),
          ((0,1,0),[(0,1,0),(0,1,1),(1,1,1),(1,1,0)]),((0,-1,0),[(0,0,0),(1,0,0),(1,0,1),(0,0,1)]),
          ((0,0,1),[(0,0,1),(1,0,1),(1,1,1),(0,1,1)]),((0,0,-1),[(0,0,0),(0,1,0),(1,1,0),(1,0,0)])]
    for c in sorted(cells):
        for d,quad in dirs:
            n=(c[0]+d[0],c[1]+d[1],c[2]+d[2])
            if n in cells: continue
            faces.append([vid((c[0]+q[0],c[1]+q[1],c[2]+q[2])) for q in quad])
    return verts,faces
cells=[(x,y,0) for x in range(5) for y in range(3) if (x,y) not in [(1,1),(3,1)]]
verts,faces=voxel_mesh(cells)
inv=sorted(verts,key=verts.get)
with open(sys.argv[1],'w') as f:
    f.write("# surface none (genus-2 voxel block: 5x3x1 cells with two through-holes)\n")
    for p in inv: f.write("v %d %d %d\n"%p)
    for q in faces: f.write("f "+" ".join(str(i+1) for i in q)+"\n")
