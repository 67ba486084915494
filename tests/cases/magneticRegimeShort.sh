# The magneticRegime tutorial (overdampedImplicit, 150 Pa) on a short
# column for 0.2 s: it runs with steps set by the motion, far longer than
# the explicit step (fewer than 1/100 of 0.2 s over the mobility rule's
# 3.4e-7 s), a deposit forms, and the liquid surface descends by the
# filtrate volume over the area (the column's volume balance, 1e-6).
shortCase ruth1D/magneticRegime 0.2
magFiltFoam > log.magFiltFoam 2>&1 || { tail -n 5 log.magFiltFoam >&2; check "magFiltFoam succeeds" false; }
check "the run ends" logHas log.magFiltFoam '^End'
check "steps set by motion: fewer than 5900" awk '/magDEM: t = / { s = $7 } END { sub(",", "", s); exit !(s > 0 && s < 5900) }' \
    log.magFiltFoam
check "the step control reports its rejected steps" logHas log.magFiltFoam 'steps taken again shorter [0-9]+'
check "a deposit forms" awk '!/^#/ { n = $16 } END { exit !(n > 10) }' postProcessing/cake/0/cake.dat
check "the surface descends by V/A" awk '!/^#/ { if (!s0) { s0 = $4 + $3 / 1.6e-9 } r = ($4 + $3 / 1.6e-9) / s0 - 1 }
    END { exit !(r * r < 1e-12) }' postProcessing/ruth1D/0/filtration.dat
check "the settings of the tables give the overdamped bound as set (0), a valid input" \
    grep -q "^# settings .*integrator overdampedImplicit; timeStep 0;" postProcessing/cake/0/cake.dat
