#!/usr/bin/env bash
# bfsi next to OpenFOAM (rhoSimpleFoam) on the inviscid NACA 0012 (M 0.5, alpha 1.25 deg, far field
# 100 c), on the same mesh, one code after the other, REPEAT times, with the ratio of their times to
# the same convergence of C_L and C_D printed for each pair (`ratio X`: OpenFOAM time / bfsi time;
# the criterion is in naca0012_compare.py) and the spread of the ratios.
#
#   benchmarks/peer/naca0012_vs_openfoam.sh [BFSI_BIN] [REFINEMENT]
#
# BFSI_BIN defaults to build/release/src/cli/bfsi, REFINEMENT (mesh.naca0012.refinement of
# cases/fv/naca0012.toml) to 2 (about 29k cells). Environment: WORK (run folder; default a new
# /tmp/bfsi-naca-vs-openfoam.XXXXXX), REPEAT (pairs of runs, default 2), NITER (rhoSimpleFoam
# iterations, default 3000), BFSI_ITER (bfsi's fluid.fv.time.max_iterations, default 300),
# BFSI_COEFFICIENT_TOLERANCE (bfsi stops once C_L and C_D vary by less than this over 20 iterations,
# default 1e-6, a little tighter than the criterion of the comparison), OMP_NUM_THREADS (bfsi's
# threads, default 1: OpenFOAM runs serial).
#
# The mesh: bfsi generates the 2D triangles once and writes them (naca2d.msh); bfsi reads that
# file back to write the one-layer prism copy for gmshToFoam (mesh.write_msh_extrude) and again for
# its own run, so both codes solve on the same triangles; the table checks that the cell counts agree.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bfsi=$(realpath "${1:-$root/build/release/src/cli/bfsi}")
level=${2:-2}
niter=${NITER:-3000}
repeat=${REPEAT:-2}
bfsi_iter=${BFSI_ITER:-300}
bfsi_coefficient_tolerance=${BFSI_COEFFICIENT_TOLERANCE:-1e-6}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
depth=0.1  # layer thickness; system/controlDict's Aref is chord x depth
case_file=$root/cases/fv/naca0012.toml
work=${WORK:-$(mktemp -d /tmp/bfsi-naca-vs-openfoam.XXXXXX)}
mkdir -p "$work"
work=$(realpath "$work")
foam=$work/openfoam-mesh
rm -rf "$foam" "$work"/pair*
mkdir -p "$foam"
echo "work folder $work; refinement $level; load average: $(cut -d' ' -f1-3 /proc/loadavg)"

# 1. One mesh: 2D for bfsi, the same triangles extruded to prisms for OpenFOAM.
"$bfsi" mesh "$case_file" --set mesh.naca0012.refinement="$level" --set mesh.write_msh="$work/naca2d.msh" \
  > "$work/log.mesh2d"
"$bfsi" mesh "$case_file" --set mesh.source=file --set mesh.file="$work/naca2d.msh" \
  --set mesh.write_msh="$foam/naca3d.msh" --set mesh.write_msh_extrude=$depth > "$work/log.mesh3d"
cp -r "$here/naca0012_openfoam/system" "$here/naca0012_openfoam/constant" "$here/naca0012_openfoam/0" "$foam/"
sed -i "s/^endTime .*/endTime         $niter;/" "$foam/system/controlDict"
set +u  # OpenFOAM's bashrc reads unset variables
# shellcheck disable=SC1091
. /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
(
  cd "$foam"
  gmshToFoam naca3d.msh > log.gmshToFoam 2>&1
  changeDictionary > log.changeDictionary 2>&1  # frontAndBack empty, wall a wall
  checkMesh > log.checkMesh 2>&1 || true         # its exit code flags warnings too; the log is read below
)
grep -E '^\s+cells:|Mesh OK|Failed' "$foam/log.checkMesh" || true

# 2. bfsi on the 2D mesh, then 3. OpenFOAM, one after the other, each under /usr/bin/time -v.
ratios=()
for pair in $(seq 1 "$repeat"); do
  run=$work/pair$pair
  mkdir -p "$run"
  cp -r "$foam" "$run/openfoam"
  echo "pair $pair: load average before: $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$run/load"
  echo "bfsi flow ($OMP_NUM_THREADS thread(s), at most $bfsi_iter iterations) ..."
  /usr/bin/time -v -o "$run/time.bfsi" "$bfsi" --quiet flow "$case_file" --set mesh.source=file \
    --set mesh.file="$work/naca2d.msh" --set fluid.fv.time.max_iterations="$bfsi_iter" \
    --set fluid.fv.time.coefficient_tolerance="$bfsi_coefficient_tolerance" --out "$run/bfsi" \
    > "$run/log.bfsi" 2>&1
  echo "rhoSimpleFoam (serial, $niter iterations) ..."
  (cd "$run/openfoam" && /usr/bin/time -v -o "$run/time.openfoam" rhoSimpleFoam > log.rhoSimpleFoam 2>&1)
  echo "pair $pair: load average after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$run/load"
  python3 "$here/naca0012_compare.py" "$run" | tee "$run/results.txt"
  ratios+=("$(awk '$1 == "ratio" {print $2}' "$run/results.txt")")
done
echo "ratios OpenFOAM / bfsi to the same load convergence, pairs 1..$repeat: ${ratios[*]}"
printf '%s\n' "${ratios[@]}" | sort -g | awk '{v[NR] = $1} END {m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
  printf "ratio median %.2f, min %.2f, max %.2f, spread (max - min) / median %.0f %%\n", m, v[1], v[NR], 100 * (v[NR] - v[1]) / m}'
