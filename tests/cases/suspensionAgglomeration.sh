# The free-suspension tutorial, shortened: the DEM moves the particles,
# prints the force audit and writes a ParaView series of particle files.
shortCase none/suspensionAgglomeration 0.002
magFiltFoam > log.magFiltFoam 2>&1
check "force audit printed" logHas log.magFiltFoam '^Force audit:'
check "dipole row in the audit" logHas log.magFiltFoam 'dipole \(head to tail\) +yes'
check "particles inserted" logHas log.magFiltFoam 'magDEM: [0-9]+ particles in box'
check "DEM advanced 2000 steps" logHas log.magFiltFoam 'steps 2000,'
check "VTK series written" test -f VTK/particles.vtp.series
check "series lists the initial and final frames" grep -q '"time" : 0.002' VTK/particles.vtp.series
check "particle file has the fields" bash -c '"$VTP_ARRAYS" VTK/particles_1.vtp | grep -q "^point velocity 3 " && "$VTP_ARRAYS" VTK/particles_1.vtp | grep -q "^point agglomerate 1 "'
# the particles moved: the two frames' positions differ
check "particles moved" bash -c '! cmp -s <("$VTP_ARRAYS" VTK/particles_0.vtp points) <("$VTP_ARRAYS" VTK/particles_1.vtp points)'
check "contact network written as lines with their forces" bash -c '"$VTP_ARRAYS" VTK/particlesContacts_1.vtp | grep -q "^cell normalForce 3 [1-9]"'
