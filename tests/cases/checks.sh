#----------------------------------------------------------------------------
# Case-level checks of tests/Alltest (sourced).  Each runs in its own folder
# under tests/results, prints what it measured, and returns 0 when every
# figure is within its reference and tolerance.  $top is the project.
#----------------------------------------------------------------------------

# csv_field file variant column: one figure of a tutorial's results.csv
csv_field()
{
    awk -F, -v v="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
        $1 == v { print $col[c] }' "$1"
}

# tube_tool_case: the compressed tube tutorial copied to ./case and entered,
# its mesh built, one time step, the 13-facet tool written as good.stl (not
# yet in constant/triSurface), for the surface-file checks
tube_tool_case()
{
    cp -r "$top/tutorials/compressedTube" case && cd case && ./Allclean || return 1
    mkdir -p constant/triSurface
    awk -f makeTubeSurface -v R=0.064 -v n=13 -v th0=-4 -v th1=94 -v z0=-0.001 -v z1=0.002 > good.stl
    blockMesh > log.blockMesh 2>&1 || return 1
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
}

# mesh_of_stl file.stl: "np nt", the points (deduplicated by their text, in
# the STL's own digits) and the triangles (from 1), for the OBJ, VTK and VTP
# writers of the surface-format checks
mesh_of_stl()
{
    awk '$1 == "vertex" { k = $2 " " $3 " " $4; if (!(k in id)) { id[k] = ++np; p[np] = k }
                          t[++nv] = id[k] }
         END { print np, nv/3; for (i = 1; i <= np; i++) print p[i]
               for (i = 1; i <= nv; i += 3) print t[i], t[i + 1], t[i + 2] }' "$1"
}

# make_indenter: constant/triSurface/indenter.stl of tests/cases/partialContact,
# a rigid cylinder R = 50 mm (40 facets over 250-290 degrees) whose bottom is
# 0.1 mm below y = 0
make_indenter()
{
    mkdir -p constant/triSurface
    awk -f "$top/tutorials/compressedTube/makeTubeSurface" -v R=0.05 -v cx=0 -v cy=0.0499 \
        -v n=40 -v th0=250 -v th1=290 -v z0=-0.001 -v z1=0.002 > constant/triSurface/indenter.stl
}

# make_ring_indenter: make_indenter's cylinder as a whole ring (closed across
# the slab: its ends are open beyond it), normals facing its axis as the
# strip's do
make_ring_indenter()
{
    mkdir -p constant/triSurface
    awk -f "$top/tutorials/compressedTube/makeTubeSurface" -v R=0.05 -v cx=0 -v cy=0.0499 \
        -v n=360 -v th0=0 -v th1=360 -v z0=-0.001 -v z1=0.002 > constant/triSurface/indenter.stl
}

# field_values file: every number of the internalField of an ASCII field
# file, at the precision written (foamDictionary would round to 6 digits)
field_values()
{
    awk '/^internalField/ { f = 1; next } f && /^\)/ { exit } f' "$1" \
        | tr '()' '  ' | tr -s ' ' '\n' | grep -E '^-?[0-9.]' | tail -n +2
}

# max_rel_diff: two columns of numbers on stdin, max |a - b| / max |a|
max_rel_diff()
{
    awk '{ x = $1; d = x - $2; if (x < 0) x = -x; if (d < 0) d = -d
           if (x > m) m = x; if (d > dm) dm = d; n++ }
         END { if (n == 0 || m == 0) print "nan"; else printf "%.3g\n", dm/m }'
}

# force_columns file: the force columns (2-10) of every row of a function
# object file, one number per line
force_columns()
{
    awk '!/^#/ { for (i = 2; i <= 10; i++) print $i }' "$1"
}

# expect_fatal log status what pattern...: a run that must have stopped with
# a FatalError (non-zero exit, no crash: no signal) printing every pattern
expect_fatal()
{
    local log="$1" status="$2" what="$3" pattern
    shift 3
    if [ "$status" = 0 ] || [ "$status" -gt 128 ]
    then
        echo "FAIL: $what: exit status $status (expected a FatalError, no crash)"
        tail -n 5 "$log"
        return 1
    fi
    for pattern in "$@"
    do
        grep -q -- "$pattern" "$log" || {
            echo "FAIL: $what: no '$pattern' in the message:"
            grep -A4 'FATAL' "$log"
            return 1
        }
    done
}

# within value lo hi: lo <= value <= hi
within()
{
    awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x >= lo && x <= hi) }'
}

# The compressed tube (paper 5.1): on the non-conformal mesh B, Nagata within
# 0.5% of Lame with an oscillation below 2%; flat clearly oscillating; mesh A
# close to Lame for both; the implicit scheme within 1.5x the outer
# iterations of the same case with its traction prescribed.
check_compressed_tube()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean
    ./Allrun > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    cat results.md
    local csv=results.csv ok=0 e o
    # Nagata with the gap on the body's smoothed boundary (evaluateAt
    # surface): within 0.5% of Lame; flat within 2% on the conformal mesh A
    # (its chords' sagitta shifts it; results.md, printed above, has the
    # errors)
    for v in A-nagata B-nagata
    do
        e=$(csv_field $csv $v error)
        within "$e" -0.005 0.005 || { echo "FAIL: $v error against Lame $e (limit 0.5%)"; ok=1; }
    done
    e=$(csv_field $csv A-flat error)
    within "$e" -0.02 0.02 || { echo "FAIL: A-flat error against Lame $e (limit 2%)"; ok=1; }
    o=$(csv_field $csv B-nagata oscillation)
    within "$o" 0 0.02 || { echo "FAIL: B-nagata oscillation $o (limit 2%)"; ok=1; }
    local of
    of=$(csv_field $csv B-flat oscillation)
    within "$of" 0.2 1e9 || { echo "FAIL: B-flat oscillation $of, expected clearly oscillating (> 20%)"; ok=1; }
    local it ip
    it=$(csv_field $csv B-nagata outer_iterations)
    ip=$(csv_field $csv prescribed outer_iterations)
    within "$it" 1 "$(awk -v p=$ip 'BEGIN{print 1.5*p}')" \
        || { echo "FAIL: implicit scheme $it outer iterations, prescribed traction $ip (limit 1.5x)"; ok=1; }
    # flat mode does no Newton iterations (the function object's newtonMean
    # and newtonMax columns); Nagata does
    local nf nn
    nf=$(awk '!/^#/ { r = ($15 + 0) " " ($16 + 0) } END { print r }' run/B-flat/postProcessing/contact/0/outer.dat)
    nn=$(awk '!/^#/ { r = ($15 + 0) " " ($16 + 0) } END { print r }' run/B-nagata/postProcessing/contact/0/outer.dat)
    [ "$nf" = "0 0" ] || { echo "FAIL: B-flat did Newton iterations (mean, max: $nf)"; ok=1; }
    within "${nn#* }" 1 30 || { echo "FAIL: B-nagata Newton iterations (mean, max: $nn)"; ok=1; }
    [ "$ok" = 0 ] && echo "B-nagata error $(csv_field $csv B-nagata error), oscillation $o; B-flat oscillation $of; outer iterations $it (prescribed traction: $ip); Newton iterations mean/max flat $nf, Nagata $nn"
    return $ok
}

# A coarse arc: the compressed tube in a tool of 15-degree facets (C: 7
# facets from -7.5 to 97.5 degrees), Nagata.  With the gap on the body's
# smoothed boundary (evaluateAt surface) the mean radial stress is within
# 0.5% of Lame, and its face-to-face oscillation, the parabolic edges' own,
# no worse than with the face centres (evaluateAt faces; both printed).
check_coarse_arc()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean > /dev/null 2>&1
    local e
    for e in faces surface
    do
        ./Allrun -only C-nagata -evaluateAt $e > log.Allrun.$e 2>&1 || { tail -n 20 log.Allrun.$e; return 1; }
        cp results.csv results.$e.csv
    done
    local es os of
    es=$(csv_field results.surface.csv C-nagata error)
    os=$(csv_field results.surface.csv C-nagata oscillation)
    of=$(csv_field results.faces.csv C-nagata oscillation)
    echo "15-degree facets, Nagata: error $es with evaluateAt surface ($(csv_field results.faces.csv C-nagata error) with faces); oscillation $os ($of with faces)"
    within "$es" -0.005 0.005 || { echo "FAIL: error against Lame $es (limit 0.5%)"; return 1; }
    within "$os" 0 "$of" || { echo "FAIL: oscillation $os, above the face centres' $of"; return 1; }
}

# The function object's force equals the integral of the written contact
# traction (1e-6 relative), and p times the contact area (the resultant of the
# mean pressure over the faces in contact, 1%).
check_compressed_tube_forces()
{
    # its own B-nagata run (the compressedTube check's is not assumed: each
    # check runs alone with -only)
    cp -r "$top/tutorials/compressedTube" . && ./compressedTube/Allclean
    ./compressedTube/Allrun -only B-nagata > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    local run="$PWD/compressedTube/run/B-nagata"
    local dat="$run/postProcessing/contact/0/outer.dat"
    local faces="$run/postProcessing/contact/1/outer_faces.dat"
    foamDictionary -entry boundaryField.outer.contactTraction -value "$run/1/D" \
        | tr '()' '\n\n' | awk 'NF == 3' > traction.txt
    [ "$(wc -l < traction.txt)" = 40 ] || { echo "contactTraction: expected 40 vectors"; return 1; }
    # integral of the written traction: sum t_i A_i, areas from the face file
    awk 'NR > 1 { print $13 }' "$faces" | paste -d' ' traction.txt - \
        | awk -v dat="$dat" 'BEGIN {
            while ((getline line < dat) > 0) if (line !~ /^#/) last = line
            split(last, f, " "); fx = f[2]; fy = f[3]
        }
        { sx += $1*$4; sy += $2*$4 }
        END {
            rel = sqrt((sx - fx)^2 + (sy - fy)^2)/sqrt(fx^2 + fy^2)
            printf "function object F = (%.8g %.8g), integral of contactTraction (%.8g %.8g): relative difference %.2e\n", fx, fy, sx, sy, rel
            exit !(rel < 1e-6)
        }' || { echo "FAIL: force and traction integral differ"; return 1; }
    # p times the area: resultant of the mean pressure over the contact faces
    awk -v dat="$dat" 'BEGIN {
            while ((getline line < dat) > 0) if (line !~ /^#/) last = line
            split(last, f, " "); F = sqrt(f[2]^2 + f[3]^2)
        }
        NR > 1 && $12 > 0.5 { p += $8*$13; A += $13; nx += $4*$13; ny += $5*$13 }
        END {
            pm = p/A; R = pm*sqrt(nx^2 + ny^2)
            printf "|F| = %.6g N, mean pressure %.6g Pa x contact area %.6g m2 (resultant %.6g N): relative difference %.2e\n", F, pm, A, R, (F - R)/R
            exit !((F - R)/R < 0.01 && (R - F)/R < 0.01)
        }' "$faces" || { echo "FAIL: |F| is not p times the contact area to 1%"; return 1; }
    echo "force = integral of the traction field; |F| = p x area to 1%"
}

# Both schemes converge on the tutorial's B-nagata for penaltyScale 0.1, 10
# and 1e4: stopped on the D tolerance before nCorrectors (20000), within 5%
# of the penalty-corrected Lame, and the explicit scheme's mean radial stress
# equal to the implicit one's (the same penalty law: 1e-4, the csv's 6 digits
# and each run's D residual of 1e-9)
check_compressed_tube_penalty()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean
    local s scheme ok=0 summary="" mean_implicit
    for s in 0.1 10 1e4
    do
        for scheme in implicit explicit
        do
            ./Allrun -penaltyScale $s -scheme $scheme -only B-nagata > log.Allrun.$s.$scheme 2>&1 \
                || { tail -n 20 log.Allrun.$s.$scheme; return 1; }
            cp results.md results.$s.$scheme.md
            cat results.md
            local it e mean
            it=$(csv_field results.csv B-nagata outer_iterations)
            e=$(csv_field results.csv B-nagata error)
            mean=$(csv_field results.csv B-nagata mean_MPa)
            within "$it" 1 19999 || { echo "FAIL: $scheme, penaltyScale $s did not converge ($it iterations)"; ok=1; }
            within "$e" -0.05 0.05 || { echo "FAIL: $scheme, penaltyScale $s error $e"; ok=1; }
            if [ $scheme = implicit ]
            then
                mean_implicit=$mean
            else
                awk -v a=$mean_implicit -v b=$mean 'BEGIN {
                        d = (b - a)/a; if (d < 0) d = -d
                        printf "penaltyScale %s: mean radial stress implicit %s MPa, explicit %s MPa (%.1e apart)\n", s, a, b, d
                        exit !(d <= 1e-4) }' s=$s \
                    || { echo "FAIL: penaltyScale $s: the schemes disagree"; ok=1; }
            fi
            summary="$summary $scheme penaltyScale $s: $it iterations, error $e;"
        done
    done
    echo "$summary"
    return $ok
}

# The half-tube sliding (paper 5.2): the tutorial's four variants.  Nagata on
# the 580-triangle tube: normal-force ripple at least 10x below flat's on the
# same tube, mean normal force within 2% of Nagata on the 2442-triangle tube,
# Ft/Fn within 2% of mu = 0.1 on both tubes, and Nagata's mean outer
# iterations per increment no higher than flat's on either tube (the tube
# moves, the contactor's top is held).
check_half_tube()
{
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean
    ./Allrun > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    cat results.md
    local csv=results.csv ok=0 rn rf fn fn2 v ratio
    rn=$(csv_field $csv 580-nagata ripple)
    rf=$(csv_field $csv 580-flat ripple)
    within "$rn" 0 "$(awk -v f=$rf 'BEGIN { print f/10 }')" \
        || { echo "FAIL: 580 ripple Nagata $rn, flat $rf: not 10x smaller"; ok=1; }
    fn=$(csv_field $csv 580-nagata mean_Fn)
    fn2=$(csv_field $csv 2442-nagata mean_Fn)
    within "$fn" "$(awk -v f=$fn2 'BEGIN { print 0.98*f }')" "$(awk -v f=$fn2 'BEGIN { print 1.02*f }')" \
        || { echo "FAIL: mean Fn 580-nagata $fn, 2442-nagata $fn2: more than 2% apart"; ok=1; }
    # On the curved face |Ft|/|Fn| exceeds mu: for a uniform pressure over
    # the arc of half-angle a = asin(1/3) it is mu a/sin(a) = 0.10195; the
    # band is about 10x the measured distance from it, which the check prints
    # (the pressure is not uniform)
    for v in 580-nagata 2442-nagata
    do
        ratio=$(csv_field $csv $v Ft_over_Fn)
        within "$ratio" 0.0993 0.1045 \
            || { echo "FAIL: $v Ft/Fn $ratio, not within 0.0026 of mu a/sin(a) = 0.10195"; ok=1; }
    done
    local i580n i580f i2442n i2442f
    i580n=$(csv_field $csv 580-nagata iterations_per_increment)
    i580f=$(csv_field $csv 580-flat iterations_per_increment)
    i2442n=$(csv_field $csv 2442-nagata iterations_per_increment)
    i2442f=$(csv_field $csv 2442-flat iterations_per_increment)
    within "$i580n" 0 "$i580f" \
        || { echo "FAIL: 580 outer iterations per increment: Nagata $i580n, more than flat's $i580f"; ok=1; }
    within "$i2442n" 0 "$i2442f" \
        || { echo "FAIL: 2442 outer iterations per increment: Nagata $i2442n, more than flat's $i2442f"; ok=1; }
    [ "$ok" = 0 ] && echo "580 ripple Nagata $rn vs flat $rf; mean Fn $fn vs $fn2 (2442); Ft/Fn $(csv_field $csv 580-nagata Ft_over_Fn), $(csv_field $csv 2442-nagata Ft_over_Fn); outer iterations per increment Nagata/flat: 580 $i580n/$i580f, 2442 $i2442n/$i2442f"
    return $ok
}

# Surfaces meshed by gmsh, not by the project: a sphere and an open cylinder
# of radius 1 in unstructured triangles of about 13-14 degrees (lc 0.26),
# smoothed by nagataSurface with the default normals (jet); the largest
# distance of the refined smoothed surface to the exact one (the cylinder
# away from its open ends), over the sagitta of a 15-degree chord,
# R (1 - cos 7.5 deg): at most 2% for Nagata, and the arc model no further;
# angle normals are reported.  The check prints every distance.
check_gmsh_surfaces()
{
    nagata_need_packages gmsh
    local ok=0 g m pn dev summary=""
    deviation()     # vtk shape: the largest | r - 1 | of the refined points
    {
        awk -v g="$2" '/^POINTS/ { n = $2; reading = 1; next }
            reading && n > 0 {
                for (i = 1; i <= NF; i += 3) {
                    n--
                    if (g == "sphere") r = sqrt($i^2 + $(i+1)^2 + $(i+2)^2)
                    else if ($(i+2) < 0.3 || $(i+2) > 1.7) continue
                    else r = sqrt($i^2 + $(i+1)^2)
                    d = r - 1; if (d < 0) d = -d; if (d > mx) mx = d
                }
                if (n <= 0) reading = 0
            }
            END { printf "%.4g", mx/(1 - cos(7.5*3.141592653589793/180)) }' "$1"
    }
    for g in sphere cylinder
    do
        gmsh -2 -setnumber lc 0.26 $g.geo -format vtk -o $g.vtk > log.gmsh.$g 2>&1 \
            || { echo "FAIL: gmsh $g"; return 1; }
        for m in nagata arc
        do
            for pn in jet angle
            do
                nagataSurface $g.vtk -surfaceModel $m -pointNormals $pn -refine 8 \
                    -output $g-$m-$pn > log.$g-$m-$pn 2>&1 || { tail -n 5 log.$g-$m-$pn; return 1; }
                dev=$(deviation $g-$m-$pn.vtk $g)
                eval "dev_${g}_${m}_${pn}=$dev"
                summary="$summary $g $m $pn $(awk -v d=$dev 'BEGIN { printf "%.2f%%", 100*d }');"
            done
        done
        local n a
        eval "n=\$dev_${g}_nagata_jet; a=\$dev_${g}_arc_jet"
        within "$n" 0 0.02 || { echo "FAIL: $g, Nagata with jet normals $n of the sagitta, above 2%"; ok=1; }
        within "$a" 0 "$n" || { echo "FAIL: $g, arc $a further than Nagata $n"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "largest distance to the exact surface / 15-degree sagitta:$summary"
    return $ok
}

# Mutation testing: tests/mutate's mutants of the core and the contact law
# against the cmocka groups.  At least 90% killed (the goal); the survivors
# are printed with the reason each may be equivalent.
check_mutants()
{
    nagata_need_packages libcmocka-dev
    "$top/tests/mutate" -min 90 -dir "$PWD" > log.mutate 2>&1
    local status=$?
    grep -E "SURVIVED|INVALID" log.mutate
    tail -n 1 log.mutate
    return $status
}

# The core's jet normals against CGAL's: Monge_via_jet_fitting of degree 4
# over each point's two rings (tests/reference/cgal/jetNormals.sh) on
# irregular cylinders and icospheres, three seeds.  On every mesh the core's
# largest interior error is within 2.5x of CGAL's (the check prints the table
# and the worst ratio), and both converge (the core at order >= 3 from the
# two finest of each seed).
check_cgal_jet()
{
    "$top/tests/reference/cgal/jetNormals.sh" -dir "$PWD" > table.txt 2> log.jetNormals \
        || { cat log.jetNormals table.txt | tail -n 20; return 1; }
    cat table.txt
    awk 'NR > 1 {
            r = $4/$5; if (r > worst) { worst = r; at = $1 " seed " $2 " " $3 }
            if ($4 > 2.5*$5) { printf "FAIL: %s seed %s, %s deg facets: core %.3g deg, CGAL %.3g deg\n", $1, $2, $3, $4, $5; bad = 1 }
            key = $1 " " $2; if (key in last) { o = log(last[key]/$4)/log(lastf[key]/$3); ord[key] = o }
            last[key] = $4; lastf[key] = $3
        }
        END {
            for (k in ord) { if (ord[k] < 3) { printf "FAIL: %s: core order %.2f\n", k, ord[k]; bad = 1 }
                             if (min == "" || ord[k] < min) min = ord[k] }
            if (!bad) printf "core jet normals within %.2fx of CGAL'"'"'s on every mesh (worst: %s deg facets); core orders >= %.2f\n", worst, at, min
            exit bad
        }' table.txt
}

