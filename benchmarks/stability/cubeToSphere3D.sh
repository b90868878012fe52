#!/bin/bash
# Stability map of tutorials/surfaceTension/cubeToSphere3D over spacing x sigma (issue 5:
# the seed code's cube became a sphere at one spacing and threw particles off at another).
# Each cell is one run of the tutorial (Allrun -resolution N -sigma S -model M) to the same
# number of capillary times, 4.4 sqrt(rho0 R^3 / sigma) (250 s at sigma = 0.0728 N/m), at
# the tutorial's fixed nu = 4e-3 m^2/s and c0 = 1 m/s (so the Ohnesorge number falls as
# sigma^(-1/2) and akinci's compression grows with sigma).
#
# Verdict of a run, from its log and its validate (tutorials/surfaceTension/cubeToSphere3D):
#   unstable   the solver stopped (a density outside [0.5, 1.5] rho0, a non-finite value)
#   escaped    a fluid particle left the drop at a written time (beyond 1.5 R or with no
#              fluid neighbour within the support: validate's separation check)
#   energy     the kinetic energy at the end above 10% of its peak (not damped: bounded
#              kinetic energy)
#   density    a written density more than 5% from rho0 (the weakly compressible bound)
#   aspherical asphericity 3% or more (validate's: the std/mean of the radius of the colour
#              field's 1/2 level over 400 rays, src/post/ColourLevelSurface.hpp; the table
#              also reports the kernel-sum asphericity, the measure before session 11)
#   holds      none of these: a sphere, every particle in it, at rest
# The first that applies is the verdict.
#
#   benchmarks/stability/cubeToSphere3D.sh [-resolutions "6 8 10"] [-sigmas "0.0182 0.0728 0.291"]
#                                          [-models "csf akinci"] [-hOverDx H] [-diffusion MODEL]
#                                          [-work DIR] [-out FILE] [-append] [-plotOnly]
# -hOverDx and -diffusion go to every run's Allrun (the tutorial's defaults when left out:
# csf 2.0 and none since session 11; akinci 1.3 and molteniColagrossi).
# -append keeps the rows of the earlier runs in DIR (rows.txt) and adds these to the table
# (a finer spacing for one model, say); -plotOnly runs nothing and writes the table and the
# map from DIR's rows.
#
# Needs the built applications on PATH (. etc/bashrc) or MENISCUS_BIN; runs each case with
# OMP_NUM_THREADS=1 under nice. Writes the Markdown table to
# benchmarks/results/stability/cubeToSphere3D.md (or -out) and the map next to it as
# cubeToSphere3D.png (gnuplot, when installed).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
resolutions="6 8 10"; sigmas="0.0182 0.0728 0.291"; models="csf akinci"
work=/tmp/meniscusStabilityCube; out="$here/benchmarks/results/stability/cubeToSphere3D.md"
append=no; plotOnly=no; hOverDx=""; diffusion=""
while [ $# -gt 0 ]; do
    case "$1" in
        -resolutions) resolutions=$2; shift 2 ;;
        -sigmas) sigmas=$2; shift 2 ;;
        -models) models=$2; shift 2 ;;
        -hOverDx) hOverDx=$2; shift 2 ;;
        -diffusion) diffusion=$2; shift 2 ;;
        -work) work=$2; shift 2 ;;
        -out) out=$2; shift 2 ;;
        -append) append=yes; shift ;;
        -plotOnly) plotOnly=yes; shift ;;
        *) echo "cubeToSphere3D.sh: unknown option '$1' (valid: -resolutions -sigmas -models -hOverDx -diffusion -work -out -append -plotOnly)" >&2; exit 1 ;;
    esac
