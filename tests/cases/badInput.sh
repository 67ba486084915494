# Bad input stops with an error that names the dictionary, the entry and
# the expected value.
shortCase none/suspensionAgglomeration 0.001
props=constant/magDEMProperties
cp $props props.orig

setEntry $props forceModels "(gravity magnetForce)"
expectFailure log.unknownModel magFiltFoam
check "unknown model named" logHas log.unknownModel "Unknown forceModels 'magnetForce'"
check "valid models listed" logHas log.unknownModel "Valid forceModels names: .*vanDerWaals"

cp props.orig $props
setEntry $props integration/integrator leapfrog
expectFailure log.unknownIntegrator magFiltFoam
check "valid integrators listed" logHas log.unknownIntegrator "Valid integrator names: .*ABM3.*exponentialVerlet"

cp props.orig $props
setEntry $props contactProps/muStatic -1
expectFailure log.range magFiltFoam
check "range error names entry and range" logHas log.range "Entry 'muStatic' of dictionary .*magDEMProperties.*contactProps.? is -1; expected a value in \[0, 10\]"

cp props.orig $props
setEntry $props contactProps/rotation on
setEntry $props integration/integrator ABM3
expectFailure log.rotation magFiltFoam
check "rotation with ABM3 names both entries" logHas log.rotation "Entry 'rotation' of dictionary .*contactProps is on, but entry 'integrator' of .*integration is ABM3"

cp props.orig $props
setEntry $props contactProps/rotation on
setEntry $props integration/integrator overdampedImplicit
expectFailure log.rotationOverdamped magFiltFoam
check "rotation with overdampedImplicit names both entries" logHas log.rotationOverdamped \
    "Entry 'rotation' of dictionary .*contactProps is on, but entry 'integrator' of .*integration is overdampedImplicit"

cp props.orig $props
setEntry $props contactProps/rollingResistance "{ model constantTorque; coefficient 0.1; }"
expectFailure log.rollingNoRotation magFiltFoam
check "rolling resistance without rotation names both entries" logHas log.rollingNoRotation \
    "Entry 'model' of dictionary .*rollingResistance.? is constantTorque, but entry 'rotation' of .*contactProps.? is off"

cp props.orig $props
setEntry $props contactProps/rotation on
setEntry $props contactProps/rollingResistance "{ model constantTorque; coefficient 2; }"
expectFailure log.rollingRange magFiltFoam
check "rolling resistance coefficient range error" logHas log.rollingRange \
    "Entry 'coefficient' of dictionary .*rollingResistance.? is 2; expected a value in \[1e-06, 1\]"

cp props.orig $props
setEntry $props integration/integrator overdampedImplicit
setEntry $props forceModels "(gravity contact)"
expectFailure log.overdampedNoDrag magFiltFoam
check "overdampedImplicit without drag is refused with the remedy" logHas log.overdampedNoDrag \
    "integrator overdampedImplicit moves beads by their drag, but the drag model is off; add drag"

cp props.orig $props
setEntry $props vtkOutput "{ contactNetwork maybe; }"
expectFailure log.contactNetwork magFiltFoam
check "contactNetwork names the entry and the value" logHas log.contactNetwork \
    "Unknown contactNetwork 'maybe' in dictionary .*vtkOutput"
check "contactNetwork lists the valid values" logHas log.contactNetwork "Valid contactNetwork names: .*on.*off"

cp props.orig $props
setEntry $props integration/gapStepFraction 0
expectFailure log.gapStep magFiltFoam
check "gapStepFraction range error" logHas log.gapStep "Entry 'gapStepFraction' of dictionary .*integration.? is 0; expected a value in \[0.001, 10\]"

cp props.orig $props
setEntry $props integration/threads 0
expectFailure log.threads magFiltFoam
check "threads range error" logHas log.threads "Entry 'threads' of dictionary .*integration.? is 0; expected a value in \[1, "

