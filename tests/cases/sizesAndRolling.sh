# A lognormal size distribution and the rolling resistance in a coupled run:
# the log shows the inserted beads' measured sizes (doc/models/polydispersity.md)
# and both in the settings echo; with rotation on the rolling resistance runs
# to the end (doc/models/rollingResistance.md).
shortCase none/suspensionAgglomeration 0.00002
props=constant/magDEMProperties
cp $props props.orig

foamDictionary -entry particles/diameter -remove $props > /dev/null
setEntry $props particles/distribution "{ type lognormal; median 5e-6; geometricSd 1.1; truncation 2; }"
magFiltFoam > log.lognormal 2>&1
check "the lognormal run ends" logHas log.lognormal "^End"
check "the log shows the measured sizes" logHas log.lognormal \
    "^Particle sizes \(number distribution, m\): [0-9]+ beads, smallest 4\.[0-9e-]+, d10 .*, Sauter d32 5\.[0-9e-]+"
check "the settings echo shows the distribution" logHas log.lognormal \
    "^ +type +lognormal;"

cp props.orig $props
setEntry $props contactProps/rotation on
setEntry $props contactProps/rollingResistance "{ model constantTorque; coefficient 0.1; }"
magFiltFoam > log.rolling 2>&1
check "the run with rolling resistance ends" logHas log.rolling "^End"
check "the settings echo shows the rolling resistance" logHas log.rolling "model +constantTorque;"
