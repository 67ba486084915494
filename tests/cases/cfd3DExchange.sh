# flowModel cfd3D with moving particles: a short run of the tutorial scene
# (a 40 x 40 x 120 um column, all forces, the beads settle and a cake
# starts). Every coupling step must
# - conserve the momentum exchanged between the phases: the drag on the
#   particles as magDEM applies it, sum_i beta_i (u_i - v_i), equals minus
#   the integrated liquid source, -rho sum_c V_c Kd_c (U_c - Up_c), to 1e-12
#   relative (round-off) without smoothing, and to 1e-9 (the tolerance of
#   the smoothing solve) with smoothing diffusion;
# - keep the continuity error (D5) below 1e-9 (local, per step) and below
#   1e-9 of the flow through a cell;
# - count the filtrate, V = sum v A dt, and lower the liquid surface by V/A.
# The written time holds U, p, phi, fluidFraction, dragCoefficient and
# particleVelocity; a restart from it repeats the next step of the run to
# 1e-6 (the fields are written with 8 digits). Bad entries stop the run
# with errors naming them.
shortCase cfd3D/classicalFiltration 0.0004
cp -r 0.orig 0
setEntry system/controlDict writeInterval 0.0003
foamDictionary -entry functions -remove system/controlDict > /dev/null
cp -r 0 0.initial
cp constant/magDEMProperties props.orig
magFiltFoam > log.magFiltFoam 2>&1
table=postProcessing/cfd3D/0/flow.dat
. "$MAGFILTFOAM_DIR/tests/cases/cfd3DTestFunctions"
check "run ends" logHas log.magFiltFoam '^End'
check "four coupling steps tabulated" test "$(grep -vc '^#' $table)" -eq 4
check "particles move" awk '!/^#/ { f = $13 } END { exit !(f < 0) }' $table
checkBalances $table 1e-12 1e-9
for f in U p phi fluidFraction dragCoefficient particleVelocity; do
    check "field $f written" test -f 0.0003/$f
done
# V(t) = sum of v A dt, A = (40 um)^2, dt = 1e-4 s; z_s = 120 um - V/A
check "filtrate volume is the integral of v A dt" awk '!/^#/ { V += $2 * 1.6e-9 * 1e-4;
    if (V - $3 > 1e-8 * V || $3 - V > 1e-8 * V) bad = 1 } END { exit bad }' $table
check "the liquid surface descends by V / A" awk '!/^#/ { z = 1.2e-4 - $3 / 1.6e-9;
    if (z - $4 > 1e-12 || $4 - z > 1e-12) bad = 1 } END { exit bad }' $table
awk '!/^#/ { printf "no smoothing: t = %s  v = %s m/s  F_p,z = %s N  F_l,z = %s N  imbalance %s  continuity %s %s\n", $1, $2, $13, $14, $15, $16, $17 }' $table

# restart from 0.0003: the step to 0.0004 again
mv postProcessing postProcessing.run
setEntry system/controlDict startFrom latestTime
rm -rf 0.0004
magFiltFoam > log.restart 2>&1
check "restart continues the filtrate" logHas log.restart 'cfd3D: continuing with the liquid surface'
check "restart repeats the step to 1e-6 (velocity, column pressure drop, drag)" awk '
    FNR == 1 { file++ } !/^#/ && $1 == 0.0004 { found++; for (k = 1; k <= 17; k++) row[file, k] = $k }
    END { if (found != 2) exit 1; for (k = 2; k <= 14; k++) { a = row[1, k]; b = row[2, k]; s = (a < 0 ? -a : a) + 1e-30;
          if ((a - b) / s > 1e-6 || (b - a) / s > 1e-6) bad = 1 }; exit bad }' \
    postProcessing.run/cfd3D/0/flow.dat postProcessing/cfd3D/0.0003/flow.dat
setEntry system/controlDict startFrom startTime

# smoothing diffusion over one diameter
rm -rf 0 0.0* postProcessing* VTK && cp -r 0.initial 0
setEntry constant/magDEMProperties cfd3DProps/smoothing diffusion
magFiltFoam > log.smoothing 2>&1
check "run with smoothing ends" logHas log.smoothing '^End'
checkBalances $table 1e-9 1e-9
awk '!/^#/ { printf "smoothing:    t = %s  v = %s m/s  imbalance %s  continuity %s %s\n", $1, $2, $15, $16, $17 }' $table

# bad entries
cp props.orig constant/magDEMProperties
setEntry constant/magDEMProperties cfd3DProps/tortuosity straight
expectFailure log.tortuosity magFiltFoam
check "bad tortuosity named" logHas log.tortuosity \
    "Entry 'tortuosity' of dictionary .*cfd3DProps.* is straight; expected 'cakeAnalysis' or a value in \[1, 100\]"
cp props.orig constant/magDEMProperties
setEntry constant/magDEMProperties cfd3DProps/smoothing gaussian
expectFailure log.smoothingName magFiltFoam
check "valid smoothings listed" logHas log.smoothingName "Valid smoothing names: .*none.*diffusion"
cp props.orig constant/magDEMProperties
foamDictionary -entry cfd3DProps/mediumResistance -remove constant/magDEMProperties > /dev/null
expectFailure log.missing magFiltFoam
check "missing mediumResistance named" logHas log.missing "Missing entry 'mediumResistance' in dictionary .*cfd3DProps"
cp props.orig constant/magDEMProperties
setEntry 0/p boundaryField/filterMedium "{ type zeroGradient; }"
expectFailure log.pType magFiltFoam
check "medium pressure type named" logHas log.pType "patch filterMedium: flowModel cfd3D needs type filterMediumPressure"
