#!/bin/bash
#----------------------------------------------------------------------------
# nagataContact tests/cases/checks_finiteStrain.sh: checks of the solver
# finiteStrainDisplacementFoam without contact, sourced by tests/Alltest
# after checks.sh (its helpers field_values, max_rel_diff, within,
# expect_fatal).  The block case is tests/cases/finiteStrainBlock: E 1 MPa,
# nu 0.3, rho 1000, plane strain, Neo-Hookean.
#----------------------------------------------------------------------------

# Lame's coefficients of the block [Pa]
fs_mu=$(awk 'BEGIN { printf "%.17g", 1e6/(2*1.3) }')
fs_lambda=$(awk 'BEGIN { printf "%.17g", 0.3e6/(1.3*0.4) }')

# fs_nh_sigma F11 F12 F21 F22 (plane strain) or the 9 components of F: the
# Neo-Hookean Cauchy stress (mu (b - I) + lambda ln(J) I)/J of the block,
# "xx xy xz yy yz zz" [Pa]; with fs_model=neoHookeanIsochoric, CalculiX's
# form mu/J dev(J^-2/3 b) + K (J - 1) I, K = lambda + 2/3 mu
fs_nh_sigma()
{
    awk -v mu="$fs_mu" -v la="$fs_lambda" -v model="${fs_model:-neoHookean}" -v F="$*" 'BEGIN {
        n = split(F, f, " ")
        if (n == 4) { split(f[1] " " f[2] " 0 " f[3] " " f[4] " 0 0 0 1", f, " ") }
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) A[i, j] = f[3*i + j + 1]
        J = A[0,0]*(A[1,1]*A[2,2] - A[1,2]*A[2,1]) - A[0,1]*(A[1,0]*A[2,2] - A[1,2]*A[2,0]) \
          + A[0,2]*(A[1,0]*A[2,1] - A[1,1]*A[2,0])
        l = la*log(J)
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
            b[i, j] = 0; for (k = 0; k < 3; k++) b[i, j] += A[i, k]*A[j, k] }
        trb = b[0,0] + b[1,1] + b[2,2]
        for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) {
            if (model == "neoHookeanIsochoric")   # mu/J dev(J^-2/3 b) + K (J - 1) I
                s[i, j] = mu/J*J^(-2/3)*(b[i, j] - (i == j)*trb/3) + (i == j)*(la + 2*mu/3)*(J - 1)
            else
                s[i, j] = (mu*(b[i, j] - (i == j)) + (i == j)*l)/J }
        printf "%.17g %.17g %.17g %.17g %.17g %.17g\n", s[0,0], s[0,1], s[0,2], s[1,1], s[1,2], s[2,2] }'
}

# fs_sigma_error time "xx xy xz yy yz zz": the largest difference of any
# cell's sigma (time/sigma) from the reference, over the reference's norm
fs_sigma_error()
{
    field_values "$1/sigma" | awk -v ref="$2" '
        BEGIN { split(ref, r, " "); for (i = 1; i <= 6; i++) s += r[i]^2*(i == 2 || i == 3 || i == 5 ? 2 : 1); s = sqrt(s) }
        { k = (NR - 1) % 6 + 1; d = $1 - r[k]; if (d < 0) d = -d; if (d > m) m = d; c++ }
        END { if (c == 0 || c % 6) print "nan"; else printf "%.3g\n", m/s }'
}

# fs_patch_values file patch: a patch's vectors "x y z", in face order, of
# a field file (one-line or multi-line nonuniform List<vector>)
fs_patch_values()
{
    awk -v p="$2" '/^boundaryField/ { bf = 1 }
        bf && $1 == p && NF == 1 { inp = 1; next }
        inp { text = text " " $0 }
        inp && /^    }/ { exit }
        END { sub(/^[^<]*List<vector>[^(]*\(/, "", text)
              while (match(text, /\([^()]*\)/)) {
                  print substr(text, RSTART + 1, RLENGTH - 2); text = substr(text, RSTART + RLENGTH) } }' "$1"
}

# fs_face_centres patch: the face centres of a patch (0/C of postProcess
# -func writeCellCentres)
fs_face_centres()
{
    fs_patch_values 0/C "$1"
}

# fs_boundary_data time "F" patch...: D = (F - I) X at the patches' face
# centres, constant/boundaryData/<patch>/{points,<time>/D}, for
# timeVaryingMappedFixedValue (mapMethod nearest); F is "F11 F12 F21 F22"
# (2D, D_z = 0) or its 9 components row by row
fs_boundary_data()
{
    local t="$1" F="$2" p
    shift 2
    for p in "$@"
    do
        local dir="constant/boundaryData/$p"
        mkdir -p "$dir/$t"
        if [ ! -f "$dir/points" ]
        then
            fs_face_centres "$p" | awk '{ x[NR] = $0 } END { print NR; print "("; for (i = 1; i <= NR; i++) print "(" x[i] ")"; print ")" }' > "$dir/points"
        fi
        fs_face_centres "$p" | awk -v F="$F" 'BEGIN {
                n = split(F, f, " ")
                if (n == 4) { split(f[1] " " f[2] " 0 " f[3] " " f[4] " 0 0 0 1", f, " ") } }
            { x[NR] = sprintf("(%.17g %.17g %.17g)", (f[1] - 1)*$1 + f[2]*$2 + f[3]*$3,
                  f[4]*$1 + (f[5] - 1)*$2 + f[6]*$3, f[7]*$1 + f[8]*$2 + (f[9] - 1)*$3) }
            END { print NR; print "("; for (i = 1; i <= NR; i++) print x[i]; print ")" }' > "$dir/$t/D"
    done
}

