# Seeded mutations of a valid case (tests/cases/fuzzMutations.py): 40 of
# magDEMProperties (a value replaced by a number out of range, nan, inf, a
# word, an empty value, a list, or a brace or semicolon deleted) and 10 of a
# particle file. Every outcome either runs to the end, or stops with
# OpenFOAM's fatal error naming the dictionary file or the particle file;
# never a signal, an uncaught exception or a hang (30 s). A run that ends
# after a changed value shows it in its settings echo (the value as used:
# magnitudes below 1e-300 read as 0).
shortCase none/suspensionAgglomeration 0.00002
props=constant/magDEMProperties
cp $props props.orig
printf '1e-5 1e-5 1e-5 5e-6\n3e-5 3e-5 3e-5 5e-6\n2e-5 2e-5 6e-5 5e-6\n' > beads.orig
mutate="python3 $MAGFILTFOAM_DIR/tests/cases/fuzzMutations.py"
# outcome <log> <rc> <file the error must name>: a clean end or a named error
outcome() {
    local log="$1" rc="$2" file="$3"
    [ "$rc" -ne 124 ] || { echo "hang (30 s), see $log" >&2; return 1; }
    [ "$rc" -lt 128 ] || { echo "signal $((rc - 128)), see $log" >&2; return 1; }
    ! grep -Eq "terminate called|Segmentation|uncaught" "$log" || { echo "crash, see $log" >&2; return 1; }
    if [ "$rc" -eq 0 ]; then grep -q '^End' "$log" && echoed "$log"; return; fi
    grep -q "FOAM FATAL" "$log" && grep -q "$file" "$log" \
        || { echo "exit $rc without an error naming $file, see $log" >&2; return 1; }
}
# echoed <log>: the changed value of mutation.txt ("... key -> 'value'"), if
# any, in the log's settings echo
echoed() {
    local key value
    key=$(sed -n "s/.*: \([A-Za-z]*\) -> '.*'$/\1/p" mutation.txt)
    [ -n "$key" ] || return 0
    value=$(sed -n "s/.* -> '\(.*\)'$/\1/p" mutation.txt)
    sed -n '/^magDEM settings (resolved/,/^Force audit/p' "$1" | awk -v k="$key" -v v="$value" '
        $1 == k { sub(/;$/, "", $2); shown = $2
                  if (shown == v || (shown + 0 == v + 0 && v ~ /^[-+0-9.e]+$/) \
                      || (shown == 0 && v + 0 > -1e-290 && v + 0 < 1e-290)) found = 1 }
        END { exit !found }' \
        || { echo "the settings echo of $1 does not show $key = $value" >&2; return 1; }
}
for k in $(seq 1 40); do
    $mutate dictionary "$k" < props.orig > $props 2> mutation.txt
    rm -rf 0 0.0* VTK postProcessing
    rc=0; timeout 30 magFiltFoam > "log.dict$k" 2>&1 || rc=$?
    check "$(cat mutation.txt): clean end or named error" outcome "log.dict$k" "$rc" magDEMProperties
done
cp props.orig $props
setEntry $props particles "{ insertion file; file \"beads.dat\"; }"
for k in $(seq 1 10); do
    $mutate particles "$k" < beads.orig > beads.dat 2> mutation.txt
    rm -rf 0 0.0* VTK postProcessing
    rc=0; timeout 30 magFiltFoam > "log.beads$k" 2>&1 || rc=$?
    check "$(cat mutation.txt): clean end or named error" outcome "log.beads$k" "$rc" beads.dat
done
