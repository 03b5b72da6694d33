// gmsh sphere of radius 1, unstructured Frontal-Delaunay triangles of size lc
// (lc 0.26: 13-degree facets on average), for the gmshSurfaces test
SetFactory("OpenCASCADE");
If (!Exists(lc))
    lc = 0.26;
EndIf
Sphere(1) = {0, 0, 0, 1};
MeshSize{ PointsOf{ Volume{1}; } } = lc;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
