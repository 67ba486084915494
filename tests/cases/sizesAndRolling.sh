# A lognormal size distribution, a tabulated one from a file, and the
# rolling resistance in a coupled run:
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
foamDictionary -entry particles/diameter -remove $props > /dev/null
printf '# d [m]  F\n4e-6 0\n5e-6 0.5\n6e-6 1\n' > constant/sizes.dat
setEntry $props particles/distribution "{ type tabulated; file \"constant/sizes.dat\"; }"
rm -rf 0 0.0* VTK postProcessing # a fresh start: the particles inserted, not continued
magFiltFoam > log.tabulated 2>&1
check "the tabulated run from a file (relative to the case) ends" logHas log.tabulated "^End"
check "its sizes lie within the table" logHas log.tabulated \
    "^Particle sizes \(number distribution, m\): [0-9]+ beads, smallest 4\.[0-9e-]+, .*, largest 5\.[0-9e-]+, "

cp props.orig $props
setEntry $props contactProps/rotation on
setEntry $props contactProps/rollingResistance "{ model constantTorque; coefficient 0.1; }"
rm -rf 0 0.0* VTK postProcessing
magFiltFoam > log.rolling 2>&1
check "the run with rolling resistance ends" logHas log.rolling "^End"
check "the settings echo shows the rolling resistance" logHas log.rolling "model +constantTorque;"