done
[ -n "${MENISCUS_BIN:-}" ] && export PATH="$MENISCUS_BIN:$PATH"
export MENISCUS_ETC="${MENISCUS_ETC:-$here/etc}"
command -v meniscus > /dev/null || { echo "cubeToSphere3D.sh: meniscus is not on PATH (. etc/bashrc)" >&2; exit 1; }
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
mkdir -p "$work" "$(dirname "$out")"
rows="$work/rows.txt"
[ "$append" = yes ] || [ "$plotOnly" = yes ] || : > "$rows"
[ "$plotOnly" = yes ] && models_to_run="" || models_to_run="$models"
[ "$append" = yes ] || [ "$plotOnly" = yes ] || : > "$work/commands.txt"
settings=()
[ -n "$hOverDx" ] && settings+=(-hOverDx "$hOverDx")
[ -n "$diffusion" ] && settings+=(-diffusion "$diffusion")
[ "$plotOnly" = yes ] || echo "benchmarks/stability/cubeToSphere3D.sh -resolutions \"$resolutions\" -sigmas \"$sigmas\" -models \"$models\"${settings[*]:+ ${settings[*]}}$([ "$append" = yes ] && echo ' -append')" >> "$work/commands.txt"

for model in $models_to_run; do
    for N in $resolutions; do
        for sigma in $sigmas; do
            name="${model}_N${N}_sigma${sigma}"
            case="$work/$name"
            rm -rf "$case" && cp -r "$here/tutorials/surfaceTension/cubeToSphere3D" "$case"
            endTime=$(python3 -c "print(round(250 * (0.0728 / $sigma) ** 0.5, 3))")
            start=$(date +%s)
            nice -n 10 "$case/Allrun" -model "$model" -resolution "$N" -sigma "$sigma" -endTime "$endTime" "${settings[@]}" > "$case/log.Allrun" 2>&1
            seconds=$(( $(date +%s) - start ))
            # One row: model N sigma verdict asphericity separated kineticRatio densityDeviation endTime wall kernelSumAsphericity note
            python3 - "$case" "$model" "$N" "$sigma" "$endTime" "$seconds" >> "$rows" <<'EOF'
import math, os, re, sys
sys.path.insert(0, os.path.join(os.environ["MENISCUS_ETC"], "python"))
import meniscusCase as mc
case, model, N, sigma, end, seconds = sys.argv[1:]
log = open(os.path.join(case, "log.meniscus")).read() if os.path.exists(os.path.join(case, "log.meniscus")) else ""
validate = open(os.path.join(case, "log.validate")).read() if os.path.exists(os.path.join(case, "log.validate")) else ""
def figure(name):
    m = re.search(r"^%s (\S+)" % name, validate, re.M)
    return float(m.group(1)) if m and m.group(1) != "-" else float("nan")
finished = bool(re.search(r"^End\s*$", log, re.M))
aspher, separated = figure("asphericity"), figure("separated_particles")
kernel_sum = figure(r"kernel-sum asphericity \(reported\)")
energies = mc.read_series(case, "energies")
ratio = float("nan")
if energies:
    peak = max(v[0] for v in energies.values())
    ratio = energies[max(energies)][0] / peak if peak > 0 else 0.0
rho0 = float(mc.dictionary_entry(os.path.join(case, "constant", "transportProperties"), "rho0"))
deviation = 0.0
for d in mc.time_directories(case):
    rho = mc.read_field(os.path.join(case, d, "rho"))
    deviation = max(deviation, max(abs(r[0] / rho0 - 1) for r in rho))
if not finished:
    verdict = "unstable"
elif not separated == 0:
    verdict = "escaped"
elif not ratio <= 0.1:
    verdict = "energy"
elif deviation > 0.05:
    verdict = "density"
elif not aspher < 0.03:
    verdict = "aspherical"
else:
    verdict = "holds"
stop = re.search(r"unstable at time (\S+)", log)
note = ("stopped at t = %s s" % stop.group(1)) if stop else ""
print(model, N, sigma, verdict, "%.4f" % aspher, "%g" % separated, "%.3g" % ratio, "%.4f" % deviation, end, seconds,
      "%.4f" % kernel_sum, note)