# fs_block_mesh: the block's mesh and face centres (0/C)
fs_block_mesh()
{
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; return 1; }
    postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1 \
        || { tail -n 20 log.writeCellCentres; return 1; }
}

# fs_solve [solver]: run it (default finiteStrainDisplacementFoam), its
# outer iterations per step in iterations.txt
fs_solve()
{
    local solver="${1:-finiteStrainDisplacementFoam}"
    "$solver" > "log.$solver" 2>&1 || { tail -n 20 "log.$solver"; return 1; }
    awk '/Solving for Dx/ { c++ } /^ExecutionTime/ { print c; c = 0 }' "log.$solver" > iterations.txt
}

# fs_rotation theta: "c s" of the rotation by theta degrees
fs_rotation()
{
    awk -v t="$1" 'BEGIN { a = t*atan2(0, -1)/180; printf "%.17g %.17g\n", cos(a), sin(a) }'
}

# Shear and stretch: the block's sides held at D = (F - I) X with
# F = [[1, gamma], [0, s]], raised in 5 equal steps to gamma = 0.5 and
# s = 1.5 (both components of D non-zero: the normalised residual of a
# component that is zero everywhere is noise and would never fall below the
# tolerance).  Every step's Cauchy stress in every cell is the Neo-Hookean
# one, to the solver's tolerance (D 1e-10).
check_finite_strain_shear()
{
    fs_block_mesh || return 1
    foamDictionary -entry endTime -set 5 system/controlDict > /dev/null
    local k
    for k in 0 1 2 3 4 5
    do
        fs_boundary_data "$k" "1 0.$k 0 1.$k" left right bottom top
    done
    mkdir isochoric && cp -r 0 constant system isochoric/ || return 1
    fs_solve || return 1
    local ok=0 worst=0 e ref summary iso
    for k in 1 2 3 4 5
    do
        ref=$(fs_nh_sigma 1 0.$k 0 1.$k)
        e=$(fs_sigma_error "$k" "$ref")
        echo "gamma 0.$k, stretch 1.$k: sigma (Pa) $ref, largest cell error $e of |sigma|"
        worst=$(awk -v a="$worst" -v b="$e" 'BEGIN { print (b > a || b != b) ? b : a }')
    done
    within "$worst" 0 1e-8 || { echo "FAIL: stress error $worst (limit 1e-8)"; ok=1; }
    summary="shear 0.5 with stretch 1.5 in 5 steps: largest Cauchy stress error $worst of |sigma| (limit 1e-8); outer iterations per step $(tr '\n' ' ' < iterations.txt)"
    # the same with CalculiX's form
    (
        cd isochoric || exit 1
        foamDictionary -entry model -set neoHookeanIsochoric constant/mechanicalProperties > /dev/null
        fs_solve || exit 1
        worst=0
        for k in 1 2 3 4 5
        do
            ref=$(fs_model=neoHookeanIsochoric fs_nh_sigma 1 0.$k 0 1.$k)
            e=$(fs_sigma_error "$k" "$ref")
            echo "neoHookeanIsochoric, gamma 0.$k, stretch 1.$k: sigma (Pa) $ref, largest cell error $e of |sigma|" 1>&2
            worst=$(awk -v a="$worst" -v b="$e" 'BEGIN { print (b > a || b != b) ? b : a }')
        done
        echo "$worst"
    ) > iso.txt 2> iso.log
    cat iso.log
    iso=$(tail -n 1 iso.txt)
    within "$iso" 0 1e-8 || { echo "FAIL: neoHookeanIsochoric stress error $iso (limit 1e-8)"; ok=1; }
    [ "$ok" = 0 ] && echo "$summary; neoHookeanIsochoric $iso"
    return $ok
}

# fs_uniaxial_stretch stretch: the plane-strain lateral stretch l of
# uniaxial Neo-Hookean tension (sigma_yy = 0: mu (l^2 - 1) + lambda ln(s l)
# = 0, Newton) and the nominal (first Piola) stress P_xx = J sigma_xx/s:
# "l P_xx sigma_xx sigma_zz" [Pa]
fs_uniaxial_stretch()
{
    awk -v mu="$fs_mu" -v la="$fs_lambda" -v s="$1" 'BEGIN {
        l = 1
        for (i = 0; i < 100; i++) l -= (mu*(l*l - 1) + la*log(s*l))/(2*mu*l + la/l)
        J = s*l; sxx = (mu*(s*s - 1) + la*log(J))/J
        printf "%.17g %.17g %.17g %.17g\n", l, J*sxx/s, sxx, la*log(J)/J }'
}

