#!/bin/bash
# Throughput of the solver (issue 8): particle-steps per second of damBreak2D and damBreak3D
# at about 10k, 100k and 1M particles (fluid + walls), with 1 and 2 threads, the peak memory
# per particle and the time per phase. The tutorials' own scheme: Wendland C2, h = 1.3 dx,
# generalized walls, Molteni-Colagrossi density diffusion, artificial viscosity, symplectic.
# Case cubeToSphere3D (size 120k only, `-cases cubeToSphere3D -sizes 120k`): the unit cube
# of water of tutorials/surfaceTension/cubeToSphere3D at a/dx = 50 (125,000 particles) with
# Akinci surface tension (its own scheme: laminar viscosity, no walls, no gravity, c0 = 1),
# at h = 1.3 dx with Molteni-Colagrossi diffusion (set here: the tutorial's csf default is
# hOverDx 2.0 without diffusion since session 11).
#
#   benchmarks/throughput.sh [-sizes "10k 100k 1M"] [-cases "damBreak2D damBreak3D"]
#                            [-threads "1 2"] [-repeat 3] [-work DIR] [-out FILE]
#
# Each run is repeated (-repeat N, default 3) and the row gives the median rate with the
# range: on this machine the same binary ran 3.05e6 and 4.51e6 particle-steps/s minutes apart
# (damBreak2D 100k, 1 thread, idle; benchmarks/results/throughput.md, session 6), so one run
# ranks nothing. The phases are those of the median run; the memory is the largest.
#
# Builds Release into build/ (bin/build) unless MENISCUS_BIN names a folder of built
# applications. Each run starts from the generated hydrostatic column with a fixed time step
# (about half the Courant limit) for a fixed number of steps, no function objects and one
# write at the end; the rate is the solver's own `Run:` line (particles x steps / wall time,
# the final write included), with the solver's own thread policy (passive waiting with a
# short spin, src/core/ThreadPolicy.hpp) unless OMP_WAIT_POLICY is set in the environment.
# CPU time is printed too: on a shared machine the wall-clock
# rate depends on the other processes, so look at the load average printed with each row.
# Writes a Markdown table to benchmarks/results/throughput.md (or -out) and prints it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sizes="10k 100k 1M"; cases="damBreak2D damBreak3D"; threadCounts="1 2"; repeat=3
work=/tmp/meniscusThroughput; out="$here/benchmarks/results/throughput.md"
while [ $# -gt 0 ]; do
    case "$1" in
        -sizes) sizes=$2; shift 2 ;;
        -cases) cases=$2; shift 2 ;;
        -threads) threadCounts=$2; shift 2 ;;
        -repeat)
            case "$2" in ''|*[!0-9]*|0) echo "throughput.sh: -repeat needs a whole number of runs, at least 1" >&2; exit 1 ;; esac
            repeat=$2; shift 2 ;;
        -work) work=$2; shift 2 ;;
        -out) out=$2; shift 2 ;;
        *) echo "throughput.sh: unknown option '$1' (valid: -sizes -cases -threads -repeat -work -out)" >&2; exit 1 ;;
    esac
done

if [ -z "${MENISCUS_BIN:-}" ]; then
    "$here/bin/build" > /dev/null
    MENISCUS_BIN="$here/build/bin"
fi
export PATH="$MENISCUS_BIN:$PATH"

# Spacing for a total particle count (fluid + 3 wall layers of the tank):
#   2D: 2/dx^2 fluid + ~30/dx wall;  3D: 1/dx^3 fluid + ~48/dx^2 wall.
# Steps: a few seconds of run at 10k and 100k (the median of -repeat runs then varies less),
# 60 for the cube, 20 at 1M.
spacingFor() {
    case "$1/$2" in
        damBreak2D/10k) echo 0.01572 ;;  damBreak2D/100k) echo 0.004625 ;; damBreak2D/1M) echo 0.001429 ;;
        damBreak3D/10k) echo 0.07692 ;;  damBreak3D/100k) echo 0.02857 ;;  damBreak3D/1M) echo 0.01149 ;;
        cubeToSphere3D/120k) echo 0.02 ;;
        *) echo "throughput.sh: no spacing for case $1 size $2 (sizes: 10k 100k 1M; cubeToSphere3D: 120k)" >&2; exit 1 ;;
    esac
}
stepsFor() {
    case "$1" in 10k) echo 400 ;; 100k) echo 200 ;; 120k) echo 60 ;; 1M) echo 20 ;; esac
}
tutorialOf() {
    case "$1" in cubeToSphere3D) echo "$here/tutorials/surfaceTension/$1" ;; *) echo "$here/tutorials/damBreak/$1" ;; esac
}