cp props.orig $props
setEntry $props neighbourSearch/cutoffDiameters 1
expectFailure log.cutoff magFiltFoam
check "a cut-off of one diameter with gap forces is refused" logHas log.cutoff \
    "Entry 'cutoffDiameters' of dictionary .*neighbourSearch is 1; with a pair force acting across a gap \\(vanDerWaals doubleLayer dipole\\) on it must exceed 1"
setEntry $props forceModels "(gravity drag contact)"
magFiltFoam > log.cutoffContactOnly 2>&1
check "a cut-off of one diameter with contact alone runs" logHas log.cutoffContactOnly '^End'
rm -rf 0/uniform 0.0* VTK postProcessing # the next cases start from the dictionary

cp props.orig $props
setEntry $props material/viscosty 1e-3
expectFailure log.misspelt magFiltFoam
check "a misspelt entry is named with the closest valid one" logHas log.misspelt \
    "Unknown entry 'viscosty' in dictionary .*material.? \(did you mean 'viscosity'\?\)"
check "the valid entries are listed" logHas log.misspelt "Valid entries: .*solidDensity.*liquidDensity.*viscosity"
cp props.orig $props
setEntry $props magneticFeild "{ B 0.05; }"
expectFailure log.misspeltDict magFiltFoam
check "a misspelt sub-dictionary is named" logHas log.misspeltDict \
    "Unknown entry 'magneticFeild' in dictionary .*magDEMProperties.? \(did you mean 'magneticField'\?\)"

cp props.orig $props
setEntry $props flowModel turbulent
expectFailure log.flowModel magFiltFoam
check "unknown flow model lists valid ones" logHas log.flowModel "Unknown flowModel type turbulent"

# Out-of-range and malformed values: each names the dictionary, the entry,
# the value and what is expected.
rangeCase() { # <entry> <value> <expected range as in the message>
    cp props.orig $props
    setEntry $props "$1" "$2"
    expectFailure "log.range.${1##*/}" magFiltFoam
    check "$1 = $2 refused with its range" logHas "log.range.${1##*/}" \
        "Entry '${1##*/}' of dictionary .*magDEMProperties.*${1%/*}.? is $2; expected a value in \[$3\]"
}
rangeCase particles/solidFraction 0.5 "1e-09, 0.38"
rangeCase particles/diameterSpread 1.5 "0, 0.99"
rangeCase contactProps/forceScale -1 "1e-30, 1e\+300"
rangeCase contactProps/allowedOverlapFraction 0 "1e-06, 0.5"
rangeCase neighbourSearch/skinDiameters -1 "0, 5"
rangeCase integration/timeStep -1 "0, 1"
rangeCase integration/slowInterval 0 "1, 1000000"
rangeCase material/viscosity 0 "1e-07, 1000"

cp props.orig $props
setEntry $props magneticField/direction "(0 0 0)"
expectFailure log.direction magFiltFoam
check "a zero field direction is refused" logHas log.direction \
    "Entry 'direction' of dictionary .*magneticField.? must be a non-zero vector"
cp props.orig $props
setEntry $props magnetisation/law foo
expectFailure log.law magFiltFoam
check "an unknown magnetisation law is named" logHas log.law "Unknown law 'foo' in dictionary .*magnetisation"
check "the valid laws are listed" logHas log.law "Valid law names: .*langevin.*tabulated"
cp props.orig $props
setEntry $props magnetisation/dipoles mutual
expectFailure log.dipoles magFiltFoam
check "an unknown dipole model is named" logHas log.dipoles "Unknown dipoles 'mutual' in dictionary .*magnetisation"
check "the dipole models are listed" logHas log.dipoles "Valid dipoles names: .*fixed.*induced"
rangeCase magnetisation/maxIterations 0 "1, 100000"
rangeCase magnetisation/tolerance 1 "1e-15, 0.1"
cp props.orig $props
setEntry $props contactProps/forceScale big
expectFailure log.notANumber magFiltFoam
check "a word for a number names the entry and the line" logHas log.notANumber \
    "expected scalar value, found on line [0-9]+: word 'big'"