# The sliding contactor on tool meshes it was not tuned on: the paper's 5.2
# case on a half-tube of 600 triangles generated by nagataShape (12 x 25
# quads, every point moved along the exact cylinder by up to 0.3 of the
# spacing), three seeds, with the default settings (Nagata, jet normals),
# against Nagata on a regular 48 x 48 tube.  Mean normal force within 3%,
# ripple (max-min)/mean at most 5%, |Ft|/|Fn| within 1% of the reference's.
# The arc model is reported and must be no further from the reference; angle
# normals are reported.  The check prints each run's figures.
check_irregular_tube()
{
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean > /dev/null 2>&1
    ./Allrun -only "reg48-nagata irr1-nagata irr2-nagata irr3-nagata irr1-arc irr2-arc irr3-arc irr1-nagata-angle" \
        > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    cat results.md
    local csv=results.csv ok=0 fref rref v fn rip ratio summary=""
    fref=$(csv_field $csv reg48-nagata mean_Fn)
    rref=$(csv_field $csv reg48-nagata Ft_over_Fn)
    for v in irr1-nagata irr2-nagata irr3-nagata irr1-arc irr2-arc irr3-arc irr1-nagata-angle
    do
        fn=$(csv_field $csv $v mean_Fn)
        rip=$(csv_field $csv $v ripple)
        ratio=$(csv_field $csv $v Ft_over_Fn)
        summary="$summary $v $(awk -v f=$fn -v r=$fref 'BEGIN { printf "%+.2f%%", 100*(f - r)/r }') ripple $(awk -v x=$rip 'BEGIN { printf "%.2f%%", 100*x }');"
        case $v in
            *-angle) continue ;;
        esac
        within "$fn" "$(awk -v f=$fref 'BEGIN { print 0.97*f }')" "$(awk -v f=$fref 'BEGIN { print 1.03*f }')" \
            || { echo "FAIL: $v mean Fn $fn, more than 3% from the reference $fref"; ok=1; }
        within "$rip" 0 0.05 || { echo "FAIL: $v ripple $rip above 5%"; ok=1; }
        within "$ratio" "$(awk -v f=$rref 'BEGIN { print 0.99*f }')" "$(awk -v f=$rref 'BEGIN { print 1.01*f }')" \
            || { echo "FAIL: $v Ft/Fn $ratio, more than 1% from the reference $rref"; ok=1; }
    done
    local s
    for s in 1 2 3
    do
        awk -v a=$(csv_field $csv irr$s-arc mean_Fn) -v n=$(csv_field $csv irr$s-nagata mean_Fn) -v r=$fref \
            'BEGIN { exit !((a - r)^2 <= (n - r)^2) }' \
            || { echo "FAIL: irr$s: the arc model further from the reference than Nagata"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "reference Fn $fref, Ft/Fn $rref;$summary"
    return $ok
}

# The arc model on the compressed tube: the 13 non-conformal facets (B) and
# the coarse 15-degree arc (C, the 12-facet ring's facets) oscillate at most
# 1% with it, and C less than with Nagata (both printed); both within 0.5% of
# Lame.
check_arc_ring()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean > /dev/null 2>&1
    ./Allrun -only "B-arc C-arc C-nagata" > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    local ok=0 ob oc on
    ob=$(csv_field results.csv B-arc oscillation)
    oc=$(csv_field results.csv C-arc oscillation)
    on=$(csv_field results.csv C-nagata oscillation)
    within "$ob" 0 0.01 || { echo "FAIL: B-arc oscillation $ob above 1%"; ok=1; }
    within "$oc" 0 0.01 || { echo "FAIL: C-arc oscillation $oc above 1%"; ok=1; }
    within "$oc" 0 "$on" || { echo "FAIL: C-arc oscillation $oc, not below Nagata's $on"; ok=1; }
    local v
    for v in B-arc C-arc
    do
        within "$(csv_field results.csv $v error)" -0.005 0.005 \
            || { echo "FAIL: $v error against Lame $(csv_field results.csv $v error)"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "oscillation B-arc $ob; C-arc $oc (C-nagata $on); errors B-arc $(csv_field results.csv B-arc error), C-arc $(csv_field results.csv C-arc error)"
    return $ok
}

# 2D tools as one writes them: a half ring of 12 facets of 15 degrees (D)
# and 14 facets of 90/13 degrees (E), turned off the symmetry planes, quads
# split in turn or along the other diagonal, off-centre on the slab, with the
# default settings.  The mean radial stress within 0.3% of Lame and its
# ripple at most 0.5% (measured +0.05% and 0.15%, the conformal tool A's
# ripple: the body's own); the log says the profile is swept.  With
# surfaceModel nagata D ripples by 12.7% (its quadratic's 3.7e-5 R).
check_tube_strips()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean > /dev/null 2>&1
    ./Allrun -only "D-default E-default" > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    local ok=0 v e o
    for v in D-default E-default
    do
        e=$(csv_field results.csv $v error)
        o=$(csv_field results.csv $v oscillation)
        within "$e" -0.003 0.003 || { echo "FAIL: $v error against Lame $e (limit 0.3%)"; ok=1; }
        within "$o" 0 0.005 || { echo "FAIL: $v oscillation $o (limit 0.5%)"; ok=1; }
        grep -q 'extruded along (0 0 1).*the profile is swept exactly' run/$v/log.solidDisplacementFoam \
            || { echo "FAIL: $v: no 'extruded along (0 0 1)' line in the log"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "default settings: D error $(csv_field results.csv D-default error), oscillation $(csv_field results.csv D-default oscillation); E error $(csv_field results.csv E-default error), oscillation $(csv_field results.csv E-default oscillation)"
    return $ok
}

# The arc model (the default) on OpenFOAM's own CAD surfaces: every file
# builds, and the smoothed surface departs from the facets by at most 3x
# as much as Nagata's (measured: at most 2.1x, opencfd_text, where both are
# under 0.06% of an edge; 1.0x on the mixer's stirrer, vessel and rotating
# part, whose blades are sheets with corners below the feature angle; it
# was 27x on opencfd_text before the arc edges took Nagata's guarded
# quadratic where the normals fit no smooth curve).
check_tutorial_surfaces()
{
    local tut="$top/build/OpenFOAM-v1912/tutorials" ok=0 n=0 f rel m
    for rel in \
        multiphase/interFoam/RAS/mixerVesselAMI/constant/triSurface/stirrer.stl \
        multiphase/interFoam/RAS/mixerVesselAMI/constant/triSurface/rotating.stl \
        multiphase/interFoam/RAS/mixerVesselAMI/constant/triSurface/vessel.stl \
        multiphase/interFoam/RAS/mixerVesselAMI/constant/triSurface/sparger.stl \
        mesh/foamyHexMesh/simpleShapes/constant/triSurface/cone.stl \
        mesh/foamyHexMesh/simpleShapes/constant/triSurface/sphere.stl \
        incompressible/pimpleFoam/RAS/propeller/constant/triSurface/propellerStem1.obj \
        incompressible/pimpleFoam/RAS/rotatingFanInRoom/constant/triSurface/fan.stl \
        mesh/snappyHexMesh/motorBike_leakDetection/constant/triSurface/bag_open.obj \
        mesh/snappyHexMesh/gap_detection/constant/triSurface/mech_test.obj \
        mesh/snappyHexMesh/opposite_walls/constant/triSurface/gap1.stl \
        mesh/foamyQuadMesh/OpenCFD/constant/triSurface/opencfd_text.stl \
        mesh/foamyQuadMesh/jaggedBoundary/constant/triSurface/jaggedBoundary.stl \
        heatTransfer/buoyantSimpleFoam/simpleCarSolarPanel/constant/triSurface/simpleCar.stl \
        compressible/rhoSimpleFoam/gasMixing/injectorPipe/constant/triSurface/walls.stl
    do
        f="$tut/$rel"
        [ -f "$f" ] || { echo "FAIL: no $f"; ok=1; continue; }
        local dn da
        for m in nagata arc
        do
            nagataSurface "$f" -surfaceModel $m -refine 2 -output "out_$m" > "log.$(basename "$f").$m" 2>&1 \
                || { echo "FAIL: nagataSurface -surfaceModel $m $f"; tail -n 5 "log.$(basename "$f").$m"; ok=1; continue 2; }
        done
        dn=$(sed -n 's/.*flat to nagata distance: max \([^,]*\),.*/\1/p' "log.$(basename "$f").nagata")
        da=$(sed -n 's/.*flat to arc distance: max \([^,]*\),.*/\1/p' "log.$(basename "$f").arc")
        n=$((n + 1))
        awk -v f="$(basename "$f")" -v dn="$dn" -v da="$da" 'BEGIN {
            printf "%-22s nagata %.3e arc %.3e ratio %.2f\n", f, dn, da, da/(dn + 1e-300)
            exit !(da <= 3*dn + 1e-12) }' || { echo "FAIL: $(basename "$f"): arc $da, above 3x Nagata's $dn"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "$n OpenFOAM tutorial surfaces: arc within 3x of Nagata's distance from the facets"
    return $ok
}

# A restart whose tool file changed: the state written at t = 3 carries the
# tool's fingerprint (kept by decomposePar); a restart with the same file
# says nothing, one with the plane moved by 1 um warns once, naming the
# patch, the file and both fingerprints (before, it was silently accepted
# with the old friction history)
check_restart_other_tool()
{
    sed -i "s/DRAG/1e-3/" 0/D
    foamDictionary -entry endTime -set 3 system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    solidDisplacementFoam > log.first 2>&1 || { tail -n 20 log.first; return 1; }
    local fp ok=0
    fp=$(foamDictionary -entry boundaryField.bottom.contactSurfaceFingerprint -value 3/D 2> /dev/null)
    case "$fp" in
        fnv[0-9a-f][0-9a-f][0-9a-f][0-9a-f]*) [ "${#fp}" = 19 ] ;;
        *) false ;;
    esac || { echo "FAIL: 3/D holds no contactSurfaceFingerprint fnv<16 hex digits> ('$fp')"; return 1; }
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n' \
        > system/decomposeParDict
    decomposePar -time 3 > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; return 1; }
    [ "$(foamDictionary -entry boundaryField.bottom.contactSurfaceFingerprint -value processor0/3/D 2> /dev/null)" = "$fp" ] \
        || { echo "FAIL: decomposePar dropped the fingerprint"; ok=1; }
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
    foamDictionary -entry endTime -set 4 system/controlDict > /dev/null
    cp -r 3 3.saved
    solidDisplacementFoam > log.same 2>&1 || { tail -n 20 log.same; return 1; }
    ! grep -q 'computed against another surface' log.same || { echo "FAIL: warned with the same file"; ok=1; }
    rm -rf 4 && rm -rf 3 && mv 3.saved 3
    awk '$1 == "vertex" { $3 = $3 + 1e-6 } { print }' constant/triSurface/plane.stl > plane.moved
    mv plane.moved constant/triSurface/plane.stl
    solidDisplacementFoam > log.moved 2>&1 || { tail -n 20 log.moved; return 1; }
    local n
    n=$(grep -c 'computed against another surface' log.moved)
    [ "$n" = 1 ] || { echo "FAIL: $n warnings with the moved plane, expected 1"; ok=1; }
    grep -A3 'computed against another surface' log.moved | tr -s ' \n' ' ' | grep -q "patch bottom.*plane.stl.*$fp" \
        || { echo "FAIL: the warning does not name the patch, the file and the old fingerprint $fp"; ok=1; }
    [ "$ok" = 0 ] && echo "fingerprint $fp written and decomposed; same file: no warning; plane moved by 1 um: $(grep -m1 -A2 'computed against another surface' log.moved | tr -s ' \n' ' ' | cut -c1-200)"
    return $ok
}

# Scotch, OpenFOAM's default method: decomposePar with method scotch splits
# the metisDecompose case's 144 cells into two non-empty halves (Debian's
# dummy library stops with "Attempted to use <scotch> without the
# scotchDecomp library loaded"), and a contact run on 2 ranks decomposed by
# scotch gives the serial force (1e-7 relative)
check_scotch_decompose()
{
    sed -i 's/^method .*/method          scotch;/' system/decomposeParDict
    blockMesh > log.blockMesh 2>&1 || { echo "blockMesh failed"; return 1; }
    decomposePar > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; return 1; }
    grep -q 'decompositionMethod scotch' log.decomposePar || { echo "FAIL: no scotch in log.decomposePar"; return 1; }
    local c0 c1
    c0=$(grep -A1 '^Processor 0' log.decomposePar | sed -n 's/.*Number of cells = //p')
    c1=$(grep -A1 '^Processor 1' log.decomposePar | sed -n 's/.*Number of cells = //p')
    [ "$((c0 + c1))" = 144 ] && [ "$c0" -gt 0 ] && [ "$c1" -gt 0 ] \
        || { echo "FAIL: scotch split 144 cells as $c0 + $c1"; return 1; }
    mkdir contact && cp -r "$top/tests/cases/frictionSliding/"* contact/ && cd contact || return 1
    sed -i "s/DRAG/1e-3/" 0/D
    foamDictionary -entry endTime -set 2 system/controlDict > /dev/null
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod scotch;\n' \
        > system/decomposeParDict
    blockMesh > log.blockMesh 2>&1 || return 1
    solidDisplacementFoam > log.serial 2>&1 || { tail -n 20 log.serial; return 1; }
    tail -n 1 postProcessing/contact/0/bottom.dat > force.serial
    rm -rf postProcessing 1 2
    decomposePar > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; return 1; }
    mpirun -np 2 solidDisplacementFoam -parallel > log.parallel 2>&1 || { tail -n 20 log.parallel; return 1; }
    tail -n 1 postProcessing/contact/0/bottom.dat > force.parallel
    cd ..
    paste -d' ' contact/force.serial contact/force.parallel | awk -v c0=$c0 -v c1=$c1 '{ h = NF/2
            d = sqrt(($2 - $(h + 2))^2 + ($3 - $(h + 3))^2 + ($4 - $(h + 4))^2); F = sqrt($2^2 + $3^2 + $4^2)
            printf "scotch split 144 cells as %d + %d; a contact run on 2 ranks (scotch): force %.10g N, serial %.10g N (%.1e relative)\n", c0, c1, sqrt($(h + 2)^2 + $(h + 3)^2 + $(h + 4)^2), F, d/F
            exit !(F > 0.1 && d <= 1e-7*F) }'
}

# The paper's 5.2 case against CalculiX: the tutorial's contactor and drive,
# Nagata on the 2484-triangle tube, against ccx on the same nodes with the
# same penalty (tests/reference/calculix/halfTube, node-to-surface) on a
# faceted tube of 384 and 768 facets, extrapolated to a smooth tube (the
# facets' error falls as 1/N^2).  Normal force within 3%, |Ft|/|Fn| within 1%
# (both differences printed).
check_half_tube_calculix()
{
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean > /dev/null 2>&1
    ./Allrun -only 2442-nagata > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    local n
    for n in 384 768
    do
        "$top/tests/reference/calculix/halfTube" -segments $n -dir "$PWD/ccx$n" > log.ccx$n 2>&1 \
            || { tail -n 20 log.ccx$n; return 1; }
    done
    awk -v fo="$(csv_field results.csv 2442-nagata mean_Fn)" \
        -v ro="$(csv_field results.csv 2442-nagata Ft_over_Fn)" '
        FNR == 1 { file++ }
        { f[file] = $3; r[file] = $7 }
        END {
            fc = f[2] + (f[2] - f[1])/3; rc = r[2] + (r[2] - r[1])/3
            printf "Fn %.5g against CalculiX %.5g (384: %.5g, 768: %.5g): %+.2f%%; |Ft|/|Fn| %.5g against %.5g: %+.2f%%\n", fo, fc, f[1], f[2], 100*(fo/fc - 1), ro, rc, 100*(ro/rc - 1)
            exit !((fo/fc - 1)^2 < 0.03^2 && (ro/rc - 1)^2 < 0.01^2)
        }' ccx384/summary ccx768/summary
}

# Where the gap is measured, on the paper's 5.2 contactor (the tutorial's
# convergence study, pressing only, frictionless, contactor cells times 1
# and 2): at penaltyScale 1000 (what is left is the mesh's) the gap on the
# body's smoothed surface gives a force that hardly moves with the mesh
# (within 0.3% from 5x4x5 to 10x8x10; measured 0.09%) and is within 1% of
# CalculiX's (node to surface, 1536 facets, same penalty) extrapolated to
# the continuum from the same two meshes (measured -0.6%), where CalculiX's
# nodes and the condition's point gaps are above it on the 5x4x5 mesh (a
# coarse node-to-surface contact is stiff: measured +1.5% and +3.2%); at
# penaltyScale 10 the penalty's own compliance is printed.
check_half_tube_convergence()
{
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean > /dev/null 2>&1
    ./convergence -refine "1 2" -calculix "0 1" > log.convergence 2>&1 || { tail -n 20 log.convergence; return 1; }
    awk -F, 'NR > 1 { f[$1 "-" $2 "-" $3 "-" $4] = $5 }
        END {
            s1 = f["finiteVolume-surface-1-1000"]; s2 = f["finiteVolume-surface-2-1000"]
            c1 = f["CalculiX-nodes-1-1000"]; c2 = f["CalculiX-nodes-2-1000"]
            p1 = f["finiteVolume-points-1-1000"]; q1 = f["finiteVolume-surface-1-10"]
            limit = (4*c2 - c1)/3
            printf "penaltyScale 1000: surface 5x4x5 %.5g, 10x8x10 %.5g (%+.2f%%); CalculiX extrapolated %.5g (5x4x5 %.5g, 10x8x10 %.5g): surface %+.2f%%, CalculiX 5x4x5 %+.2f%%, points 5x4x5 %+.2f%%; penaltyScale 10: surface 5x4x5 %+.2f%%\n", \
                s1, s2, 100*(s1/s2 - 1), limit, c1, c2, 100*(s1/limit - 1), 100*(c1/limit - 1), 100*(p1/limit - 1), 100*(q1/limit - 1)
            exit !((s1/s2 - 1)^2 < 0.003^2 && (s1/limit - 1)^2 < 0.01^2 && c1 > limit && p1 > limit)
        }' convergence.csv
}

