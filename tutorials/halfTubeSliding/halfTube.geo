// nagataContact tutorial halfTubeSliding: the rigid half-tube, radius 3,
// length 15, axis along z, the lower half (y <= 0), unstructured triangles
// of size lc:  gmsh -2 -setnumber lc 0.77 halfTube.geo -format vtk -o halfTube.vtk
// (lc 0.77: about 580 triangles, 0.372: about 2442).  VTK keeps the
// coordinates in full precision (gmsh's STL has 6 digits).
SetFactory("OpenCASCADE");
If (!Exists(lc))
    lc = 0.77;
EndIf
R = 3;
L = 15;
Circle(1) = {0, 0, 0, R, Pi, 2*Pi};
Extrude {0, 0, L} { Curve{1}; }
MeshSize{ PointsOf{ Surface{:}; } } = lc;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
