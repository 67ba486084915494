# A decomposed run (mpirun, 2 processors) equals the serial run to the last
# bit: every processor holds all the particles and advances them alike
# (doc/ARCHITECTURE.md, "Parallel runs"). The mesh is split across x, so that
# the x-periodic faces become processorCyclic faces.
shortCase ruth1D/classicalFiltration 0.0005
setEntry system/controlDict writeInterval 0.00025
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
cd ..
cp -r case parallel
(cd case && magFiltFoam > log.magFiltFoam 2>&1)
cd parallel
decomposePar > log.decomposePar 2>&1
mpirun --oversubscribe -np 2 magFiltFoam -parallel > log.magFiltFoam 2>&1
reconstructPar -latestTime > log.reconstructPar 2>&1

state=0.0005/uniform/magDEM/particles.dat
check "the periodic x axis is seen in the decomposed mesh" \
    logHas log.magFiltFoam 'periodic x 1, y 1'
check "processors hold the same particles" cmp processor0/$state processor1/$state
check "particles equal the serial run's" cmp processor0/$state ../case/$state
check "cake table equals the serial run's" \
    cmp postProcessing/cake/0/cake.dat ../case/postProcessing/cake/0/cake.dat
check "reconstructed porosity equals the serial run's" test \
    "$(sed -n '/^internalField/,/^)/p' 0.0005/porosity)" = \
    "$(sed -n '/^internalField/,/^)/p' ../case/0.0005/porosity)"
check "one VTK series, in the case folder" \
    test -f VTK/particles.vtp.series -a ! -e processor0/VTK -a ! -e processor1/VTK
check "filtration and timing tables only in the case folder" \
    test -s postProcessing/ruth1D/0/filtration.dat -a ! -e processor0/postProcessing
check "filtration table equals the serial run's" \
    cmp postProcessing/ruth1D/0/filtration.dat ../case/postProcessing/ruth1D/0/filtration.dat
