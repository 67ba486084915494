# integration/threads: the pair loop on 2 threads gives the trajectory of
# 1 thread up to the round-off of the reordered force sums (100 DEM steps,
# before the many-body motion amplifies it), with rotation on.
shortCase none/suspensionAgglomeration 1e-4
setEntry system/controlDict deltaT 1e-5
setEntry constant/magDEMProperties contactProps/rotation on
state=0.0001/uniform/magDEM/particles.dat
for n in 1 2; do
    setEntry constant/magDEMProperties integration/threads $n
    magFiltFoam > log.threads$n 2>&1
    check "run on $n threads" test -f $state
    sort -n $state > state.threads$n
    rm -rf 0.0001 0/uniform
done
check "contacts spun particles" awk '$1 != "#" && ($9 != 0 || $10 != 0 || $11 != 0) { found = 1 } END { exit !found }' state.threads1
check "same particles" bash -c 'diff <(cut -d" " -f1 state.threads1) <(cut -d" " -f1 state.threads2)'
# largest velocity difference against the largest velocity (columns 5-7)
check "velocities equal to round-off" awk '
    NR == FNR { if ($1 != "#") for (c = 5; c <= 7; ++c) v[FNR, c] = $c; next }
    $1 != "#" { for (c = 5; c <= 7; ++c) { d = $c - v[FNR, c]; if (d < 0) d = -d
                                            s = $c < 0 ? -$c : $c
                                            if (d > dmax) dmax = d; if (s > smax) smax = s } }
    END { printf "largest difference %g of %g\n", dmax, smax; exit !(smax > 0 && dmax < 1e-9 * smax) }
' state.threads1 state.threads2
