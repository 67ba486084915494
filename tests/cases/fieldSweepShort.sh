# The field-sweep tooling on a short column and two flux densities: one
# summary row per B with the documented header, and the plots.
mkdir -p tutorials/ruth1D tutorials/tools
cp -r "$MAGFILTFOAM_DIR/tutorials/tools/." tutorials/tools/
cp -r "$MAGFILTFOAM_DIR/tutorials/ruth1D/fieldSweep" tutorials/ruth1D/
(cd tutorials/ruth1D && shortCase ruth1D/classicalFiltration 0.05 && rm -rf constant/polyMesh log.* && cd .. && rm -rf classicalFiltration && mv case classicalFiltration)
cd tutorials/ruth1D/fieldSweep
./Allclean
FIELDS="0 0.1" ./Allrun > log.Allrun 2>&1
check "summary header" test "$(head -n1 summary.csv | cut -d, -f1-8)" = \
    "B_T,cakeHeight_m,porosity,tortuosity,specificResistance_per_m2,E_S,meanAgglomerateSize,cakeOnset_s"
check "one row per B" test "$(tail -n +2 summary.csv | cut -d, -f1 | tr '\n' ' ')" = "0 0.1 "
check "a cake at both fields" awk -F, 'NR > 1 && !($2 > 0) { bad = 1 } END { exit bad }' summary.csv
check "no field: E_S infinite" awk -F, 'NR == 2 { exit !($6 == "inf") }' summary.csv
for plot in cakeHeight cakeVsField filtrationCurves phaseDiagram; do
    check "$plot.png written" test -s $plot.png
done