rows=()
for case in $cases; do
    for size in $sizes; do
        spacing=$(spacingFor "$case" "$size")
        steps=$(stepsFor "$size")
        dir="$work/${case}_$size"
        if [ ! -f "$dir/constant/domain" ]; then
            rm -rf "$dir"; mkdir -p "$work"
            cp -r "$(tutorialOf "$case")" "$dir"
            (cd "$dir" && meniscusDict system/particlesDict -entry spacing -set "$spacing" > /dev/null \
                       && meniscusGen > log.meniscusGen 2>&1)
            if [ "$case" = cubeToSphere3D ]; then
                # Issue 8's conditions (h = 1.3 dx, density diffusion), which the tutorial's csf
                # defaults no longer are since session 11 (hOverDx 2.0, no diffusion).
                (cd "$dir" && meniscusDict constant/surfaceProperties -entry surfaceTension/model -set akinci > /dev/null \
                           && meniscusDict system/sphSchemes -entry hOverDx -set 1.3 > /dev/null \
                           && meniscusDict system/sphSchemes -entry densityDiffusion/model -set molteniColagrossi > /dev/null)
            fi
        fi
        # Half the Courant limit 0.2 h / c0, with c0 = 10 sqrt(2 g H) for H = 2 (2D) or 1 (3D)
        # in the dam breaks, the tutorial's c0 = 1 in cubeToSphere3D (whose viscous and
        # capillary limits are larger at this spacing).
        deltaT=$(python3 -c "import math; H = 2 if '$case' == 'damBreak2D' else 1; \
c0 = 1.0 if '$case' == 'cubeToSphere3D' else 10 * math.sqrt(2 * 9.81 * H); \
print('%.3g' % (0.5 * 0.2 * 1.3 * $spacing / c0))")
        endTime=$(python3 -c "print('%.6g' % ($steps * $deltaT))")
        (cd "$dir"
         meniscusDict system/controlDict -entry adjustTimeStep -set no > /dev/null
         meniscusDict system/controlDict -entry deltaT -set "$deltaT" > /dev/null
         meniscusDict system/controlDict -entry endTime -set "$endTime" > /dev/null
         meniscusDict system/controlDict -entry writeControl -set timeStep > /dev/null
         meniscusDict system/controlDict -entry writeInterval -set 1000000 > /dev/null
         meniscusDict system/controlDict -entry runTimeModifiable -set no > /dev/null)
        for threads in $threadCounts; do
            load=$(cut -d' ' -f1 /proc/loadavg)
            results=()   # "rate cpuRate bytes run" per repetition
            for run in $(seq "$repeat"); do
                (cd "$dir" && find . -maxdepth 1 -name '[0-9]*' ! -name 0 -exec rm -rf {} + && rm -rf VTK postProcessing)
                ( cd "$dir" && OMP_NUM_THREADS=$threads \
                    /usr/bin/time -f "%U %S %M" -o time.txt meniscus -noFunctionObjects > log.meniscus.$threads.$run 2>&1 )
                log="$dir/log.meniscus.$threads.$run"
                particles=$(sed -n 's/^Particles: \([0-9]*\).*/\1/p' "$log")
                rate=$(sed -n 's/^Run: .*(\([0-9.e+]*\) particle-steps\/s.*/\1/p' "$log")
                ran=$(sed -n 's/^Run: \([0-9]*\) steps.*/\1/p' "$log")
                read -r user system rssKb < "$dir/time.txt"
                cpuRate=$(python3 -c "print('%.3g' % ($particles * $ran / max($user + $system, 1e-9)))")
                bytes=$(python3 -c "print('%.0f' % ($rssKb * 1024 / $particles))")
                results+=("$rate $cpuRate $bytes $run")
            done
            # The median run by wall-clock rate (the lower middle for an even count), the range,
            # and the largest memory.
            read -r rate cpuRate medianRun range bytes < <(printf '%s\n' "${results[@]}" | python3 -c "
import sys
runs = [line.split() for line in sys.stdin if line.strip()]
ordered = sorted(runs, key=lambda r: float(r[0]))
median = ordered[(len(ordered) - 1) // 2]
low, high = ordered[0][0], ordered[-1][0]
span = '%s-%s' % (low, high) if len(runs) > 1 else '-'
print(median[0], median[1], median[3], span, max(int(r[2]) for r in runs))")
            log="$dir/log.meniscus.$threads.$medianRun"
            cp "$log" "$dir/log.meniscus.$threads"
            phases=$(sed -n 's/^Time per phase: //p' "$log" \
                     | python3 -c "import re,sys; t=sys.stdin.read(); \
print(', '.join('%s %s%%' % (n.strip(), p) for n, p in re.findall(r'([a-z ]+?) [0-9.]+ s \(([0-9]+)%\)', t)))")
            row="| $case | $particles | $threads | $ran | $rate ($range) | $cpuRate | $bytes | $load | $phases |"
            echo "$row"
            rows+=("$row")
        done
    done
done

mkdir -p "$(dirname "$out")"
{
    echo "# Throughput ($(date -u +%Y-%m-%d), $(git -C "$here" rev-parse --short HEAD), $(nproc) cores)"
    echo
    echo "Command: \`benchmarks/throughput.sh -sizes \"$sizes\" -cases \"$cases\" -threads \"$threadCounts\" -repeat $repeat\`"
    echo
    echo "| case | particles | threads | steps | particle-steps/s (wall): median (range of $repeat runs) | per CPU-second (median run) | peak bytes/particle (largest) | load before | time per phase (median run) |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
    printf '%s\n' "${rows[@]}"
} > "$out"
echo "Table written to $out"
