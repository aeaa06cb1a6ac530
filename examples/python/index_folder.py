"""Index a folder of meshes with cgal_bof, save the index, and query a mesh it has never seen.

    python3 index_folder.py FOLDER QUERY_MESH [INDEX_FILE]
"""
import pathlib
import sys

import cgal_bof

folder, query = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
index_file = sys.argv[3] if len(sys.argv) > 3 else "folder.bofidx"
paths = sorted(str(p) for p in folder.rglob("*") if p.suffix.lower() in {".off", ".ply", ".obj", ".stl"})
index = cgal_bof.Index.build(paths, methods=["bof"])
index.save(index_file)
print(f"{len(index)} models indexed with {index.methods} into {index_file}")

# The query as numpy arrays (any (V, F) would do: trimesh, libigl, ...).
V, F, _ = cgal_bof.read_mesh(str(query))  # prepared numpy arrays: float64 n x 3, int64 m x 3
for rank, (name, distance) in enumerate(cgal_bof.Index.load(index_file).query(V, F, k=5), 1):
    print(f"{query.name}  {rank}  {name}  {distance:.4f}")
