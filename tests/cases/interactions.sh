# magDEMInteractions writes the pair-force curves with the documented header
# and honours -B (no field: no dipole force; the audit shows M(B) = 0).
shortCase none/suspensionAgglomeration 0.001
magDEMInteractions > log.interactions 2>&1
csv=postProcessing/interactions/pairForces.csv
check "csv written" test -f $csv
check "header exact" test "$(head -n1 $csv)" = "gap_m,vdW_N,doubleLayer_N,dipoleHeadToTail_N,dipoleSideBySide_N,contact_N"
check "audit printed" logHas log.interactions '^Force audit:'
# head-to-tail attracts (negative), side-by-side repels (positive) at B = 0.05 T
check "dipole signs" awk -F, 'NR>1 && $1>0 { if ($4 >= 0 || $5 <= 0) bad=1 } END { exit bad }' $csv
# side by side = -1/2 head to tail for point dipoles, to round-off
check "dipole ratio" awk -F, 'NR>1 && $1>0 { r = $5/$4; if (r > -0.4999999 || r < -0.5000001) bad=1 } END { exit bad }' $csv
check "contact only at overlap" awk -F, 'NR>1 { if (($1 < 0) != ($6 > 0)) bad=1 } END { exit bad }' $csv
magDEMInteractions -B 0 > log.interactionsB0 2>&1
check "-B 0 removes the dipole force" awk -F, 'NR>1 { if ($4 != 0 || $5 != 0) bad=1 } END { exit bad }' $csv
check "-B 0 in the audit" logHas log.interactionsB0 'B = 0 T'
