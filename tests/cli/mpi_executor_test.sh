#!/usr/bin/env bash
# The mpi executor with real MPI: 3 ranks on one machine (oversubscribed) end exactly as a
# serial run with the same seed; a worker rank killed mid-run is reported, its results so far
# are in the journal, and --resume finishes the run as if nothing happened; an objective
# script's error on a worker rank is one line naming the script.
# A simulation that diverges on a worker rank fails that evaluation and the run goes on, with the
# serial run's log.
#   mpi_executor_test.sh SKILLFORGE_EXE SOURCE_DIR WORK_DIR FIXTURE_PLUGIN_DIR
set -uo pipefail
exe=$1 src=$2 work=$3 fixtures=$4
rm -rf "$work" && mkdir -p "$work"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mpirun=(mpirun --oversubscribe -np 3)
failed=0
fail() { echo "FAIL $*"; failed=1; }
ok() { echo "ok   $*"; }

config() {  # config NAME EXECUTOR ITERATIONS [OBJECTIVE]
  local objective=${4:-'objective = "sideKick";'}
  cat > "$work/$1.cfg" <<CFG
name = "$1";
seed = 4;
behavior = "$src/behaviors/side_kick_left.xml";
slots = ["legOut", "strike"];
$objective
algorithm = "hcr";
numExp = 2;
nMax = $3;
useGyroStabilization = true;
waitAfter = 3.0;
beamBall = [0.03, 0.16];
simulator = { name = "simbody"; beamNoise = 0.003; jointNoise = 0.1; };
experiment = { prepare = "$src/behaviors/stand.xml"; };
executor = { name = "$2"; };
CFG
  echo "$work/$1.cfg"
}

# 1. Three ranks against serial, same seed.
"$exe" optimize "$(config serial serial 24)" --seed 7 --out "$work/serial" > "$work/serial.out" 2>&1 || fail "the serial run: $(tail -1 "$work/serial.out")"
"${mpirun[@]}" "$exe" optimize "$(config mpi mpi 24)" --seed 7 --out "$work/mpi" > "$work/mpi.out" 2>&1 || fail "the MPI run: $(tail -3 "$work/mpi.out")"
if cmp -s "$work/serial/log.csv" "$work/mpi/log.csv"; then ok "3 MPI ranks give the serial run's log, evaluation by evaluation"; else fail "the MPI log differs from the serial one"; fi
best_serial=$(grep "best fitness" "$work/serial.out"); best_mpi=$(tr '\r' '\n' < "$work/mpi.out" | grep "best fitness")
if [ -n "$best_serial" ] && [ "$best_serial" = "$best_mpi" ]; then ok "the same best ($best_mpi)"; else fail "best: serial '$best_serial', MPI '$best_mpi'"; fi
[ "$(grep -c "run directory" "$work/mpi.out")" -eq 1 ] && ok "only rank 0 reports" || fail "more than one rank reported"

# 2. A worker rank dies mid-run.
"${mpirun[@]}" "$exe" optimize "$(config killed mpi 24)" --seed 7 --out "$work/killed" > "$work/killed.out" 2> "$work/killed.err" &
mpirun_pid=$!
for _ in $(seq 1 600); do
  [ -f "$work/killed/log.csv" ] && [ "$(wc -l < "$work/killed/log.csv")" -ge 6 ] && break
  sleep 0.1
done
for pid in $(pgrep -f "optimize $work/killed.cfg"); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then kill -9 "$pid"; fi
done
wait "$mpirun_pid"; code=$?
[ "$code" -ne 0 ] && ok "the run stops when a rank dies (exit $code)" || fail "a dead rank went unnoticed"
grep -q "rank 1 .*exited on signal 9" "$work/killed.err" && ok "it says which rank died" || fail "no report of the dead rank: $(cat "$work/killed.err")"
kept=$(( $( [ -f "$work/killed/log.csv" ] && wc -l < "$work/killed/log.csv" || echo 0) - 1 ))
[ "$kept" -ge 5 ] && ok "the journal keeps the $kept evaluations done before" || fail "the journal kept $kept evaluations"
"${mpirun[@]}" "$exe" optimize "$work/killed.cfg" --seed 7 --resume "$work/killed" > "$work/resumed.out" 2>&1 || fail "resume: $(tail -3 "$work/resumed.out")"
if cmp -s "$work/serial/log.csv" "$work/killed/log.csv"; then ok "--resume ends where the uninterrupted run ends"; else fail "the resumed log differs from the uninterrupted one"; fi

# 3. Bad input found on a worker rank: the objective script fails there.
printf 'function objective(exp)\n  return exp.no_such_field.x\nend\n' > "$work/broken.lua"
"${mpirun[@]}" "$exe" optimize "$(config broken mpi 4 "objectiveScript = \"broken.lua\";")" --out "$work/broken" > "$work/broken.out" 2> "$work/broken.err"; code=$?
errors=$(grep -c "skillforge: error" "$work/broken.err")
[ "$code" -ne 0 ] && [ "$errors" -eq 1 ] && grep -q "broken.lua:2" "$work/broken.err" \
  && ok "a worker's Lua error is one line naming broken.lua:2 (exit $code)" \
  || fail "Lua error on a worker: exit $code, $errors error lines: $(cat "$work/broken.err")"
[ -f "$work/broken/log.csv" ] && ok "and the log is kept" || fail "no log after the Lua error"
# 4. A simulation that diverges (its state NaN) on the worker ranks.
diverging() {  # diverging NAME EXECUTOR
  cat > "$work/$1.cfg" <<CFG
name = "$1";
seed = 1;
plugins = ["$fixtures/skillforge_simulator_diverging.so"];
simulator = { name = "diverging"; mode = "nan"; every = 3; };
behaviour = { file = "$src/behaviors/side_kick_left.xml"; slots = ["strike"]; };
objective = "sideKick";
experiment = { numExp = 1; waitAfter = 0.5; };
algorithm = "random";
budget = { evaluations = 12; };
executor = { name = "$2"; };
CFG
  echo "$work/$1.cfg"
}
"$exe" optimize "$(diverging dv_serial serial)" --out "$work/dv_serial" > /dev/null 2>&1 || fail "the diverging serial run failed"
"${mpirun[@]}" "$exe" optimize "$(diverging dv_mpi mpi)" --out "$work/dv_mpi" > "$work/dv_mpi.out" 2>&1; code=$?
diverged=$(grep -c "the simulation diverged" "$work/dv_mpi/log.csv" 2>/dev/null || echo 0)
[ "$code" -eq 0 ] && [ "$diverged" -ge 1 ] && cmp -s "$work/dv_serial/log.csv" "$work/dv_mpi/log.csv" \
  && ok "a diverging simulation on the workers fails $diverged of 12 evaluations, the run goes on, the serial log" \
  || fail "diverging on MPI: exit $code, $diverged diverged: $(tail -2 "$work/dv_mpi.out")"
exit $failed
