// gmsh open cylinder of radius 1 and length 2 about z, unstructured triangles
// of size lc (lc 0.26: 14-degree facets on average), for the gmshSurfaces test
SetFactory("OpenCASCADE");
If (!Exists(lc))
    lc = 0.26;
EndIf
Circle(1) = {0, 0, 0, 1, 0, 2*Pi};
Extrude {0, 0, 2} { Curve{1}; }
MeshSize{ PointsOf{ Surface{:}; } } = lc;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