# A sharp CAD tool: OpenFOAM's own simpleShapes cone.stl (mesh/foamyHexMesh,
# from the source tree Allwmake fetched), turned tip down and scaled to 6 mm,
# pressed 2 mm into a 3D block in 4 steps with each surfaceModel.  Every
# step converges (no step uses all of nCorrectors; arc took more than 19000
# outer iterations in its first step when it bulged off the cone) and
# arc's and flat's forces are within 2e-4 of nagata's at every step
# (measured 1.5e-5: on this cone every model keeps its edges straight; the
# issue asked for 1%).
# nagataSurface on the same file: the smoothed surface within 1e-6 of the
# cone's length of the flat one (measured 6e-8: it is flat), and its error
# estimate, the straight rim's, within 0.7-1.2 of the rim's 6-degree
# sagitta R (1 - cos 3 deg) (measured 0.89), with the warning that names it.
check_cone_press()
{
    force_magnitude() { awk '!/^#/ { print sqrt($5^2 + $6^2 + $7^2) }' "$1/postProcessing/contact/0/top.dat"; }
    local tutorials="" t
    for t in "$top/build/OpenFOAM-v1912/tutorials" "${FOAM_TUTORIALS:-}" "${WM_PROJECT_DIR:-}/tutorials"
    do
        [ -s "$t/mesh/foamyHexMesh/simpleShapes/constant/triSurface/cone.stl" ] && { tutorials="$t"; break; }
    done
    [ -n "$tutorials" ] || { echo "FAIL: no OpenFOAM tutorials with simpleShapes/cone.stl (run ./Allwmake)"; return 1; }
    mkdir -p constant/triSurface
    # (x, y, z) -> 6 mm (-y, z, 0.5 - x): a rotation, the tip (x = 0.5) at the origin
    awk '/vertex/ { printf "   vertex %.10g %.10g %.10g\n", -0.006*$3, 0.006*$4, 0.006*(0.5 - $2); next } { print }' \
        "$tutorials/mesh/foamyHexMesh/simpleShapes/constant/triSurface/cone.stl" > constant/triSurface/cone.stl
    local report
    report=$(cd constant/triSurface && nagataSurface cone.stl -overlap 1e-6 2>&1) \
        || { echo "$report" | tail -n 20; return 1; }
    echo "$report" | grep -q "Most of it is at edges every model keeps straight" \
        || { echo "FAIL: nagataSurface on cone.stl does not name the straight edges"; echo "$report" | tail -n 8; return 1; }
    echo "$report" | awk '
        /distance: max/ { sub(/.*distance: max /, ""); d = $1 + 0 }
        /error estimate / && !/overlap/ { e = $3 + 0 }
        END {
            s = 0.003*(1 - cos(3*3.141592653589793/180))
            printf "nagataSurface: flat to nagata %.3g m, error estimate %.4g m against the rim sagitta %.4g m (%.2f); ", d, e, s, e/s
            exit !(d < 6e-9 && e > 0.7*s && e < 1.2*s)
        }' || { echo; echo "FAIL: nagataSurface on cone.stl"; return 1; }
    blockMesh > log.blockMesh 2>&1 || return 1
    local m
    for m in nagata arc flat
    do
        mkdir $m && cp -r 0 constant system $m/ || return 1
        foamDictionary -entry boundaryField.top.surfaceModel -set $m $m/0/D > /dev/null
        (cd $m && solidDisplacementFoam > log.solidDisplacementFoam 2>&1) || { tail -n 20 $m/log.solidDisplacementFoam; return 1; }
        if grep -q "reached the last" $m/log.solidDisplacementFoam
        then
            echo "FAIL: $m: a step used all of nCorrectors"
            return 1
        fi
    done
    paste -d' ' <(force_magnitude nagata) <(force_magnitude arc) <(force_magnitude flat) | awk '
        { n++; f = $1; for (i = 2; i <= 3; i++) { d = ($i - f)/f; if (d < 0) d = -d; if (d > worst) worst = d } }
        END {
            printf "cone.stl pressed 2 mm in %d steps, each model converged; |Fn| at the end %.6g N (nagata), arc and flat within %.1e of nagata at every step\n", n, f, worst
            exit !(n == 4 && f > 0 && worst < 2e-4)
        }'
}

# OpenFOAM's solver performance record: the condition keeps only the latest
# solve of each time step in it (its bookkeeping is quadratic in the outer
# iterations otherwise).  The compressed tube (B-nagata) with
# trimSolverPerformance true (the default) and false must give the same
# contact stress, oscillation and outer iterations; the wall times are
# printed, not asserted.
check_solver_performance()
{
    cp -r "$top/tutorials/compressedTube" . && cd compressedTube && ./Allclean
    local trim line ok=0
    for trim in true false
    do
        foamDictionary -entry boundaryField.outer.trimSolverPerformance -set $trim 0/D > /dev/null
        ./Allrun -only B-nagata > log.Allrun.$trim 2>&1 || { tail -n 20 log.Allrun.$trim; return 1; }
        grep '^B-nagata' run/figures.txt > figures.$trim
    done
    awk 'NR == FNR { for (i = 2; i <= 5; i++) a[i] = $i; wa = $6; next }
        { same = 1; for (i = 2; i <= 5; i++) if ($i != a[i]) same = 0
          printf "trimmed: mean %s MPa, error %s, oscillation %s, %s outer iterations, %s s; untrimmed: %s %s %s %s, %s s (%.1fx)\n", a[2], a[3], a[4], a[5], wa, $2, $3, $4, $5, $6, $6/wa
          exit !same }' figures.true figures.false
}

# Bad dictionary entries and a missing surface stop the solver with a
# FatalIOError naming the keyword and the value (or the file).
check_bad_input()
{
    cp -r "$top/tutorials/compressedTube" case && cd case && ./Allclean
    mkdir -p constant/triSurface
    awk -f makeTubeSurface -v R=0.064 -v n=13 -v th0=-4 -v th1=94 -v z0=-0.001 -v z1=0.002 \
        > constant/triSurface/rigidTube.stl
    blockMesh > log.blockMesh 2>&1 || return 1
    cp 0/D D.orig
    local ok=0 n=0
    # expect entry value pattern...: the solver must fail and print every pattern
    expect()
    {
        local entry="$1" value="$2" file="0/D" status
        shift 2
        cp D.orig 0/D
        case "$entry" in
            functions.*) file=system/controlDict ;;
            *) entry="boundaryField.outer.$entry" ;;
        esac
        cp "$top/tutorials/compressedTube/system/controlDict" system/controlDict
        foamDictionary -entry "$entry" -set "$value" "$file" > /dev/null
        solidDisplacementFoam > log.bad 2>&1
        status=$?
        n=$((n + 1))
        expect_fatal log.bad $status "$entry = $value" "$@" || { ok=1; return; }
        echo "$entry = $value: $(grep -m1 -E 'keyword|function object|surface file' log.bad | sed 's/^ *//')"
    }
    expect surfaceModel smooth "keyword surfaceModel" "smooth" "allowed values" "nagata" "flat"
    expect pointNormals median "keyword pointNormals" "median" "angle"
    expect evaluateAt cells "keyword evaluateAt" "cells" "faces" "points"
    expect contactScheme semi "keyword contactScheme" "implicit" "explicit"
    expect penaltyScale -5 "keyword penaltyScale" "-5" "outside the allowed range"
    expect penaltyFactor 0 "keyword penaltyFactor" "outside the allowed range"
    expect frictionCoeff lots "keyword frictionCoeff" "lots" "is not a number"
    expect frictionCoeff -0.1 "keyword frictionCoeff" "outside the allowed range"
    expect relaxationFactor 1.5 "keyword relaxationFactor" "1.5" "(0, 1]"
    expect relaxationFactor 0 "keyword relaxationFactor" "(0, 1]"
    expect featureAngle 200 "keyword featureAngle" "200" "[0, 180]"
    expect penaltyScale big "keyword penaltyScale" "big" "is not a number"
    expect penaltyFactor -1e9 "keyword penaltyFactor" "outside the allowed range"
    expect penaltyFactor "(1 2)" "keyword penaltyFactor" "is not a number"
    expect featureAngle -1 "keyword featureAngle" "[0, 180]"
    expect tangentialPenaltyScale 0 "keyword tangentialPenaltyScale" "outside the allowed range"
    expect releaseIterations 2.5 "keyword releaseIterations" "2.5" "is not a whole number"
    expect releaseIterations 0 "keyword releaseIterations" "outside the allowed range"
    expect surface missing.stl "keyword surface" "missing.stl" "does not exist"
    expect functions.contact.vtkRefine 65 "keyword vtkRefine" "outside the allowed range"
    expect functions.contact.patches "(inner)" "patch inner" "not nagataContact"
    expect functions.contact.patches "(nowhere)" "nowhere" "no patch of the mesh"
    # inverted normals: partialContact with its indenter a closed ring (an
    # open one is two-sided), without flipNormals
    cd .. && cp -r "$top/tests/cases/partialContact" flipped && cd flipped
    make_ring_indenter
    foamDictionary -entry boundaryField.top.flipNormals -set false 0/D > /dev/null
    foamDictionary -entry stressAnalysis.nCorrectors -set 3 system/fvSolution > /dev/null
    blockMesh > log.blockMesh 2>&1
    solidDisplacementFoam > log.flipped 2>&1
    if tr -s ' \n' ' ' < log.flipped | grep -q "see its back.*Set flipNormals true"
    then
        echo "inverted normals: $(grep -m1 'see its back' log.flipped | sed 's/^ *//')"
    else
        echo "FAIL: no flipNormals warning for inverted normals"
        ok=1
    fi
    # solvers without the fields the condition needs: potentialFoam (U, no
    # material) and solidEquilibriumDisplacementFoam (it solves for Dcorr)
    cd .. && cp -r case solvers && cd solvers
    cp D.orig 0/D
    sed 's/object *D;/object U;/; s/^dimensions.*/dimensions [0 1 -1 0 0 0 0];/; s/tractionDisplacement;/fixedValue;/' \
        0/D > 0/U
    cat > 0/p <<'EOF_P'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { ".*" { type zeroGradient; } inner { type fixedValue; value uniform 0; }
    frontAndBack { type empty; } "symmetry.*" { type symmetryPlane; } }
EOF_P
    foamDictionary -entry potentialFlow -set '{ nNonOrthogonalCorrectors 0; }' system/fvSolution > /dev/null
    foamDictionary -entry solvers -set '{ "(Phi|D|Dcorr)" { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0.1; } }' \
        system/fvSolution > /dev/null
    foamDictionary -entry stressAnalysis.accelerationFactor -set 0.1 system/fvSolution > /dev/null
    foamDictionary -entry divSchemes -set '{ default Gauss linear; }' system/fvSchemes > /dev/null
    foamDictionary -entry laplacianSchemes -set '{ default Gauss linear corrected; }' system/fvSchemes > /dev/null
    local solver pattern
    for solver in potentialFoam solidEquilibriumDisplacementFoam
    do
        pattern="which this solver does not provide"
        [ $solver = potentialFoam ] || pattern="solves for a displacement correction"
        $solver > log.$solver 2>&1
        local status=$?
        n=$((n + 1))
        if expect_fatal log.$solver $status $solver "$pattern"
        then
            echo "$solver: $(grep -m1 "$pattern" log.$solver | sed 's/^ *//')"
        else
            ok=1
        fi
    done
    [ "$ok" = 0 ] && echo "$n bad inputs, each stopped with a message naming it; inverted normals warned"
    return $ok
}

# Bad surface files, on the tube case of check_bad_input: each stops the
# solver with a FatalIOError naming the file and the defect (and the item:
# triangle or point, with its position), no crash; a surface with triangles
# oriented against their neighbours is repaired with a warning and gives the
# clean surface's force (1e-8 relative: the solver converges to 1e-9, and the
# flipped patches differ from the clean ones in round-off only); a surface
# that never touches the body gives zero force.
check_bad_surface()
{
    tube_tool_case || return 1
    surfaceConvert good.stl good.stlb > log.surfaceConvert 2>&1 || return 1
    # the files: line 4 is the first vertex, lines 2-8 the first facet
    : > empty.stl
    printf 'solid none\nendsolid none\n' > zeroFacets.stl
    { head -c 80 good.stlb; printf '\000\000\000\000'; } > zeroFacetsBinary.stl
    printf 'solid line\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 2 0 0\n  endloop\n endfacet\nendsolid line\n' > slivers.stl
    head -c 300 good.stlb > truncated.stl
    head -c 50 good.stlb > short.stl
    { cat good.stl; head -c 200 good.stlb; } > binaryInAscii.stl
    sed '21s/.*/garbage 1 2 x/' good.stl > garbage.stl
    sed '4s/vertex [^ ]*/vertex nan/' good.stl > nan.stl
    sed '4s/vertex [^ ]*/vertex inf/' good.stl > inf.stl
    cp good.stlb nanBinary.stl
    printf '\000\000\300\177' | dd of=nanBinary.stl bs=1 seek=96 conv=notrunc 2> /dev/null
    awk 'NR == 5 { print prev; next } { prev = $0; print }' good.stl > zeroArea.stl
    { head -n 8 good.stl; tail -n +2 good.stl; } > duplicate.stl
    # a fin on the first diagonal edge: three triangles on one edge
    { head -n -1 good.stl; sed -n '2,4p' good.stl; sed -n '5p' good.stl
      echo "      vertex 0.07 0 0.0005"; sed -n '7,8p' good.stl; tail -n 1 good.stl; } > nonManifold.stl
    # triangles 1 and 5 reversed (two vertices swapped)
    awk '{ l[NR] = $0 } END { for (i = 1; i <= NR; i++) {
            j = i; if (i == 11 || i == 39) j = i + 1; else if (i == 12 || i == 40) j = i - 1; print l[j] } }' \
        good.stl > reversed.stl
    local ok=0 n=0
    # expect file pattern...: file as the tool rigidTube.<its extension>
    # (0/D names that file), the solver stops naming it and the patterns
    expect()
    {
        local file="$1" status pattern
        shift
        cp "$file" "constant/triSurface/rigidTube.${file##*.}"
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$file 2>&1
        status=$?
        n=$((n + 1))
        expect_fatal log.$file $status "$file" "rigidTube.${file##*.}" "$@" || { ok=1; return; }
        echo "$file: $(grep -A1 -m1 'FATAL' log.$file | tail -n 1 | cut -c1-160)"
    }
    expect empty.stl "is empty"
    expect zeroFacets.stl "holds no triangles"
    expect zeroFacetsBinary.stl "holds no triangles"
    expect slivers.stl "holds no triangles of non-zero area"
    expect truncated.stl "truncated binary STL" "announces 26 triangles" "300 bytes"
    expect short.stl "shorter than the 84-byte header"
    expect binaryInAscii.stl "holds binary data"
    expect garbage.stl "could not be read" "line 21" "garbage"
    expect nan.stl "could not be read" "line 4" "nan"
    expect inf.stl "could not be read" "line 4" "inf"
    expect nanBinary.stl "triangle 0" "non-finite coordinate"
    expect nonManifold.stl "more than two triangles" "triangle 26 (" "meets triangle"
    # a format that is not read: the message lists those that are
    cp good.stl constant/triSurface/rigidTube.ply
    foamDictionary -entry boundaryField.outer.surface -set rigidTube.ply 0/D > /dev/null
    rm -rf 1 postProcessing
    solidDisplacementFoam > log.ply 2>&1
    local plyStatus=$?
    n=$((n + 1))
    expect_fatal log.ply $plyStatus ply "rigidTube.ply" "format '.ply' is not read" "Readable: .stl" ".vtp" ".obj" || ok=1
    echo "good.ply: $(grep -A1 -m1 'FATAL' log.ply | tail -n 1 | cut -c1-160)"
    foamDictionary -entry boundaryField.outer.surface -set rigidTube.stl 0/D > /dev/null

    # repaired orientation, and the same force as the clean surface
    # repairable: a zero-area and a duplicate triangle dropped with a warning
    local f
    for f in good reversed zeroArea duplicate
    do
        cp $f.stl constant/triSurface/rigidTube.stl
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$f 2>&1 || { tail -n 20 log.$f; return 1; }
        tail -n 1 postProcessing/contact/0/outer.dat > force.$f
    done
    grep -q "2 of 26 triangles were oriented against their neighbours" log.reversed \
        || { echo "FAIL: no warning about the 2 reversed triangles"; ok=1; }
    grep -q "dropped 1 zero-area triangle(s) (0) and 0 duplicate" log.zeroArea \
        || { echo "FAIL: no warning naming zero-area triangle 0"; ok=1; }
    grep -q "dropped 0 zero-area triangle(s) () and 1 duplicate triangle(s) (1)" log.duplicate \
        || { echo "FAIL: no warning naming duplicate triangle 1"; ok=1; }
    # (two rows side by side: the second's Fx, Fy are fields h + 2, h + 3)
    paste -d' ' force.good force.duplicate | awk '{ h = NF/2
            printf "duplicate triangle 1 dropped with a warning: force %.10g N, clean surface %.10g N\n", sqrt($(h + 2)^2 + $(h + 3)^2), sqrt($2^2 + $3^2)
            exit !($2 == $(h + 2) && $3 == $(h + 3)) }' || ok=1
    echo "zeroArea.stl: $(grep -m1 'dropped' log.zeroArea | cut -c1-160)"
    paste -d' ' force.good force.reversed | awk '{ h = NF/2
            d = sqrt(($2 - $(h + 2))^2 + ($3 - $(h + 3))^2); F = sqrt($2^2 + $3^2)
            printf "reversed triangles 1 and 5: flipped with a warning; force %.10g N, clean surface %.10g N (%.1e relative)\n", sqrt($(h + 2)^2 + $(h + 3)^2), F, d/F
            exit !(F > 1 && d <= 1e-8*F)
        }' || ok=1

    # OBJ, read by the project's own reader in double precision: the same
    # force as the STL; a NaN coordinate, an index beyond the vertices and a
    # two-corner face stop with the file and the line (OpenFOAM's reader
    # died in readDouble with a floating-point exception on the NaN)
    mesh_of_stl good.stl | awk 'NR == 1 { np = $1; next } NR <= np + 1 { print "v", $0; next } { print "f", $0 }' > good.obj
    local nv
    nv=$(grep -c '^v ' good.obj)
    sed '1s/^v [^ ]*/v nan/' good.obj > nan.obj
    awk '/^f/ && !d { print "f 1 2 99999"; d = 1; next } { print }' good.obj > badIndex.obj
    awk '/^f/ && !d { print "f 1 2"; d = 1; next } { print }' good.obj > shortFace.obj
    foamDictionary -entry boundaryField.outer.surface -set rigidTube.obj 0/D > /dev/null
    expect nan.obj "line 1:" "'nan'" "not a finite number"
    expect badIndex.obj "line $((nv + 1)):" "names vertex 99999" "$nv are defined before it"
    expect shortFace.obj "line $((nv + 1)):" "three or more corners"
    cp good.obj constant/triSurface/rigidTube.obj
    rm -rf 1 postProcessing
    solidDisplacementFoam > log.goodObj 2>&1 || { tail -n 20 log.goodObj; return 1; }
    tail -n 1 postProcessing/contact/0/outer.dat > force.goodObj
    paste -d' ' force.good force.goodObj | awk '{ h = NF/2
            d = sqrt(($2 - $(h + 2))^2 + ($3 - $(h + 3))^2); F = sqrt($2^2 + $3^2)
            printf "good.obj: force %.10g N, the STL %.10g N (%.1e relative)\n", sqrt($(h + 2)^2 + $(h + 3)^2), F, d/F
            exit !(F > 1 && d <= 1e-12*F) }' || ok=1
    foamDictionary -entry boundaryField.outer.surface -set rigidTube.stl 0/D > /dev/null

    # a surface 5 mm away from the body: zero force, nothing active
    awk -f makeTubeSurface -v R=0.070 -v n=13 -v th0=-4 -v th1=94 -v z0=-0.001 -v z1=0.002 \
        > constant/triSurface/rigidTube.stl
    rm -rf 1 postProcessing
    solidDisplacementFoam > log.far 2>&1 || { tail -n 20 log.far; return 1; }
    awk '!/^#/ { printf "surface 5 mm away: force (%g %g %g), %d of %d faces active\n", $2, $3, $4, $13, $14
            exit !($2 == 0 && $3 == 0 && $4 == 0 && $13 == 0) }' postProcessing/contact/0/outer.dat || ok=1
    [ "$ok" = 0 ] && echo "$n bad surface files, each stopped with a message naming the file and the defect; reversed triangles repaired; a zero-area and a duplicate triangle dropped with a warning; OBJ the STL's force; a distant surface gives zero force"
    return $ok
}