# Uniaxial stretch to 1.5 under load: symmetry planes on the left and
# bottom, the analytic nominal traction P_xx on the right (the
# tractionDisplacement condition in first Piola form) and a free top, in
# one load step.  The right face must move by 0.5 (stretch 1.5), the top by
# l - 1, and the Cauchy stress be (sigma_xx, 0, sigma_zz) in every cell, to
# the solver's tolerance.
check_finite_strain_stretch()
{
    local p
    for p in left bottom
    do
        sed -i "/^    $p\$/,/}/ s/type patch;/type symmetryPlane;/" system/blockMeshDict
    done
    fs_block_mesh || return 1
    local l P sxx szz
    read -r l P sxx szz <<< "$(fs_uniaxial_stretch 1.5)"
    # (written whole: foamDictionary -set would round the traction to 6 digits)
    cat > 0/D <<EOD
FoamFile { version 2.0; format ascii; class volVectorField; object D; }
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    "(left|bottom)" { type symmetryPlane; }
    right { type tractionDisplacement; traction uniform ($P 0 0); pressure uniform 0; value uniform (0 0 0); }
    top { type tractionDisplacement; traction uniform (0 0 0); pressure uniform 0; value uniform (0 0 0); }
    frontAndBack { type empty; }
}
EOD
    fs_solve || return 1
    # the right face's mean D_x and the top's mean D_y (boundary values)
    local dx dy
    dx=$(fs_patch_values 1/D right | awk '{ s += $1; c++ } END { printf "%.14g", s/c }')
    dy=$(fs_patch_values 1/D top | awk '{ s += $2; c++ } END { printf "%.14g", s/c }')
    local e es el ok=0
    e=$(fs_sigma_error 1 "$sxx 0 0 0 0 $szz")
    es=$(awk -v d="$dx" 'BEGIN { x = (1 + d - 1.5)/1.5; printf "%.3g", x < 0 ? -x : x }')
    el=$(awk -v d="$dy" -v l="$l" 'BEGIN { x = (1 + d - l)/l; printf "%.3g", x < 0 ? -x : x }')
    echo "analytic: lateral stretch $l, P_xx $P Pa, sigma_xx $sxx Pa, sigma_zz $szz Pa"
    echo "computed: stretch $(awk -v d="$dx" 'BEGIN { printf "%.10g", 1 + d }') (error $es), lateral $(awk -v d="$dy" 'BEGIN { printf "%.10g", 1 + d }') (error $el), sigma error $e of |sigma|"
    within "$es" 0 2e-10 || { echo "FAIL: stretch error $es (limit 2e-10)"; ok=1; }
    within "$el" 0 2e-10 || { echo "FAIL: lateral stretch error $el (limit 2e-10)"; ok=1; }
    within "$e" 0 1e-8 || { echo "FAIL: Cauchy stress error $e (limit 1e-8)"; ok=1; }
    [ "$ok" = 0 ] && echo "uniaxial nominal traction $P Pa: stretch 1.5 error $es, lateral stretch $l error $el (limits 2e-10), Cauchy stress error $e (limit 1e-8), $(cat iterations.txt) outer iterations"
    return $ok
}

# fs_rotated_sigma theta "xx xy xz yy yz zz": R sigma R^T for the rotation
# by theta degrees about z
fs_rotated_sigma()
{
    awk -v t="$1" -v s0="$2" 'BEGIN { split(s0, s, " "); a = t*atan2(0, -1)/180; c = cos(a); n = sin(a)
        xx = c*c*s[1] - 2*c*n*s[2] + n*n*s[4]; yy = n*n*s[1] + 2*c*n*s[2] + c*c*s[4]
        xy = c*n*(s[1] - s[4]) + (c*c - n*n)*s[2]
        printf "%.17g %.17g 0 %.17g 0 %.17g\n", xx, xy, yy, s[6] }'
}

# A stressed body turned rigidly by 90 degrees: the block's sides held at
# D = (F - I) X, F = F0 = [[1.2, 0.2], [0, 0.9]] in step 1, then
# F = R(10 k degrees) F0 in steps 2..10.  Every step's Cauchy stress is
# R sigma0 R^T in every cell to the solver's tolerance (no spurious stress
# from the rotation); linearElastic on the same path, for scale, is far off.
check_finite_strain_rotation()
{
    fs_block_mesh || return 1
    foamDictionary -entry endTime -set 10 system/controlDict > /dev/null
    fs_boundary_data 0 "1 0 0 1" left right bottom top
    local k c s
    for k in 1 2 3 4 5 6 7 8 9 10
    do
        read -r c s <<< "$(fs_rotation $((10*(k - 1))))"
        fs_boundary_data "$k" "$(awk -v c="$c" -v s="$s" 'BEGIN {
            printf "%.17g %.17g %.17g %.17g", 1.2*c, 0.2*c - 0.9*s, 1.2*s, 0.2*s + 0.9*c }')" \
            left right bottom top
    done
    mkdir -p linear && cp -r 0 constant system linear/ || return 1
    fs_solve || return 1
    local sigma0 ok=0 worst=0 e
    sigma0=$(fs_nh_sigma 1.2 0.2 0 0.9)
    for k in 1 2 3 4 5 6 7 8 9 10
    do
        e=$(fs_sigma_error "$k" "$(fs_rotated_sigma $((10*(k - 1))) "$sigma0")")
        echo "step $k, turned $((10*(k - 1))) degrees: largest cell error $e of |sigma0|"
        worst=$(awk -v a="$worst" -v b="$e" 'BEGIN { print (b > a || b != b) ? b : a }')
    done
    local it
    it=$(tr '\n' ' ' < iterations.txt)
    # the same path in linearElastic: the rotation's spurious stress
    local el
    (
        cd linear || exit 1
        sed -i '/^model/d' constant/mechanicalProperties
        fs_solve > /dev/null
    ) || { echo "FAIL: the linearElastic run"; return 1; }
    el=$(cd linear && fs_sigma_error 10 "$(fs_rotated_sigma 90 "$sigma0")")
    echo "linearElastic on the same path, at 90 degrees: error $el of |sigma0|"
    within "$worst" 0 5e-8 || { echo "FAIL: rotated stress error $worst (limit 5e-8)"; ok=1; }
    within "$el" 0.1 1e9 || { echo "FAIL: linearElastic at 90 degrees within $el of the rotated stress: the check cannot tell"; ok=1; }
    [ "$ok" = 0 ] && echo "turned 90 degrees in 9 steps after F0: largest Cauchy stress error $worst of |sigma0| (limit 5e-8; linearElastic $el); outer iterations per step $it"
    return $ok
}