EOF
            tail -1 "$rows"
        done
    done
done

{
    echo "# Stability map of cubeToSphere3D over spacing x sigma"
    echo
    echo "Commands (from the repository root, after \`. etc/bashrc\`):"
    echo
    sed 's/^/    /' "$work/commands.txt"
    echo
    echo "($(date -u +%Y-%m-%d), a machine of $(getconf _NPROCESSORS_ONLN) cores shared with other work, each run on one thread under nice; wall seconds depend on the load.)"
    echo
    echo "Unit cube of water in void, nu = 4e-3 m^2/s, c0 = 1 m/s, Wendland C2 at h = ${hOverDx:-1.3} dx, continuity"
    echo "density with ${diffusion:-molteniColagrossi} density diffusion, each run to 4.4 capillary times. Verdict: the first"
    echo "of unstable (the solver stopped), escaped (a particle left the drop), energy (kinetic energy at"
    echo "the end above 10% of its peak), density (|rho/rho0 - 1| > 5% at a written time), aspherical"
    echo "(asphericity >= 3%); else holds. Asphericity: the std/mean of the radius of the colour field's 1/2"
    echo "level over 400 rays (src/post/ColourLevelSurface.hpp); kernel-sum: the std/mean of the radius of"
    echo "the particles with a kernel sum below 0.9 at the case's h (reported; the measure before session 11)."
    echo
    echo "| model | a/dx | sigma (N/m) | verdict | asphericity | kernel-sum (reported) | separated | E_k end/peak | max abs(rho/rho0-1) | end (s) | wall (s) | note |"
    echo "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---|"
    while read -r model N sigma verdict aspher separated ratio deviation end seconds kernelSum note; do
        echo "| $model | $N | $sigma | $verdict | $aspher | $kernelSum | $separated | $ratio | $deviation | $end | $seconds | ${note:-} |"
    done < "$rows"
} > "$out"
cat "$out"

png="${out%.md}.png"
plotModels=$(awk '!seen[$1]++ { printf "%s ", $1 }' "$rows")  # every model of the table, in order
if command -v gnuplot > /dev/null && [ -n "$plotModels" ]; then
    # One panel per model: a/dx across, sigma up (log), each cell coloured by its verdict.
    {
        echo "set terminal png size $((520 * $(echo $plotModels | wc -w))),440"
        echo "set output '$png'"
        echo "set multiplot layout 1,$(echo $plotModels | wc -w)"
        echo "set logscale y; set xlabel 'a/dx'; set ylabel 'sigma (N/m)'; set key off; set grid"
        echo "set xrange [$(awk 'NR == 1 || $2 < m { m = $2 } END { print m - 1 }' "$rows"):$(awk '$2 > m { m = $2 } END { print m + 1 }' "$rows")]"
        echo "set yrange [$(awk 'NR == 1 || $3 < m { m = $3 } END { print m / 2 }' "$rows"):$(awk '$3 > m { m = $3 } END { print m * 2 }' "$rows")]"
        echo "set palette defined (0 'red', 1 'orange', 2 'yellow', 3 'cyan', 4 'blue', 5 'green'); set cbrange [0:5]; unset colorbox"
        for model in $plotModels; do
            echo "set title '$model (green holds, blue aspherical, orange escaped, red unstable)' font ',9'"
            echo "\$d << EOD"
            awk -v m="$model" '$1 == m { v = ($4 == "unstable") ? 0 : ($4 == "escaped") ? 1 : ($4 == "energy") ? 2 : ($4 == "density") ? 3 : ($4 == "aspherical") ? 4 : 5; print $2, $3, v, $4 }' "$rows"
            echo "EOD"
            echo "plot \$d u 1:2:3 w p pt 5 ps 6 palette, \$d u 1:2:4 w labels offset 0,2.2 font ',8'"
        done
        echo "unset multiplot"
    } | gnuplot && echo "Plot: $png"
fi
