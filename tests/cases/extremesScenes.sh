# Extremes (doc/extremes.md) read by the solver, each on the default
# tutorial's short column: one and two beads, zero gravity, every force off,
# and a c_v = 0.5 packing from a file that fills the column. Each runs with
# every value finite and the overlaps bounded, or stops with a message
# naming the cause and the remedy.
shortCase ruth1D/classicalFiltration 0.0005
props=constant/magDEMProperties
cp $props props.orig
tables="postProcessing/ruth1D/0/filtration.dat postProcessing/cake/0/cake.dat"

runScene() { # <name>: run, the run ends, nothing is NaN, overlaps bounded
    freshRun
    magFiltFoam > log.$1 2>&1 || { tail -n 5 log.$1 >&2; check "$1 runs" false; }
    check "$1: the run ends" logHas log.$1 '^End'
    check "$1: nothing written is NaN" noNaN $tables
    local state="$(latestState)"
    check "$1: the last state is written" test -s "$state"
    check "$1: the state and the filtration table are finite" \
        finiteValues postProcessing/ruth1D/0/filtration.dat "$state"
    check "$1: overlaps below 5 allowed overlaps" boundedOverlap log.$1 5
}

for n in 1 2; do
    cp props.orig $props
    foamDictionary -entry particles/solidFraction -remove $props > /dev/null
    setEntry $props particles/count $n
    runScene count$n
    check "N = $n: $n particles" logHas log.count$n "^magDEM: $n particles in box"
done

cp props.orig $props
setEntry $props gravity "(0 0 0)"
runScene zeroGravity

# every force off: nothing sets the force scale or the step; with both set
# the beads keep their (zero) velocities
cp props.orig $props
setEntry $props forceModels "()"
freshRun
expectFailure log.allOffAuto magFiltFoam
check "all forces off names the cause and both remedies" logHas log.allOffAuto \
    "every force model is off, so nothing sets the contact force scale .* set contactProps/forceScale \[N\] > 0 and integration/timeStep \[s\] > 0"
setEntry $props contactProps/forceScale 1e-9
setEntry $props integration/timeStep 1e-6
runScene allOff

# a simple cubic packing at c_v = 0.5 (8 x 8 beads of 5 um a layer, layers
# pi d / 3 apart) filling the column to 115 um: the liquid surface meets
# the bed at once, and the run ends there
cp props.orig $props
awk 'BEGIN { d = 5e-6; dz = 3.14159265358979 * d / 3
    for (k = 0; k < 22; ++k) for (i = 0; i < 8; ++i) for (j = 0; j < 8; ++j)
        printf "%.10e %.10e %.10e %.10e\n", (i + 0.5) * d, (j + 0.5) * d, d / 2 + k * dz, d }' > packing.dat
setEntry $props particles "{ insertion file; file packing.dat; }"
runScene fullColumn
check "full column: 1408 particles" logHas log.fullColumn "^magDEM: 1408 particles in box"
check "full column: the run ends when the surface reaches the bed" logHas log.fullColumn 'The flow model has finished'