# fs_plate_hole dir: v1912's plateHole tutorial copied to dir, its mesh
# built, 14 digits written
fs_plate_hole()
{
    cp -r "$WM_PROJECT_DIR/tutorials/stressAnalysis/solidDisplacementFoam/plateHole" "$1" || return 1
    (
        cd "$1" || exit 1
        foamDictionary -entry writePrecision -set 14 system/controlDict > /dev/null
        blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; exit 1; }
    )
}

# fs_converged dir traction: plane strain, one load step solved to D 1e-10
# (GAMG to 1e-13), the right side's traction set [Pa]
fs_converged()
{
    (
        cd "$1" || exit 1
        foamDictionary -entry planeStress -set no constant/mechanicalProperties > /dev/null
        foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
        foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
        foamDictionary -entry stressAnalysis.nCorrectors -set 20000 system/fvSolution > /dev/null
        foamDictionary -entry stressAnalysis.D -set 1e-10 system/fvSolution > /dev/null
        foamDictionary -entry solvers -set \
            '{ D { solver GAMG; tolerance 1e-13; relTol 0.1; smoother GaussSeidel; nCellsInCoarsestLevel 20; } }' \
            system/fvSolution > /dev/null
        foamDictionary -entry boundaryField.right.traction -set "uniform ($2 0 0)" 0/D > /dev/null
    )
}

# The small-strain limit, on v1912's plateHole tutorial: (1) the tutorial
# as it is (plane stress, 100 steps of one outer iteration), linearElastic
# against solidDisplacementFoam: D and sigma equal to the digits written;
# (2) plane strain solved to convergence, neoHookean against linearElastic
# at the tutorial's traction (10 kPa, strains ~1e-7) and at 1000 times it:
# the difference is O(strain) (between 0.05 and 5 times the largest strain
# sigmaEq/E, and 1000 times larger at the larger load, within 20%), in the
# same number of outer iterations within 10%.
check_finite_strain_small_strain()
{
    fs_plate_hole stock || return 1
    cp -r stock stockFs
    (cd stock && fs_solve solidDisplacementFoam) || return 1
    (cd stockFs && fs_solve) || return 1
    local dD dS ok=0
    dD=$(paste <(field_values stock/100/D) <(field_values stockFs/100/D) | max_rel_diff)
    dS=$(paste <(field_values stock/100/sigma) <(field_values stockFs/100/sigma) | max_rel_diff)
    echo "plateHole as in the tutorial, linearElastic against solidDisplacementFoam: D differs by $dD, sigma by $dS of their largest"
    within "$dD" 0 1e-12 || { echo "FAIL: D differs from solidDisplacementFoam's by $dD (limit 1e-12)"; ok=1; }
    within "$dS" 0 1e-12 || { echo "FAIL: sigma differs from solidDisplacementFoam's by $dS (limit 1e-12)"; ok=1; }

    local load summary="" r1="" t
    for t in 1e4 1e7
    do
        fs_plate_hole "le$t" && fs_converged "le$t" "$t" || return 1
        cp -r "le$t" "nh$t" && echo "model neoHookean;" >> "nh$t/constant/mechanicalProperties"
        (cd "le$t" && fs_solve) && (cd "nh$t" && fs_solve) || return 1
        local strain dn ds rn il in
        strain=$(awk '/^Max sigmaEq/ { s = $4 } END { printf "%.3g", s/2e11 }' "le$t/log.finiteStrainDisplacementFoam")
        dn=$(paste <(field_values "le$t/1/D") <(field_values "nh$t/1/D") | max_rel_diff)
        ds=$(paste <(field_values "le$t/1/sigma") <(field_values "nh$t/1/sigma") | max_rel_diff)
        rn=$(awk -v d="$dn" -v e="$strain" 'BEGIN { printf "%.3g", d/e }')
        il=$(cat "le$t/iterations.txt")
        in=$(cat "nh$t/iterations.txt")
        echo "traction $t Pa: largest strain $strain; neoHookean against linearElastic: D $dn, sigma $ds of their largest ($rn of the strain); outer iterations $in against $il"
        within "$rn" 0.05 5 || { echo "FAIL: traction $t: D difference $dn is not O(strain $strain)"; ok=1; }
        within "$(awk -v d="$ds" -v e="$strain" 'BEGIN { print d/e }')" 0.05 5 \
            || { echo "FAIL: traction $t: sigma difference $ds is not O(strain $strain)"; ok=1; }
        within "$in" 1 "$(awk -v i="$il" 'BEGIN { print 1.1*i }')" \
            || { echo "FAIL: traction $t: neoHookean took $in outer iterations, linearElastic $il"; ok=1; }
        summary="$summary traction $t: D $dn ($rn of the strain), $in/$il outer iterations;"
        [ -z "$r1" ] && r1="$dn" || load=$(awk -v a="$r1" -v b="$dn" 'BEGIN { printf "%.4g", b/a }')
    done
    echo "difference at 1e7 Pa over that at 1e4 Pa: $load (strain ratio 1000)"
    within "$load" 990 1010 || { echo "FAIL: the difference grew $load times for 1000 times the load"; ok=1; }
    [ "$ok" = 0 ] && echo "plateHole: linearElastic = solidDisplacementFoam (D $dD, sigma $dS); neoHookean - linearElastic:$summary ratio $load"
    return $ok
}

