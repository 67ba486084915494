# tutorials/tools/tradeStudy on a knob with a closed-form effect: the step h
# of exponentialVerlet on a bead settling from rest under gravity and Stokes
# drag (flow none). The kicks are exact for a constant force, the drift takes
# the half-step velocity, so after t >> tau_p = rho_s d^2 / (18 eta) the bead
# lags the exact trajectory by v_t (tau_p - h / (2 sinh(h / (2 tau_p)))):
# the table's position error of h against the reference step h_ref is
# ((TS1) of doc/tradeoffs.md)
#     v_t |h_ref / (2 sinh(h_ref / (2 tau_p))) - h / (2 sinh(h / (2 tau_p)))|
# (1e-3), and the cost follows the steps: the particle-steps of a run are
# endTime / h. A value the solver refuses is a row naming the diagnosis.
copyTutorial none/suspensionAgglomeration base
cd base
setEntry system/controlDict endTime 1e-4
setEntry system/controlDict deltaT 1e-5
setEntry system/controlDict writeInterval 1e-4
setEntry system/blockMeshDict vertices \
    "((0 0 0) (40 0 0) (40 40 0) (0 40 0) (0 0 120) (40 0 120) (40 40 120) (0 40 120))"
setEntry system/blockMeshDict blocks "(hex (0 1 2 3 4 5 6 7) (4 4 12) simpleGrading (1 1 1))"
props=constant/magDEMProperties
setEntry $props forceModels "(gravity drag)"
setEntry $props magneticField/B 0
setEntry $props magneticField/gradB 0
setEntry $props integration/integrator exponentialVerlet
echo "2e-5 2e-5 6e-5 5e-6" > bead.dat
setEntry $props particles "{ insertion file; file bead.dat; }"
cd ..

STUDY_RUNS=study "$MAGFILTFOAM_DIR/tutorials/tools/tradeStudy" base integration/timeStep 1e-8 1e-6 2.5e-6 5e-6 refused=-1 \
    > log.tradeStudy 2>&1 || { tail -n 5 log.tradeStudy >&2; check "tradeStudy runs" false; }
check "the table is written" test -s study/table.md
for h in 1e-6 2.5e-6 5e-6; do
    check "h = $h: the position error is the closed form" awk -v h=$h -F '|' '
        function lag(step, tau) { x = step / (2 * tau); return step / (2 * (exp(x) - exp(-x)) / 2) }
        $2 ~ "^ " h " $" {
            tau = 1400 * 25e-12 / (18 * 1e-3); vt = 400 * 9.81 * 25e-12 / (18 * 1e-3)
            expected = vt * (lag(1e-8, tau) - lag(h, tau)); if (expected < 0) expected = -expected
            found = 1; e = $8 + 0; exit !((e - expected) ^ 2 < (1e-3 * expected) ^ 2)
        }
        END { if (!found) exit 1 }' study/table.md
    check "h = $h: endTime / h DEM steps" logHas study/$h/seed_1/log.magFiltFoam \
        "^magDEM: t = 0.0001 s, steps $(awk -v h=$h 'BEGIN { printf "%d", 1e-4 / h + 0.5 }'),"
done
check "a run that stops is a row with its diagnosis" \
    grep -qE '^\| refused \| 0 \|.*seeds 1: .*timeStep.*-1' study/table.md
check "the reference has no error" awk -F '|' '$2 ~ /\(reference\)/ { e = $8 + 0; exit !(e == 0) }' study/table.md

# a reference that stops ends the study with its diagnosis; a value that
# cannot name its run is refused before any run
! STUDY_RUNS=refusedReference "$MAGFILTFOAM_DIR/tutorials/tools/tradeStudy" base integration/timeStep -1 1e-6 \
    > log.refusedReference 2>&1
check "a reference that stops ends the study" logHas log.refusedReference "the reference integration/timeStep = -1, seed 1 stopped: .*expected a value in"
check "no other run after it" test ! -e refusedReference/1e-6
! STUDY_RUNS=unnamed "$MAGFILTFOAM_DIR/tutorials/tools/tradeStudy" base forceModels "(gravity drag)" "(drag)" \
    > log.unnamed 2>&1
check "a value with spaces needs a name" logHas log.unnamed "the run of '\(gravity drag\)' needs a name"
