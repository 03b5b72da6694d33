#!/bin/bash
# nagataContact case checks: finite strain with large contact.  Sourced by
# tests/Alltest; each function runs in a fresh folder and prints its
# summary last.

# The rubber indentation tutorial (tutorials/rubberIndentation): the right
# half of a plane-strain Neo-Hookean block (neoHookeanIsochoric) indented
# 30% of its height by a rigid cylinder faceted at 12 degrees, mu = 0.2, in
# 24 increments, against CalculiX NLGEOM with NEO HOOKE on the same mesh,
# penalty and friction, the cylinder faceted at 0.25 degrees (a smooth
# reference; tests/reference/calculix/indentation).
#   - The indentation force |Fy| within 3% of CalculiX's at every increment
#     from the first quarter (0.75 mm) on.  Before it the contact spans one
#     to four faces of the top (0.5 mm each), where the finite-volume and
#     finite-element contact discretisations (face tractions against node
#     springs) differ most: bounded by 10% there.
#   - Nagata closer to CalculiX than the flat facets (largest difference
#     from the first quarter on).
#   - Ft/Fn within 1% of CalculiX's over the last three increments (2.75 to
#     3 mm), where the slip zone covers most of the contact; earlier the
#     tangential resultant changes sign (the outer slip reverses while the
#     middle sticks), so its relative difference is not bounded there.
#     Ft at the end within 2%.
#   - The finite-strain effect: model linearElastic (with the small-strain
#     CalculiX) gives a final force more than 3% (the tolerance) away from
#     the Neo-Hookean one, and the change from small to finite strain
#     agrees with CalculiX's within 3% of the force.
check_rubber_indentation()
{
    cp -r "$top/tutorials/rubberIndentation" . && cd rubberIndentation && ./Allclean > /dev/null 2>&1
    ./Allrun > log.Allrun 2>&1 || { tail -n 20 log.Allrun; return 1; }
    local v
    for v in nagata flat nagata-linear CalculiX CalculiX-linear
    do
        [ -s "run/$v.force" ] || { echo "no run/$v.force"; return 1; }
    done
    local n
    n=$(foamDictionary -entry endTime -value system/controlDict)
    awk -v n="$n" -v itN="$(csv_field results.csv nagata iterations_per_increment)" \
        -v itL="$(csv_field results.csv nagata-linear iterations_per_increment)" '
        function rel(a, b) { return a/b - 1 }
        function absv(x) { return x < 0 ? -x : x }
        { F[FILENAME, FNR] = $2; Fn[FILENAME, FNR] = $3; Ft[FILENAME, FNR] = $4 }
        END {
            N = "run/nagata.force"; L = "run/flat.force"; S = "run/nagata-linear.force"
            C = "run/CalculiX.force"; CL = "run/CalculiX-linear.force"
            for (i = 1; i <= n; i++) {
                d = rel(F[N, i], F[C, i]); df = rel(F[L, i], F[C, i])
                if (i >= n/4) { if (absv(d) > absv(late)) late = d; if (absv(df) > absv(flat)) flat = df }
                else if (absv(d) > absv(early)) early = d
                if (i > n - 3) { r = rel(Ft[N, i]/Fn[N, i], Ft[C, i]/Fn[C, i]); if (absv(r) > absv(ratio)) ratio = r }
            }
            ft = rel(Ft[N, n], Ft[C, n])
            fs = rel(F[N, n], F[S, n])
            effect = F[N, n]/F[S, n] - F[C, n]/F[CL, n]
            printf "rubber indentation 30%%, Nagata 12-degree facets against CalculiX NLGEOM: |Fy| %+.2f%% at most from 0.75 mm on (flat %+.2f%%), %+.2f%% before; final |Fy| %.5g N against %.5g; Ft/Fn over 2.75-3 mm %+.2f%% at most (final %.5f against %.5f), Ft %+.2f%%; Neo-Hookean over linearElastic %+.1f%% (CalculiX %+.1f%%); outer iterations per increment %s (linearElastic %s)\n", \
                100*late, 100*flat, 100*early, F[N, n], F[C, n], 100*ratio, Ft[N, n]/Fn[N, n], Ft[C, n]/Fn[C, n], 100*ft, \
                100*fs, 100*rel(F[C, n], F[CL, n]), itN, itL
            exit !(absv(late) < 0.03 && absv(early) < 0.10 && absv(late) < absv(flat) \
                && absv(ratio) < 0.01 && absv(ft) < 0.02 && absv(fs) > 0.03 && absv(effect)*F[S, n]/F[N, n] < 0.03)
        }' run/nagata.force run/flat.force run/nagata-linear.force run/CalculiX.force run/CalculiX-linear.force
}