# Bad input to finiteStrainDisplacementFoam: each stops with a FatalError
# naming the file or keyword and what is allowed (an unknown model,
# thermalStress yes, planeStress with neoHookean).  (nagataContact under
# neoHookean: checks_contactFiniteStrain.sh.)
check_finite_strain_bad_input()
{
    fs_block_mesh || return 1
    local n=0 status
    cp constant/mechanicalProperties mechanicalProperties.orig
    # fs_expect what pattern...: the solver must stop printing every pattern
    fs_expect()
    {
        local what="$1"
        shift
        finiteStrainDisplacementFoam > log.bad 2>&1
        status=$?
        n=$((n + 1))
        expect_fatal log.bad $status "$what" "$@" || return 1
        echo "$what: $(grep -m1 -E 'keyword|thermalStress|planeStress|sigmaD' log.bad | sed 's/^ *//')"
        [ -f mechanicalProperties.orig ] && cp mechanicalProperties.orig constant/mechanicalProperties
        rm -f constant/thermalProperties
    }
    fs_boundary_data 1 "1 0 0 1" left right bottom top
    foamDictionary -entry model -set neoHooke constant/mechanicalProperties > /dev/null
    fs_expect "model neoHooke" "keyword model" "neoHooke" "allowed values" "linearElastic" "neoHookean" || return 1
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object thermalProperties; }\nthermalStress yes;\n' \
        > constant/thermalProperties
    fs_expect "thermalStress yes" "constant/thermalProperties" "thermalStress yes is not supported" || return 1
    foamDictionary -entry planeStress -set yes constant/mechanicalProperties > /dev/null
    fs_expect "planeStress yes, neoHookean" "planeStress yes" "model neoHookean" || return 1

    # a linear-solver tolerance above stressAnalysis D: warned, the run goes on
    cp system/fvSolution fvSolution.orig
    foamDictionary -entry solvers.D.tolerance -set 1e-3 system/fvSolution > /dev/null
    foamDictionary -entry stressAnalysis.nCorrectors -set 3 system/fvSolution > /dev/null
    finiteStrainDisplacementFoam > log.tolerance 2>&1 || { tail -n 20 log.tolerance; return 1; }
    grep -q "solvers D tolerance 0.001 is above stressAnalysis D" log.tolerance \
        || { echo "FAIL: no warning for the linear-solver tolerance above stressAnalysis D"; return 1; }
    cp fvSolution.orig system/fvSolution
    echo "solvers D tolerance 1e-3 above D: $(grep -m1 -o 'solvers D tolerance .* stops on D' log.tolerance)"

    echo "$n bad inputs stopped with their messages, the linear tolerance warned"
}

# nagataContact unchanged under finiteStrainDisplacementFoam's
# linearElastic model: tests/cases/partialContact (a cylinder indenting a
# block) gives solidDisplacementFoam's contact forces and D, to the digits
# written, in the same outer iterations.
check_finite_strain_contact_linear()
{
    make_indenter
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; return 1; }
    mkdir fs && cp -r 0 constant system fs/ || return 1
    fs_solve solidDisplacementFoam || return 1
    (cd fs && fs_solve) || return 1
    local dF dD ok=0 it itf
    dF=$(paste <(force_columns postProcessing/contact/0/top.dat) <(force_columns fs/postProcessing/contact/0/top.dat) | max_rel_diff)
    dD=$(paste <(field_values 1/D) <(field_values fs/1/D) | max_rel_diff)
    it=$(cat iterations.txt)
    itf=$(cat fs/iterations.txt)
    within "$dF" 0 1e-9 || { echo "FAIL: contact forces differ by $dF (limit 1e-9)"; ok=1; }
    within "$dD" 0 1e-9 || { echo "FAIL: D differs by $dD (limit 1e-9)"; ok=1; }
    [ "$it" = "$itf" ] || { echo "FAIL: $itf outer iterations, solidDisplacementFoam $it"; ok=1; }
    [ "$ok" = 0 ] && echo "partialContact, linearElastic against solidDisplacementFoam: forces differ by $dF, D by $dD (limits 1e-9); outer iterations $itf and $it"
    return $ok
}

