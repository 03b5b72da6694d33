#!/bin/bash
# nagataContact case checks: the condition under finiteStrainDisplacementFoam
# (total Lagrangian, Neo-Hookean).  Sourced by tests/Alltest; each function
# runs in a fresh copy of its case and prints its summary last.

# A Neo-Hookean block squeezed 20% between two rigid plates, frictionless
# (tests/cases/compressedBlock): plane-strain uniaxial compression, whose
# state is homogeneous.  From the stretches read off D (lambda_y across the
# block, lambda_x along it): the free side's sigma_xx = 0, the plates' force
# P_yy W0 t0 (P the first Piola-Kirchhoff stress of
# P = mu (F - F^-T) + lambda ln J F^-T, W0 t0 the undeformed face area),
# and the penetration P_yy/(k lambda_x): the penalty pressure acts on the
# deformed area, lambda_x W0 t0 (Nanson); without that factor the
# penetration would be 9.3% larger.  Then, with mu = 0.3, the lower plate
# dragged 3 mm under the block held by its symmetry plane: sliding, Ft/Fn = mu.
check_compressed_block()
{
    blockMesh > log.blockMesh 2>&1 || return 1
    finiteStrainDisplacementFoam > log.frictionless 2>&1 || { tail -n 20 log.frictionless; return 1; }
    local fn pen
    fn=$(tail -n 1 postProcessing/contact/0/bottom.dat | awk '{ print $3 }')
    pen=$(tail -n 1 postProcessing/contact/0/bottom.dat | awk '{ print $12 }')
    awk -v fn="$fn" -v pen="$pen" '/^internalField/ { on = 1; next }
        on && /^\(/ && NF == 3 { gsub(/[()]/, ""); dx[n + 0] = $1; dy[n + 0] = $2; n++ }
        on && /^\)/ { exit }
        END {
            # cells i + 10 j, 10 x 10 of 0.5 mm: the centres of the first
            # and last columns and rows are 4.5 mm apart
            lx = 1 + (dx[9] - dx[0])/4.5e-3; ly = 1 + (dy[90] - dy[0])/4.5e-3
            E = 2e8; nu = 0.3; mu = E/(2*(1 + nu)); la = E*nu/((1 + nu)*(1 - 2*nu))
            J = lx*ly
            sxx = (mu*(lx*lx - 1) + la*log(J))/J
            Pyy = -(mu*(ly*ly - 1) + la*log(J))/ly
            k = 10*(2*mu + la)/0.5e-3
            F = Pyy*5e-3*1e-3; p = Pyy/(k*lx)
            printf "20%% compression (lambda_y %.5f, lambda_x %.5f): sigma_xx/P_yy %.1e, Fn %.6f N against %.6f (%.1e), penetration %.6e m against P_yy/(k lambda_x) %.6e (%.1e); ", \
                ly, lx, sxx/Pyy, fn, F, (fn - F)/F, pen, p, (pen - p)/p
            bad = (sxx/Pyy > 1e-6 || sxx/Pyy < -1e-6) || ((fn - F)/F > 4e-7 || (fn - F)/F < -4e-7) \
               || ((pen - p)/p > 3e-6 || (pen - p)/p < -3e-6) || ly > 0.81 || ly < 0.79
            exit bad
        }' 10/D || return 1
    mkdir friction && cp -r 0 constant system friction/ && cd friction || return 1
    foamDictionary -entry boundaryField.bottom.frictionCoeff -set 0.3 0/D > /dev/null
    foamDictionary -entry endTime -set 16 system/controlDict > /dev/null
    finiteStrainDisplacementFoam > log.friction 2>&1 || { tail -n 20 log.friction; return 1; }
    awk '/^[0-9]/ && $1 >= 14 { r = sqrt($8^2 + $9^2 + $10^2)/sqrt($5^2 + $6^2 + $7^2); d = r - 0.3; if (d < 0) d = -d; if (d > worst) worst = d; last = r }
        END { printf "dragged 1.5 to 3 mm with mu 0.3: Ft/Fn %.6f (within %.1e of mu)\n", last, worst; exit !(worst < 5e-8) }' \
        postProcessing/contact/0/bottom.dat
}