cp props.orig $props
setEntry $props particles/diameterSpread 0.1
setEntry $props particles/distribution "{ type lognormal; median 5e-6; geometricSd 1.3; }"
expectFailure log.distributionAndSpread magFiltFoam
check "a distribution beside diameterSpread names both" logHas log.distributionAndSpread \
    "Entries 'distribution' and 'diameterSpread' of dictionary .*particles.? are both given"

cp props.orig $props
foamDictionary -entry particles/diameter -remove $props > /dev/null
setEntry $props particles/distribution "{ type tabulated; table ((3e-6 0) (4e-6 0.6) (5e-6 0.5) (6e-6 1)); }"
expectFailure log.distributionTable magFiltFoam
check "a non-monotone size table names the point and the value" logHas log.distributionTable \
    "entry 'table \(F of point 3\)' is 0.5; expected at least the previous point's 0.6"

cp props.orig $props
foamDictionary -entry particles/diameter -remove $props > /dev/null
expectFailure log.missing magFiltFoam
check "missing entry named" logHas log.missing "Missing entry 'diameter' in dictionary .*particles"

cp props.orig $props
setEntry $props flowModel ruth1D
setEntry $props ruth1DProps "{ pressureDifference 60000; mediumResistance 1e9; loading stokes; }"
expectFailure log.loading magFiltFoam
check "unknown ruth1D loading named with its dictionary" logHas log.loading "Unknown loading 'stokes' in dictionary .*ruth1DProps"
check "valid loadings listed" logHas log.loading "Valid loading names: .*source.*consistent"
setEntry $props ruth1DProps "{ pressureDifference 60000; mediumResistance 1e9; loading consistent; dragLaw ergun; }"
expectFailure log.dragLaw magFiltFoam
check "unknown ruth1D drag law named with its dictionary" logHas log.dragLaw "Unknown dragLaw 'ergun' in dictionary .*ruth1DProps"
check "valid drag laws listed" logHas log.dragLaw "Valid dragLaw names: .*kozenyCarmanStokes.*diFelice.*beetstra"
# The cake analysis settings of a flow model (cakeAnalysisProps)
cd ..
mkdir ruth && cd ruth
shortCase ruth1D/classicalFiltration 0.0002
props=constant/magDEMProperties
cp $props props.orig
for entry in "voxelDiameters 2 0.05, 1" "bulkMarginDiameters -1 0, 10" \
    "fluidVoxelPorosity 1 0.05, 0.95" "depositSpeedFraction 0 1e-06, 1" \
    "contactTolerance 0.6 0, 0.5" "resistanceLayerDiameters 0 0.05, 10"; do
    set -- $entry
    cp props.orig $props
    setEntry $props cakeAnalysisProps/$1 $2
    expectFailure log.$1 magFiltFoam
    check "$1 range error names dictionary, entry, value and range" logHas log.$1 \
        "Entry '$1' of dictionary .*magDEMProperties.*cakeAnalysisProps.? is $2; expected a value in \[$3 $4\]"
done
cp props.orig $props
setEntry $props cakeAnalysisProps/resistanceTortuosity hydraulic
expectFailure log.resistanceTortuosity magFiltFoam
check "unknown resistanceTortuosity lists the rules" logHas log.resistanceTortuosity \
    "Unknown resistanceTortuosity 'hydraulic' in dictionary .*cakeAnalysisProps"
check "valid resistanceTortuosity names listed" logHas log.resistanceTortuosity \
    "Valid resistanceTortuosity names: .*pathRule.*geometric"
cp props.orig $props
setEntry $props cakeAnalysisProps/cakeThreshold 0.75
expectFailure log.cakeThreshold magFiltFoam
check "cakeThreshold refused with the reason" logHas log.cakeThreshold \
    "Entry 'cakeThreshold' of dictionary .*cakeAnalysisProps.? is no longer used"