# The same in 3D: the block 1 x 1 x 1 on 6 x 6 x 6 graded cells, every face
# held at D = (F - I) X with a general F (shear 0.5 and stretches 1.5, 0.8,
# 1.2, det F = 1.442) in 4 steps: every cell's Cauchy stress is the
# Neo-Hookean one at every step, to 1e-8 of |sigma|.
check_finite_strain_3d()
{
    sed -i 's/(0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1)/(0 0 1) (1 0 1) (1 1 1) (0 1 1)/; s/(8 8 1) simpleGrading (2 0.5 1)/(6 6 6) simpleGrading (2 0.5 1.5)/' system/blockMeshDict
    sed -i '/^    frontAndBack$/,/}/ s/type empty;/type patch;/' system/blockMeshDict
    sed -i 's/"(left|right|bottom|top)"/"(left|right|bottom|top|frontAndBack)"/; /^    frontAndBack$/,/}/d' 0/D
    fs_block_mesh || return 1
    foamDictionary -entry endTime -set 4 system/controlDict > /dev/null
    local k F ok=0 worst=0 e ref
    for k in 0 1 2 3 4
    do
        F=$(awk -v k="$k" 'BEGIN { split("1.5 0.5 0.1 0 0.8 0.2 0.1 0 1.2", f, " ")
            for (i = 1; i <= 9; i++) printf "%.17g ", ((i - 1) % 4 == 0) + k/4*(f[i] - ((i - 1) % 4 == 0)) }')
        fs_boundary_data "$k" "$F" left right bottom top frontAndBack
        [ "$k" = 0 ] && continue
        echo "$k $F" >> steps.txt
    done
    fs_solve || return 1
    while read -r k F
    do
        ref=$(fs_nh_sigma $F)
        e=$(fs_sigma_error "$k" "$ref")
        echo "step $k, F ($F): sigma (Pa) $ref, largest cell error $e of |sigma|"
        worst=$(awk -v a="$worst" -v b="$e" 'BEGIN { print (b > a || b != b) ? b : a }')
    done < steps.txt
    within "$worst" 0 1e-8 || { echo "FAIL: 3D stress error $worst (limit 1e-8)"; ok=1; }
    [ "$ok" = 0 ] && echo "3D block, general F (det 1.442) in 4 steps: largest Cauchy stress error $worst of |sigma| (limit 1e-8); outer iterations per step $(tr '\n' ' ' < iterations.txt)"
    return $ok
}

# Restart and parallel: the rotated block (finiteStrainRotation's case)
# restarted from step 5 ends at step 10 with the full run's D and sigma
# (the solver's state is D alone), to 1e-12; the uniaxial stretch
# (finiteStrainStretch's case: symmetry planes, traction condition) on 2
# ranks (decomposition simple, 2 x 1, across the stretch) gives the serial
# D and sigma to 1e-9.
check_finite_strain_restart_parallel()
{
    local ok=0 dD dS pD pS
    mkdir rotation stretch && cp -r 0 constant system rotation/ && cp -r 0 constant system stretch/ || return 1
    (cd rotation && check_finite_strain_rotation > log.rotation) || { echo "FAIL: the rotation run"; return 1; }
    (
        cd rotation || exit 1
        mkdir full && mv 10 full/ && rm -rf 6 7 8 9
        foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
        finiteStrainDisplacementFoam > log.restart 2>&1 || { tail -n 20 log.restart; exit 1; }
    ) || return 1
    dD=$(paste <(field_values rotation/10/D) <(field_values rotation/full/10/D) | max_rel_diff)
    dS=$(paste <(field_values rotation/10/sigma) <(field_values rotation/full/10/sigma) | max_rel_diff)
    within "$dD" 0 1e-12 || { echo "FAIL: restart D differs by $dD (limit 1e-12)"; ok=1; }
    within "$dS" 0 1e-12 || { echo "FAIL: restart sigma differs by $dS (limit 1e-12)"; ok=1; }

    (cd stretch && check_finite_strain_stretch > log.stretch) || { echo "FAIL: the serial stretch run"; return 1; }
    (
        cd stretch || exit 1
        mkdir serial && mv 1 serial/
        printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n' \
            > system/decomposeParDict
        decomposePar -force > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; exit 1; }
        mpirun -np 2 finiteStrainDisplacementFoam -parallel > log.parallel 2>&1 || { tail -n 20 log.parallel; exit 1; }
        reconstructPar > log.reconstructPar 2>&1 || { tail -n 20 log.reconstructPar; exit 1; }
    ) || return 1
    pD=$(paste <(field_values stretch/1/D) <(field_values stretch/serial/1/D) | max_rel_diff)
    pS=$(paste <(field_values stretch/1/sigma) <(field_values stretch/serial/1/sigma) | max_rel_diff)
    within "$pD" 0 1e-9 || { echo "FAIL: parallel D differs by $pD (limit 1e-9)"; ok=1; }
    within "$pS" 0 1e-9 || { echo "FAIL: parallel sigma differs by $pS (limit 1e-9)"; ok=1; }
    [ "$ok" = 0 ] && echo "restart from step 5 of 10: D $dD, sigma $dS (limits 1e-12); 2 ranks: D $pD, sigma $pS of the serial (limits 1e-9)"
    return $ok
}