# surfaceTransform places the tool file: the compressed tube's 13-facet tool
# written in mm, turned by -30 degrees about z through (20, 10) mm and moved
# by (-5, 3) mm (STL, and OBJ with its exact normals turned likewise), placed
# back by { scale 0.001; rotation { axis (0 0 1); angle 30; origin (0.02
# 0.01 0); } translate (0.005 -0.003 0); } gives the force of the tool
# written in place (1e-8 relative: the points differ in round-off); a
# negative scale and an unknown entry stop naming the keyword.
check_surface_transform()
{
    tube_tool_case || return 1
    # x_file = (R^T (x - o - t) + o)/s, R the +30 degree turn about z
    local inverse='BEGIN { pi = atan2(0, -1); c = cos(pi/6); s = sin(pi/6); ox = 0.02; oy = 0.01; tx = 0.005; ty = -0.003 }
        function px(x, y) { x -= ox + tx; y -= oy + ty; return (c*x + s*y + ox)*1000 }
        function py(x, y) { x -= ox + tx; y -= oy + ty; return (-s*x + c*y + oy)*1000 }
        function nx(x, y) { return c*x + s*y }
        function ny(x, y) { return -s*x + c*y }'
    awk "$inverse"' $1 == "vertex" { printf "      vertex %.17g %.17g %.17g\n", px($2, $3), py($2, $3), $4*1000; next }
        $1 == "facet" { printf "  facet normal %.17g %.17g %.17g\n", nx($3, $4), ny($3, $4), $5; next } { print }' good.stl > moved.stl
    mesh_of_stl good.stl > mesh.txt
    awk 'NR == 1 { np = $1; next } NR <= np + 1 { r = sqrt($1^2 + $2^2)
            printf "v %.17g %.17g %.17g\n", $1, $2, $3; n[NR - 1] = sprintf("vn %.17g %.17g 0", $1/r, $2/r); next }
         NR == np + 2 { for (i = 1; i <= np; i++) print n[i] }
         { printf "f %d//%d %d//%d %d//%d\n", $1, $1, $2, $2, $3, $3 }' mesh.txt > good.obj
    awk "$inverse"' $1 == "v" { printf "v %.17g %.17g %.17g\n", px($2, $3), py($2, $3), $4*1000; next }
        $1 == "vn" { printf "vn %.17g %.17g %.17g\n", nx($2, $3), ny($2, $3), $4; next } { print }' good.obj > moved.obj
    local place='{ scale 0.001; rotation { axis (0 0 1); angle 30; origin (0.02 0.01 0); } translate (0.005 -0.003 0); }'
    local ok=0
    # run name file normals [transform]: the force of the last step
    run()
    {
        cp "$2" "constant/triSurface/${2%.*}Tool.${2##*.}"
        foamDictionary -entry boundaryField.outer.surface -set "${2%.*}Tool.${2##*.}" 0/D > /dev/null
        foamDictionary -entry boundaryField.outer.pointNormals -set "$3" 0/D > /dev/null
        foamDictionary -entry boundaryField.outer.surfaceTransform -remove 0/D > /dev/null 2>&1
        [ -n "$4" ] && foamDictionary -entry boundaryField.outer.surfaceTransform -set "$4" 0/D > /dev/null
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$1 2>&1
    }
    run good good.stl jet || { tail -n 20 log.good; return 1; }
    tail -n 1 postProcessing/contact/0/outer.dat > force.good
    run moved moved.stl jet "$place" || { tail -n 20 log.moved; return 1; }
    tail -n 1 postProcessing/contact/0/outer.dat > force.moved
    run goodObj good.obj file || { tail -n 20 log.goodObj; return 1; }
    tail -n 1 postProcessing/contact/0/outer.dat > force.goodObj
    run movedObj moved.obj file "$place" || { tail -n 20 log.movedObj; return 1; }
    tail -n 1 postProcessing/contact/0/outer.dat > force.movedObj
    local a b
    for a in moved goodObj movedObj
    do
        paste -d' ' force.good force.$a | awk -v name=$a '{ h = NF/2
                d = sqrt(($2 - $(h + 2))^2 + ($3 - $(h + 3))^2); F = sqrt($2^2 + $3^2)
                printf "%s: force %.10g N, the tool in place %.10g N (%.1e relative)\n", name, sqrt($(h + 2)^2 + $(h + 3)^2), F, d/F
                exit !(F > 1 && d <= 1e-8*F) }' || ok=1
    done
    run badScale moved.stl jet '{ scale -1; }'
    expect_fatal log.badScale $? badScale "keyword scale" "-1" || ok=1
    run badEntry moved.stl jet '{ shift (1 0 0); }'
    expect_fatal log.badEntry $? badEntry "surfaceTransform: unknown entry 'shift'" "translate" || ok=1
    # nagataShape's own placement: the cylinder's first point (R, 0, 0) and
    # its normal, turned by 30 degrees about z and moved by 10 mm along x
    nagataShape cylinder 4 1 0.05 0 90 0.001 -rotate 0 0 1 30 -translate 0.01 0 0 > shape.obj \
        || { echo "FAIL: nagataShape -rotate -translate"; ok=1; }
    awk '$1 == "v" && !v { v = 1; x = $2; y = $3; z = $4 } $1 == "vn" && !n { n = 1; a = $2; b = $3; c = $4 }
        END { pi = atan2(0, -1); ex = 0.05*cos(pi/6) + 0.01; ey = 0.05*sin(pi/6)
              d = sqrt((x - ex)^2 + (y - ey)^2 + z^2) + sqrt((a - cos(pi/6))^2 + (b - sin(pi/6))^2 + c^2)
              printf "nagataShape -rotate 0 0 1 30 -translate 0.01 0 0: first point (%.6g %.6g %.6g), normal (%.6g %.6g %.6g), off by %.1e\n", x, y, z, a, b, c, d
              exit !(d < 1e-15) }' shape.obj || ok=1
    [ "$ok" = 0 ] && echo "a tool in mm, turned and moved, placed back by surfaceTransform: the force of the tool in place (STL, and OBJ with its normals); bad entries stop naming them; nagataShape -rotate -translate place its points and normals"
    return $ok
}

# A 2D case's tool checked at the first iteration: the tube's strip as it
# is says nothing; one above the slab (z from 2 to 3 mm, the slab 0 to 1 mm)
# warns that it misses the slab (and gives zero force, as before, but no
# longer silently); one from 0.4 mm up warns that points beyond it see no
# tool; the strip turned upright (90 degrees about x) warns that its
# triangles lean out of the plane.
check_two_dimensional_tool()
{
    tube_tool_case || return 1
    local ok=0
    # run name file [transform]
    run()
    {
        cp "$2" constant/triSurface/rigidTube.stl
        foamDictionary -entry boundaryField.outer.surfaceTransform -remove 0/D > /dev/null 2>&1
        [ -n "$3" ] && foamDictionary -entry boundaryField.outer.surfaceTransform -set "$3" 0/D > /dev/null
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$1 2>&1 || { echo "FAIL: $1: the solver failed"; tail -n 8 log.$1; ok=1; }
    }
    awk -f makeTubeSurface -v R=0.064 -v n=13 -v th0=-4 -v th1=94 -v z0=0.002 -v z1=0.003 > above.stl
    awk -f makeTubeSurface -v R=0.064 -v n=13 -v th0=-4 -v th1=94 -v z0=0.0004 -v z1=0.002 > partial.stl
    run good good.stl
    ! grep -q 'the mesh is 2D' log.good || { echo "FAIL: the good strip warned"; grep -A3 'the mesh is 2D' log.good; ok=1; }
    run above above.stl
    grep -A4 'the mesh is 2D' log.above | tr -s ' \n' ' ' | grep -q 'spans z from 0.002 to 0.003.*misses the slab' \
        || { echo "FAIL: no 'misses the slab' warning for the strip above the slab"; ok=1; }
    awk '!/^#/ { f = $2^2 + $3^2 } END { exit !(f == 0) }' postProcessing/contact/0/outer.dat \
        || { echo "FAIL: the strip above the slab gave a force"; ok=1; }
    run partial partial.stl
    grep -A4 'the mesh is 2D' log.partial | tr -s ' \n' ' ' | grep -q 'beyond it see no tool' \
        || { echo "FAIL: no warning for the strip from 0.4 mm"; ok=1; }
    run upright good.stl '{ rotation { axis (1 0 0); angle 90; origin (0 0 0.0005); } }'
    grep -A6 'the mesh is 2D' log.upright | tr -s ' \n' ' ' | grep -q 'triangles of the surface.*lean out of the plane normal to z' \
        || { echo "FAIL: no warning for the upright strip"; ok=1; }
    [ "$ok" = 0 ] && echo "2D tool checks: good strip silent; above the slab: $(grep -A3 'the mesh is 2D' log.above | tr -s ' \n' ' ' | cut -c1-150)...; partial and upright strips warned"
    return $ok
}

# Where faces start against the tool, told apart at the first iteration
# (the old warning said "set flipNormals true" for every deep start):
# - partialContact as it is (0.1 mm in, normals right): nothing;
# - its indenter (open) and the friction block's plane (open), their normals
#   facing away from the body: no warning and the same force (open tools
#   are two-sided; before, "see its back ... Set flipNormals");
# - a closed ring in the indenter's place, its normals facing away:
#   "see its back ... Set flipNormals true";
# - a full 5 mm cylinder whose centre is 1 mm inside the block: stops, "the
#   tool starts past its middle ... move it in", no flipNormals advice;
# - the plane moved 2 cells up into the block: "start more than a cell deep
#   behind", the penalty times the depth, and no flipNormals advice;
# - the indenter cut to 4 degrees of arc: the contact runs off its edge.
check_starting_side()
{
    local ok=0
    # case name from: a copy of tests/cases/<from>
    fresh() { rm -rf "$1" && cp -r "$top/tests/cases/$2" "$1" && cd "$1" && mkdir -p constant/triSurface; }
    solve() { blockMesh > log.blockMesh 2>&1 && solidDisplacementFoam > log.solver 2>&1 || { echo "FAIL: $PWD: the solver failed"; tail -n 5 log.solver; ok=1; }; }
    fresh right partialContact && make_indenter && solve
    ! grep -q 'see its back\|past its middle\|more than a cell deep' log.solver || { echo "FAIL: partialContact warned"; ok=1; }
    cd ..
    fresh inverted partialContact && make_indenter
    foamDictionary -entry boundaryField.top.flipNormals -set false 0/D > /dev/null
    solve
    ! grep -q 'Set flipNormals' log.solver || { echo "FAIL: the open indenter facing away was told to flip normals"; ok=1; }
    cd ..
    fresh planeRight frictionSliding
    sed -i "s/DRAG/0/" 0/D
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    solve
    cd ..
    fresh plane frictionSliding
    sed -i "s/DRAG/0/" 0/D
    foamDictionary -entry boundaryField.bottom.flipNormals -set true 0/D > /dev/null
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    solve
    ! grep -q 'Set flipNormals' log.solver || { echo "FAIL: the open plane facing away was told to flip normals"; ok=1; }
    cd ..
    # open tools are two-sided: facing away from the body, the same force
    local fr fi pr pi
    fr=$(awk '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%.12g", f }' right/postProcessing/contact/0/top.dat)
    fi=$(awk '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%.12g", f }' inverted/postProcessing/contact/0/top.dat)
    pr=$(awk '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%.12g", f }' planeRight/postProcessing/contact/0/bottom.dat)
    pi=$(awk '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%.12g", f }' plane/postProcessing/contact/0/bottom.dat)
    awk -v fr="$fr" -v fi="$fi" -v pr="$pr" -v pi="$pi" 'BEGIN {
        d1 = (fi - fr)/fr; if (d1 < 0) d1 = -d1; d2 = (pi - pr)/pr; if (d2 < 0) d2 = -d2
        printf "open tools facing away: indenter Fn %.10g against %.10g (%.1e), plane %.10g against %.10g (%.1e)\n", fi, fr, d1, pi, pr, d2
        exit !(fr > 1 && pr > 1 && d1 <= 1e-9 && d2 <= 1e-9) }' || ok=1
    # a closed tool facing away, touching: "see its back ... Set flipNormals
    # true" (before the open tools were two-sided the plane above warned
    # so; silent, it gave zero force and used all 20000 outer iterations of
    # each step)
    fresh ring partialContact
    make_ring_indenter
    foamDictionary -entry boundaryField.top.flipNormals -set false 0/D > /dev/null
    foamDictionary -entry stressAnalysis.nCorrectors -set 3 system/fvSolution > /dev/null
    solve
    grep -A4 'see its back' log.solver | tr -s ' \n' ' ' | grep -q 'Set flipNormals true' \
        || { echo "FAIL: inverted ring: no 'see its back ... Set flipNormals true'"; ok=1; }
    cd ..
    fresh deep partialContact
    awk -f "$top/tutorials/compressedTube/makeTubeSurface" -v R=0.005 -v cx=0 -v cy=-0.001 \
        -v n=72 -v th0=0 -v th1=360 -v z0=-0.001 -v z1=0.002 > constant/triSurface/indenter.stl
    blockMesh > log.blockMesh 2>&1
    solidDisplacementFoam > log.solver 2>&1
    expect_fatal log.solver $? "the cylinder past the block's top" "faces start" "past its middle" "move it in" || ok=1
    ! grep -q 'Set flipNormals' log.solver || { echo "FAIL: the deep cylinder was told to flip normals"; ok=1; }
    cd ..
    fresh raised frictionSliding
    sed -i "s/DRAG/0/" 0/D
    awk '$1 == "vertex" { $3 = $3 + 0.002 } { print }' constant/triSurface/plane.stl > plane.raised
    mv plane.raised constant/triSurface/plane.stl
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    foamDictionary -entry stressAnalysis.nCorrectors -set 3 system/fvSolution > /dev/null
    solve
    grep -A4 'more than a cell deep behind' log.solver | tr -s ' \n' ' ' | grep -q 'penalty times that depth' \
        || { echo "FAIL: the raised plane: no 'more than a cell deep behind' warning"; ok=1; }
    ! grep -q 'Set flipNormals' log.solver || { echo "FAIL: the raised plane was told to flip normals"; ok=1; }
    cd ..
    # the contact running off the tool's edge: the indenter cut to 268-272
    # degrees (3.5 mm wide, the contact about 6 mm) warns once; partialContact
    # as it is (250-290 degrees) does not
    ! grep -q 'off the tool.s edge' right/log.solver || { echo "FAIL: partialContact warned of its edge"; ok=1; }
    fresh narrow partialContact
    awk -f "$top/tutorials/compressedTube/makeTubeSurface" -v R=0.05 -v cx=0 -v cy=0.0499 \
        -v n=8 -v th0=268 -v th1=272 -v z0=-0.001 -v z1=0.002 > constant/triSurface/indenter.stl
    foamDictionary -entry stressAnalysis.nCorrectors -set 200 system/fvSolution > /dev/null
    solve
    [ "$(grep -c 'off the tool.s edge' log.solver)" = 1 ] \
        || { echo "FAIL: the narrow indenter: $(grep -c 'off the tool.s edge' log.solver) 'off the tool's edge' warnings, expected 1"; ok=1; }
    cd ..
    [ "$ok" = 0 ] && echo "right: silent; narrow indenter: off its edge; open indenter and plane facing away: the same force; inverted ring: $(grep -m1 -A1 'see its back' ring/log.solver | tr -s ' \n' ' ' | cut -c1-120)...; deep cylinder: past its middle; raised plane: deep behind"
    return $ok
}

# pointNormals file: the compressed tube's 13-facet tool written as OBJ with
# its exact normals (vn) and as ASCII VTK (NORMALS) gives the same force from
# both, and from jet normals (exact on this strip); the normals' errors name
# the file: none in an OBJ or a VTK, a face naming a normal that is not
# there, a format without normals.  Points a few ulps apart (a CAD export)
# are merged with a warning, same force.
check_file_normals()
{
    tube_tool_case || return 1
    mesh_of_stl good.stl > mesh.txt
    awk 'NR == 1 { np = $1; next } NR <= np + 1 { r = sqrt($1^2 + $2^2)
            printf "v %s %s %s\n", $1, $2, $3; n[NR - 1] = sprintf("vn %.17g %.17g 0", $1/r, $2/r); next }
         NR == np + 2 { for (i = 1; i <= np; i++) print n[i] }
         { printf "f %d//%d %d//%d %d//%d\n", $1, $1, $2, $2, $3, $3 }' mesh.txt > good.obj
    grep -v '^vn' good.obj | sed 's|//[0-9]*||g' > noNormals.obj
    awk 'NR == 1 { np = $1; nt = $2; print "# vtk DataFile Version 2.0\ntube\nASCII\nDATASET POLYDATA"
                   printf "POINTS %d double\n", np; next }
         NR <= np + 1 { print; r = sqrt($1^2 + $2^2); n[NR - 1] = sprintf("%.17g %.17g 0", $1/r, $2/r); next }
         NR == np + 2 { printf "POLYGONS %d %d\n", nt, 4*nt }
         { printf "3 %d %d %d\n", $1 - 1, $2 - 1, $3 - 1 }
         END { printf "POINT_DATA %d\nNORMALS Normals double\n", np; for (i = 1; i <= np; i++) print n[i] }' \
        mesh.txt > good.vtk
    sed '/^POINT_DATA/,$d' good.vtk > noNormals.vtk
    awk '/^vn/ { last = NR } { l[NR] = $0 } END { for (i = 1; i <= NR; i++) if (i != last) print l[i] }' \
        good.obj > missingNormal.obj
    # one vertex of the first facet a few ulps off its neighbours' copy
    awk 'NR == 4 { printf "      vertex %.17g %s %s\n", $2*(1 + 1e-13), $3, $4; next } { print }' good.stl > nearPoints.stl
    local ok=0 f ext
    run()   # file, pointNormals: the force on the last line of the log's .dat
    {
        ext="${1##*.}"
        cp "$1" constant/triSurface/rigidTube.$ext
        foamDictionary -entry boundaryField.outer.surface -set rigidTube.$ext 0/D > /dev/null
        foamDictionary -entry boundaryField.outer.pointNormals -set "$2" 0/D > /dev/null 2>&1 \
            || foamDictionary -entry boundaryField.outer.pointNormals -add "$2" 0/D > /dev/null
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$1.$2 2>&1
    }
    for f in good.obj good.vtk
    do
        run $f file || { tail -n 20 log.$f.file; return 1; }
        tail -n 1 postProcessing/contact/0/outer.dat > force.$f
    done
    run good.stl jet || return 1
    tail -n 1 postProcessing/contact/0/outer.dat > force.jet
    run nearPoints.stl jet || return 1
    tail -n 1 postProcessing/contact/0/outer.dat > force.near
    local forces
    forces=$(paste -d' ' force.good.obj force.good.vtk force.jet force.near | awk '{
            F = sqrt($2^2 + $3^2); n = split($0, a, " ")/4
            Fv = sqrt(a[n + 2]^2 + a[n + 3]^2); Fj = sqrt(a[2*n + 2]^2 + a[2*n + 3]^2)
            Fn = sqrt(a[3*n + 2]^2 + a[3*n + 3]^2)
            printf "force with file normals: OBJ %.10g N, VTK %.10g N; jet %.10g N (%+.1e); near points merged %.10g N (%+.1e)", F, Fv, Fj, (Fj - F)/F, Fn, (Fn - Fj)/Fj
            exit !(F > 1 && Fv == F && (Fj - F)^2 <= (1e-3*F)^2 && (Fn - Fj)^2 <= (1e-9*Fj)^2) }') \
        || { echo "FAIL: $forces"; ok=1; }
    grep -q "merged 1 point(s) closer than" log.nearPoints.stl.jet \
        || { echo "FAIL: no warning about the merged point"; ok=1; }
    run noNormals.obj file
    expect_fatal log.noNormals.obj.file $? noNormals.obj "rigidTube.obj" "pointNormals file" "no vertex normals" || ok=1
    run noNormals.vtk file
    expect_fatal log.noNormals.vtk.file $? noNormals.vtk "rigidTube.vtk" "no point normals" || ok=1
    run missingNormal.obj file
    expect_fatal log.missingNormal.obj.file $? missingNormal.obj "rigidTube.obj" "line " "names normal" "are defined before it" || ok=1
    run good.stl file
    expect_fatal log.good.stl.file $? good.stl "rigidTube.stl" "carries no vertex normals" || ok=1
    echo "e.g. $(grep -A1 -m1 FATAL log.missingNormal.obj.file | tail -n 1 | cut -c1-160)"
    [ "$ok" = 0 ] && echo "$forces; 3 files missing normals and an STL stopped naming the file"
    return $ok
}

