# The magneticHold tutorial at B = 0 and 0.1 T (its Allrun, FIELDS="0 0.1"):
# a cake forms at 0 T; at 0.1 T, above the force-balance B_crit, the field
# holds the beads: no cake forms during filtration, and the descending
# surface stops above the beads it swept onto the medium (C23b) without
# crushing them. B_crit of the force balance against a bisection of its own:
#   rho_s V M(B) 3820 B = (rho_s - rho_l) V g + 3 pi eta d v,  v = dp/(eta R_m)
# with the Langevin M(B) of the case (doc/theory/physics.md S3; sweepSummary.py).
mkdir -p tutorials/ruth1D
cp -r "$MAGFILTFOAM_DIR/tutorials/tools" tutorials/
cp -r "$MAGFILTFOAM_DIR/tutorials/ruth1D/magneticHold" tutorials/ruth1D/
cd tutorials/ruth1D/magneticHold
./Allclean > /dev/null
FIELDS="0 0.1" ./Allrun > log.Allrun 2>&1 || { tail -n 5 log.Allrun >&2; check "Allrun succeeds" false; }
value() { # <B> <column>
    awk -F, -v B="$1" -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) col[$k] = k; next }
        $col["B_T"] == B { print $col[c] }' summary.csv
}
check "a cake forms at 0 T" test "$(value 0 cakeFormsDuringFiltration_fraction)" = 1
check "no cake forms at 0.1 T" test "$(value 0.1 cakeFormsDuringFiltration_fraction)" = 0
# After the batch the surface has stopped on the beads it swept onto the
# medium, and a swept bead come to rest there counts as deposit (C22, C23b):
# at most a few (1 % of the beads), no cake (at 0 T the deposit is the cake).
beads=$(awk '/particles in box/ { print $2; exit }' runs/B_0.1/log.magFiltFoam)
check "at 0.1 T the final deposit is at most the swept beads: $(value 0.1 depositParticles_mean) beads" \
    awk -v n="$(value 0.1 depositParticles_mean)" -v N="$beads" 'BEGIN { exit !(n <= 0.01 * N) }'
check "at 0 T the deposit is a cake of $(value 0 depositParticles_mean) beads" \
    awk -v n="$(value 0 depositParticles_mean)" -v N="$beads" 'BEGIN { exit !(n > 0.5 * N) }'
check "the surface never crushed the swept beads" awk '/largest overlap so far/ { r = $6 } END { exit !(r > 0 && r < 5) }' \
    runs/B_0.1/log.magFiltFoam
Bcrit=$(awk 'BEGIN { pi = atan2(0, -1); mu0 = 1.25663706212e-6; rs = 1400; rl = 1000; d = 5e-6
    V = pi / 6 * d^3; v = 10000 / (1e-3 * 1e9); need = (rs - rl) * V * 9.81 + 3 * pi * 1e-3 * d * v
    lo = 1e-4; hi = 1
    for (k = 0; k < 100; k++) { B = (lo + hi) / 2; x = 3 * 1 * B / (mu0 * rs * 22.6)
        M = 22.6 * ((exp(2 * x) + 1) / (exp(2 * x) - 1) - 1 / x)
        if (rs * V * M * 3820 * B > need) hi = B; else lo = B }
    printf "%.10g", B }')
check "B_crit of the force balance: $(value 0 Bcrit_forceBalance_T) against $Bcrit T (1e-6)" \
    awk -v a="$(value 0 Bcrit_forceBalance_T)" -v b="$Bcrit" 'BEGIN { r = a / b - 1; exit !(r * r < 1e-12) }'
