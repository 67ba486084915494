# The 1D-vs-3D comparison tooling on a short column (40 x 40 x 120 um, 1 ms):
# six runs (ruth1D with the source's and with the consistent loading, and
# cfd3D, at B = 0 and 0.1 T) from the same initial state, comparison.csv
# with the documented header, one row per model and field with finite means
# (one seed: no interval) and nan for ruth1D's hydraulic tortuosity, and the
# plots.
mkdir -p tutorials/comparison
cp -r "$MAGFILTFOAM_DIR/tutorials/tools" tutorials/
copyTutorial comparison/flow1Dvs3D tutorials/comparison/flow1Dvs3D
cd tutorials/comparison/flow1Dvs3D
setEntry system/controlDict endTime 1e-3
setEntry system/controlDict writeInterval 1e-3
setEntry system/blockMeshDict vertices \
    "((0 0 0) (40 0 0) (40 40 0) (0 40 0) (0 0 120) (40 0 120) (40 40 120) (0 40 120))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (4 4 12) simpleGrading (1 1 1))"
check "Allrun succeeds (see log.Allrun)" bash -c './Allrun > log.Allrun 2>&1'
check "same initial state in every run" logHas log.runs 'every run starts from the particles of'
check "comparison header" test "$(head -n1 comparison.csv | cut -d, -f1-9)" = \
    "model,B_T,seeds,stopped,cakeHeight_m_mean,cakeHeight_m_ci95,filtrateVelocity_m_per_s_mean,filtrateVelocity_m_per_s_ci95,porosity_mean"
check "one row per model and field" test "$(tail -n +2 comparison.csv | cut -d, -f1,2 | tr '\n' ' ')" = \
    "ruth1D,0 ruth1D,0.1 ruth1Dconsistent,0 ruth1Dconsistent,0.1 cfd3D,0 cfd3D,0.1 "
# column <name>: its number in comparison.csv
column() { head -n1 comparison.csv | tr , '\n' | grep -nx "$1" | cut -d: -f1; }
# a cake at the medium after 1 ms: h_c > 0, eps in (0, 1), tau >= 1, r_c > 0,
# v below the clean-medium 0.06 m/s, a wall time; one seed, so no interval
finite() {
    awk -F, -v h="$(column cakeHeight_m_mean)" -v v="$(column filtrateVelocity_m_per_s_mean)" \
        -v e="$(column porosity_mean)" -v t="$(column tortuosityPath_mean)" \
        -v r="$(column specificResistance_per_m2_mean)" -v w="$(column wallTime_s_mean)" \
        'NR > 1 && !($h > 0 && $v > 0 && $v < 0.06 && $e > 0 && $e < 1 && $t >= 1 && $r > 0 && $w > 0) { bad = 1 } END { exit bad }' comparison.csv
}
check "finite cake, velocity and wall time in every row" finite
check "one seed, none stopped, no interval" awk -F, -v c="$(column porosity_ci95)" \
    'NR > 1 && !($3 == 1 && $4 == 0 && $c == "nan") { bad = 1 } END { exit bad }' comparison.csv
tauHydraulic=$(column tortuosityHydraulic_mean)
check "ruth1D: no hydraulic tortuosity (nan)" awk -F, -v c="$tauHydraulic" \
    '$1 ~ /^ruth1D/ && $c != "nan" { bad = 1 } END { exit bad }' comparison.csv
check "cfd3D: hydraulic tortuosity >= 1" awk -F, -v c="$tauHydraulic" \
    '$1 == "cfd3D" && !($c >= 1) { bad = 1 } END { exit bad }' comparison.csv
for model in ruth1D ruth1Dconsistent; do
    loading=$( [ $model = ruth1D ] && echo source || echo consistent )
    check "$model runs the $loading loading" \
        logHas runs/$model/B_0/postProcessing/ruth1D/0/filtration.dat "^# loading $loading\$"
done
check "differences.csv: each 1D model against cfd3D, per field, one seed" \
    test "$(tail -n +2 differences.csv | cut -d, -f1-4 | tr '\n' ' ')" = \
    "ruth1D,cfd3D,0,1 ruth1D,cfd3D,0.1,1 ruth1Dconsistent,cfd3D,0,1 ruth1Dconsistent,cfd3D,0.1,1 "
for plot in history_B_0 history_B_0.1 wallTime; do
    check "$plot.png written" test -s $plot.png
done

# The wall-time split: the stages of each model, cumulated (never
# decreasing), the total their sum, and the summary at the end of the log
checkTiming() { # <model> <field> <header>
    local flowModel=${1%consistent}
    local table=runs/$1/$2/postProcessing/$flowModel/0/timing.dat
    check "$1 $2: timing stages" test "$(grep '^#' $table | tail -n1)" = "$3"
    check "$1 $2: timing cumulated, total the sum of the stages" awk '!/^#/ {
        s = 0; for (k = 2; k < NF; k++) { s += $k; if ($k < last[k]) bad = 1; last[k] = $k }
        if (s - $NF > 1e-6 * $NF || $NF - s > 1e-6 * $NF) bad = 1; rows++ }
        END { exit bad || rows != 10 }' $table
    check "$1 $2: split in the log" logHas runs/$1/$2/log.magFiltFoam "^Wall time of the coupling steps \($flowModel\): DEM "
}
checkTiming ruth1D B_0 "# time_s DEM_s flowModel_s total_s"
checkTiming ruth1Dconsistent B_0.1 "# time_s DEM_s flowModel_s total_s"
checkTiming cfd3D B_0.1 "# time_s DEM_s mapping_s solve_s analysis_s total_s"
