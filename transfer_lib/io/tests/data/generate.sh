#!/bin/bash
# Regenerates the mesh fixtures of the io/ tests (run once, results committed).
# gmsh: gmsh/<name>.geo -> <name>_v41.msh, <name>_v41_binary.msh, <name>_v22.msh
# OpenFOAM: blockMesh cases -> openfoam/<case>/constant/polyMesh
# Needs gmsh and Debian's openfoam (blockMesh with WM_PROJECT_DIR set).
set -euo pipefail
data=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cd "$data/gmsh"
for geo in square_tri square_quad box_tet box_mixed; do
  dim=2
  [[ $geo == box* ]] && dim=3
  gmsh -$dim $geo.geo -format msh41 -o ${geo}_v41.msh > /dev/null
  gmsh -$dim $geo.geo -format msh41 -bin -o ${geo}_v41_binary.msh > /dev/null
  gmsh -$dim $geo.geo -format msh22 -o ${geo}_v22.msh > /dev/null
done
# Second-order triangles: the reader must refuse them by name.
gmsh -2 square_tri.geo -order 2 -format msh41 -o square_tri_order2_v41.msh > /dev/null

# block_case <case> <cells x y z> <size x y z> <front/back patch type>
#            <writeFormat> <writeCompression>
# One graded block (x grading 2, z grading 0.5) with the front and back
# (z = 0, z = size z) faces in patch frontAndBack.
block_case() {
  local name=$1
  mkdir -p "$work/$name/system"
  cat > "$work/$name/system/controlDict" << END
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application blockMesh; startFrom startTime; startTime 0; stopAt endTime;
endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;
writePrecision 17; writeFormat $9; writeCompression ${10};
END
  cat > "$work/$name/system/blockMeshDict" << END
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (0 0 0) ($5 0 0) ($5 $6 0) (0 $6 0)
           (0 0 $7) ($5 0 $7) ($5 $6 $7) (0 $6 $7) );
blocks ( hex (0 1 2 3 4 5 6 7) ($2 $3 $4) simpleGrading (2 1 0.5) );
edges ();
boundary (
  sides { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); }
  frontAndBack { type $8; faces ( (0 3 2 1) (4 5 6 7) ); }
);
mergePatchPairs ();
END
  (cd "$work/$name" && WM_PROJECT_DIR=/usr/share/openfoam blockMesh > /dev/null)
  rm -rf "$data/openfoam/$name"
  mkdir -p "$data/openfoam/$name/constant"
  cp -r "$work/$name/constant/polyMesh" "$data/openfoam/$name/constant/"
}
block_case box3d_ascii      4 2 2  1 0.5 0.25  wall  ascii  off
block_case box3d_binary     4 2 2  1 0.5 0.25  wall  binary off
block_case channel2d_ascii  4 3 1  2 1 0.1     empty ascii  off
block_case channel2d_binary 4 3 1  2 1 0.1     empty binary off
block_case channel2d_ascii_gz 4 3 1 2 1 0.1    empty ascii  on
# Two cells thick with empty front/back: not a 2D mesh.
block_case thick2d          4 3 2  2 1 0.1     empty ascii  off
# OpenFOAM does not compress binary files itself but reads gzipped ones.
rm -rf "$data/openfoam/box3d_binary_gz"
cp -r "$data/openfoam/box3d_binary" "$data/openfoam/box3d_binary_gz"
gzip "$data/openfoam/box3d_binary_gz/constant/polyMesh/"{points,faces,owner,neighbour}

# One cell thick in x (empty patches normal to x): 2D, but not in the x-y plane.
mkdir -p "$work/thin_x/system"
cp "$work/box3d_ascii/system/controlDict" "$work/thin_x/system/"
cat > "$work/thin_x/system/blockMeshDict" << END
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (0 0 0) (0.1 0 0) (0.1 1 0) (0 1 0) (0 0 1) (0.1 0 1) (0.1 1 1) (0 1 1) );
blocks ( hex (0 1 2 3 4 5 6 7) (1 3 3) simpleGrading (1 1 1) );
edges ();
boundary (
  sides { type wall; faces ( (0 3 2 1) (4 5 6 7) (0 1 5 4) (3 7 6 2) ); }
  leftAndRight { type empty; faces ( (0 4 7 3) (1 2 6 5) ); }
);
mergePatchPairs ();
END
(cd "$work/thin_x" && WM_PROJECT_DIR=/usr/share/openfoam blockMesh > /dev/null)
rm -rf "$data/openfoam/thin_x"
mkdir -p "$data/openfoam/thin_x/constant"
cp -r "$work/thin_x/constant/polyMesh" "$data/openfoam/thin_x/constant/"

# Triangles extruded one layer (gmsh), converted with gmshToFoam: a 2D mesh of
# triangular prisms whose front and back patch is made `empty` here.
gmsh -3 "$data/gmsh/extruded_triangles.geo" -format msh22 \
  -o "$work/extruded_triangles.msh" > /dev/null
mkdir -p "$work/extruded_triangles/system"
cp "$work/box3d_ascii/system/controlDict" "$work/extruded_triangles/system/"
(cd "$work/extruded_triangles" &&
  WM_PROJECT_DIR=/usr/share/openfoam gmshToFoam ../extruded_triangles.msh > /dev/null)
polymesh="$data/openfoam/triangles2d/constant/polyMesh"
rm -rf "$data/openfoam/triangles2d"
mkdir -p "$polymesh"
for file in points faces owner neighbour boundary; do
  cp "$work/extruded_triangles/constant/polyMesh/$file" "$polymesh/"
done
sed -i '/frontAndBack/,/}/s/type            patch;/type            empty;/' "$polymesh/boundary"