# VTK XML PolyData: the compressed tube's 13-facet tool written by
# tests/cases/vtpSurfaces/writeVtp.c in every encoding nagataVtpReader reads
# (ascii; binary as VTK writes it, header and data apart, and as OpenFOAM
# does, in one stream; appended raw and base64; each with UInt32 and UInt64
# headers, plain and zlib-compressed; Float64 points) gives exactly the force
# of the STL, also with pointNormals file from its Normals array (the jet
# normals' force: exact on this strip); OpenFOAM's own .vtp (Float32 points)
# within 1e-5; files cut short anywhere stop naming the file.
check_vtp_surfaces()
{
    tube_tool_case || return 1
    gcc -O2 -std=gnu11 -o writeVtp ../writeVtp.c -lz -lm || { echo "FAIL: writeVtp does not build"; return 1; }
    mesh_of_stl good.stl > mesh.txt
    foamDictionary -entry boundaryField.outer.pointNormals -add jet 0/D > /dev/null
    force()     # file pointNormals: the force's x and y on the last line
    {
        local ext="${1##*.}"
        cp "$1" constant/triSurface/rigidTube.$ext
        foamDictionary -entry boundaryField.outer.surface -set rigidTube.$ext 0/D > /dev/null
        foamDictionary -entry boundaryField.outer.pointNormals -set "$2" 0/D > /dev/null
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$1.$2 2>&1 || { tail -n 8 log.$1.$2 1>&2; return 1; }
        tail -n 1 postProcessing/contact/0/outer.dat | awk '{ printf "%.12g %.12g", $2, $3 }'
    }
    local ok=0 ref f h z got n=0
    ref=$(force good.stl jet) || return 1
    for f in ascii binary joint raw base64
    do
        for h in UInt32 UInt64
        do
            for z in 0 1
            do
                ./writeVtp mesh.txt $f-$h-$z.vtp $f $h $z || { echo "FAIL: writeVtp $f $h $z"; return 1; }
                got=$(force $f-$h-$z.vtp jet) || { echo "FAIL: $f-$h-$z.vtp"; ok=1; continue; }
                [ "$got" = "$ref" ] || { echo "FAIL: $f-$h-$z.vtp force $got, STL $ref"; ok=1; }
                n=$((n + 1))
            done
        done
    done
    got=$(force raw-UInt64-1.vtp file) || return 1
    [ "$got" = "$ref" ] || { echo "FAIL: pointNormals file from raw-UInt64-1.vtp: force $got, jet on the STL $ref"; ok=1; }
    surfaceConvert good.stl foam.vtp > log.surfaceConvert 2>&1 || return 1
    got=$(force foam.vtp jet) || return 1
    awk -v a="$got" -v b="$ref" 'BEGIN { split(a, x, " "); split(b, y, " ")
            d = sqrt((x[1] - y[1])^2 + (x[2] - y[2])^2)/sqrt(y[1]^2 + y[2]^2)
            printf "OpenFOAM'"'"'s own .vtp (Float32 points): force %.3e from the STL'"'"'s; ", d
            exit !(d < 1e-5) }' || ok=1
    # cut anywhere (inside a tag, an inline array, the appended data): an
    # error naming the file, no crash
    local cut
    for f in ascii-UInt32-0 joint-UInt64-1 raw-UInt64-1
    do
        for cut in 150 400 900 2000
        do
            head -c $cut $f.vtp > constant/triSurface/rigidTube.vtp
            rm -rf 1 postProcessing
            solidDisplacementFoam > log.cut.$f.$cut 2>&1
            expect_fatal log.cut.$f.$cut $? "$f.vtp cut at $cut bytes" "rigidTube.vtp" || ok=1
        done
    done
    echo "e.g. raw-UInt64-1.vtp cut at 2000 bytes: $(grep -A1 -m1 FATAL log.cut.raw-UInt64-1.2000 | tail -n 1 | cut -c1-120)"
    # a corrupt block size (2^54 bytes) in the Points array's header: an
    # error naming the file, not an allocation that aborts the solver
    local tagAt us pointsAt
    cp raw-UInt64-1.vtp corrupt.vtp
    tagAt=$(grep -abo -m1 "<AppendedData" corrupt.vtp | cut -d: -f1)
    us=$(tail -c +$((tagAt + 1)) corrupt.vtp | grep -abo -m1 _ | cut -d: -f1)
    pointsAt=$(grep -ao -m1 "Name='Points'[^>]*offset='[0-9]*'" corrupt.vtp | sed "s/.*offset='//; s/'//")
    # the header: UInt64 number of blocks, then the block size, byte 6 of it
    printf '\x40' | dd of=corrupt.vtp bs=1 seek=$((tagAt + us + 1 + pointsAt + 8 + 6)) conv=notrunc 2> /dev/null
    cp corrupt.vtp constant/triSurface/rigidTube.vtp
    rm -rf 1 postProcessing
    solidDisplacementFoam > log.corrupt 2>&1
    expect_fatal log.corrupt $? "a block size of 2^54 bytes" "rigidTube.vtp" "corrupt header" || ok=1
    [ "$ok" = 0 ] && echo "$n encodings give the STL's force $ref exactly, also with pointNormals file; 12 files cut short and a corrupt block size stop naming the file"
    return $ok
}

# Partial contact: a rigid cylinder (R = 50 mm, 40 facets of 1 degree,
# Nagata) pressed 0.1 mm into the top of a block (80 x 40 cells of 0.5 mm):
# the contact edge lies inside the patch.  Both schemes must converge (D 1e-9
# before nCorrectors) with a settled contact width, and agree on the peak
# pressure (1e-4: the same penalty law, each stopped at a D residual of
# 1e-9); the contact half-width and peak pressure are compared with Hertz
# (plane strain cylinder on a half-space, with the load the run produced):
#     a = sqrt(4 P' R/(pi E*)),  p0 = 2 P'/(pi a),  E* = E/(1 - nu^2)
# The half-width counts the faces under pressure, above 1e-3 of the peak (+-
# half a face, 0.25 mm; the explicit scheme's released faces ease off
# gradually and may still carry a few Pa when D has converged); the block is
# 20 mm deep, not a half-space: 5% on p0.
# partial_contact_setup: partialContact's indenter and mesh, its 0/D kept as
# D.orig; partial_contact_run name entry value: a run with the top's entry
# set to value (log.name), printing "F iterations faces half-width a pmax p0"
# (the force per thickness times t, the faces under pressure above 1e-3 of
# the peak, half-width = faces w/2, Hertz's a and p0 for that force)
partial_contact_setup()
{
    mkdir -p constant/triSurface
    make_indenter
    blockMesh > log.blockMesh 2>&1 || return 1
    cp 0/D D.orig
}

partial_contact_run()
{
    rm -rf 1 postProcessing
    cp D.orig 0/D
    foamDictionary -entry boundaryField.top.$2 -set $3 0/D > /dev/null
    solidDisplacementFoam > log.$1 2>&1 || { tail -n 20 log.$1 1>&2; return 1; }
    awk -v iters="$(grep -c 'Solving for Dx' log.$1)" 'NR > 1 {
            p[NR] = $8; F += -$10*$13
            if ($8 > pmax) pmax = $8
        }
        END {
            for (i in p) if (p[i] > 1e-3*pmax) n++
            E = 2e8; nu = 0.3; R = 0.05; t = 0.001; w = 0.0005
            Es = E/(1 - nu*nu); P = F/t
            a = sqrt(4*P*R/(3.141592653589793*Es)); p0 = 2*P/(3.141592653589793*a)
            printf "%.10g %d %d %.10g %.10g %.10g %.10g\n", F, iters, n, n*w/2, a, pmax, p0
        }' postProcessing/contact/1/top_faces.dat
}

check_partial_contact()
{
    local scheme ok=0 summary="" peaks="" figures line
    partial_contact_setup || return 1
    for scheme in implicit explicit
    do
        figures=$(partial_contact_run $scheme contactScheme $scheme) || return 1
        line=$(echo "$figures" | awk -v scheme=$scheme '{
                iters = $2; n = $3; half = $4; a = $5; pmax = $6; p0 = $7; w = 0.0005
                printf "%s: %d outer iterations, %d faces in contact: half-width %.3f mm (Hertz %.3f), peak %.3f MPa (Hertz %.3f)\n", scheme, iters, n, 1000*half, 1000*a, pmax/1e6, p0/1e6
                bad = iters >= 20000 || half < a - w/2 || half > a + w/2 || pmax < 0.95*p0 || pmax > 1.05*p0
                exit bad
            }')
        local status=$?
        echo "$line"
        [ $status = 0 ] || { echo "FAIL: $scheme"; ok=1; }
        summary="$summary $line;"
        peaks="$peaks $(echo "$figures" | awk '{ print $6 }')"
    done
    echo "$summary"
    echo "$peaks" | awk '{ d = ($1 - $2)/$1; if (d < 0) d = -d
        printf "peak pressure implicit %.10g Pa, explicit %.10g Pa: %.1e apart\n", $1, $2, d
        exit !(d <= 1e-4) }' || ok=1
    return $ok
}

# evaluateAt surfaceMean (the mean gap over each face, from its centre and
# samples near its corners) on partialContact's 2D Hertz press: the
# half-width within half a face of Hertz's and the peak pressure within 2%
# (measured +0.8%) for the force it gives; the force within 1% of evaluateAt
# surface's (measured -0.18%) and the implicit scheme's outer iterations
# within 20% of its (measured the same, 208)
check_face_mean_gap()
{
    local ev figures
    partial_contact_setup || return 1
    for ev in surface surfaceMean
    do
        figures=$(partial_contact_run $ev evaluateAt $ev) || return 1
        echo "$ev $figures" >> figures
    done
    awk '{ F[$1] = $2; it[$1] = $3; half[$1] = $5; a[$1] = $6; pmax[$1] = $7; p0[$1] = $8 }
        END {
            s = "surface"; m = "surfaceMean"; w = 0.0005
            dF = (F[m] - F[s])/F[s]; dp = (pmax[m] - p0[m])/p0[m]
            printf "surfaceMean: Fn %.6g (surface %.6g, %+.2f%%), %d outer iterations (surface %d), half-width %.3f mm (Hertz %.3f), peak %.4f MPa (Hertz %.4f, %+.2f%%)\n", \
                F[m], F[s], 100*dF, it[m], it[s], 1000*half[m], 1000*a[m], pmax[m]/1e6, p0[m]/1e6, 100*dp
            bad = (dF < 0 ? -dF : dF) > 0.01 || it[m] > 1.2*it[s] || half[m] < a[m] - w/2 || half[m] > a[m] + w/2 \
               || (dp < 0 ? -dp : dp) > 0.02
            exit bad
        }' figures
}

# evaluateAt surfaceMean in parallel: the pressed block of tests/scale
# (20^3 cells, pressed 0.2 mm in 4 steps, frictionless) split in two at the
# contact's centre (simple, x): its samples' point normals and point
# displacements are summed over the ranks, so the force is the serial one
# (1e-7 relative)
check_face_mean_gap_parallel()
{
    local level=7
    . "$top/tests/scale/pressedBlockCase.sh"
    makeCase "$PWD/press" 20 0 0 > log.makeCase 2>&1 || { tail -n 20 log.makeCase; return 1; }
    cd press || return 1
    foamDictionary -entry boundaryField.top.evaluateAt -set surfaceMean 0/D > /dev/null
    solidDisplacementFoam > log.serial 2>&1 || { tail -n 20 log.serial; return 1; }
    tail -n 1 postProcessing/contact/0/top.dat > force.serial
    rm -rf postProcessing [1-9]*
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n' \
        > system/decomposeParDict
    decomposePar > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; return 1; }
    mpirun -np 2 solidDisplacementFoam -parallel > log.parallel 2>&1 || { tail -n 20 log.parallel; return 1; }
    tail -n 1 postProcessing/contact/0/top.dat > force.parallel
    paste -d' ' force.serial force.parallel | awk '{ h = NF/2
            d = sqrt(($5 - $(h + 5))^2 + ($6 - $(h + 6))^2 + ($7 - $(h + 7))^2); F = sqrt($5^2 + $6^2 + $7^2)
            printf "surfaceMean, 20^3 block split at the contact centre, 2 ranks: Fn %.10g N, serial %.10g N (%.1e relative)\n", sqrt($(h + 5)^2 + $(h + 6)^2 + $(h + 7)^2), F, d/F
            exit !(F > 10 && d <= 1e-7*F) }'
}

# strip_stl name x0 y0 x1 y1: an ASCII STL strip from (x0, y0) to (x1, y1) mm
# in the x-y plane, extruded over z = -0.5..1.5 mm (across partialContact's
# slab), its normal the strip's direction crossed with z (turned by -90
# degrees about z)
strip_stl()
{
    awk -v name="$1" -v x0="$2" -v y0="$3" -v x1="$4" -v y1="$5" 'BEGIN {
        s = 0.001; za = -0.5*s; zb = 1.5*s; x0 *= s; y0 *= s; x1 *= s; y1 *= s
        print "solid " name
        tri(x0, y0, za, x1, y1, za, x1, y1, zb); tri(x0, y0, za, x1, y1, zb, x0, y0, zb)
        print "endsolid " name
    }
    function tri(ax, ay, az, bx, by, bz, cx, cy, cz) {
        print "facet normal 0 0 0"; print "outer loop"
        printf "vertex %.10g %.10g %.10g\nvertex %.10g %.10g %.10g\nvertex %.10g %.10g %.10g\n", ax, ay, az, bx, by, bz, cx, cy, cz
        print "endloop"; print "endfacet"
    }'
}

# Open tools are two-sided: contact is with the side a face is on.  On
# partialContact's block (top at y = 0, faces 0.5 mm), one static step:
# - a flat sheet 0.05 mm deep, x in [-5, 5] mm, normals facing the body
#   (down) and facing away (up): the same force (1e-9 relative), and no
#   flipNormals warning for the one facing away (before: zero force and the
#   warning);
# - a vertical blade at x = 0.1 mm, its edge 0.25 mm into the block, normals
#   along +x: the faces beside it on its back are not in contact (before:
#   4 back faces penetrated by their distance, 407 N), nor those in front;
#   no face is active and the force is zero.
check_open_sheets()
{
    local tool ok=0
    mkdir -p constant/triSurface
    strip_stl down -5 -0.05 5 -0.05 > constant/triSurface/down.stl
    strip_stl up 5 -0.05 -5 -0.05 > constant/triSurface/up.stl
    strip_stl blade 0.1 -0.25 0.1 5 > constant/triSurface/blade.stl
    blockMesh > log.blockMesh 2>&1 || return 1
    cp 0/D D.orig
    for tool in down up blade
    do
        rm -rf 1 postProcessing
        cp D.orig 0/D
        foamDictionary -entry boundaryField.top.surface -set $tool.stl 0/D > /dev/null
        foamDictionary -entry boundaryField.top.flipNormals -set false 0/D > /dev/null
        solidDisplacementFoam > log.$tool 2>&1 || { tail -n 20 log.$tool; return 1; }
        awk -v t=$tool '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%s %.12g\n", t, f }' \
            postProcessing/contact/0/top.dat >> forces
        grep "^nagataContact top: active" log.$tool | tail -n 1 | sed 's/,.*//' | awk -v t=$tool '{ print t, $4 }' >> active
    done
    ! grep -q "Set flipNormals" log.up || { echo "FAIL: the sheet facing away still asks for flipNormals"; ok=1; }
    awk 'FILENAME ~ /forces/ { f[$1] = $2; next } { a[$1] = $2 }
        END {
            d = (f["up"] - f["down"])/f["down"]; if (d < 0) d = -d
            printf "flat sheet 0.05 mm deep: Fn %.10g N facing the body, %.10g N facing away (%.1e apart); blade beside the faces: Fn %.3g N, active %s\n", \
                f["down"], f["up"], d, f["blade"], a["blade"]
            exit !(f["down"] > 1 && d <= 1e-9 && f["blade"] == 0 && a["blade"] == "0/80")
        }' forces active || ok=1
    return $ok
}

# stirrer_case patch "vertices" "cells" "faces of the other patches": a
# block case pressed by the mixer stirrer (OpenFOAM's mixerVessel surface),
# the tool moved by constant/toolMotion, the patch named in contact, held
# and sides as given, one step
stirrer_case()
{
    mkdir -p system constant/triSurface 0
    cp "$top/build/OpenFOAM-v1912/tutorials/multiphase/interFoam/RAS/mixerVesselAMI/constant/triSurface/stirrer.stl" \
        constant/triSurface/ || return 1
    cp "$top/tests/cases/frictionSliding/system/fvSchemes" system/
    cp "$top/tests/cases/frictionSliding/constant/mechanicalProperties" \
       "$top/tests/cases/frictionSliding/constant/thermalProperties" constant/
    cat > system/blockMeshDict <<EOB
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices ( $2 );
blocks ( hex (0 1 2 3 4 5 6 7) ($3) simpleGrading (1 1 1) );
boundary ( $4 );
EOB
    cat > system/controlDict <<EOB
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application     solidDisplacementFoam;
libs            ("libnagataContact.so");
startFrom       startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl    timeStep; writeInterval 1; runTimeModifiable false;
functions { contact { type nagataContactForces; libs ("libnagataContact.so"); patches ($1); writeFields false; } }
EOB
    cat > system/fvSolution <<'EOB'
FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers { "D|T" { solver GAMG; tolerance 1e-9; relTol 0.1; smoother GaussSeidel; } }
stressAnalysis { compactNormalStress yes; nCorrectors 3000; D 1e-6; }
EOB
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; return 1; }
}

