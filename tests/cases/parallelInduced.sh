# Induced dipoles (doc/models/inducedDipoles.md) with the DEM distributed
# over 2 processors against the serial run: the ruth1D column of
# parallel.sh (743 beads in 160 x 40 x 80 um, slabs of 80 um) at B = 0.05 T
# with magnetisation/dipoles induced, 4 coupling steps of 1e-4 s (about
# 2450 DEM steps: the slow cadence solves every 100). The ghosts' moments are
# their owners', so the beads move as in the serial run: the same ids, each
# on one processor, every position within 1e-14 m (the solves' sums run in
# another order: round-off; 6e-19 m measured).
. "$MAGFILTFOAM_DIR/tests/cases/parallelTestFunctions"
states="python3 $MAGFILTFOAM_DIR/tests/cases/parallelStates.py"
end=0.0004

copyTutorial ruth1D/classicalFiltration case
cd case
setEntry system/controlDict endTime $end
setEntry system/controlDict writeInterval $end
setEntry system/blockMeshDict vertices \
    "((0 0 0) (160 0 0) (160 40 0) (0 40 0) (0 0 80) (160 0 80) (160 40 80) (0 40 80))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (12 4 8) simpleGrading (1 1 1))"
setEntry constant/magDEMProperties magneticField/B 0.05
setEntry constant/magDEMProperties magneticField/gradB 1.91
setEntry constant/magDEMProperties magnetisation/dipoles induced
blockMesh > log.blockMesh 2>&1
cd ..

runSerial case serial
check "serial: the induced dipoles are on" logHas serial/log.magFiltFoam "dipoles +induced"
runDecomposed case np2 2
check "np 2: each id on one processor" $states merge np2 $end np2/merged.dat
check "np 2: positions as the serial run's to 1e-14 m" \
    $states compare serial/$end/uniform/magDEM/particles.dat np2/merged.dat 160e-6 40e-6 1e-14