# Particle files (particles/insertion file): a malformed row, a bead outside
# the box, two beads overlapping beyond the allowed overlap; each error names
# the file and the line.
cd ..
mkdir files && cd files
shortCase none/suspensionAgglomeration 0.0001
props=constant/magDEMProperties
setEntry $props particles "{ insertion file; file \"beads.dat\"; }"
fileCase() { # <name> <second row> <expected message>
    printf '# x y z d\n1e-5 1e-5 1e-5 5e-6\n%s\n' "$2" > beads.dat
    expectFailure "log.$1" magFiltFoam
    check "particle file, $1: error names the file, the line and the cause" logHas "log.$1" "$3"
}
fileCase nan "nan 2e-5 1e-5 5e-6" "beads.dat:3: 'nan 2e-5 1e-5 5e-6': expected four finite numbers"
fileCase extraColumn "2e-5 2e-5 1e-5 5e-6 1" "beads.dat:3: .*and nothing else"
fileCase outside "2e-5 2e-5 2e-4 5e-6" "beads.dat:3: centre .* lies outside the box"
fileCase overlap "1.4e-5 1e-5 1e-5 5e-6" "beads.dat:2: overlaps .*beads.dat:3 by .* more than the allowed"
fileCase zeroDiameter "2e-5 2e-5 1e-5 0" "beads.dat:3: '2e-5 2e-5 1e-5 0': expected four finite numbers .*diameter > 0"
fileCase infinite "2e-5 inf 1e-5 5e-6" "beads.dat:3: '2e-5 inf 1e-5 5e-6': expected four finite numbers"
fileCase text "abc 2e-5 1e-5 5e-6" "beads.dat:3: 'abc 2e-5 1e-5 5e-6': expected four finite numbers"
fileCase threeColumns "2e-5 2e-5 1e-5" "beads.dat:3: '2e-5 2e-5 1e-5': expected four finite numbers"
rm beads.dat
expectFailure log.noFile magFiltFoam
check "a missing particle file is named" logHas log.noFile "cannot open particle file '.*beads.dat'"

# A tabulated magnetisation curve: it starts at (0 0); a field above its
# last point stops unless the curve is declared saturated there.
cd ..
mkdir table && cd table
shortCase none/suspensionAgglomeration 0.0001
props=constant/magDEMProperties
cp $props props.orig
setEntry $props magnetisation/law tabulated
setEntry $props magnetisation/table "((0.01 5) (0.1 20))"
expectFailure log.remanence magFiltFoam
check "a table without (0 0) is refused" logHas log.remanence "superparamagnetic beads have M\(0\) = 0: start it with the point \(0 0\)"
setEntry $props magnetisation/table "((0 0) (0.02 8))"
setEntry $props magneticField/B 0.05
expectFailure log.aboveTable magFiltFoam
check "B above the table names B, the last point and the remedy" logHas log.aboveTable \
    "B = 0.05 T lies above the magnetisation table, whose last point is B = 0.02 T; .*extrapolation constant"
setEntry $props magnetisation/extrapolation constant
magFiltFoam > log.saturated 2>&1
check "extrapolation constant runs" logHas log.saturated '^End'
setEntry $props magnetisation/extrapolation linear
expectFailure log.extrapolation magFiltFoam
check "unknown extrapolation lists the valid ones" logHas log.extrapolation "Valid extrapolation names: .*none.*constant"

# Plausibility (doc/userGuide/magDEMProperties.md): a value far outside the
# range of magnetic filtration, likely a unit slip, is named in a warning and
# the run goes on.
cp props.orig $props
rm -rf 0/uniform 0.0* VTK postProcessing # start from the dictionary, not a written state
setEntry $props material/solidDensity 1.4
magFiltFoam > log.plausibility 2>&1
check "an implausible density is named with its value" logHas log.plausibility \
    "Entry 'solidDensity' of dictionary .*material.? is 1.4 kg/m\^3, outside the plausible range \[500, 20000\]"
check "the run goes on" logHas log.plausibility '^End'
cp props.orig $props
rm -rf 0/uniform 0.0* VTK postProcessing # start from the dictionary, not a written state
setEntry $props particles "{ insertion file; file \"nano.dat\"; }"
printf '2e-5 2e-5 2e-5 5e-9\n' > nano.dat
magFiltFoam > log.plausibleDiameter 2>&1
check "an implausible diameter is named with its value" logHas log.plausibleDiameter \
    "Entry 'diameter \(smallest\)' of dictionary .*particles.? is 5e-09 m, outside the plausible range"
