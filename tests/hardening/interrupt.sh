#!/usr/bin/env bash
# Ctrl-C (SIGINT) during a long run.
# study: stops cleanly (exit 130), says how many profiles are committed and the
#   exact command that resumes; the store keeps them; running that command
#   finishes the study and the store then holds every profile once.
# simulate: stops starting profiles, exits 130 saying how many had finished,
#   that nothing was written and how to get a resumable run (flexride study); an
#   existing output is left untouched (atomic outputs), with no temporary behind.
# Usage: interrupt.sh FLEXRIDE SCRATCH_DIR   (from the source tree)
set -u
set -m # job control: background jobs get SIGINT (not ignored as without it)
fr=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail=0
cat >"$dir/long.yaml" <<EOS
flexride_study: 1
model: $PWD/examples/quarter-car.yaml
speeds_kmh: {from: 30, to: 100, step: 10}
roads: [good]
method: modal
simulation: {length_m: 60, run_in_m: 10}
profiles: 1000  # ~4 s on one thread: still running at the SIGINT after 1 s
EOS
"$fr" study "$dir/long.yaml" --db "$dir/long.db" --threads 1 --quiet >"$dir/out1" 2>"$dir/err1" &
pid=$!
sleep 1
kill -INT $pid
wait $pid
rc=$?
want="Continue with: flexride study $dir/long.yaml --resume --db $dir/long.db"
if [ $rc -ne 130 ]; then
  echo "FAIL study: exit $rc after SIGINT (expected 130)"; cat "$dir/err1"; fail=1
elif ! grep -q "^flexride study: stopped with [0-9]* of 8 cases finished; [0-9]* profiles are committed in $dir/long.db\.$" "$dir/err1" ||
     ! grep -qF "$want" "$dir/err1"; then
  echo "FAIL study: message after SIGINT:"; cat "$dir/err1"; fail=1
else
  echo "ok   study: SIGINT -> exit 130: $(head -1 "$dir/err1")"
fi
[ -e "$dir/long.db" ] || { echo "FAIL study: no store after SIGINT"; fail=1; }
# resume with the command it printed
"$fr" study "$dir/long.yaml" --resume --db "$dir/long.db" --threads 1 --quiet >"$dir/out2" 2>"$dir/err2"
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL study --resume: exit $rc"; cat "$dir/err2"; fail=1; fi
"$fr" results "$dir/long.db" --csv "$dir/csv" >/dev/null 2>&1 || { echo "FAIL results"; fail=1; }
rows=$(($(wc -l <"$dir/csv/profiles.csv") - 1))
uniq=$(tail -n +2 "$dir/csv/profiles.csv" | cut -d, -f1-3 | sort -u | wc -l)
if [ "$rows" -ne 16000 ] || [ "$uniq" -ne 16000 ]; then
  echo "FAIL study: after resume $rows rows ($uniq distinct), expected 8 cases x 1000 profiles x 2 observations = 16000"
  fail=1
else
  echo "ok   study --resume: finished, 16000 profile rows, each once"
fi

# simulate: SIGINT during the run; the previous --out result must survive.
mkdir -p "$dir/sim"
echo '{"previous": "complete"}' >"$dir/sim/simulate.json"
"$fr" simulate examples/urban-bus.yaml --profiles 400 --length 100 --threads 1 --out "$dir/sim" \
  >/dev/null 2>"$dir/err3" &
pid=$!
sleep 1
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 0 ]; then
  echo "FAIL simulate: finished before SIGINT (make the run longer)"; fail=1
elif [ $rc -ne 130 ] || ! grep -q "^flexride: simulate: interrupted after [0-9]* of 400 profiles; nothing was written.*--resume" "$dir/err3"; then
  echo "FAIL simulate: exit $rc (expected 130) or no interruption message: $(cat "$dir/err3")"; fail=1
elif [ "$(cat "$dir/sim/simulate.json")" != '{"previous": "complete"}' ] ||
     [ "$(find "$dir/sim" -name '*.tmp*' | wc -l)" -ne 0 ]; then
  echo "FAIL simulate: output modified or temporary left after SIGINT"; fail=1
else
  echo "ok   simulate: SIGINT -> exit $rc, previous output untouched"
fi
exit $fail
