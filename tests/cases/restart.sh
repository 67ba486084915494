# A run restarted from a written time continues from its state exactly:
# 0 -> T equals 0 -> T/2 plus startFrom latestTime -> T to the last bit (the
# particle and engine states at T the same bytes, the flow model's table
# rows after T/2 the same), for every flow model and for overdampedImplicit.

# exactRestart <name> <T/2> <T> [table]: the case in ./case run 0 -> T in
# <name>.whole and in two runs in <name>.halves; table: the flow model's
# table under postProcessing/<model>/<startTime>/, as <model> <file>
exactRestart() {
    local name=$1 half=$2 end=$3 model=${4:-} file=${5:-}
    cp -r case "$name.whole"
    cp -r case "$name.halves"
    (cd "$name.whole" && setEntry system/controlDict writeInterval "$half" &&
        magFiltFoam > log.run 2>&1) || check "$name: the whole run succeeds" false
    (cd "$name.halves" && setEntry system/controlDict writeInterval "$half" &&
        setEntry system/controlDict endTime "$half" && magFiltFoam > log.first 2>&1 &&
        setEntry system/controlDict endTime "$end" &&
        setEntry system/controlDict startFrom latestTime && magFiltFoam > log.restart 2>&1) ||
        check "$name: the first half and the restart succeed" false
    check "$name: the restart reads the engine state" \
        logHas "$name.halves/log.restart" "magDEM: continuing exactly from .*$half/uniform/magDEM"
    for state in particles.dat engineState.dat; do
        check "$name: $state at $end bitwise" \
            cmp "$name".{whole,halves}/"$end/uniform/magDEM/$state"
    done
    [ -n "$model" ] || return 0
    local tables=postProcessing/$model
    check "$name: $file rows after $half as the uninterrupted run's" diff \
        <(awk -v t="$half" '!/^#/ && $1 > t * (1 + 1e-9)' "$name.whole/$tables/0/$file") \
        <(grep -v '^#' "$name.halves/$tables/$half/$file")
}

shortCase none/suspensionAgglomeration 0.002
cd ..
exactRestart none 0.001 0.002
halves=none.halves
check "series keeps the frames before the restart" \
    bash -c "grep -c '\"time\"' $halves/VTK/particles.vtp.series | grep -qx 3"
check "same particle ids" bash -c "diff <(cut -d' ' -f1 $halves/0.001/uniform/magDEM/particles.dat \
    | sort -n) <(cut -d' ' -f1 $halves/0.002/uniform/magDEM/particles.dat | sort -n)"
# the DEM clock goes on from the written time: the last report is the end time
check "the DEM clock continues from the written time" \
    bash -c "grep '^magDEM: t = ' $halves/log.restart | tail -n 1 | grep -q '^magDEM: t = 0.002 s'"
rm -rf case

shortCase ruth1D/classicalFiltration 0.0014
cd ..
exactRestart ruth1D 0.0007 0.0014 ruth1D filtration.dat
rm -rf case

# loading consistent: the drag of each layer's porosity of the last analysis
shortCase ruth1D/classicalFiltration 0.0006
setEntry constant/magDEMProperties ruth1DProps/loading consistent
setEntry constant/magDEMProperties ruth1DProps/analysisInterval 2e-4
cd ..
exactRestart ruth1DConsistent 0.0003 0.0006 ruth1D filtration.dat
rm -rf case

# the cake analysis every 5 steps: the restart at 12 steps continues its cadence
shortCase ruth1D/magneticRegime 0.024
cd ..
exactRestart overdampedImplicit 0.012 0.024 ruth1D filtration.dat
rm -rf case

shortCase cfd3D/classicalFiltration 0.0006
cp -r 0.orig 0
setEntry system/controlDict writePrecision 17 # OpenFOAM's fields with all digits
cd ..
exactRestart cfd3D 0.0003 0.0006 cfd3D flow.dat

# a state of an older version (no engine state) continues, saying so
rm ruth1D.halves/0.0007/uniform/magDEM/engineState.dat
(cd ruth1D.halves && rm -rf 0.0014 && magFiltFoam > log.legacy 2>&1) ||
    check "a state without engine state continues" false
check "the log says the run continues without the history" \
    logHas ruth1D.halves/log.legacy 'engineState.dat"? is missing .*not the uninterrupted run'
