# flowModel cfd3D with the DEM distributed (doc/theory/parallel.md) against
# the serial run:
# - the Ruth limit of cfd3DRuthLimit (a frozen bed of 4 layers, R_m = 1e8)
#   on 2 slabs along x (the x-periodic faces become processorCyclic; the
#   beads of the slab faces are owned on one side, ghosts on the other),
#   with and without smoothing: the steady superficial velocity and the
#   hydraulic tortuosity equal the serial ones to 1e-8, the exchange
#   balances hold (the drag the particles feel is the source the liquid
#   loses, summed over the processors);
# - moving beads (the tutorial in a 160 x 40 x 80 um column of 12 x 4 x 8
#   cells, 743 beads, 5 coupling steps, inner pressure solves converged,
#   relTol 0) on 2, 3 and 4 processors (slabs of 80, 53 and 40 um, at least
#   two list radii of 16.5 um): each id on one processor, positions within
#   1e-13 m of the serial run's (1.1e-15 m measured: round-off of the pair
#   sums and of the split linear solves),
#   the velocity and the drag on the particles as the serial run's to 1e-9
#   (equal to the 10 digits of the table measured), the balances to 1e-12.
. "$MAGFILTFOAM_DIR/tests/cases/cfd3DTestFunctions"
. "$MAGFILTFOAM_DIR/tests/cases/parallelTestFunctions"
states="python3 $MAGFILTFOAM_DIR/tests/cases/parallelStates.py"
flow=postProcessing/cfd3D/0/flow.dat

# lastRowsAgree <serial flow.dat> <parallel flow.dat> <column> <relative tolerance>
lastRowsAgree() {
    paste <(grep -v '^#' "$1" | tail -n 1) <(grep -v '^#' "$2" | tail -n 1) |
        awk -v c="$3" -v tol="$4" '{ n = NF / 2; a = $c; b = $(c + n)
            r = (a - b) / (a != 0 ? a : 1); if (r < 0) r = -r; print "column", c, a, b, r; exit !(r <= tol) }'
}

for smoothing in none diffusion; do
    bedCase "bed_$smoothing" 4 12 120 4 1e8 1.3 "$smoothing"
    dir="bed_${smoothing}_np2"
    rm -rf "$dir.setup"
    mkdir "$dir.setup"
    cp -r "bed_$smoothing"/{0,constant,system,bed.dat} "$dir.setup"/
    rm -rf "$dir.setup"/0/uniform
    runDecomposed "$dir.setup" "$dir" 2
    check "$dir: the table is written once, in the case folder" \
        test -s "$dir/$flow" -a ! -e "$dir/processor0/postProcessing"
    check "$dir: steady superficial velocity as the serial run's to 1e-8" \
        lastRowsAgree "bed_$smoothing/$flow" "$dir/$flow" 2 1e-8
    check "$dir: steady hydraulic tortuosity as the serial run's to 1e-8" \
        lastRowsAgree "bed_$smoothing/$flow" "$dir/$flow" 11 1e-8
    checkBalances "$dir/$flow" 1e-12 1e-9
done

# moving beads: the tutorial's first 5 coupling steps
rm -rf beads
cp -r base beads
(
    cd beads
    cp -r 0.orig 0
    setEntry system/controlDict endTime 5e-4
    setEntry system/controlDict writeInterval 5e-4
    setEntry system/fvSolution solvers/p/relTol 0
    setEntry system/blockMeshDict vertices \
        "((0 0 0) (160 0 0) (160 40 0) (0 40 0) (0 0 80) (160 0 80) (160 40 80) (0 40 80))"
    setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (12 4 8) simpleGrading (1 1 1))"
    blockMesh > log.blockMesh 2>&1
)
runSerial beads beads_serial
end=$(cd beads_serial && foamListTimes -latestTime)
for n in 2 3 4; do
    runDecomposed beads "beads_np$n" "$n"
    check "beads np $n: each id on one processor" $states merge "beads_np$n" "$end" "beads_np$n/merged.dat"
    check "beads np $n: positions as the serial run's to 1e-13 m" \
        $states compare "beads_serial/$end/uniform/magDEM/particles.dat" "beads_np$n/merged.dat" \
        160e-6 40e-6 1e-13
    check "beads np $n: velocity and drag on the particles as the serial run's to 1e-9" \
        tablesAgree "beads_serial/$flow" "beads_np$n/$flow" 1e-9 2 13
    checkBalances "beads_np$n/$flow" 1e-12 1e-9
done