# stirrer_run patch tool: 0/D with the tool on the patch, held and sides as
# stirrer_case's, run (log.tool); prints the step's log line and the force
# from the function object's file (12 digits)
stirrer_run()
{
    cat > 0/D <<EOB
FoamFile { version 2.0; format ascii; class volVectorField; object D; }
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    held { type fixedValue; value uniform (0 0 0); }
    $1
    {
        type            nagataContact;
        surface         $2.stl;
        surfaceMotion { solidBodyMotionFunction tabulated6DoFMotion; CofG (0 0 0); timeDataFileName "\$FOAM_CASE/constant/toolMotion"; }
        value           uniform (0 0 0);
    }
    sides { type tractionDisplacement; traction uniform (0 0 0); pressure uniform 0; value uniform (0 0 0); }
}
EOB
    rm -rf 1 postProcessing
    solidDisplacementFoam > log.$2 2>&1 || { echo "FAIL: the run with $2 stopped:" 1>&2; grep -A3 "FATAL" log.$2 1>&2; return 1; }
    echo "$(grep "^nagataContact $1: active" log.$2 | tail -n 1 | tr -d ',') $(awk '!/^#/ { f = sqrt($5^2 + $6^2 + $7^2) } END { printf "%.12g", f }' postProcessing/contact/0/$1.dat)"
}

# OpenFOAM's mixer stirrer (116 open edges: its six blades are sheets, one
# of them the plane x = 0, y from 65 to 165 mm, z from 50 to 110 mm, its
# normals along +x):
# - pressed 0.25 mm into a block under that blade (faces 2.5 mm), edge
#   first: the faces beside it are on its two sides, none penetrates, the
#   run ends with no face in contact and zero force (before the open tools
#   were two-sided, 138 faces behind the blades read as more than a cell
#   deep and the run stopped, "the tool starts past its middle"; earlier,
#   the issue measured 85 kN);
# - a block beside the blade, on its back (x < 0, beyond the disk), the
#   stirrer moved 0.25 mm into it: the blade's back presses the block's
#   face as the blade thickened to a closed 1 mm plate does (1e-6; measured
#   equal to 12 digits; before, the block passed through the sheet with no
#   force)
check_stirrer_press()
{
    local line sheet plate
    mkdir under && cd under || return 1
    stirrer_case top "(-0.02 0.05 0.03) (0.02 0.05 0.03) (0.02 0.18 0.03) (-0.02 0.18 0.03) (-0.02 0.05 0.05) (0.02 0.05 0.05) (0.02 0.18 0.05) (-0.02 0.18 0.05)" \
        "16 52 8" "held { type patch; faces ((0 3 2 1)); } top { type patch; faces ((4 5 6 7)); } sides { type patch; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); }" || return 1
    printf '(\n(0 ((0 0 0) (0 0 0)))\n(1 ((0 0 -0.00025) (0 0 0)))\n)\n' > constant/toolMotion
    line=$(stirrer_run top stirrer) || return 1
    echo "$line" | awk '{ printf "stirrer pressed 0.25 mm under a blade: active %s, Fn %s N\n", $4, $9
        exit !($4 == "0/832" && $9 == 0) }' || return 1
    cd .. && mkdir beside && cd beside || return 1
    stirrer_case face "(-0.02 0.105 0.055) (0 0.105 0.055) (0 0.165 0.055) (-0.02 0.165 0.055) (-0.02 0.105 0.105) (0 0.105 0.105) (0 0.165 0.105) (-0.02 0.165 0.105)" \
        "8 24 20" "held { type patch; faces ((0 4 7 3)); } face { type patch; faces ((1 2 6 5)); } sides { type patch; faces ((0 3 2 1) (4 5 6 7) (0 1 5 4) (3 7 6 2)); }" || return 1
    printf '(\n(0 ((0 0 0) (0 0 0)))\n(1 ((-0.00025 0 0) (0 0 0)))\n)\n' > constant/toolMotion
    # the blade thickened on its +x side to a closed plate, normals outward
    awk 'BEGIN { x0 = 0; x1 = 0.001; y0 = 0.065; y1 = 0.165; z0 = 0.05; z1 = 0.11
        print "solid plate"
        quad(x0,y0,z0, x0,y0,z1, x0,y1,z1, x0,y1,z0); quad(x1,y0,z0, x1,y1,z0, x1,y1,z1, x1,y0,z1)
        quad(x0,y0,z0, x1,y0,z0, x1,y0,z1, x0,y0,z1); quad(x0,y1,z0, x0,y1,z1, x1,y1,z1, x1,y1,z0)
        quad(x0,y0,z0, x0,y1,z0, x1,y1,z0, x1,y0,z0); quad(x0,y0,z1, x1,y0,z1, x1,y1,z1, x0,y1,z1)
        print "endsolid plate" }
        function tri(ax,ay,az,bx,by,bz,cx,cy,cz) { print "facet normal 0 0 0\nouter loop"; printf "vertex %.10g %.10g %.10g\nvertex %.10g %.10g %.10g\nvertex %.10g %.10g %.10g\n", ax,ay,az,bx,by,bz,cx,cy,cz; print "endloop\nendfacet" }
        function quad(ax,ay,az,bx,by,bz,cx,cy,cz,dx,dy,dz) { tri(ax,ay,az,bx,by,bz,cx,cy,cz); tri(ax,ay,az,cx,cy,cz,dx,dy,dz) }' \
        > constant/triSurface/plate.stl
    sheet=$(stirrer_run face stirrer) || return 1
    plate=$(stirrer_run face plate) || return 1
    echo "$sheet $plate" | awk '{ n = NF/2; fs = $n; fp = $NF; d = (fs - fp)/fp; if (d < 0) d = -d
        printf "a block beside the blade, on its back, pressed 0.25 mm: sheet Fn %s N (active %s), the 1 mm plate %s N (active %s): %.1e apart\n", fs, $4, fp, $(n + 4), d
        exit !(fp > 1000 && d <= 1e-6) }'
}

# Coulomb friction: a block 10 x 5 mm (20 x 10 cells, plane strain) pressed
# 10 um onto a rigid plane, its top then dragged along x over 5 steps,
# mu = 0.3.  Dragged by 1 mm: it slides, |Ft|/Fn = mu to 1% on the last
# steps.  Dragged by 2 um (a shear below mu p): it stays stuck but for the
# faces at its free corners, where the shear of the pressed block's Poisson
# expansion exceeds mu p even before the drag.  So its forces are within 1%
# of those of the same drag with mu = 1000, which nowhere slips, Ft grows in
# proportion to the drag (1%), and Ft/A is within 25% of the simple-shear
# estimate G drag/H (the free sides let the block bend, so Ft falls below
# it).  The check prints each figure.
check_friction_sliding()
{
    local run ok=0 summary=""
    for run in 1e-3_0.3 2e-6_0.3 2e-6_1000
    do
        local drag=${run%_*} mu=${run#*_}
        rm -rf run.$run && mkdir run.$run && cp -r 0 constant system run.$run/
        (
            cd run.$run || exit 1
            sed -i "s/DRAG/$drag/" 0/D
            sed -i "s/frictionCoeff   0.3;/frictionCoeff   $mu;/" 0/D
            blockMesh > log.blockMesh 2>&1 && solidDisplacementFoam > log.solidDisplacementFoam 2>&1
        ) || { tail -n 20 run.$run/log.solidDisplacementFoam; return 1; }
    done
    local line status
    line=$(awk -v mu=0.3 '!/^#/ {
            n++; ratio[n] = sqrt($8^2 + $9^2)/sqrt($5^2 + $6^2); act[n] = $13
        }
        END {
            bad = 0
            for (i = n - 2; i <= n; i++) if (ratio[i] < 0.99*mu || ratio[i] > 1.01*mu || act[i] != 20) bad = 1
            printf "dragged 1 mm: sliding, |Ft|/Fn = %.5f %.5f %.5f on the last steps (mu %.1f)", ratio[n-2], ratio[n-1], ratio[n], mu
            exit bad
        }' run.1e-3_0.3/postProcessing/contact/0/bottom.dat)
    status=$?
    echo "$line"
    [ $status = 0 ] || { echo "FAIL: $line"; ok=1; }
    summary="$line;"
    # E 2e8, nu 0.3: G = E/(2(1 + nu)); H 5 mm; the drag at step t is 2 um (t - 1)/5
    line=$(awk -v G=7.6923077e7 -v H=5e-3 '
        FNR == 1 { f++ }
        !/^#/ { k = FNR; ft[f, k] = sqrt($8^2 + $9^2); fn[f, k] = sqrt($5^2 + $6^2); A = $11; n = k }
        END {
            bad = 0; worst = 0; lin = 0
            # rows 2 to n (after the header) are t = 1 to 6, dragged from 0
            for (i = 3; i <= n; i++) {
                d = (ft[1, i] - ft[2, i])/ft[2, i]; if (d < 0) d = -d; if (d > worst) worst = d
                e = (fn[1, i] - fn[2, i])/fn[2, i]; if (e < 0) e = -e; if (e > worst) worst = e
                l = ft[1, i]/(ft[1, n]*(i - 2)/(n - 2)) - 1; if (l < 0) l = -l; if (l > lin) lin = l
            }
            est = G*2e-6/H*A
            printf "dragged 2 um: stuck, forces within %.1e of the mu = 1000 run, Ft proportional to the drag to %.1e, Ft %.4g N against G drag A/H %.4g N (%.1f%%), |Ft|/Fn %.4f < mu 0.3", worst, lin, ft[1, n], est, 100*(ft[1, n] - est)/est, ft[1, n]/fn[1, n]
            bad = worst > 0.01 || lin > 0.01 || ft[1, n] < 0.75*est || ft[1, n] > 1.25*est || !(ft[1, n]/fn[1, n] < 0.3)
            exit bad
        }' run.2e-6_0.3/postProcessing/contact/0/bottom.dat run.2e-6_1000/postProcessing/contact/0/bottom.dat)
    status=$?
    echo "$line"
    [ $status = 0 ] || { echo "FAIL: $line"; ok=1; }
    summary="$summary $line;"
    echo "$summary"
    return $ok
}

# plane_stl y up|down: the frictionSliding case's plane (two triangles,
# x from -0.02 to 0.02, z from -0.01 to 0.02) at height y, its normal along
# +y or -y, as ASCII STL to stdout
plane_stl()
{
    awk -v y="$1" -v dir="$2" 'BEGIN {
        printf "solid plane\n"
        if (dir == "up") split("-0.02 -0.01 0.02 0.02 0.02 -0.01 -0.02 -0.01 -0.02 0.02 0.02 0.02", c, " ")
        else split("-0.02 -0.01 0.02 -0.01 0.02 0.02 -0.02 -0.01 0.02 0.02 -0.02 0.02", c, " ")
        for (t = 0; t < 2; t++) {
            printf "  facet normal 0 %d 0\n    outer loop\n", dir == "up" ? 1 : -1
            for (k = 0; k < 3; k++) printf "      vertex %.17g %.17g %.17g\n", c[6*t + 2*k + 1], y, c[6*t + 2*k + 2]
            printf "    endloop\n  endfacet\n"
        }
        printf "endsolid plane\n" }'
}

# Coordinates in double precision: the sliding block and its plane moved to
# y = 1.1 m and pressed by 10 um, the plane read from an ASCII STL, the same
# file named .STL, and an OBJ.  OpenFOAM's own reader keeps ASCII STL points
# as float (1.1 is then 2.4e-8 m off, 0.24% of the force); the three forces
# must agree to 1e-9.
check_stl_precision()
{
    sed -i "s/DRAG/0/" 0/D
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    transformPoints -translate '(0 1.1 0)' > log.transformPoints 2>&1 || return 1
    plane_stl 1.1 up > constant/triSurface/plane.stl
    cp constant/triSurface/plane.stl constant/triSurface/PLANE.STL
    awk 'BEGIN { y = 1.1
        printf "v -0.02 %.17g -0.01\nv 0.02 %.17g 0.02\nv 0.02 %.17g -0.01\nv -0.02 %.17g 0.02\n", y, y, y, y
        printf "f 1 4 2\nf 1 2 3\n" }' > constant/triSurface/plane.obj
    local f
    for f in plane.stl PLANE.STL plane.obj
    do
        foamDictionary -entry boundaryField.bottom.surface -set $f 0/D > /dev/null
        rm -rf 1 postProcessing
        solidDisplacementFoam > log.$f 2>&1 || { tail -n 20 log.$f; return 1; }
        tail -n 1 postProcessing/contact/0/bottom.dat | awk -v f=$f '{ print f, $3 }' >> forces
    done
    awk '{ F[NR] = $2; name[NR] = $1 }
        END {
            d = 0
            for (i = 2; i <= 3; i++) { x = (F[i] - F[1])/F[1]; if (x < 0) x = -x; if (x > d) d = x }
            printf "plane at y = 1.1 m pressed by 10 um: Fy %.10g (%s), %.10g (%s), %.10g (%s): %.1e apart\n", F[1], name[1], F[2], name[2], F[3], name[3], d
            exit !(F[1] > 0 && d <= 1e-9)
        }' forces
}

# featureAngle above 90: a unit box (12 triangles) with featureAngle 120
# loses its 12 creases, and the build warns with that count; at the default
# 60 it keeps them, with no warning.
check_feature_angle()
{
    awk 'BEGIN {
        split("0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1", p, " ")
        nf = split("1 3 2 1 4 3 5 6 7 5 7 8 1 2 6 1 6 5 2 3 7 2 7 6 3 4 8 3 8 7 4 1 5 4 5 8", f, " ")
        print "solid box"
        for (t = 0; t < nf/3; t++) {
            print " facet normal 0 0 0\n  outer loop"
            for (k = 1; k <= 3; k++) { i = f[3*t + k]; printf "   vertex %s %s %s\n", p[3*i - 2], p[3*i - 1], p[3*i] }
            print "  endloop\n endfacet"
        }
        print "endsolid box" }' > box.stl
    nagataSurface box.stl -featureAngle 120 -output box120 > log.120 2>&1 || { tail -n 20 log.120; return 1; }
    nagataSurface box.stl -output box60 > log.60 2>&1 || { tail -n 20 log.60; return 1; }
    local c120 c60
    c120=$(sed -n 's/.*crease edges *\([0-9]*\).*/\1/p' log.120)
    c60=$(sed -n 's/.*crease edges *\([0-9]*\).*/\1/p' log.60)
    echo "box: $c60 creases at featureAngle 60, $c120 at 120; $(grep -o 'featureAngle 120 rounds off [0-9]* edges' log.120)"
    [ "$c60" = 12 ] && [ "$c120" = 0 ] || { echo "FAIL: crease counts $c60, $c120 (expected 12, 0)"; return 1; }
    grep -q "featureAngle 120 rounds off 12 edges that featureAngle 90 keeps" log.120 \
        || { echo "FAIL: no warning at featureAngle 120"; return 1; }
    ! grep -q "rounds off" log.60 || { echo "FAIL: a warning at featureAngle 60"; return 1; }
}

# nagataSurface: on the 13-facet tube strip of radius 64 mm, the largest
# flat-to-Nagata distance is the sagitta R(1 - cos(theta/2)) of a facet of
# theta = 98/13 degrees, to 2% (the Nagata arc is within 1e-6 R of the
# circle); the refined surface is written as VTK and STL.
check_nagata_surface()
{
    awk -f "$top/tutorials/compressedTube/makeTubeSurface" -v R=0.064 -v n=13 -v th0=-4 -v th1=94 \
        -v z0=-0.001 -v z1=0.002 > tube.stl
    nagataSurface tube.stl -surfaceModel nagata -refine 8 -output tube_smoothed > log.nagataSurface 2>&1 \
        || { tail -n 20 log.nagataSurface; return 1; }
    [ -s tube_smoothed.vtk ] && [ -s tube_smoothed.stl ] || { echo "no VTK/STL written"; return 1; }
    # the strip's open edges: counted, the first three named, what they mean
    grep -q 'open edges     28 ((.*), \.\.\.): points beyond an open boundary never count as penetrating, and an open surface is two-sided' log.nagataSurface \
        || { echo "FAIL: the open edges are not named"; grep 'open edges' log.nagataSurface; return 1; }
    local d
    d=$(sed -n 's/.*distance: max \([^,]*\),.*/\1/p' log.nagataSurface)
    awk -v d="$d" 'BEGIN {
        s = 0.064*(1 - cos(98/13/2*3.141592653589793/180))
        printf "max flat-to-Nagata distance %.6g m, sagitta %.6g m (%.2f%%); ", d, s, 100*(d - s)/s
        exit !(d > 0.98*s && d < 1.02*s)
    }' || return 1
    # The error estimate against the true error of Nagata's parabolic edge,
    # R ((cos(t/2) + sec(t/2))/2 - 1) for the facet angle t (the arc model it
    # is compared with is far closer to the circle), within 10%; and the
    # -overlap warning when it exceeds a tenth of the overlap, not below
    local e
    e=$(sed -n 's/.*error estimate \([^ ]*\) .*/\1/p' log.nagataSurface)
    awk -v e="$e" 'BEGIN {
        t = 98/13*3.141592653589793/180
        x = 0.064*((cos(t/2) + 1/cos(t/2))/2 - 1)
        printf "error estimate %.4g m, Nagata edge error %.4g m", e, x
        exit !(e > 0.9*x && e < 1.1*x)
    }' || return 1
    nagataSurface tube.stl -overlap 1e-6 > log.overlap1 2>&1 || return 1
    nagataSurface tube.stl -overlap 1e-5 > log.overlap2 2>&1 || return 1
    grep -q "the contact force will depend on the tool mesh" log.overlap1 \
        || { echo; echo "FAIL: no warning for an overlap of 1e-6 m"; return 1; }
    grep -q "the contact force will depend on the tool mesh" log.overlap2 \
        && { echo; echo "FAIL: a warning for an overlap of 1e-5 m"; return 1; }
    # Two triangles reversed: the build flips them back, and the
    # flat-to-Nagata distance, sampled in the surface's corner order, is the
    # clean file's (max and mean) to 1e-6 relative
    awk '/facet normal/ { ++f; rev = (f == 5 || f == 18) }
        rev && /facet normal/ { printf "  facet normal %.12g %.12g %.12g\n", -$3, -$4, -$5; next }
        rev && /vertex/ { if (++v == 2) { held = $0; next } print; if (v == 3) print held; next }
        /endloop/ { v = 0 }
        { print }' tube.stl > tubeReversed.stl
    nagataSurface tubeReversed.stl -surfaceModel nagata -refine 8 -output tubeReversed_smoothed > log.reversed 2>&1 \
        || { tail -n 20 log.reversed; return 1; }
    grep -q ": 2 of 26 triangles were oriented against their neighbours" log.reversed \
        || { echo; echo "FAIL: the 2 reversed triangles were not flipped"; return 1; }
    local clean reversed
    clean=$(sed -n 's/.*distance: max \([^,]*\), mean \([^ ]*\) .*/\1 \2/p' log.nagataSurface)
    reversed=$(sed -n 's/.*distance: max \([^,]*\), mean \([^ ]*\) .*/\1 \2/p' log.reversed)
    awk -v c="$clean" -v r="$reversed" 'BEGIN {
        split(c, a, " "); split(r, b, " ")
        printf "; 2 reversed triangles: max %.6g m, mean %.6g m (clean: %.6g, %.6g)", b[1], b[2], a[1], a[2]
        exit !(a[1] > 0 && a[2] > 0 && b[1] != "" && b[2] != "" \
               && (b[1] - a[1])^2 <= (1e-6*a[1])^2 && (b[2] - a[2])^2 <= (1e-6*a[2])^2)
    }' || { echo; echo "FAIL: reversed triangles change the flat-to-Nagata distance"; return 1; }
    echo "; -overlap 1e-6 warns, 1e-5 does not"
}

