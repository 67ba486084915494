# Extremes (doc/extremes.md): the default tutorial's pressure difference
# x100 (6 MPa) and x1/100 (600 Pa) on a short column.
# At 6 MPa the clean-medium velocity is 6 m/s: the 120 um column drains in
# 2e-5 s, a fifth of the tutorial's coupling step (1e-4 s), and the liquid
# surface comes down onto the bed within the first step: the run stops
# naming that cause and the shorter coupling step. With a 1e-5 s step it
# runs, ends when the surface reaches the bed, and the force scale holds the
# beads' impact at 6 m/s (FA4 of doc/theory/forceAudit.md): overlaps below
# 1.5 allowed overlaps. At 600 Pa it runs bounded.
shortCase ruth1D/classicalFiltration 0.0005
props=constant/magDEMProperties
cp $props props.orig

# runBounded <name> <overlap bound>: the run ends, nothing is NaN, overlaps bounded
runBounded() {
    freshRun
    magFiltFoam > log.$1 2>&1 || { tail -n 5 log.$1 >&2; check "$1 runs" false; }
    check "$1: the run ends" logHas log.$1 '^End'
    check "$1: nothing written is NaN" noNaN postProcessing/ruth1D/0/filtration.dat postProcessing/cake/0/cake.dat
    local state="$(latestState)"
    check "$1: the last state is written" test -s "$state"
    check "$1: the state and the filtration table are finite" \
        finiteValues postProcessing/ruth1D/0/filtration.dat "$state"
    check "$1: overlaps below $2 allowed overlaps" boundedOverlap log.$1 "$2"
}

setEntry $props ruth1DProps/pressureDifference 6e6
freshRun
expectFailure log.dp6e6 magFiltFoam
check "6 MPa, coupling step 1e-4 s: the surface on the bed is the cause" logHas log.dp6e6 \
    "Cause: the liquid surface \(z = .* m\) has come down onto the beads: .* above random close packing"
check "6 MPa, coupling step 1e-4 s: the remedy is a shorter coupling step" logHas log.dp6e6 \
    "Remedy: lower the coupling step \(controlDict deltaT\)"

setEntry system/controlDict deltaT 1e-5
setEntry $props ruth1DProps/analysisInterval 1e-5
runBounded dp6e6Step1e-5 1.5
check "6 MPa: the run ends when the surface reaches the bed" logHas log.dp6e6Step1e-5 'The flow model has finished'
check "6 MPa: the impact (FA4) sets the force scale" awk '/^  impact / { i = $3 } /^  cake load / { c = $4 }
    /contact force scale/ { for (k = 1; k < NF; ++k) if ($k == "scale") f = $(k + 1) }
    END { exit !(i > c && (f - i) * (f - i) < 1e-6 * i * i) }' log.dp6e6Step1e-5

cp props.orig $props
setEntry system/controlDict deltaT 1e-4
setEntry $props ruth1DProps/pressureDifference 600
runBounded dp600 5
