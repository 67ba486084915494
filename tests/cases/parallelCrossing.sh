# Beads crossing processor and periodic faces (doc/theory/parallel.md):
# layers of beads in free flight along x and y (contact only, no gravity,
# no liquid) on 2, 3 and 4 processors, 100 um along x in a 120 um periodic
# box of slabs 30-60 um wide. The reference is the motion itself: every bead
# at x0 + v0 t (by periodic image), each id on exactly one processor, the
# one whose slab holds its centre (up to the migration's lag), and the
# momentum unchanged. The
# start is a serial state that decomposePar hands to every processor: the
# log says that it is split without its (empty) history.
. "$MAGFILTFOAM_DIR/tests/cases/parallelTestFunctions"
states="python3 $MAGFILTFOAM_DIR/tests/cases/parallelStates.py"

copyTutorial none/suspensionAgglomeration case
cd case
cp -r 0.orig 0
setEntry system/controlDict endTime 4e-4
setEntry system/controlDict deltaT 1e-4
setEntry system/controlDict writeInterval 4e-4
setEntry system/controlDict functions '{}'
setEntry system/blockMeshDict vertices \
    "((0 0 0) (120 0 0) (120 40 0) (0 40 0) (0 0 60) (120 0 60) (120 40 60) (0 40 60))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (12 4 6) simpleGrading (1 1 1))"
setEntry constant/magDEMProperties forceModels "(contact)"
setEntry constant/magDEMProperties gravity "(0 0 0)"
setEntry constant/magDEMProperties integration/timeStep 1e-6
setEntry constant/magDEMProperties contactProps/forceScale 1e-9
setEntry constant/magDEMProperties vtkOutput/contactNetwork off
blockMesh > log.blockMesh 2>&1
# 5 layers 10 um apart (d = 5 um: no contact between layers), 6 x 2 beads
# each; a layer moves as one, along +x or -x, and the odd ones along y too
mkdir -p 0/uniform/magDEM
awk 'BEGIN { print "# magDEM particle state: id x y z vx vy vz d wx wy wz (SI units)"
    id = 0
    for (k = 0; k < 5; ++k) for (j = 0; j < 2; ++j) for (i = 0; i < 6; ++i) {
        vx = (k % 2 ? -0.25 : 0.25); vy = (k % 2 ? 0.05 : 0)
        printf "%d %.17g %.17g %.17g %g %g 0 5e-06 0 0 0\n", id++, (i * 20 + 3 + k) * 1e-6,
            (j * 20 + 5) * 1e-6, (k + 1) * 10e-6, vx, vy }
}' > 0/uniform/magDEM/particles.dat
cd ..

runSerial case serial
check "serial: the beads in free flight" \
    $states ballistic case/0/uniform/magDEM/particles.dat serial/0.0004/uniform/magDEM/particles.dat \
    4e-4 120e-6 40e-6 1e-12
for n in 2 3 4; do
    runDecomposed case "np$n" "$n"
    state=0.0004/uniform/magDEM/particles.dat
    check "np $n: the start is split without its history" \
        logHas "np$n/log.magFiltFoam" "not the processors' own"
    check "np $n: each id on one processor" $states merge "np$n" 0.0004 "np$n/merged.dat"
    check "np $n: every bead at x0 + v0 t" \
        $states ballistic case/0/uniform/magDEM/particles.dat "np$n/merged.dat" \
        4e-4 120e-6 40e-6 1e-12
    # a bead migrates at the list build after it crossed: by then it is at
    # most half a skin (0.3 d / 2) and a step (0.25 um) beyond the face
    check "np $n: each processor holds its slab's beads (to half a skin and a step)" \
        $states slabs "np$n" 0.0004 1e-6 $(slabBounds "np$n/log.magFiltFoam")
    check "np $n: momentum unchanged" \
        $states momentum case/0/uniform/magDEM/particles.dat "np$n/merged.dat" 1e-12
done
