#!/usr/bin/env bash
# bfsi next to OpenFOAM (pimpleFoam) on Schaefer and Turek's 2D-2 cylinder (Re 100, periodic shedding),
# on the same mesh, for the same simulated time, one code after the other, with the ratio of their
# wall times printed (OpenFOAM's over bfsi's).
#
#   benchmarks/peer/schaefer_turek_vs_openfoam.sh [BFSI_BIN]
#
# Environment: WORK (run folder; default a new /tmp/bfsi-st2d2-vs-openfoam.XXXXXX), UNITS (simulated time
# in D / U_mean, default 65: OpenFOAM's 6.5 s at U_mean 1 m/s), SIZE and CYLINDER_SIZE (cell sizes of
# mesh.channel_cylinder, default those of cases/fv/schaefer_turek_2d2.toml), OMP_NUM_THREADS (bfsi's
# threads, default 1: OpenFOAM runs serial), SKIP_OPENFOAM=1 (bfsi only).
#
# bfsi runs cases/fv/schaefer_turek_2d2.toml compressibly at a peak Mach number of 0.03 (U_mean
# 6.8058 m/s, D / U_mean = 0.014693 s); OpenFOAM runs the incompressible case at U_mean 1 m/s
# (D / U_mean = 0.1 s) with the tuned recipe's schemes and time step (schaefer_turek_openfoam/). Both
# solve on bfsi's triangles (one prism layer for OpenFOAM) and report c_D,max, c_L,max, St and dp over
# the last third of the run.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bfsi=$(realpath "${1:-$root/build/release/src/cli/bfsi}")
units=${UNITS:-65}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
case_file=$root/cases/fv/schaefer_turek_2d2.toml
work=${WORK:-$(mktemp -d /tmp/bfsi-st2d2-vs-openfoam.XXXXXX)}
mkdir -p "$work"
work=$(realpath "$work")
foam=$work/openfoam
rm -rf "$foam" "$work/bfsi"
mkdir -p "$foam"
sizes=()
[[ -n ${SIZE:-} ]] && sizes+=(--set "mesh.channel_cylinder.size=$SIZE")
[[ -n ${CYLINDER_SIZE:-} ]] && sizes+=(--set "mesh.channel_cylinder.cylinder_size=$CYLINDER_SIZE")
echo "work folder $work; $units D/U_mean simulated; load average: $(cut -d' ' -f1-3 /proc/loadavg)"

# bfsi's time step and steps for the same simulated time; the analysis over the last third.
dt=$(sed -n 's/^time_step *= *\([0-9.eE+-]*\).*/\1/p' "$case_file")
read -r steps t_bfsi start_bfsi < <(python3 -c "
t = $units * 0.1 / 6.8058
print(round(t / $dt), t, 2.0 * t / 3.0)")
t_foam=$(python3 -c "print($units * 0.1)")

# 1. One mesh: 2D triangles for bfsi, the same triangles as one prism layer for OpenFOAM.
"$bfsi" mesh "$case_file" "${sizes[@]}" --set mesh.write_msh="$work/st2d.msh" > "$work/log.mesh2d"
"$bfsi" mesh "$case_file" --set mesh.source=file --set mesh.file="$work/st2d.msh" \
  --set mesh.write_msh="$foam/st3d.msh" --set mesh.write_msh_extrude=0.1 > "$work/log.mesh3d"

# 2. bfsi.
echo "bfsi flow ($OMP_NUM_THREADS thread(s), $steps steps of $dt s) ..."
/usr/bin/time -v -o "$work/time.bfsi" "$bfsi" --quiet flow "$case_file" --set mesh.source=file \
  --set mesh.file="$work/st2d.msh" --set fluid.fv.time.steps="$steps" \
  --set fluid.fv.output.analysis_start="$start_bfsi" --out "$work/bfsi" > "$work/log.bfsi" 2>&1

# 3. OpenFOAM.
if [[ -z ${SKIP_OPENFOAM:-} ]]; then
  cp -r "$here/schaefer_turek_openfoam/system" "$here/schaefer_turek_openfoam/constant" \
    "$here/schaefer_turek_openfoam/0" "$foam/"
  sed -i "s/^endTime .*/endTime         $t_foam;/" "$foam/system/controlDict"
  set +u  # OpenFOAM's bashrc reads unset variables
  # shellcheck disable=SC1091
  . /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
  set -u
  (
    cd "$foam"
    gmshToFoam st3d.msh > log.gmshToFoam 2>&1
    changeDictionary > log.changeDictionary 2>&1  # frontAndBack empty, walls and cylinder walls
    checkMesh > log.checkMesh 2>&1 || true
  )
  grep -E '^\s+cells:' "$foam/log.checkMesh" || true
  echo "pimpleFoam (serial, 0 to $t_foam s) ..."
  (cd "$foam" && /usr/bin/time -v -o "$work/time.openfoam" pimpleFoam > log.pimpleFoam 2>&1)
fi

echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 "$here/schaefer_turek_compare.py" "$work" | tee "$work/results.txt"
