#----------------------------------------------------------------------------
# nagataContact scale studies: the pressed block's case, sourced by
# tests/scale/pressedBlock and tests/scale/pressConvergence (needs $top and
# $level set, Make/bashrc sourced)
#----------------------------------------------------------------------------

# makeCase dir n [mu [slide]]: the case with n^3 cells, friction mu
# (default 0.3), pressed 0.2 mm in 4 steps and, unless slide is 0, moved
# 0.2 mm along x in 2 more
makeCase()
{
    local d="$1" n="$2" mu="${3:-0.3}" slide="${4:-1}"
    rm -rf "$d" && mkdir -p "$d/system" "$d/constant/triSurface" "$d/0"
    cp "$top/tests/cases/frictionSliding/system/fvSchemes" "$d/system/"
    cp "$top/tests/cases/frictionSliding/constant/mechanicalProperties" \
       "$top/tests/cases/frictionSliding/constant/thermalProperties" "$d/constant/"
    nagataShape sphere "$level" 0.01 > "$d/constant/triSurface/sphere.obj" || return 1
    cat > "$d/system/blockMeshDict" <<EOB
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 0.001;
vertices ( (0 0 0) (20 0 0) (20 20 0) (0 20 0) (0 0 20) (20 0 20) (20 20 20) (0 20 20) );
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n $n) simpleGrading (1 1 1) );
boundary
(
    bottom { type patch; faces ((0 3 2 1)); }
    top { type patch; faces ((4 5 6 7)); }
    sides { type patch; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); }
);
EOB
    cat > "$d/system/controlDict" <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application     solidDisplacementFoam;
libs            ("libnagataContact.so");
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         6;
deltaT          1;
writeControl    timeStep;
writeInterval   6;
writeFormat     binary;
writePrecision  10;
timePrecision   6;
runTimeModifiable false;
functions { contact { type nagataContactForces; libs ("libnagataContact.so"); patches (top); writeFields false; } }
EOB
    cat > "$d/system/fvSolution" <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers { "D|T" { solver GAMG; tolerance 1e-9; relTol 0.1; smoother GaussSeidel; } }
stressAnalysis { compactNormalStress yes; nCorrectors 3000; D 1e-6; }
EOB
    # pressed 0.2 mm in 4 steps, then 0.2 mm along x in 2
    awk 'BEGIN { print "("; for (t = 0; t <= 6; t++) printf "(%d ((%.6g 0 %.6g) (0 0 0)))\n", t, (t > 4 ? 1e-4*(t - 4) : 0), -5e-5*(t < 4 ? t : 4); print ")" }' \
        > "$d/constant/toolMotion"
    cat > "$d/0/D" <<'EOB'
FoamFile { version 2.0; format ascii; class volVectorField; object D; }
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    bottom { type fixedValue; value uniform (0 0 0); }
    top
    {
        type            nagataContact;
        surface         sphere.obj;
        frictionCoeff   MU;
        surfaceMotion
        {
            solidBodyMotionFunction tabulated6DoFMotion;
            CofG            (0 0 0);
            timeDataFileName "$FOAM_CASE/constant/toolMotion";
        }
        value           uniform (0 0 0);
    }
    sides { type tractionDisplacement; traction uniform (0 0 0); pressure uniform 0; value uniform (0 0 0); }
}
EOB
    # the sphere touches the top's centre (10, 10, 20) mm from above
    awk '/^v / { printf "v %.17g %.17g %.17g\n", $2 + 0.01, $3 + 0.01, $4 + 0.03; next } { print }' \
        "$d/constant/triSurface/sphere.obj" > "$d/constant/triSurface/s.obj" \
        && mv "$d/constant/triSurface/s.obj" "$d/constant/triSurface/sphere.obj"
    sed -i "s/frictionCoeff   MU;/frictionCoeff   $mu;/" "$d/0/D"
    [ "$slide" = 1 ] || foamDictionary -entry endTime -set 4 "$d/system/controlDict" > /dev/null
    (cd "$d" && blockMesh > log.blockMesh 2>&1) || { echo "blockMesh failed in $d" 1>&2; return 1; }
}

