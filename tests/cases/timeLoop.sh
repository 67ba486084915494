# magFiltFoam reads controlDict, the mesh and magDEMProperties, runs its
# time loop to endTime, writes the time directories and reports ExecutionTime.
copyTutorial none/suspensionAgglomeration case
cd case
setEntry system/controlDict endTime 0.003
setEntry system/controlDict writeInterval 0.001
setEntry system/blockMeshDict "blocks" "(hex (0 1 2 3 4 5 6 7) (2 2 6) simpleGrading (1 1 1))"
blockMesh > log.blockMesh 2>&1
magFiltFoam > log.magFiltFoam 2>&1
for t in 0.001 0.002 0.003; do
    check "time directory $t written" test -d "$t"
done
check "log reports ExecutionTime" logHas log.magFiltFoam '^ExecutionTime = '
check "log ends with End" logHas log.magFiltFoam '^End$'
check "flow model reported" logHas log.magFiltFoam 'Selecting flowModel none'
