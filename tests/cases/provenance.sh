# The provenance of a run: the log and the first two lines of every table
# hold the revision of the build and the settings as used (defaults
# included, forceScale auto as its number); the settings line of a table,
# put back as constant/magDEMProperties, gives the same run.
shortCase ruth1D/classicalFiltration 0.0005
cp -r . ../rerun
magFiltFoam > log.magFiltFoam 2>&1
revision=$(sed -n 's/^#define MAGFILTFOAM_REVISION "\(.*\)"$/\1/p' \
    "$MAGFILTFOAM_DIR/build/revision/magFiltFoamRevision.H")
check "the build has a revision" test -n "$revision"
check "the log shows the settings with the revision" \
    logHas log.magFiltFoam "^magDEM settings \(resolved, defaults included\), revision $revision:"
tables=$(find postProcessing -name '*.dat')
check "the run writes tables" test -n "$tables"
for table in $tables; do
    check "$table: the revision first" test "$(sed -n 1p "$table")" = \
        "# magFiltFoam revision $revision"
    check "$table: the settings second" test "$(sed -n 2p "$table" | cut -d' ' -f1-4)" = \
        "# settings flowModel ruth1D;"
done
settings=$(sed -n '2s/^# settings //p' postProcessing/ruth1D/0/filtration.dat)
hasSetting() { [[ " $settings " == *" $1 "* ]]; }
check "forceScale auto resolved to a number" \
    grep -Eq 'contactProps \{ stiffness forceScale; forceScale [0-9.]+e-[0-9]+;' <<< "$settings"
check "the time step in use" grep -Eq 'timeStep [0-9.]+e-[0-9]+;' <<< "$settings"
check "the default loading" hasSetting "loading source;"
check "the integrator" hasSetting "integrator exponentialVerlet;"
check "the seed" hasSetting "seed 1;"
check "the default cake analysis" hasSetting "kozenyConstant 2.5;"

cd ../rerun
printf 'FoamFile { version 2.0; format ascii; class dictionary; object magDEMProperties; }\n%s\n' \
    "$settings" > constant/magDEMProperties
magFiltFoam > log.magFiltFoam 2>&1
check "the settings line gives the same run" \
    cmp postProcessing/ruth1D/0/filtration.dat ../case/postProcessing/ruth1D/0/filtration.dat
check "and the same cake" cmp postProcessing/cake/0/cake.dat ../case/postProcessing/cake/0/cake.dat
