# The magneticRegime study (its Allrun) on a 120 um column at B = 0 and
# 0.2 T, two seeds, both loadings: summary.csv has the documented columns, a
# row per loading and B with two seeds each, and the plots are written. At
# 0.2 T, above the force-balance B_crit (0.106 T at 150 Pa), no cake of the
# suspension forms: the beads the insertion put on the medium stay there
# (van der Waals), the chains hanging from them reach the liquid surface and
# end the run within a tenth of the filtration time at 0 T, with less than a
# tenth of its filtrate. (The flag "cake forms during filtration" is set by
# those first beads: the force balance leaves out adhesion and chaining,
# tutorials/ruth1D/magneticRegime/README.md.)
mkdir -p tutorials/ruth1D
cp -r "$MAGFILTFOAM_DIR/tutorials/tools" tutorials/
cp -r "$MAGFILTFOAM_DIR/tutorials/ruth1D/magneticRegime" tutorials/ruth1D/
cd tutorials/ruth1D/magneticRegime
./Allclean > /dev/null
setEntry system/blockMeshDict vertices \
    "((0 0 0) (40 0 0) (40 40 0) (0 40 0) (0 0 120) (40 0 120) (40 40 120) (0 40 120))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (4 4 12) simpleGrading (1 1 1))"
FIELDS="0 0.2" SEEDS=2 JOBS=2 ./Allrun > log.Allrun 2>&1 \
    || { tail -n 5 log.Allrun >&2; check "Allrun succeeds" false; }
header=$(head -n 1 summary.csv)
for column in loading B_T seeds porosity_mean porosity_ci95 bulkPorosity_mean tortuosity_mean \
    geometricTortuosity_mean specificResistance_per_m2_mean cakeHeight_m_mean \
    filtrateVolume_m3_mean cakeFormsDuringFiltration_fraction Bcrit_simulation_T \
    Bcrit_forceBalance_T; do
    check "summary.csv has the column $column" grep -Eq "(^|,)$column(,|$)" <<< "$header"
done
value() { # <loading> <B> <column>
    awk -F, -v l="$1" -v B="$2" -v c="$3" 'NR == 1 { for (k = 1; k <= NF; k++) col[$k] = k; next }
        $col["loading"] == l && $col["B_T"] == B { print $col[c] }' summary.csv
}
check "four rows" test "$(($(wc -l < summary.csv) - 1))" = 4
for loading in source consistent; do
    check "$loading: two seeds per B" test "$(value $loading 0 seeds)$(value $loading 0.2 seeds)" = 22
    check "$loading: a cake forms at 0 T" test "$(value $loading 0 cakeFormsDuringFiltration_fraction)" = 1
    for quantity in filtrationTime_s_mean filtrateVolume_m3_mean; do
        check "$loading: $quantity at 0.2 T below a tenth of that at 0 T" \
            awk -v a="$(value $loading 0.2 $quantity)" -v b="$(value $loading 0 $quantity)" \
                'BEGIN { exit !(a < 0.1 * b) }'
    done
    check "$loading: B_crit of the force balance is 0.106 T" \
        awk -v b="$(value $loading 0 Bcrit_forceBalance_T)" 'BEGIN { exit !(b > 0.105 && b < 0.107) }'
done
for plot in cakeVsField cakeHeight filtrateVolume phaseDiagram; do
    check "$plot.png written" test -s "$plot.png"
done
