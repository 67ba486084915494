# flowModel cfd3D, mesh refinement of the homogeneous bed: a frozen cubic
# lattice of 7 layers (h = 35 um, eps = 1 - pi/6) in a 40 x 40 x 120 um
# column with R_m = 1e8 1/m, on cubic cells of 20, 10 and 5 um.
#
# At 20 and 10 um the top of the bed lies inside a cell: its beads see that
# cell's mean fluid fraction in the drag law (D3), and that cell is as
# resistant as a bed of its mean porosity, less than the bed it holds.
# This is the layered Ruth law (F2) of ruth1D; cfd3D must give it to 1e-8
# at every resolution (its own discretisation adds nothing in 1D). Against
# the Ruth law of the real bed the error must fall with the cell size
# (first order: the partly filled cell is a fraction ~ l/h of the bed) and
# vanish, to 1e-8, once the top of the bed is a cell face (5 um cells).
# The references include the inertia of the inflow into the bed (D15).
. "$MAGFILTFOAM_DIR/tests/cases/cfd3DTestFunctions"

printf '%-6s %-14s %-14s %-11s %-14s %-11s\n' cell v_cfd3D v_Ruth error v_layered error_layered
errors=""
for res in "20 2 6" "10 4 12" "5 8 24"; do
    set -- $res
    l=$1
    dir="cells_${l}um"
    bedCase "$dir" "$2" "$3" 120 7 1e8 1
    table="$dir/postProcessing/cfd3D/0/flow.dat"
    set -- $(ruthError "$table" 35e-6 1e8 1) $(ruthError "$table" 35e-6 1e8 1 "${l}e-6")
    printf '%-6s %-14s %-14s %-11s %-14s %-11s\n' "${l}um" $1 $2 $3 $5 $6
    errors="$errors $3"
    check "$dir: the layered Ruth law (F2) to 1e-8" \
        awk -v e="$6" 'BEGIN { exit !(e < 1e-8 && e > -1e-8) }'
    checkBalances "$table" 1e-12 1e-9
done
set -- $errors
check "error falls by more than 2 from 20 to 10 um cells" \
    awk -v a="$1" -v b="$2" 'BEGIN { exit !(4*b*b < a*a) }'
check "error below 1e-8 once the top of the bed is a cell face (5 um cells)" \
    awk -v c="$3" 'BEGIN { exit !(c < 1e-8 && c > -1e-8) }'
