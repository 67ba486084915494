# ruth1D with the DEM distributed (doc/theory/parallel.md) on 2, 3 and 4
# processors against the serial run: a 160 x 40 x 80 um column of 12 x 4 x 8
# cells (743 beads) split into slabs along x of 40-80 um, each at least two
# list radii (2 x 16.5 um) wide (the x-periodic faces become processorCyclic
# ones), 4 coupling steps of a settling suspension whose beads overlap the
# slab faces and the periodic ones.
# - the same ids, each on exactly one processor (and in the merged state of
#   reconstructParticles), every position within 1e-14 m (2e-9 d) of the
#   serial run's (the pair forces summed in another order: round-off; 1e-18 m
#   measured);
# - the filtration table (filtrate velocity, cake height, drag on the
#   particles: the load they pass on) as the serial run's to 1e-12;
# - the cake analysis (on the whole scene gathered at its cadence): the rows
#   of its tables as the serial run's, and the porosity field (each
#   processor its cells) reconstructed as the serial one;
# - one VTK series of the whole scene, in the case folder;
# - reconstructParticles merges the processors' beads into one state, from
#   which a serial run continues (without history, as its log says);
# - a restart from the decomposed case at T/2 equals the uninterrupted
#   decomposed run to the last bit (states and table rows);
# - a split that is not slabs along x stops with an error naming
#   system/decomposeParDict.
. "$MAGFILTFOAM_DIR/tests/cases/parallelTestFunctions"
states="python3 $MAGFILTFOAM_DIR/tests/cases/parallelStates.py"
end=0.0004
half=0.0002

copyTutorial ruth1D/classicalFiltration case
cd case
setEntry system/controlDict endTime $end
setEntry system/controlDict writeInterval $half
setEntry system/blockMeshDict vertices \
    "((0 0 0) (160 0 0) (160 40 0) (0 40 0) (0 0 80) (160 0 80) (160 40 80) (0 40 80))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (12 4 8) simpleGrading (1 1 1))"
blockMesh > log.blockMesh 2>&1
cd ..

runSerial case serial
table=postProcessing/ruth1D/0/filtration.dat
for n in 2 3 4; do
    runDecomposed case "np$n" "$n"
    check "np $n: each id on one processor" $states merge "np$n" $end "np$n/merged.dat"
    check "np $n: positions as the serial run's to 1e-14 m" \
        $states compare serial/$end/uniform/magDEM/particles.dat "np$n/merged.dat" \
        160e-6 40e-6 1e-14
    check "np $n: the filtration table as the serial run's to 1e-12" \
        tablesAgree serial/$table "np$n/$table" 1e-12 2 5 9
    check "np $n: one VTK series of the whole scene, in the case folder" \
        test -f "np$n/VTK/particles.vtp.series" -a ! -e "np$n/processor0/VTK"
    check "np $n: the last VTK frame holds every bead" test \
        "$("$VTP_ARRAYS" "np$n/VTK/particles_2.vtp" id | sort -n)" = \
        "$(grep -v '^#' "np$n/merged.dat" | cut -d' ' -f1)"
    check "np $n: tables only in the case folder" test ! -e "np$n/processor0/postProcessing"
    for t in cake porosityProfile depositProfile agglomerateSizes; do
        check "np $n: the rows of $t.dat as the serial run's" \
            diff <(grep -v '^#' serial/postProcessing/cake/0/$t.dat) \
                 <(grep -v '^#' "np$n/postProcessing/cake/0/$t.dat")
    done
done

(cd np2 && reconstructPar -latestTime > log.reconstructPar 2>&1)
check "reconstructed porosity as the serial run's" test \
    "$(sed -n '/^internalField/,/^)/p' np2/$end/porosity)" = \
    "$(sed -n '/^internalField/,/^)/p' serial/$end/porosity)"
# after reconstructPar (which copies processor 0's uniform/)
(cd np2 && reconstructParticles -latestTime > log.reconstructParticles 2>&1)
check "reconstructParticles: the merged state of every processor's beads" \
    diff <(grep -v '^#' np2/$end/uniform/magDEM/particles.dat) <(grep -v '^#' np2/merged.dat)
check "reconstructParticles: no engine state of processor 0 beside it" \
    test ! -e np2/$end/uniform/magDEM/engineState.dat
# a serial run continued from the reconstructed case: every bead, no history
rm -rf continuedSerially
mkdir continuedSerially
cp -r np2/{constant,system,$end} continuedSerially/
(
    cd continuedSerially
    setEntry system/controlDict startFrom latestTime
    setEntry system/controlDict endTime 0.0005
    setEntry system/controlDict writeInterval 0.0001
    magFiltFoam > log.magFiltFoam 2>&1
) || check "a serial run continues from the reconstructed case" false
check "the serial continuation says it has no engine state" \
    logHas continuedSerially/log.magFiltFoam 'engineState.dat" is missing.*reconstructParticles'
# one coupling step later: the same beads, none moved farther than the
# liquid carries it in a step (60 kPa / (eta R_m) = 0.06 m/s: 6 um)
check "the serial continuation advances every bead" \
    $states compare np2/merged.dat continuedSerially/0.0005/uniform/magDEM/particles.dat \
    160e-6 40e-6 1e-5


# restart of the decomposed case from T/2
rm -rf restart
cp -r case restart
decomposeAlongX restart 2
(
    cd restart
    decomposePar > log.decomposePar 2>&1
    setEntry system/controlDict endTime $half
    mpirun --oversubscribe -np 2 magFiltFoam -parallel > log.first 2>&1
    setEntry system/controlDict endTime $end
    setEntry system/controlDict startFrom latestTime
    mpirun --oversubscribe -np 2 magFiltFoam -parallel > log.restart 2>&1
) || check "restart: both halves run" false
check "restart: each processor continues from its own engine state" \
    logHas restart/log.restart "magDEM: continuing exactly from .*processor0/$half/uniform/magDEM"
for r in 0 1; do
    for state in particles.dat engineState.dat; do
        check "restart: processor$r's $state at $end bitwise the uninterrupted run's" \
            cmp {np2,restart}/processor$r/$end/uniform/magDEM/$state
    done
done
check "restart: the filtration rows after T/2 as the uninterrupted run's" diff \
    <(awk -v t=$half '!/^#/ && $1 > t * (1 + 1e-9)' np2/$table) \
    <(grep -v '^#' restart/postProcessing/ruth1D/$half/filtration.dat)

# not slabs along x
rm -rf wrongSplit
cp -r case wrongSplit
sed 's/n (2 1 1)/n (1 2 1)/' restart/system/decomposeParDict > wrongSplit/system/decomposeParDict
(cd wrongSplit && decomposePar > log.decomposePar 2>&1)
expectFailure wrongSplit/log.magFiltFoam bash -c \
    "cd wrongSplit && mpirun --oversubscribe -np 2 magFiltFoam -parallel"
check "a split along y is an error" \
    logHas wrongSplit/log.magFiltFoam 'not split into slabs along x.*processor 0 spans'
check "the error names system/decomposeParDict and the slabs to use" bash -c \
    "grep -q 'in system/decomposeParDict use' wrongSplit/log.magFiltFoam &&
     grep -q 'method simple; coeffs { n (2 1 1); }' wrongSplit/log.magFiltFoam"