check "the run with it goes on" logHas log.plausibleDiameter '^End'

# One place per input (doc/userGuide/magDEMProperties.md, "One place per
# input"): a value in its old place stops the run naming the file, the
# entry, its value and the new place; a missing numerics entry of cfd3D
# names system/fvSolution and what is expected.
cd ..
mkdir places && cd places
shortCase cfd3D/classicalFiltration 0.0002
props=constant/magDEMProperties
cp -r 0.orig 0
cp $props props.orig
cp 0/p p.orig
cp system/fvSolution fvSolution.orig
setEntry 0/p boundaryField/filterMedium/mediumResistance 1e9
expectFailure log.pMedium magFiltFoam
check "R_m in 0/p names the patch dictionary, the value and cfd3DProps/mediumResistance" logHas log.pMedium \
    "Entry 'mediumResistance' of dictionary .*0/p.*filterMedium.? \(1e\+?0?9\) is no longer read there: it is set in constant/magDEMProperties cfd3DProps/mediumResistance"
cp p.orig 0/p
setEntry 0/p boundaryField/filterMedium/nu 1e-6
expectFailure log.pNu magFiltFoam
check "nu in 0/p names material/viscosity and material/liquidDensity" logHas log.pNu \
    "Entry 'nu' of dictionary .*0/p.*filterMedium.? \(1e-0?6\) is no longer read there: it is set in constant/magDEMProperties material/viscosity and material/liquidDensity"
cp p.orig 0/p
setEntry $props cfd3DProps/nCorrectors 3
expectFailure log.nCorrectors magFiltFoam
check "cfd3DProps/nCorrectors names system/fvSolution PISO/nCorrectors" logHas log.nCorrectors \
    "Entry 'nCorrectors' of dictionary .*cfd3DProps.? \(3\) is no longer read there: it is set in system/fvSolution PISO/nCorrectors"
cp props.orig $props
foamDictionary -entry PISO -remove system/fvSolution > /dev/null
expectFailure log.noPiso magFiltFoam
check "a missing PISO/nCorrectors is named with an example" logHas log.noPiso \
    "Missing entry 'nCorrectors' in sub-dictionary PISO of .*system/fvSolution.?: flowModel cfd3D needs the number of PISO pressure corrections"
cp fvSolution.orig system/fvSolution
setEntry system/fvSolution PISO/nCorrectors 0
expectFailure log.pisoRange magFiltFoam
check "PISO/nCorrectors out of range" logHas log.pisoRange \
    "Entry 'nCorrectors' of dictionary .*fvSolution.*PISO.? is 0; expected a value in \[1, 100\]"
cp fvSolution.orig system/fvSolution
foamDictionary -entry solvers/smoothing -remove system/fvSolution > /dev/null
setEntry $props cfd3DProps/smoothing diffusion
expectFailure log.noSmoothingSolver magFiltFoam
check "smoothing diffusion without solvers/smoothing names it" logHas log.noSmoothingSolver \
    "Missing sub-dictionary 'smoothing' in sub-dictionary solvers of .*system/fvSolution.?: cfd3DProps/smoothing diffusion solves \(D4\) with it"
cp props.orig $props
setEntry $props material/liquidDensity 0
expectFailure log.noLiquid magFiltFoam
check "no liquid density for cfd3D names the entry" logHas log.noLiquid \
    "Entry 'liquidDensity' of dictionary .*material.? is 0; the liquid flow needs a liquid"
cp props.orig $props
cp fvSolution.orig system/fvSolution
magFiltFoam > log.places 2>&1
check "with every input in its place the case runs" logHas log.places '^End'
check "the PISO correctors of fvSolution are used" logHas log.places 'cfd3D: .* 3 PISO correctors \(system/fvSolution\)'
