# The field-sweep tooling on a short column and two flux densities: an
# ensemble of two seeds per B (runs/B_<T>/seed_<k>/ with particles/seed k),
# one summary row per B with the documented columns, and the plots; the cake
# values at a given time (--time); then one
# run with the base case's seed (runs/B_<T>/) of a column twice as wide: four
# times the cells, the beads and the filter area.
mkdir -p tutorials/ruth1D tutorials/tools
cp -r "$MAGFILTFOAM_DIR/tutorials/tools/." tutorials/tools/
cp -r "$MAGFILTFOAM_DIR/tutorials/ruth1D/fieldSweep" tutorials/ruth1D/
(cd tutorials/ruth1D && shortCase ruth1D/classicalFiltration 0.05 && rm -rf constant/polyMesh log.* && cd .. && rm -rf classicalFiltration && mv case classicalFiltration)
cd tutorials/ruth1D/fieldSweep
./Allclean
SEEDS=2 FIELDS="0 0.1" ./Allrun > log.Allrun 2>&1

# csvColumn <name> [csv]: the column's values, blank-separated
csvColumn() {
    awk -F, -v name="$1" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == name) c = k; next }
        c { printf "%s ", $c }' "${2:-summary.csv}"
}
# everyRow <python condition on r, the row's values by column name> [csv]
everyRow() {
    python3 -c 'import csv, sys
settings = {"revision", "integrator", "loading", "forceScale_N", "timeStep_s", "gapStepFraction",
            "seedList"}
rows = [{k: v if k in settings else float(v) for k, v in row.items()}
        for row in csv.DictReader(open(sys.argv[2]))]
sys.exit(not rows or not all(eval(sys.argv[1], {"r": r}) for r in rows))' "$1" "${2:-summary.csv}"
}
initial() { echo "runs/B_$1/seed_$2/0/uniform/magDEM/particles.dat"; }
particleCount() { sed -nE 's/^magDEM: ([0-9]+) particles in box.*/\1/p' "$1/log.magFiltFoam"; }
cellCount() { sed -nE 's/^ *nCells: ([0-9]+).*/\1/p' "$1/log.blockMesh"; }

check "summary header" test "$(head -n1 summary.csv | cut -d, -f1-6)" = \
    "B_T,seeds,cakeHeight_m_mean,cakeHeight_m_ci95,porosity_mean,porosity_ci95"
check "one row per B" test "$(csvColumn B_T)" = "0 0.1 "
check "two seeds per B" test "$(csvColumn seeds)" = "2 2 "
check "seed_2 runs with particles/seed 2" test \
    "$(foamDictionary -entry particles/seed -value runs/B_0.1/seed_2/constant/magDEMProperties)" = 2
check "the seeds start from different particles" bash -c "! cmp -s $(initial 0 1) $(initial 0 2)"
check "one seed starts from the same particles at both fields" cmp -s "$(initial 0 1)" "$(initial 0.1 1)"
check "the provenance of the runs in every row" everyRow \
    'r["loading"] == "source" and r["seedList"] == "1 2" and float(r["forceScale_N"]) > 0'
check "a cake at both fields" everyRow 'r["cakeHeight_m_mean"] > 0'
check "a finite porosity interval" everyRow '0 <= r["porosity_ci95"] < 1'
check "no field: E_S infinite, no interval" test "$(csvColumn E_S_mean | cut -d' ' -f1) $(csvColumn E_S_ci95 | cut -d' ' -f1)" = "inf nan"
check "cake fraction inside its Wilson interval" everyRow \
    '0 <= r["cakeFormsDuringFiltration_low95"] <= r["cakeFormsDuringFiltration_fraction"] <= r["cakeFormsDuringFiltration_high95"] <= 1'
for plot in cakeHeight cakeVsField filtrationCurves phaseDiagram; do
    check "$plot.png written" test -s $plot.png
done

# --time: the cake values of the analysis nearest that time, over the seeds
t0=$(awk '!/^#/ && ++n == 3 { print $1 }' runs/B_0/seed_1/postProcessing/cake/0/cake.dat)
python3 ../../tools/sweepSummary.py runs early.csv --time "$t0" > log.earlySummary 2>&1
heightAt() { awk -v t="$t0" '!/^#/ && $1 == t { print $2 }' "runs/B_0/seed_$1/postProcessing/cake/0/cake.dat"; }
check "--time $t0: h_c the seeds' mean at that analysis" awk \
    -v m="$(csvColumn cakeHeight_m_mean early.csv | cut -d' ' -f1)" -v a="$(heightAt 1)" -v b="$(heightAt 2)" \
    'BEGIN { d = m - (a + b) / 2; exit !(a != "" && b != "" && d * d <= 1e-14 * m * m) }'

SWEEP_RUNS=wide WIDTH=2 SWEEP_SET=integration/timeStepFactor=0.4 \
    ../../tools/runFieldSweep ../classicalFiltration 38.2 0 > log.wide 2>&1
check "the wide run succeeds (see log.wide)" test -f wide/B_0/case.foam
python3 ../../tools/sweepSummary.py wide wide.csv > log.wideSummary 2>&1
check "wide column: four times the cells" test "$(cellCount wide/B_0)" = "$(( 4 * $(cellCount runs/B_0/seed_1) ))"
check "wide column: four times the beads (to rounding)" awk -v w="$(particleCount wide/B_0)" \
    -v n="$(particleCount runs/B_0/seed_1)" 'BEGIN { d = w - 4 * n; exit !(d * d <= 9) }'
check "wide column: four times the filter area" awk -v w="$(csvColumn filterArea_m2 wide.csv)" \
    -v a="$(csvColumn filterArea_m2 | cut -d' ' -f1)" 'BEGIN { r = w / (4 * a) - 1; exit !(r * r < 1e-12) }'
check "wide column: one seed, no interval" test "$(csvColumn seeds wide.csv)$(csvColumn porosity_ci95 wide.csv)" = "1 nan "
# E_S with the source's M and with M_eff = 0.39 M (cakeAnalysis.md (C18)):
# E_S_dipole = E_S / 0.39^2 on every row at 0.1 T, infinite at 0 T
cake() { echo "runs/B_$1/seed_1/postProcessing/cake/0/cake.dat"; }
check "E_S_dipole = E_S / 0.39^2 at 0.1 T" awk '!/^#/ { r = $18 * 0.39 * 0.39 / $8 - 1; n++
    if (!(r * r < 1e-12)) bad = 1 } END { exit bad || !n }' "$(cake 0.1)"
check "E_S_dipole infinite without field" awk '!/^#/ { n++; if ($18 != "inf") bad = 1 } END { exit bad || !n }' "$(cake 0)"
