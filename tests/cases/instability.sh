# A run that goes unstable stops with a diagnosis (particle, force, step)
# instead of writing NaNs, and keeps the time directories written before.
shortCase none/suspensionAgglomeration 0.003
setEntry system/controlDict writeInterval 0.001
props=constant/magDEMProperties
# ABM3 with explicit drag is unstable above 0.29 tau_p (tau_p = 1.9e-6 s)
setEntry $props integration/integrator ABM3
setEntry $props integration/timeStep 4e-6
expectFailure log.magFiltFoam magFiltFoam
check "diagnosis names the particle" logHas log.magFiltFoam 'unstable at step [0-9]+ .*particle id [0-9]+'
check "diagnosis names a force model" logHas log.magFiltFoam 'largest force model on it: [a-zA-Z]+'
check "the frames before the failure are written" test -s VTK/particles.vtp.series
check "no NaN written" bash -c 'set -o pipefail; for f in VTK/*.vtp; do for a in points velocity force; do "$VTP_ARRAYS" $f $a; done; done | { ! grep -qi nan; }'
check "remedy: the integrator with exact drag" logHas log.magFiltFoam 'use integrator exponentialVerlet'
check "remedy: the automatic step" logHas log.magFiltFoam 'set it to 0 for the automatic step'
