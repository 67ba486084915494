# The tutorials' picture (tutorials/tools/renderCake): a short ruth1D
# filtration rendered headless by ParaView, its bead colours checked against
# the agglomerate ids of the particle file (checkCakePicture.py). Skipped
# only outside CI where ParaView is not installed; in CI (CI=true) it fails.
if ! command -v pvbatch > /dev/null 2>&1 || ! command -v xvfb-run > /dev/null 2>&1; then
    [ "${CI:-}" = true ] && check "pvbatch and xvfb-run installed in CI (etc/setup)" false
    echo "SKIPPED: pvbatch or xvfb-run not installed (etc/setup installs paraview, python3-paraview, xvfb)"
    exit 77
fi
shortCase ruth1D/classicalFiltration 0.001
magFiltFoam > log.magFiltFoam 2>&1
touch case.foam
check "renderCake renders" "$MAGFILTFOAM_DIR/tutorials/tools/renderCake" . cake.png
check "picture written" test -s cake.png
check "picture's beads coloured by agglomerate, porosity behind" \
    "$MAGFILTFOAM_DIR/tests/cases/checkCakePicture.py" . cake.png