# Two tools of the same file name in two folders: the block squeezed
# between lower/plane.stl (the plane y = 0 under it) and upper/plane.stl
# (a plane 10 um below its top, facing down), both frictional (mu 0.3, which
# holds the block along x).  The two surfaces are two objects: the forces
# on the bottom and the top balance to 1e-3 and are within 10% of the block
# pressed 10 um by its top (4.78 N).  Shared under one key, the top would
# see the lower plane 5 mm away and nothing would press.
check_tool_names()
{
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    mkdir -p constant/triSurface/lower constant/triSurface/upper
    mv constant/triSurface/plane.stl constant/triSurface/lower/plane.stl
    plane_stl 0.00499 down > constant/triSurface/upper/plane.stl
    foamDictionary -entry boundaryField.bottom.surface -set '"lower/plane.stl"' 0/D > /dev/null
    foamDictionary -entry boundaryField.top -set \
        '{ type nagataContact; surface "upper/plane.stl"; penaltyScale 10; frictionCoeff 0.3; value uniform (0 0 0); }' \
        0/D > /dev/null
    foamDictionary -entry functions.contact.patches -set '(bottom top)' system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 && solidDisplacementFoam > log.solidDisplacementFoam 2>&1 \
        || { tail -n 20 log.solidDisplacementFoam; return 1; }
    paste -d' ' <(awk '!/^#/' postProcessing/contact/0/bottom.dat | tail -n 1) \
        <(awk '!/^#/' postProcessing/contact/0/top.dat | tail -n 1) \
        | awk '{ fb = $6; ft = -$23; d = (fb - ft)/fb; if (d < 0) d = -d
            printf "Fn on the bottom %.5g N (lower/plane.stl), on the top %.5g N (upper/plane.stl): %.1e apart; pressed by its top 4.78 N\n", fb, ft, d
            exit !(fb > 0 && d < 1e-3 && fb > 0.9*4.78 && fb < 1.1*4.78) }'
}

# A moving tool drags: the same block, its top held, the rigid plane moving
# along +x at 2e-4 m per step through surfaceMotion (linearMotion): the
# surface is not rebuilt, friction pulls the block's bottom along +x at
# |Ft|/Fn = mu from the first step on (the tool's first move counts as slip).
check_moving_tool()
{
    sed -i "s/DRAG/0/" 0/D
    foamDictionary -entry boundaryField.bottom.surfaceMotion \
        -set "{ solidBodyMotionFunction linearMotion; velocity (2e-4 0 0); }" 0/D > /dev/null
    foamDictionary -entry functions.contact.writeVTK -set true system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 && solidDisplacementFoam > log.solidDisplacementFoam 2>&1 \
        || { tail -n 20 log.solidDisplacementFoam; return 1; }
    # the function object's VTK files at t = 6: the tool moved by 6 x 2e-4 m
    # (its first corner from x = -0.02 to -0.0188; float output), the
    # deformed patch with its 20 faces and their fields
    local tool=postProcessing/contact/6/bottom_tool.vtk contact=postProcessing/contact/6/bottom_contact.vtk
    awk '/^POINTS/ { getline; x = $1; exit } END { printf "VTK: tool corner at x = %.9g (expected -0.0188)\n", x; exit !(x > -0.0188 - 1e-8 && x < -0.0188 + 1e-8) }' $tool \
        || { echo "FAIL: the moved tool in $tool"; return 1; }
    grep -q '^POLYGONS 20 ' $contact && grep -q '^CELL_DATA 20' $contact \
        && grep -q '^stick 1 20 float$' $contact && grep -q '^traction 3 20 float$' $contact \
        || { echo "FAIL: $contact lacks the 20 faces or their fields"; return 1; }
    [ "$(grep -c 'nagataContact: surface plane.stl: .* read and built' log.solidDisplacementFoam)" = 1 ] \
        || { echo "FAIL: the surface was built more than once"; return 1; }
    awk -v mu=0.3 '!/^#/ { n++; fx[n] = $8; fn[n] = sqrt($5^2 + $6^2) }
        END {
            bad = 0
            lo = 1; hi = 0
            for (i = 1; i <= n; i++) {
                r = fx[i]/fn[i]; if (r < lo) lo = r; if (r > hi) hi = r
                if (!(fx[i] > 0) || r < 0.99*mu || r > 1.01*mu) bad = 1
            }
            printf "tool moving +x: Ftx/Fn from %.5f to %.5f over the %d steps, the first included (mu %.1f), surface built once\n", lo, hi, n, mu
            exit bad
        }' postProcessing/contact/0/bottom.dat
}

# Exact restart: the sliding block run to the end, and again stopped at t = 3
# (written) and restarted from there: the contact forces and D at t = 6 agree
# to 1e-10 relative.  The friction history lives in D's boundary entries, so
# nothing is lost.  The outer iterations are reported, not compared:
# solidDisplacementFoam builds its first explicit stress term at startup in
# another form than inside its loop (div(sigmaD) minus the Laplacian), so the
# restarted step's first solve starts from another residual and its step may
# take other iterations to the same converged state (the steps after it take
# as many iterations as uninterrupted).
check_restart()
{
    sed -i "s/DRAG/1e-3/" 0/D
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    mkdir full && cp -r 0 constant system full/
    (cd full && solidDisplacementFoam > log.solidDisplacementFoam 2>&1) || return 1
    foamDictionary -entry endTime -set 3 system/controlDict > /dev/null
    solidDisplacementFoam > log.first 2>&1 || return 1
    foamDictionary -entry endTime -set 6 system/controlDict > /dev/null
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
    solidDisplacementFoam > log.second 2>&1 || return 1
    # the restart read the settings as written back from the members, the
    # defaults included (0/D gives none of these)
    local key want got
    for key in contactScheme=implicit relaxationFactor=0.5 evaluateAt=surface \
        releaseIterations=10 surfaceModel=arc pointNormals=jet flipNormals=false
    do
        want=${key#*=}
        key=${key%%=*}
        got=$(foamDictionary -entry "boundaryField.bottom.$key" -value 3/D 2>/dev/null)
        [ "$got" = "$want" ] || { echo "written $key: '$got', expected '$want'"; return 1; }
        ! grep -q "^ *$key " 0/D || { echo "0/D sets $key: not a default"; return 1; }
    done
    local a b c
    a=$(grep -c 'Solving for Dx' full/log.solidDisplacementFoam)
    b=$(grep -c 'Solving for Dx' log.first)
    c=$(grep -c 'Solving for Dx' log.second)
    # forces: the last rows; D: every number of the internal field at t = 6
    paste -d' ' <(tail -n 1 full/postProcessing/contact/0/bottom.dat) \
        <(tail -n 1 postProcessing/contact/3/bottom.dat) > forces.txt
    paste -d' ' <(field_values full/6/D) <(field_values 6/D) > D.txt
    awk -v a=$a -v b=$b -v c=$c 'FNR == NR {
            for (i = 2; i <= 10; i++) { x = $i; y = $(i + NF/2); s = (x > 0 ? x : -x); if (s > fmax) fmax = s;
                d = x - y; if (d < 0) d = -d; if (d > fdiff) fdiff = d }
            next
        }
        { x = $1; y = $2; s = (x > 0 ? x : -x); if (s > dmax) dmax = s
          d = x - y; if (d < 0) d = -d; if (d > ddiff) ddiff = d; n++ }
        END {
            printf "settings written with their defaults; restart at t = 3: forces differ by %.2e relative, D by %.2e relative (%d values); outer iterations %d uninterrupted, %d + %d restarted\n", fdiff/fmax, ddiff/dmax, n, a, b, c
            exit !(fdiff <= 1e-10*fmax && ddiff <= 1e-10*dmax && n > 0)
        }' forces.txt D.txt
}

# Parallel runs: the sliding block (20 x 10 cells, dragged 1 mm, mu = 0.3)
# serial, and decomposed with METIS on 2 and 4 ranks (4 with --oversubscribe
# on this 2-core machine).  On 4 ranks the contact patch is split across
# processors, some hold no contact face, and patch points lie on processor
# boundaries.  The force history (every column, every step) and the
# reconstructed D at the end must equal the serial run's to 1e-7 relative:
# each run stops its outer iterations when the D residual is below 1e-8, and
# decomposed linear solvers reach that point by different paths, so the runs
# agree to about that residual, not to round-off.
check_parallel()
{
    sed -i "s/DRAG/1e-3/" 0/D
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    local d ok=0 summary=""
    for d in 1 2 4
    do
        mkdir np$d && cp -r 0 constant system np$d/
        nagata_solve np$d $d || return 1
    done
    local empty split
    empty=$(for i in 0 1 2 3; do awk '/^ *bottom$/ { f = 1 } f && /nFaces/ { print $2 + 0; exit }' \
        np4/processor$i/constant/polyMesh/boundary; done | grep -c '^0$')
    split=$((4 - empty))
    echo "4 ranks: the contact patch on $split processors, $empty without contact faces"
    [ "$split" -ge 2 ] && [ "$empty" -ge 1 ] || { echo "FAIL: the decomposition does not split the contact patch with an empty processor"; ok=1; }
    for d in 2 4
    do
        local f D line
        f=$(paste -d' ' <(force_columns np1/postProcessing/contact/0/bottom.dat) \
            <(force_columns np$d/postProcessing/contact/0/bottom.dat) | max_rel_diff)
        D=$(paste -d' ' <(field_values np1/6/D) <(field_values np$d/6/D) | max_rel_diff)
        line="$d ranks: force history differs from serial by $f, D by $D (relative)"
        echo "$line"
        within "$f" 0 1e-7 && within "$D" 0 1e-7 || { echo "FAIL: $line (limit 1e-7)"; ok=1; }
        summary="$summary $line;"
    done
    echo "$summary"
    return $ok
}

# One search radius on every processor: the block graded 8:1 along x (its
# bottom faces 1.0 to 1.5 mm across, with the depth) over a plane of 1-mm
# triangles, so the automatic radius is 5 of the largest face sizes; on 2
# ranks split along x (processor 0 holding the small faces) the radius
# printed is the serial one.
check_search_radius()
{
    sed -i "s/DRAG/0/" 0/D
    foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
    sed -i 's/simpleGrading (1 1 1)/simpleGrading (8 1 1)/' system/blockMeshDict
    awk 'BEGIN { nx = 40; nz = 30; printf "solid plane\n"
        for (i = 0; i < nx; i++) for (j = 0; j < nz; j++) {
            x0 = -0.02 + 0.001*i; x1 = x0 + 0.001; z0 = -0.01 + 0.001*j; z1 = z0 + 0.001
            printf "  facet normal 0 1 0\n    outer loop\n      vertex %.6f 0 %.6f\n      vertex %.6f 0 %.6f\n      vertex %.6f 0 %.6f\n    endloop\n  endfacet\n", x0, z0, x1, z1, x1, z0
            printf "  facet normal 0 1 0\n    outer loop\n      vertex %.6f 0 %.6f\n      vertex %.6f 0 %.6f\n      vertex %.6f 0 %.6f\n    endloop\n  endfacet\n", x0, z0, x0, z1, x1, z1
        }
        printf "endsolid plane\n" }' > constant/triSurface/plane.stl
    blockMesh > log.blockMesh 2>&1 || return 1
    mkdir serial parallel && cp -r 0 constant system serial/ && cp -r 0 constant system parallel/
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n' \
        > parallel/system/decomposeParDict
    (cd parallel && decomposePar > log.decomposePar 2>&1) || return 1
    nagata_solve serial 1 || return 1
    nagata_solve parallel 2 restart || return 1
    local a b
    a=$(grep -m1 "search radius" serial/log.solidDisplacementFoam | sed 's/.*search radius \([^ ]*\).*/\1/')
    b=$(grep -m1 "search radius" parallel/log.solidDisplacementFoam | sed 's/.*search radius \([^ ]*\).*/\1/')
    echo "automatic search radius: serial $a, 2 ranks split along the grading $b"
    [ -n "$a" ] && [ "$a" = "$b" ]
}

# Exact restarts in parallel.  (a) The 2-rank run of the sliding block
# stopped at t = 3 (written), continued from the processor folders to t = 6
# and reconstructed: forces and D at t = 6 equal the uninterrupted 2-rank
# run's to 1e-10 relative.  (b) The block dragged by only 2 um, which stays
# stuck, so that its tangential traction is all friction history: run serial
# to t = 3, decomposePar of that time, continued on 2 ranks, reconstructPar:
# the same as the serial run to t = 6 to 1e-7 (the serial/parallel tolerance
# of check_parallel); a history lost in decomposePar would show here.
check_parallel_restart()
{
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    local ok=0 line summary=""
    # two copies of the block dragged by $3: $1 run to t = 6 and $2 to t = 3,
    # on $4 ranks, $2 then set to continue to t = 6
    run_and_stop()
    {
        mkdir "$1" "$2"
        cp -r 0 constant system "$1"/ && sed -i "s/DRAG/$3/" "$1/0/D"
        cp -r "$1/0" constant system "$2"/
        nagata_solve "$1" "$4" || return 1
        foamDictionary -entry endTime -set 3 "$2/system/controlDict" > /dev/null
        nagata_solve "$2" "$4" || return 1
        foamDictionary -entry endTime -set 6 "$2/system/controlDict" > /dev/null
        foamDictionary -entry startFrom -set latestTime "$2/system/controlDict" > /dev/null
    }
    # the last force rows and D at t = 6 of $1 and $2 within $3: "$4 $f, D by $D"
    compare()
    {
        local f D
        f=$(paste -d' ' <(tail -n 1 "$1/postProcessing/contact/0/bottom.dat" | force_columns /dev/stdin) \
            <(tail -n 1 "$2/postProcessing/contact/3/bottom.dat" | force_columns /dev/stdin) | max_rel_diff)
        D=$(paste -d' ' <(field_values "$1/6/D") <(field_values "$2/6/D") | max_rel_diff)
        line="$4 $f, D by $D"
        echo "$line"
        within "$f" 0 "$3" && within "$D" 0 "$3" || { echo "FAIL: $line (limit $3)"; ok=1; }
    }
    # (a)
    run_and_stop full half 1e-3 2 || return 1
    nagata_solve half 2 restart || return 1
    compare full half 1e-10 "2 ranks stopped at t = 3 and restarted: forces differ by"
    summary="$line;"
    # (b)
    run_and_stop stuck stuckHalf 2e-6 1 || return 1
    printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod metis;\n' \
        > stuckHalf/system/decomposeParDict
    (cd stuckHalf && decomposePar -latestTime > log.decomposePar 2>&1) || { tail -n 20 stuckHalf/log.decomposePar; return 1; }
    mv stuckHalf/postProcessing stuckHalf/postProcessing.serial
    nagata_solve stuckHalf 2 restart || return 1
    compare stuck stuckHalf 1e-7 "stuck block serial to t = 3, decomposePar, 2 ranks to t = 6, reconstructPar: forces differ from serial by"
    echo "$summary $line"
    return $ok
}