# A load step too large for the mesh: the finite-strain block's right side
# pushed 1.2 of its length in one step (left and bottom symmetry planes, top
# free) inverts every cell at the first outer iteration (F_xx = -0.2); the
# error gives the fraction of the step that keeps det(F) above half of its
# start, 1/(2 x 1.2) = 0.417 by det(F) linear (measured 0.411, the graded
# cells' lateral stretch).  The outer iterations of a step that large still
# overshoot (measured: min det(F) -2.6 at deltaT 0.411), and the error
# then gives a smaller step again: following its advice, the first step
# runs within 3 tries (measured 2: deltaT 0.411, 0.0567)
check_finite_strain_step_estimate()
{
    local p
    for p in left bottom
    do
        sed -i "/^    $p\$/,/}/ s/type patch;/type symmetryPlane;/" system/blockMeshDict
    done
    fs_block_mesh || return 1
    cat > 0/D <<'EOD'
FoamFile { version 2.0; format ascii; class volVectorField; object D; }
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    "(left|bottom)" { type symmetryPlane; }
    right { type uniformFixedValue; uniformValue table ((0 (0 0 0)) (1 (-1.2 0 0))); value uniform (0 0 0); }
    top { type tractionDisplacement; traction uniform (0 0 0); pressure uniform 0; value uniform (0 0 0); }
    frontAndBack { type empty; }
}
EOD
    local dt=1 tries=0 s first="" list=""
    while [ "$tries" -lt 4 ]
    do
        foamDictionary -entry deltaT -set "$dt" system/controlDict > /dev/null
        foamDictionary -entry endTime -set "$dt" system/controlDict > /dev/null
        rm -rf [1-9]* 0.[0-9]*
        if finiteStrainDisplacementFoam > log.try$tries 2>&1
        then
            break
        fi
        expect_fatal log.try$tries 1 "deltaT $dt" "inverted cells" "of this step's" "keeps det(F) above half" || return 1
        s=$(tr -s ' \n' ' ' < log.try$tries | sed -n "s/.*by this iterate, about \([0-9.e+-]*\) of this step's.*/\1/p")
        [ -n "$first" ] || first="$s"
        dt=$(tr -s ' \n' ' ' < log.try$tries | sed -n "s/.* of this step's, deltaT \([0-9.e+-]*\) .*/\1/p")
        list="$list $dt"
        tries=$((tries + 1))
    done
    awk -v s="$first" -v tries="$tries" -v list="$list" 'BEGIN { e = 1/(2*1.2); d = (s - e)/e; if (d < 0) d = -d
        printf "the 1.2 push in one step: inverted; first estimate %s of the step (linear det(F): %.4f, %.1e off); advised deltaT:%s; the first step ran after %d tries\n", s, e, d, list, tries
        exit !(d < 0.05 && tries >= 1 && tries <= 3) }'
}

# fs_anderson dir: the case's stressAnalysis set to solutionAlgorithm
# anderson (andersonDepth and andersonIterations default)
fs_anderson()
{
    foamDictionary -entry stressAnalysis.solutionAlgorithm -set anderson "$1/system/fvSolution" > /dev/null
}

# fs_outer log: the outer iterations of a log's steps, summed
fs_outer()
{
    awk '/^stressAnalysis: [a-z]*, time/ { s += $5 } END { print s }' "$1"
}

