# forceModels auto (doc/theory/forceAudit.md, FA1-FA3) on the default
# tutorial's scene: the models it keeps are those whose force at contact in
# the explicit run's force audit reaches 1 % of the largest of drag,
# gravity-buoyancy and magnetic gradient force (for these laws the largest
# force over the gap range is the one at contact); the resolved list is the
# one of the tables' settings, and a run with that list gives the same
# table. Bad entries stop with an error naming the entry.
shortCase ruth1D/classicalFiltration 0.001
props=constant/magDEMProperties
cp $props props.orig

magFiltFoam > log.explicit 2>&1 || { tail -n 5 log.explicit >&2; check "explicit run succeeds" false; }
# the models the explicit audit says matter (forceModels names)
expected=$(awk '
    /^Force audit:/ { audit = 1; next }
    audit && NF == 0 { audit = 0 }
    audit && $(NF-3) ~ /^(yes|no)$/ { force[$1] = $(NF-2); ++rows }
    END {
        if (rows < 7) exit 1
        ref = force["gravityBuoyancy"]
        if (force["drag"] > ref) ref = force["drag"]
        if (force["magneticGradient"] > ref) ref = force["magneticGradient"]
        list = "gravity drag"
        if (force["magneticGradient"] >= 0.01 * ref) list = list " magneticGradient"
        n = split("vanDerWaals doubleLayer dipole", laws, " ")
        for (k = 1; k <= n; ++k) if (force[laws[k]] >= 0.01 * ref) list = list " " laws[k]
        print "(" list " contact)"
    }' log.explicit) || check "the explicit run's force audit is in its log" false

# each run from the initial particles (not the state the last one wrote at 0)
freshStart() { rm -rf 0/uniform 0.001 postProcessing; }
freshStart
setEntry $props forceModels auto
magFiltFoam > log.auto 2>&1 || { tail -n 5 log.auto >&2; check "auto run succeeds" false; }
check "the log states the threshold and the reference" \
    logHas log.auto "forceModels auto: a model is kept when its largest force over the gap range reaches 0.01"
check "each droppable model with its ratio and decision" \
    logHas log.auto "^  doubleLayer .* dropped \(ratio < 0.01\)"
check "drag, gravity and contact are never dropped" logHas log.auto "^  gravity .* kept \(never dropped\)"
resolved=$(sed -n 's/^forceModels auto resolved: //p' log.auto)
check "auto keeps what the explicit audit needs: $expected, got $resolved" test "$resolved" = "$expected"
settingsHold() { grep '^# settings' "$2" | grep -qF "$1"; }
check "the tables' settings hold the resolved list" \
    settingsHold "forceModels $(echo "$resolved" | sed 's/(/( /; s/)/ )/');" postProcessing/ruth1D/0/filtration.dat
mv postProcessing postProcessing.auto

cp props.orig $props
setEntry $props forceModels "$resolved"
freshStart
magFiltFoam > log.resolved 2>&1 || { tail -n 5 log.resolved >&2; check "resolved run succeeds" false; }
check "the resolved list gives the same run" \
    cmp postProcessing/ruth1D/0/filtration.dat postProcessing.auto/ruth1D/0/filtration.dat

cp props.orig $props
setEntry $props forceModels automatic
expectFailure log.badWord magFiltFoam
check "a word that is not auto is refused" \
    logHas log.badWord "Entry 'forceModels' of dictionary .*magDEMProperties.? is 'automatic'; expected auto or a list"

cp props.orig $props
setEntry $props forceModels auto
setEntry $props forceModelsAutoThreshold 2
expectFailure log.badThreshold magFiltFoam
check "the threshold's range" \
    logHas log.badThreshold "Entry 'forceModelsAutoThreshold' of dictionary .*magDEMProperties.? is 2; expected a value in \[0, 1\]"

cp props.orig $props
setEntry $props forceModelsAutoThreshold 0.05
expectFailure log.thresholdWithList magFiltFoam
check "a threshold beside a list is refused" \
    logHas log.thresholdWithList "Entry 'forceModelsAutoThreshold' of dictionary .* is read only with forceModels auto"

# In parallel (the DEM distributed over slabs along x) every processor takes
# the serial run's decision, on the diameters of all the beads (a spread, so
# that each processor's smallest and largest differ from the scene's).
cd ..
. "$MAGFILTFOAM_DIR/tests/cases/parallelTestFunctions"
copyTutorial ruth1D/classicalFiltration wide
cd wide
setEntry system/controlDict endTime 1e-4
setEntry system/controlDict writeInterval 1e-4
setEntry system/blockMeshDict vertices \
    "((0 0 0) (160 0 0) (160 40 0) (0 40 0) (0 0 80) (160 0 80) (160 40 80) (0 40 80))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (12 4 8) simpleGrading (1 1 1))"
setEntry constant/magDEMProperties forceModels auto
setEntry constant/magDEMProperties particles/diameterSpread 0.1
blockMesh > log.blockMesh 2>&1
cd ..
runSerial wide wideSerial
runDecomposed wide wideNp2 2
decision() { sed -n '/^forceModels auto:/,/^forceModels auto resolved:/p' "$1"; }
check "the serial run prints its decision" test -n "$(decision wideSerial/log.magFiltFoam)"
check "2 processors take the serial run's decision, row by row" \
    test "$(decision wideNp2/log.magFiltFoam)" = "$(decision wideSerial/log.magFiltFoam)"
