# PstreamCommunicator (couplingLib/parallel), magDEM's transport on
# OpenFOAM's Pstream, under mpirun on 2 and 3 processors: the exchanges
# around the ring, the reductions and the gather against values known in
# closed form (tests/couplingLib/pstreamCommunicatorTest).
mkdir -p system
for n in 2 3; do
    if ! mpirun --oversubscribe -np "$n" pstreamCommunicatorTest -parallel > "log.np$n" 2>&1; then
        cat "log.np$n" >&2
        echo "FAILED: pstreamCommunicatorTest on $n processors" >&2
        exit 1
    fi
    check "np $n: the ten checks passed" test "$(grep -c "^passed:" "log.np$n")" -eq 10
done