# solutionAlgorithm anderson against segregated, the same stopping test
# (stressAnalysis D) on each case:
# (1) plateHole, Neo-Hookean, plane strain, solved to D 1e-10: D equal to
#     1e-7 of its largest (measured 9e-9), in at most 0.3 of the outer
#     iterations (measured 50 against 325);
# (2) partialContact, frictionless contact: the forces equal to 1e-8
#     (measured 9e-10) in at most 0.5 of the outer iterations (59/208);
# (3) rubberIndentation, Neo-Hookean, friction 0.2 (the tutorial's run):
#     the forces of every step equal to 1e-4 of the largest (measured
#     1.1e-5: both stop at the tutorial's D 1e-7, which leaves them that far
#     apart) in at most 0.6 of the outer iterations (1309/3533);
# (4) partialContact anderson on 2 ranks (METIS): the serial forces to 1e-8;
# (5) rubberIndentation anderson stopped at step 12 and restarted: the
#     uninterrupted run's forces to 5e-5 (measured 4.9e-6: not exact, as a
#     segregated restart is; the first restarted step differs by 7e-9, and
#     the accelerated path, restarted at each stick/slip switch, takes its
#     switches an iteration apart from step 17 on, within D 1e-7's 1e-6).
check_anderson_loop()
{
    local ok=0 d it0 it1 summary=""
    fs_plate_hole seg && fs_converged seg 1e4 || return 1
    echo "model neoHookean;" >> seg/constant/mechanicalProperties
    cp -r seg and && fs_anderson and
    (cd seg && fs_solve) && (cd and && fs_solve) || return 1
    d=$(paste <(field_values seg/1/D) <(field_values and/1/D) | max_rel_diff)
    it0=$(fs_outer seg/log.finiteStrainDisplacementFoam)
    it1=$(fs_outer and/log.finiteStrainDisplacementFoam)
    echo "plateHole Neo-Hookean: D differs by $d of its largest; outer iterations anderson $it1, segregated $it0"
    within "$d" 0 1e-7 || { echo "FAIL: plateHole: D differs by $d (limit 1e-7)"; ok=1; }
    within "$it1" 1 "$(awk -v i="$it0" 'BEGIN { print 0.3*i }')" || { echo "FAIL: plateHole: $it1 outer iterations, segregated $it0"; ok=1; }
    summary="plateHole D $d, $it1/$it0 outer;"

    mkdir contact && (
        cd contact && cp -r "$top/tests/cases/partialContact/." . && make_indenter \
            && blockMesh > log.blockMesh 2>&1 && mkdir seg && cp -r 0 constant system seg/ \
            && cp -r seg and && fs_anderson and && (cd seg && fs_solve) && (cd and && fs_solve)
    ) || { echo "partialContact did not run"; return 1; }
    d=$(paste <(force_columns contact/seg/postProcessing/contact/0/top.dat) <(force_columns contact/and/postProcessing/contact/0/top.dat) | max_rel_diff)
    it0=$(fs_outer contact/seg/log.finiteStrainDisplacementFoam)
    it1=$(fs_outer contact/and/log.finiteStrainDisplacementFoam)
    echo "partialContact, frictionless: forces differ by $d; outer iterations anderson $it1, segregated $it0"
    within "$d" 0 1e-8 || { echo "FAIL: partialContact: forces differ by $d (limit 1e-8)"; ok=1; }
    within "$it1" 1 "$(awk -v i="$it0" 'BEGIN { print 0.5*i }')" || { echo "FAIL: partialContact: $it1 outer iterations, segregated $it0"; ok=1; }
    summary="$summary partialContact forces $d, $it1/$it0;"

    (
        cd contact && cp -r and par && cd par && rm -rf 1 postProcessing processor* \
            && printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod metis;\n' \
                > system/decomposeParDict \
            && decomposePar > log.decomposePar 2>&1 \
            && mpirun -np 2 finiteStrainDisplacementFoam -parallel > log.finiteStrainDisplacementFoam 2>&1
    ) || { tail -n 20 contact/par/log.finiteStrainDisplacementFoam; return 1; }
    d=$(paste <(force_columns contact/and/postProcessing/contact/0/top.dat) <(force_columns contact/par/postProcessing/contact/0/top.dat) | max_rel_diff)
    it1=$(fs_outer contact/par/log.finiteStrainDisplacementFoam)
    echo "partialContact anderson on 2 ranks against serial: forces differ by $d; $it1 outer iterations"
    within "$d" 0 1e-8 || { echo "FAIL: 2 ranks: forces differ by $d from serial (limit 1e-8)"; ok=1; }
    summary="$summary 2 ranks $d;"

    local rubber="$results/rubberIndentation/rubberIndentation/run/nagata"
    if [ ! -d "$rubber" ]
    then
        # not run before (tests/Alltest -only): the tutorial's nagata case
        cp -r "$top/tutorials/rubberIndentation" tutorial && (cd tutorial && ./Allclean > /dev/null 2>&1 \
            && ./Allrun -only nagata -noCalculix > log.Allrun 2>&1) || { tail -n 20 tutorial/log.Allrun; return 1; }
        rubber=tutorial/run/nagata
    fi
    mkdir rubber && cp -r "$rubber/0" "$rubber/constant" "$rubber/system" rubber/ || return 1
    cp -r rubber rubberAnd && fs_anderson rubberAnd
    (cd rubber && fs_solve) && (cd rubberAnd && fs_solve) || return 1
    d=$(paste <(force_columns rubber/postProcessing/contact/0/top.dat) <(force_columns rubberAnd/postProcessing/contact/0/top.dat) | max_rel_diff)
    it0=$(fs_outer rubber/log.finiteStrainDisplacementFoam)
    it1=$(fs_outer rubberAnd/log.finiteStrainDisplacementFoam)
    echo "rubberIndentation, friction 0.2: forces differ by $d; outer iterations anderson $it1, segregated $it0 ($(grep -c 'goes on segregated' rubberAnd/log.finiteStrainDisplacementFoam) steps fell back)"
    within "$d" 0 1e-4 || { echo "FAIL: rubberIndentation: forces differ by $d (limit 1e-4)"; ok=1; }
    within "$it1" 1 "$(awk -v i="$it0" 'BEGIN { print 0.6*i }')" || { echo "FAIL: rubberIndentation: $it1 outer iterations, segregated $it0"; ok=1; }
    summary="$summary rubberIndentation forces $d, $it1/$it0;"

    # stopped at step 12 (written, binary) and restarted: the uninterrupted
    # anderson run's forces (each step starts its history afresh)
    (
        mkdir -p restart && cp -r rubberAnd/0 rubberAnd/constant rubberAnd/system restart/ && cd restart \
            && foamDictionary -entry writeInterval -set 12 system/controlDict > /dev/null \
            && foamDictionary -entry writeFormat -set binary system/controlDict > /dev/null \
            && foamDictionary -entry endTime -set 12 system/controlDict > /dev/null \
            && finiteStrainDisplacementFoam > log.first 2>&1 \
            && foamDictionary -entry endTime -set 24 system/controlDict > /dev/null \
            && foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null \
            && finiteStrainDisplacementFoam > log.second 2>&1
    ) || { tail -n 20 restart/log.second; return 1; }
    d=$(paste <(force_columns rubberAnd/postProcessing/contact/0/top.dat | tail -n 108) \
              <(force_columns restart/postProcessing/contact/12/top.dat) | max_rel_diff)
    echo "rubberIndentation anderson stopped at step 12 and restarted: the last 12 steps' forces differ by $d from the uninterrupted run's"
    within "$d" 0 5e-5 || { echo "FAIL: the restart's forces differ by $d (limit 5e-5)"; ok=1; }
    summary="$summary restart $d"
    [ "$ok" = 0 ] && echo "anderson against segregated: $summary"
    return $ok
}