# The paper's 5.2 half-tube slide at finite strain: the contactor Neo-Hookean
# (neoHookeanIsochoric, CalculiX's NEO HOOKE with the same E and nu) under
# finiteStrainDisplacementFoam, against CalculiX with NLGEOM on the same
# contactor mesh and penalty (tests/reference/calculix/halfTube -nlgeom,
# 384 facets), each also linear.  The finite-strain change of the mean
# normal force (NLGEOM over linear) must agree between the two codes to
# 0.15% of the force, and be there (above 0.2%); |Ft|/|Fn| within 1% of
# CalculiX's.  The mean force itself differs by the same amount as in the
# linear runs (CalculiX's coarse node-to-surface contact is stiff, the
# penalty soft, and its 384 facets add: halfTubeConvergence,
# halfTubeCalculix), reported and bounded by 5%.
check_half_tube_finite_strain()
{
    cp -r "$top/tutorials/halfTubeSliding" . && cd halfTubeSliding && ./Allclean > /dev/null 2>&1
    ./Allrun -only 580-nagata > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    mkdir nh && cp -r run/580-nagata/0 run/580-nagata/constant run/580-nagata/system nh/ && cd nh || return 1
    foamDictionary -entry model -add neoHookeanIsochoric constant/mechanicalProperties > /dev/null
    foamDictionary -entry application -set finiteStrainDisplacementFoam system/controlDict > /dev/null
    finiteStrainDisplacementFoam > log.finiteStrainDisplacementFoam 2>&1 \
        || { tail -n 20 log.finiteStrainDisplacementFoam; return 1; }
    awk '!/^#/ && $1 >= 11 - 1e-9 { n++; f += sqrt($5^2 + $6^2 + $7^2); r += sqrt($8^2 + $9^2 + $10^2)/sqrt($5^2 + $6^2 + $7^2) }
        END { printf "%.8g %.8g\n", f/n, r/n }' postProcessing/contact/0/bottom.dat > ../nh.figures
    local iterations
    iterations=$(awk '/Solving for Dx/ { c++ } /^ExecutionTime/ { t++ } END { printf "%.1f", c/t }' log.finiteStrainDisplacementFoam)
    cd .. || return 1
    local mode
    for mode in linear nlgeom
    do
        "$top/tests/reference/calculix/halfTube" $([ $mode = nlgeom ] && echo -nlgeom) -dir "$PWD/ccx-$mode" \
            > log.ccx-$mode 2>&1 || { tail -n 20 log.ccx-$mode; return 1; }
    done
    awk -v fl="$(csv_field results.csv 580-nagata mean_Fn)" -v it="$iterations" \
        -v itl="$(csv_field results.csv 580-nagata iterations_per_increment)" '
        FILENAME == "nh.figures" { fn = $1; rn = $2; next }
        FNR == 1 { file++ }
        { f[file] = $3; r[file] = $7 }
        END {
            io = fn/fl - 1; ic = f[2]/f[1] - 1
            printf "Neo-Hookean over linear: ours %+.3f%% (Fn %.5g, %.5g), CalculiX NLGEOM %+.3f%% (%.5g, %.5g); Fn against CalculiX %+.2f%% (linear %+.2f%%); |Ft|/|Fn| %.5g against %.5g (%+.2f%%); outer iterations per increment %s (linear %s)\n", \
                100*io, fn, fl, 100*ic, f[2], f[1], 100*(fn/f[2] - 1), 100*(fl/f[1] - 1), rn, r[2], 100*(rn/r[2] - 1), it, itl
            exit !((io - ic)^2 < 0.0015^2 && io > 0.002 && (rn/r[2] - 1)^2 < 0.01^2 && (fn/f[2] - 1)^2 < 0.05^2)
        }' nh.figures ccx-linear/summary ccx-nlgeom/summary
}

# The squeezed and dragged Neo-Hookean block (compressedBlock, mu 0.3) on
# 2 ranks (METIS) and restarted at t = 12 (halfway through the drag): the
# force history and D at the end equal the serial uninterrupted run's, to
# 1e-7 on 2 ranks (each run stops its outer iterations at a D residual of
# 1e-8, reached by different paths) and to 1e-9 restarted (D is written to
# 10 digits).  The restart needs the solver's written traction gradients
# and its explicit stress part started as the outer iteration leaves it.
check_compressed_block_parallel()
{
    foamDictionary -entry boundaryField.bottom.frictionCoeff -set 0.3 0/D > /dev/null
    foamDictionary -entry endTime -set 16 system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 4 system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || return 1
    local d
    for d in 1 2
    do
        mkdir np$d && cp -r 0 constant system np$d/
        nagata_solve np$d $d || return 1
    done
    mkdir restart && cp -r 0 constant system restart/
    foamDictionary -entry endTime -set 12 restart/system/controlDict > /dev/null
    nagata_solve restart || return 1
    foamDictionary -entry endTime -set 16 restart/system/controlDict > /dev/null
    foamDictionary -entry startFrom -set latestTime restart/system/controlDict > /dev/null
    nagata_solve restart || return 1
    local f2 D2 fr Dr
    f2=$(paste -d' ' <(force_columns np1/postProcessing/contact/0/bottom.dat) \
        <(force_columns np2/postProcessing/contact/0/bottom.dat) | max_rel_diff)
    D2=$(paste -d' ' <(field_values np1/16/D) <(field_values np2/16/D) | max_rel_diff)
    fr=$(paste -d' ' <(tail -n 4 np1/postProcessing/contact/0/bottom.dat | force_columns /dev/stdin) \
        <(force_columns restart/postProcessing/contact/12/bottom.dat) | max_rel_diff)
    Dr=$(paste -d' ' <(field_values np1/16/D) <(field_values restart/16/D) | max_rel_diff)
    echo "Neo-Hookean block, squeezed and dragged (mu 0.3): 2 ranks (METIS) against serial: forces $f2, D $D2; restarted at t = 12: forces $fr, D $Dr (relative)"
    within "$f2" 0 1e-7 && within "$D2" 0 1e-7 && within "$fr" 0 1e-9 && within "$Dr" 0 1e-9
}