# The extremes (reduced for CI): the sliding block (mu = 0.3, pressed 10 um,
# dragged 1 mm over 5 steps, here the first 3 steps) with one setting pushed
# to its end per run.  Every run must end normally, write no NaN or Inf, keep
# |Ft| <= mu Fn with a positive normal force (to 1e-5: sliding faces'
# tangential traction is relaxed explicitly and lags the pressure by the
# outer-iteration tolerance, so that relaxationFactor 0.01 may end a little
# above mu), and either converge each step (D residual 1e-8 before
# nCorrectors) or say that it did not.  penaltyScale 1e4 and 1e6 must
# converge within nCorrectors 300 (each run's outer iterations per step are
# printed) and give the same forces to 1e-4 (their penetrations, printed, are
# a small part of the press).  The stick stiffness is capped by
# tangentialPenaltyScale, without which both flip between stick and slip at
# the edge of the stick zone and never settle.  Also: the block dragged 4 mm
# past the edge of a plane that ends under it (faces leave the surface: fewer
# active faces, no failure), and the plane built with a sliver (aspect
# 2.5e-6) right under the face centres (the two-triangle plane's force to
# 1e-8), and the plane split at a thin fin whose sides' normals are
# near-antiparallel (the two-triangle plane's force to 1e-8).  A coarse
# curved surface: check_coarse_tube.
check_extremes()
{
    foamDictionary -entry endTime -set 3 system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 3 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    local ok=0 n=0
    # run name drag mu entry=value...: one variant, its figures on one line
    run()
    {
        local name="$1" drag="$2" mu="$3" ncorr=20000
        shift 3
        rm -rf "$name" && mkdir "$name" && cp -r 0 constant system "$name"/
        if [ "${1%%=*}" = nCorrectors ]
        then
            ncorr="${1#*=}"
            shift
            foamDictionary -entry stressAnalysis.nCorrectors -set "$ncorr" "$name/system/fvSolution" > /dev/null
        fi
        sed -i "s/DRAG/$drag/" "$name/0/D"
        foamDictionary -entry boundaryField.bottom.frictionCoeff -set "$mu" "$name/0/D" > /dev/null
        local kv
        for kv in "$@"
        do
            foamDictionary -entry "${kv%%=*}" -set "${kv#*=}" "$name/0/D" > /dev/null
        done
        [ -f "surface.$name.stl" ] && cp "surface.$name.stl" "$name/constant/triSurface/plane.stl"
        n=$((n + 1))
        (cd "$name" && solidDisplacementFoam > log.solidDisplacementFoam 2>&1)
        local status=$?
        if [ "$status" != 0 ]
        then
            echo "FAIL: $name: exit status $status"; tail -n 8 "$name/log.solidDisplacementFoam"; ok=1; return
        fi
        if grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' "$name/postProcessing/contact/0/bottom.dat" "$name/3/D"
        then
            echo "FAIL: $name: NaN or Inf in the output"; ok=1; return
        fi
        # outer iterations per step (a step that hits nCorrectors = 20000 did not converge)
        local iters
        iters=$(awk '/^Iteration:/ { if (c) printf "%d ", c; c = 0 } /Solving for Dx/ { c++ } END { printf "%d", c }' \
            "$name/log.solidDisplacementFoam")
        local warned
        warned=$(grep -c 'outer iterations stressAnalysis nCorrectors allows without D converging' \
            "$name/log.solidDisplacementFoam")
        awk -v name="$name" -v mu="$mu" -v iters="$iters" -v ncorr=$ncorr -v warned=$warned '!/^#/ {
                fn = sqrt($5^2 + $6^2); ft = sqrt($8^2 + $9^2); act = $13; pen = $12
                if (!(fn > 0) || ft > mu*fn*(1 + 1e-5) + 1e-12) bad = 1
            }
            END {
                unconverged = 0
                split(iters, it, " "); for (i in it) if (it[i] >= ncorr) unconverged++
                if (unconverged != warned) bad = 1
                printf "%s: Fn %.6g, Ft/Fn %.4f, max penetration %.3g m, %d active faces, outer iterations per step %s%s%s\n", name, fn, (fn > 0 ? ft/fn : 0), pen, act, iters, unconverged ? sprintf(" (%d steps at nCorrectors %d, %d warned)", unconverged, ncorr, warned) : "", bad ? "  FAIL" : ""
                exit bad
            }' "$name/postProcessing/contact/0/bottom.dat" || ok=1
    }
    run penalty1e-3 1e-3 0.3 boundaryField.bottom.penaltyScale=1e-3
    run penalty1e4 1e-3 0.3 nCorrectors=300 boundaryField.bottom.penaltyScale=1e4
    run penalty1e6 1e-3 0.3 nCorrectors=300 boundaryField.bottom.penaltyScale=1e6
    run relax0.01 1e-3 0.3 boundaryField.bottom.relaxationFactor=0.01
    run relax1 1e-3 0.3 boundaryField.bottom.relaxationFactor=1
    run mu0 1e-3 0
    run mu1 1e-3 1
    # a plane ending at x = 3 mm under the block (x from -5 to 5 mm), dragged 4 mm
    sed 's/vertex 0\.02 /vertex 0.003 /' constant/triSurface/plane.stl > surface.slideOff.stl
    run slideOff 4e-3 0.3
    # the plane with a sliver (height 1e-7 m over 0.04 m) along z = 0.5 mm, the
    # face centres' z; corners A B C D, E F at z = 0.5 mm, G on the sliver's tip
    awk 'function v(x, z) { printf "      vertex %s 0 %s\n", x, z }
        function t(a, b, c) { printf "  facet normal 0 1 0\n    outer loop\n"; v(X[a], Z[a]); v(X[b], Z[b]); v(X[c], Z[c]); printf "    endloop\n  endfacet\n" }
        BEGIN {
            split("A B C D E F G", k, " ")
            split("-0.02 0.02 0.02 -0.02 -0.02 0.02 0", xs, " "); split("-0.01 -0.01 0.02 0.02 0.0005 0.0005 0.0005001", zs, " ")
            for (i = 1; i <= 7; i++) { X[k[i]] = xs[i]; Z[k[i]] = zs[i] }
            print "solid plane"
            t("A", "F", "B"); t("A", "E", "F"); t("E", "G", "F"); t("E", "D", "G"); t("G", "D", "C"); t("G", "C", "F")
            print "endsolid plane"
        }' > surface.sliver.stl
    run sliver 1e-3 0.3
    # near-antiparallel normals: the plane split at a thin fin 10 mm beside
    # the block (x = 15 mm, 5 mm high, 0.2 mm wide at its foot), whose two
    # sides' normals are 177.7 degrees apart at the ridge and 89 degrees off
    # the plane's at the foot: creases, so the plane under the block stays
    # exactly flat
    awk 'function v(x, y, z) { printf "      vertex %s %s %s\n", x, y, z }
        function quad(x0, y0, x1, y1) {   # from (x0, y0) to (x1, y1), all z
            printf "  facet normal 0 0 0\n    outer loop\n"; v(x0, y0, -0.01); v(x0, y0, 0.02); v(x1, y1, 0.02); printf "    endloop\n  endfacet\n"
            printf "  facet normal 0 0 0\n    outer loop\n"; v(x0, y0, -0.01); v(x1, y1, 0.02); v(x1, y1, -0.01); printf "    endloop\n  endfacet\n"
        }
        BEGIN {
            print "solid plane"
            quad(-0.02, 0, 0.0149, 0); quad(0.0149, 0, 0.015, 0.005); quad(0.015, 0.005, 0.0151, 0); quad(0.0151, 0, 0.02, 0)
            print "endsolid plane"
        }' > surface.fin.stl
    run fin 1e-3 0.3
    run plane 1e-3 0.3
    local r f
    for r in penalty1e4 penalty1e6
    do
        grep -q 'without D converging' $r/log.solidDisplacementFoam \
            && { echo "FAIL: $r: a step reached nCorrectors 300"; ok=1; }
    done
    f=$(paste -d' ' <(force_columns penalty1e4/postProcessing/contact/0/bottom.dat) \
        <(force_columns penalty1e6/postProcessing/contact/0/bottom.dat) | max_rel_diff)
    echo "penaltyScale 1e4 and 1e6: forces differ by $f relative"
    within "$f" 0 1e-4 || { echo "FAIL: penaltyScale 1e4 and 1e6 forces differ by $f (limit 1e-4)"; ok=1; }
    local act0 act1
    act0=$(awk '!/^#/ { print $13; exit }' slideOff/postProcessing/contact/0/bottom.dat)
    act1=$(awk '!/^#/ { a = $13 } END { print a }' slideOff/postProcessing/contact/0/bottom.dat)
    echo "slideOff: active faces $act0 -> $act1 as the block leaves the plane"
    [ "$act1" -lt "$act0" ] || { echo "FAIL: slideOff: the block did not leave the plane"; ok=1; }
    f=$(paste -d' ' <(force_columns plane/postProcessing/contact/0/bottom.dat) \
        <(force_columns sliver/postProcessing/contact/0/bottom.dat) | max_rel_diff)
    echo "sliver plane: forces differ from the two-triangle plane by $f relative"
    within "$f" 0 1e-8 || { echo "FAIL: sliver plane force differs by $f (limit 1e-8)"; ok=1; }
    grep -m1 'triangles' fin/log.solidDisplacementFoam | sed 's/^ *//'
    f=$(paste -d' ' <(force_columns plane/postProcessing/contact/0/bottom.dat) \
        <(force_columns fin/postProcessing/contact/0/bottom.dat) | max_rel_diff)
    echo "plane with a fin (near-antiparallel normals): forces differ from the two-triangle plane by $f relative"
    within "$f" 0 1e-8 || { echo "FAIL: fin plane force differs by $f (limit 1e-8)"; ok=1; }
    [ "$ok" = 0 ] && echo "$n extreme runs: each converged or warned that it did not, finite, |Ft| <= mu Fn; slide-off, sliver and fin fine"
    return $ok
}

# The extremes, continued: the half-tube tutorial on a coarse tube of 60
# triangles (gmsh lc 2.5; the tutorial's have 582 and 2484), pressed and slid
# 1 along the axis in 10 increments, Nagata and flat.  Each step must
# converge before nCorrectors with no warning, the output stay finite, the
# normal force positive, and |Ft| <= mu/sqrt(1 + mu^2) sum(|t| A) (the
# Coulomb bound |t_t| <= mu p summed over the faces, at the last step, with
# |t|^2 = p^2 + |t_t|^2: the faces file's pressure is along the face normal,
# not the tool's; the tutorial's own check, Ft/Fn within 2% of mu, holds for
# the vector sums of its fine tubes only).
check_coarse_tube()
{
    nagata_need_packages gmsh
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean > /dev/null 2>&1
    local ok=0 model
    for model in nagata flat
    do
        rm -rf $model && mkdir -p $model/constant/triSurface
        cp -r 0 system $model/ && cp constant/*Properties constant/toolMotion $model/constant/
        gmsh -2 -setnumber lc 2.5 halfTube.geo -format vtk -o $model/constant/triSurface/halfTube.vtk \
            > $model/log.gmsh 2>&1 || { echo "FAIL: gmsh"; return 1; }
        (
            cd $model
            foamDictionary -entry boundaryField.bottom.surfaceModel -set $model 0/D > /dev/null
            foamDictionary -entry endTime -set 11 system/controlDict > /dev/null
            foamDictionary -entry writeInterval -set 11 system/controlDict > /dev/null
            foamDictionary -entry functions.contact.writeFields -set true system/controlDict > /dev/null
            blockMesh > log.blockMesh 2>&1 && solidDisplacementFoam > log.solidDisplacementFoam 2>&1
        ) || { echo "FAIL: $model: the solver failed"; tail -n 8 $model/log.solidDisplacementFoam; ok=1; continue; }
        local log=$model/log.solidDisplacementFoam tris iters
        tris=$(sed -n 's/.*surface halfTube.vtk: \([0-9]*\) triangles.*/\1/p' $log)
        iters=$(awk '/^Iteration:/ { if (c) printf "%d ", c; c = 0 } /Solving for Dx/ { c++ } END { printf "%d", c }' $log)
        if grep -q 'without D converging' $log || grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' \
            $model/postProcessing/contact/0/bottom.dat $model/postProcessing/contact/11/bottom_faces.dat
        then
            echo "FAIL: $model: a step did not converge, or NaN/Inf in the output"; ok=1
        fi
        awk -v model=$model -v tris=$tris -v iters="$iters" -v mu=0.1 '
            FNR == NR { if (!/^#/) { fn = sqrt($5^2 + $6^2 + $7^2); ft = sqrt($8^2 + $9^2 + $10^2) }; next }
            !/^#/ { ta += sqrt($9^2 + $10^2 + $11^2)*$13 }
            END {
                bound = mu/sqrt(1 + mu*mu)*ta
                printf "%s, %d triangles: last step Fn %.6g, Ft %.6g <= mu/sqrt(1 + mu^2) sum(|t| A) %.6g; outer iterations per step %s\n", model, tris, fn, ft, bound, iters
                exit !(fn > 0 && ft <= bound*(1 + 1e-5))
            }' $model/postProcessing/contact/0/bottom.dat $model/postProcessing/contact/11/bottom_faces.dat \
            || { echo "FAIL: $model"; ok=1; }
    done
    [ "$ok" = 0 ] && echo "coarse tube (60 triangles), Nagata and flat: every step converged, finite, |Ft| within the Coulomb bound"
    return $ok
}

# The core's unit tests again under AddressSanitizer (with leak detection)
# and UndefinedBehaviorSanitizer: built straight with gcc, every test must
# pass and the sanitizers report nothing.
check_core_sanitizers()
{
    gcc -std=c11 -g -O1 -fsanitize=address,undefined -fno-omit-frame-pointer \
        -fno-sanitize-recover=undefined \
        -I"$top/src/nagata/include" -I"$top/src/nagataShapes/include" \
        "$top"/src/nagata/*.c "$top/src/nagataShapes/shapes.c" "$top"/tests/core/*.c \
        -lcmocka -lm -o coreTests > log.build 2>&1 || { tail -n 20 log.build; return 1; }
    ASAN_OPTIONS=detect_leaks=1 CMOCKA_MESSAGE_OUTPUT=TAP ./coreTests > core.tap 2>&1
    local status=$? ok bad
    ok=$(grep -c '^ok ' core.tap)
    bad=$(grep -c '^not ok ' core.tap)
    if [ "$status" != 0 ] || [ "$bad" != 0 ] || grep -qE 'runtime error|AddressSanitizer|LeakSanitizer' core.tap
    then
        grep -E -A5 'runtime error|AddressSanitizer|LeakSanitizer|^not ok' core.tap | head -n 30
        return 1
    fi
    echo "ASan + UBSan: $ok core tests pass, no reports"
}

# Fuzzing: tests/fuzz/fuzz_core.c (libFuzzer, clang from Debian, with ASan
# and UBSan) builds surfaces from arbitrary doubles and connectivity and
# projects arbitrary points for 60 s: no crash, no sanitizer report, no
# non-finite projection.  Longer by hand:
#     ./fuzz_core -max_total_time=3600 corpus
check_fuzz()
{
    clang -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
        -I"$top/src/nagata/include" "$top/tests/fuzz/fuzz_core.c" "$top"/src/nagata/*.c \
        -lm -o fuzz_core > log.build 2>&1 || { tail -n 20 log.build; return 1; }
    mkdir -p corpus
    ./fuzz_core -max_total_time=60 -print_final_stats=1 corpus > log.fuzz 2>&1 \
        || { grep -E -A10 'ERROR|runtime error|deadly signal' log.fuzz | head -n 30; return 1; }
    echo "fuzzed 60 s: $(sed -n 's/^stat::number_of_executed_units: *//p' log.fuzz) executions, no failure"
}

# valgrind: the partial-contact case with friction, and the compressedTube
# tutorial (mesh B, Nagata), each for 5 outer iterations under memcheck: no
# error, nothing definitely lost.
check_valgrind()
{
    mkdir -p constant/triSurface
    make_indenter
    blockMesh > log.blockMesh 2>&1 || return 1
    foamDictionary -entry stressAnalysis.nCorrectors -set 5 system/fvSolution > /dev/null
    foamDictionary -entry boundaryField.top.frictionCoeff -set 0.2 0/D > /dev/null
    cp -r "$top/tutorials/compressedTube" tube && (cd tube && ./Allclean > /dev/null)
    mkdir -p tube/constant/triSurface
    awk -f tube/makeTubeSurface -v R=0.064 -v n=13 -v th0=-4 -v th1=94 -v z0=-0.001 -v z1=0.002 \
        > tube/constant/triSurface/rigidTube.stl
    foamDictionary -entry stressAnalysis.nCorrectors -set 5 tube/system/fvSolution > /dev/null
    (cd tube && blockMesh > log.blockMesh 2>&1) || return 1
    local dir status ok=0 summary=""
    for dir in . tube
    do
        (cd $dir && valgrind --error-exitcode=3 --errors-for-leak-kinds=definite --leak-check=full \
            --suppressions="$top/tests/valgrind/openfoam-v1912.supp" \
            solidDisplacementFoam > log.valgrind 2>&1)
        status=$?
        grep -E 'ERROR SUMMARY|definitely lost' $dir/log.valgrind | sed 's/^==[0-9]*== *//'
        if [ "$status" != 0 ]
        then
            grep -E -A8 'Invalid|uninitialised|definitely lost in' $dir/log.valgrind | head -n 30
            ok=1
        fi
        summary="$summary $([ $dir = . ] && echo partialContact || echo compressedTube): $(sed -n 's/.*ERROR SUMMARY: \([0-9]*\) errors.*/\1/p' $dir/log.valgrind) errors;"
    done
    [ "$ok" = 0 ] && echo "valgrind:$summary nothing definitely lost"
    return $ok
}

# Lazy projection: a point far from the tool is not projected again while
# its last gap, less how far it has moved, keeps it away.  The partial
# contact (faces entering contact over the iterations), implicit and
# explicit, and with evaluateAt points: D and the forces must equal, digit
# for digit, the run that projects every point (DebugSwitches nagataContact 1).
check_lazy_projection()
{
    mkdir -p constant/triSurface
    make_indenter
    blockMesh > log.blockMesh 2>&1 || return 1
    cp 0/D D.orig
    local v ok=0 summary=""
    for v in implicit-surface explicit-surface implicit-points
    do
        local d
        for d in lazy exact
        do
            mkdir -p $v-$d && cp -r 0 constant system $v-$d/
            cp D.orig $v-$d/0/D
            foamDictionary -entry boundaryField.top.contactScheme -set ${v%-*} $v-$d/0/D > /dev/null
            foamDictionary -entry boundaryField.top.evaluateAt -add ${v#*-} $v-$d/0/D > /dev/null
            [ $d = exact ] && foamDictionary -entry DebugSwitches -add '{ nagataContact 1; }' \
                $v-$d/system/controlDict > /dev/null
            (cd $v-$d && solidDisplacementFoam > log.solidDisplacementFoam 2>&1) \
                || { tail -n 20 $v-$d/log.solidDisplacementFoam; return 1; }
        done
        local n
        n=$(grep -c 'Solving for Dx' $v-lazy/log.solidDisplacementFoam)
        if cmp -s <(field_values $v-lazy/1/D) <(field_values $v-exact/1/D) \
            && cmp -s <(force_columns $v-lazy/postProcessing/contact/0/top.dat) \
                <(force_columns $v-exact/postProcessing/contact/0/top.dat) \
            && [ "$n" = "$(grep -c 'Solving for Dx' $v-exact/log.solidDisplacementFoam)" ]
        then
            summary="$summary $v: D, forces and $n outer iterations identical;"
        else
            echo "FAIL: $v: lazy and exact projection differ"
            ok=1
        fi
    done
    echo "$summary"
    return $ok
}

# The stopping test's warning: partialContact solved to stressAnalysis D
# 1e-4 stops with its force about 1e-4 from the force at D 1e-9 (measured
# 1.09e-4); with forceTolerance 1e-5 the condition warns, and its estimate
# of how far from converged (the last two changes extrapolated
# geometrically) is within a factor 2 of the true distance (measured 0.90
# of it); at D 1e-9 it does not warn.
check_force_settling()
{
    make_indenter
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; return 1; }
    foamDictionary -entry boundaryField.top.forceTolerance -set 1e-5 0/D > /dev/null
    local tol F ok=0
    for tol in 1e-9 1e-4
    do
        mkdir "D$tol" && cp -r 0 constant system "D$tol/" || return 1
        foamDictionary -entry stressAnalysis.D -set "$tol" "D$tol/system/fvSolution" > /dev/null
        (cd "D$tol" && solidDisplacementFoam > log.solidDisplacementFoam 2>&1) || { tail -n 20 "D$tol/log.solidDisplacementFoam"; return 1; }
    done
    if grep -q "still changing" D1e-9/log.solidDisplacementFoam
    then
        echo "FAIL: warned at D 1e-9: $(grep -m1 'still changing' D1e-9/log.solidDisplacementFoam)"; ok=1
    fi
    local estimate truth ratio
    estimate=$(grep -m1 -o 'an estimated [^ ]* from converged' D1e-4/log.solidDisplacementFoam | awk '{ print $3 }')
    [ -n "$estimate" ] || { echo "FAIL: no warning at D 1e-4"; return 1; }
    truth=$(paste <(awk '!/^#/ { print sqrt($2^2 + $3^2 + $4^2) }' D1e-9/postProcessing/contact/0/top.dat) \
                  <(awk '!/^#/ { print sqrt($2^2 + $3^2 + $4^2) }' D1e-4/postProcessing/contact/0/top.dat) \
            | awk '{ d = ($2 - $1)/$1; printf "%.3g\n", d < 0 ? -d : d }')
    ratio=$(awk -v e="$estimate" -v t="$truth" 'BEGIN { printf "%.3g", e/t }')
    echo "D 1e-4: the force $truth from D 1e-9's; the warning's estimate $estimate ($ratio of it)"
    within "$ratio" 0.5 2 || { echo "FAIL: the estimate $estimate is not within a factor 2 of $truth"; ok=1; }
    [ "$ok" = 0 ] && echo "stopped at D 1e-4 with the force $truth from converged: warned, estimate $estimate ($ratio of it); D 1e-9 not warned"
    return $ok
}

# tests/mutateLayer: at least 85% of the C++ layer's mutants killed by the
# layer fixture and six case checks (measured 25 of 27), printed apart
# from the core's (mutants)
check_mutants_layer()
{
    "$top/tests/mutateLayer" -min 85 -dir "$PWD" > log.mutateLayer 2>&1
    local status=$?
    grep -E "SURVIVED|INVALID|DOES NOT BUILD" log.mutateLayer
    tail -n 1 log.mutateLayer
    return $status
}

# The C++ layer on its own (tests/layer/nagataLayerTests.C): the active set,
# the relaxation factor, the solver fields and the condition's implicit and
# explicit schemes driven by updateCoeffs on the one-patch fixture
# tests/cases/layerFixture, each against its closed form
check_layer()
{
    blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; return 1; }
    "$NAGATA_DIR/platforms/$WM_OPTIONS/tests/nagataLayerTests" > log.layer 2>&1
    local status=$?
    grep '^not ok' log.layer
    tail -n 1 log.layer
    [ "$status" = 0 ] && grep -q ' 0 failed$' log.layer
}
