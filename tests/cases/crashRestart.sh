# A run killed (SIGKILL) at seeded random moments, writing every step, and
# each time restarted with startFrom latestTime, ends in the state of the
# uninterrupted run to the last bit: every restart resumes from a complete
# time directory (uniform/magDEM/complete written last), and an incomplete
# latest one is removed, named in the log.
kills=12
RANDOM=12 # the seed of the kill moments
shortCase ruth1D/classicalFiltration 0.0014
setEntry system/controlDict writeInterval 1e-4 # every step: most kills hit a write
cd ..
cp -r case crashed
start=$(date +%s%N)
(cd case && magFiltFoam > log.run 2>&1) || check "the uninterrupted run succeeds" false
runTime=$(( ($(date +%s%N) - start) / 1000000 )) # ms

cd crashed
setEntry system/controlDict startFrom latestTime
for k in $(seq "$kills"); do
    magFiltFoam > "log.killed$k" 2>&1 &
    pid=$!
    # within the first third of a whole run: a few steps each, or none
    sleep "$(awk -v r="$RANDOM" -v t="$runTime" 'BEGIN { printf "%.3f", r / 32768 * t / 3000 }')"
    kill -KILL "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
    check "restart $k starts from a readable state" bash -c "! grep -q 'FOAM FATAL' log.killed$k"
done
echo "killed $kills times; time directories removed as incomplete:" \
    "$(cat log.killed* | grep -c 'removing time directory.*incomplete')"

# a time directory after the latest, half written (no marker): removed
latest=$(ls -d 0.* | sort -g | tail -n 1)
halfWritten=$(awk -v t="$latest" 'BEGIN { print t + 5e-5 }')
cp -r "$latest" "$halfWritten"
rm "$halfWritten/uniform/magDEM/complete"
magFiltFoam > log.final 2>&1 || check "the last restart completes the run" false
check "the incomplete time directory is removed, named" \
    logHas log.final "removing time directory .*$halfWritten.*: incomplete"
cd ..
for state in particles.dat engineState.dat; do
    check "$state at the end as the uninterrupted run's" \
        cmp {case,crashed}/0.0014/uniform/magDEM/$state
done
