# The progress report of a run (progressReport.H): before the first step
# the regime of the force audit, the DEM step and the steps to endTime;
# after it the projected wall time; then a progress line every
# progressInterval coupling steps (or wall seconds), whose numbers obey
# rate = (t - t_start)/wall and ETA = (endTime - t)/rate to the printed
# digits (1e-4 relative), and whose ETA at mid-run foresees the wall time
# of the whole run within a factor of 2, the projection of the first step
# within a factor of 3 (the machine is shared: loose).
shortCase none/suspensionAgglomeration 0.02
setEntry system/controlDict progressControl timeStep
setEntry system/controlDict progressInterval 4
magFiltFoam > log.steps 2>&1
check "run ends" logHas log.steps '^End$'
check "the interval is named" logHas log.steps '^Progress: a line every 4 coupling steps'
check "the regime before the first step" \
    awk '/^Regime \(force audit, d = .* largest at contact / { r = NR } /^Time = / { if (!t) t = NR }
         END { exit !(r && r < t) }' log.steps
check "the DEM step before the first step" \
    awk '/^DEM step [0-9.e+-]+ s .* DEM steps to endTime 0.02 s/ { r = NR } /^Time = / { if (!t) t = NR }
         END { exit !(r && r < t) }' log.steps
check "the projected wall time after the first step, saying how it is measured" \
    logHas log.steps '^Projected wall time to endTime 0.02 s: [0-9.e+-]+ s \(measured on the first coupling step'

# progressNumbers <log>: per progress line "t endTime wall DEMsteps rate ETA"
progressNumbers() {
    sed -nE 's/^Progress: t = (\S+) s of (\S+) s .*, wall (\S+) s, DEM steps (\S+) .*, rate (\S+) simulated s per wall s, ETA (\S+) s$/\1 \2 \3 \4 \5 \6/p' "$1"
}

# the lines: at every 4th of the 20 steps of 1e-3 s
progressNumbers log.steps > progress.lines
cat progress.lines
check "five progress lines" test "$(wc -l < progress.lines)" -eq 5
check "a line every 4 coupling steps" \
    awk '{ k++; d = $1 - k * 0.004; if (d < -1e-12 || d > 1e-12) bad = 1 } END { exit bad }' progress.lines
check "1000 DEM steps per coupling step of the tutorial (DEM step 1e-6 s)" \
    awk '{ k++; if ($4 != k * 4000) bad = 1 } END { exit bad }' progress.lines
check "rate = t/wall and ETA = (endTime - t)/rate to the printed digits (1e-4)" awk '
    function rel(a, b) { d = a - b; if (d < 0) d = -d; return d / (a < 0 ? -a : a) }
    { if (rel($5, $1 / $3) > 1e-4) bad = 1
      if ($1 < $2 && rel($6 * $5, $2 - $1) > 1e-4) bad = 1 }
    END { exit bad }' progress.lines
check "the last line at endTime has ETA 0" awk 'END { exit !($1 == 0.02 && $6 == 0) }' progress.lines
check "the mid-run ETA foresees the whole run within a factor of 2" awk '
    NR == 3 { predicted = $3 + $6 } END { ratio = predicted / $3
      printf "mid-run wall + ETA %g s, run %g s: ratio %g\n", predicted, $3, ratio
      exit !(ratio > 0.5 && ratio < 2) }' progress.lines
projected=$(sed -nE 's/^Projected wall time to endTime 0.02 s: (\S+) s \(measured.*/\1/p' log.steps)
check "the projection of the first step foresees the run within a factor of 3" awk -v p="$projected" '
    END { ratio = p / $3; printf "projected %g s, run %g s: ratio %g\n", p, $3, ratio
      exit !(ratio > 1.0 / 3 && ratio < 3) }' progress.lines

# a wall-time interval: the lines at least that far apart
rm -rf 0.0* VTK postProcessing 0/uniform
setEntry system/controlDict endTime 0.04
setEntry system/controlDict progressControl clockTime
setEntry system/controlDict progressInterval 0.5
magFiltFoam > log.clock 2>&1
check "run with a wall-time interval ends" logHas log.clock '^End$'
progressNumbers log.clock > clock.lines
cat clock.lines
check "at least one progress line" test -s clock.lines
check "lines at least 0.5 s of wall time apart" \
    awk '{ if ($3 - last < 0.5) bad = 1; last = $3 } END { exit bad }' clock.lines

# bad settings name controlDict, the entry, the value and what is expected
setEntry system/controlDict progressInterval 0
expectFailure log.interval magFiltFoam
check "a zero interval is refused" logHas log.interval \
    "Entry 'progressInterval' of dictionary .*controlDict.? is 0; expected a value in \[0.001, 1000000\]"
setEntry system/controlDict progressControl wallClock
expectFailure log.control magFiltFoam
check "an unknown progressControl lists the valid ones" logHas log.control \
    "Valid progressControl names: .*clockTime.*timeStep"
