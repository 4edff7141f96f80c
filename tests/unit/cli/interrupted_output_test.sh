#!/bin/sh
# A report folder holds one complete run or nothing new: covis sfm killed at any time (Ctrl-C, SIGTERM, a file size
# limit) leaves --out as it was, and --force replaces the old run as a whole, never mixing two runs' files.
# usage: interrupted_output_test.sh COVIS DATA_DIR WORK_DIR (the environment variable COVIS_DATA_DIR overrides DATA_DIR)
covis=$1
data=${COVIS_DATA_DIR:-$2}/kitti07-mini
work=$3
rm -rf "$work" && mkdir -p "$work/out" && cd "$work" || exit 1
[ -d "$data/image_0" ] || { echo "kitti07-mini not found in $2 (set COVIS_DATA_DIR)"; exit 1; }
cases=0
failed=0

fail() {
  failed=$((failed + 1))
  echo "FAIL: $1"
}

# sfm FRAMES ARGS...: the run every case uses (software path, no progress lines).
sfm() {
  frames=$1
  shift
  "$covis" sfm --data "$data" --frames "$frames" --accel off --quiet "$@"
}

# lines_after_header FILE: the lines of map.ply's body.
lines_after_header() {
  sed '1,/^end_header$/d' "$1" | wc -l
}

# run_frames DIR: how many frames the run in DIR covered, from report.txt ("frames N, ...").
run_frames() {
  sed -n 's/^frames \([0-9]*\),.*/\1/p' "$1/report.txt"
}

# complete DIR: DIR holds every file of one run and nothing else: the manifest lists exactly the files there,
# report.txt, frames.csv, trajectory.tum and map.ply agree with each other, no temporary is left.
complete() {
  d=$1
  [ -f "$d/covis-manifest.txt" ] || { echo "  $d: no covis-manifest.txt"; return 1; }
  [ -f "$d/report.txt" ] || { echo "  $d: no report.txt"; return 1; }
  listed=$(sed 1d "$d/covis-manifest.txt" | sort)
  present=$(cd "$d" && find . -type f ! -name covis-manifest.txt | sed 's|^\./||' | sort)
  [ "$listed" = "$present" ] || { echo "  $d: files differ from its manifest:"; echo "$listed" >listed.txt; echo "$present" >present.txt; diff listed.txt present.txt | sed 's/^/    /'; return 1; }
  n=$(run_frames "$d")
  tracked=$(sed -n 's/^frames [0-9]*, tracked \([0-9]*\),.*/\1/p' "$d/report.txt")
  [ "$(($(wc -l <"$d/frames.csv") - 1))" = "$n" ] || { echo "  $d: frames.csv is not the run of report.txt ($n frames)"; return 1; }
  [ "$(($(wc -l <"$d/trajectory.tum") - 1))" = "$tracked" ] || { echo "  $d: trajectory.tum is not the run of report.txt"; return 1; }
  vertices=$(sed -n 's/^element vertex //p' "$d/map.ply")
  [ "$(lines_after_header "$d/map.ply")" = "$vertices" ] || { echo "  $d: map.ply holds fewer vertices than its header says"; return 1; }
  return 0
}

# 1. A first complete run (with colmap/) to replace.
cases=$((cases + 1))
sfm 16 --colmap --out out/run >log.txt 2>&1 || fail "the first run exited $?"
complete out/run || fail "the first run is not complete"
[ -d out/run/colmap ] || fail "the first run has no colmap/"

# observe WHEN: out/run is one complete run of 12 or 16 frames.
observe() {
  if complete out/run; then
    n=$(run_frames out/run)
    [ "$n" = 12 ] || [ "$n" = 16 ] || fail "$1: out/run holds a $n-frame run"
  else
    fail "$1: out/run is not one complete run"
  fi
}

# started: a file of the run is written (the shell's own tests only, so that the check takes no time of its own).
started() {
  for f in out/run/* out/run.partial-*/*; do
    [ "$f" -nt stamp ] && return 0
  done
  return 1
}

# 2. --force runs of 12 and 16 frames in turn, each over the other's output: from the moment a run writes its first
# file it is stopped (SIGSTOP) after a few steps of 2 ms and out/run checked while it stands, then killed with
# SIGINT, SIGTERM or SIGKILL after a growing number of steps. At every stop and after every end, out/run is the old
# run or the new one, complete; an interrupted run leaves nothing but out/run.partial-* beside it.
killed=0
finished=0
runs=0
for steps in 0 1 2 3 4 5 6 7 8 10 12 16; do
  runs=$((runs + 1))
  frames=$((12 + 4 * (runs % 2)))
  case $((runs % 3)) in
    0) signal=INT ;;
    1) signal=TERM ;;
    *) signal=KILL ;;
  esac
  cases=$((cases + 1))
  rm -rf out/run.partial-*
  touch stamp
  # covis itself in the background (not through the shell function, whose subshell would take the signal).
  "$covis" sfm --data "$data" --frames "$frames" --accel off --quiet --force --out out/run >log.txt 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && ! started; do :; done
  step=0
  while [ "$step" -lt "$steps" ] && kill -STOP "$pid" 2>/dev/null; do
    observe "a $frames-frame run stopped at step $step"
    kill -CONT "$pid" 2>/dev/null
    sleep 0.002
    step=$((step + 1))
  done
  kill -"$signal" "$pid" 2>/dev/null
  { wait "$pid"; } 2>/dev/null
  rc=$?
  observe "a $frames-frame run after SIG$signal at step $steps (exit $rc)"
  if [ "$rc" -eq 0 ]; then
    finished=$((finished + 1))
    [ "$(run_frames out/run)" = "$frames" ] || fail "a $frames-frame run ended well but out/run holds another"
    for p in out/run.partial-*; do
      [ ! -e "$p" ] || fail "a run that ended well left $p"
    done
  else
    killed=$((killed + 1))
  fi
done
echo "$runs interrupted runs: $killed killed while writing, $finished finished before the signal"

# 3. --force over the 12-frame run with colmap/ leaves only the new run's files.
cases=$((cases + 1))
rm -rf out/run out/run.partial-*
sfm 12 --colmap --out out/run >log.txt 2>&1
sfm 16 --force --out out/run >log.txt 2>&1 || fail "the --force run exited $?"
complete out/run && [ "$(run_frames out/run)" = 16 ] || fail "--force did not leave the new run complete"
[ ! -e out/run/colmap ] || fail "--force left the old run's colmap/ beside the new run"
[ -z "$(ls out | grep -v '^run$')" ] || fail "--force left $(ls out | grep -v '^run$') beside out/run"

# 4. A folder holding a file covis did not write is refused, --force or not, and kept as it was.
cases=$((cases + 1))
echo "my notes" >out/run/notes.txt
sfm 12 --force --out out/run >log.txt 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "--force over a folder with the user's notes.txt exited $rc, expected 2"
grep -q "holds 'notes.txt', which covis did not write" log.txt || fail "no message naming notes.txt: $(cat log.txt)"
[ "$(cat out/run/notes.txt)" = "my notes" ] && [ "$(run_frames out/run)" = 16 ] || fail "the refused run changed out/run"
rm out/run/notes.txt

# 5. A write that fails (a file size limit standing in for a full disk): exit 2 naming the file, out/run as it
# was, no staging folder, no temporary.
cases=$((cases + 1))
(trap '' XFSZ && ulimit -f 16 && sfm 12 --force --out out/run) >log.txt 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "a run that could not write exited $rc, expected 2: $(cat log.txt)"
grep -Eq "cannot write .*out/run\.partial-[0-9]+/[a-z_.]+: File too large" log.txt || fail "no message naming the file: $(cat log.txt)"
complete out/run && [ "$(run_frames out/run)" = 16 ] || fail "the failed run changed out/run"
[ -z "$(ls -A out | grep -v '^run$')" ] || fail "the failed run left $(ls -A out | grep -v '^run$')"
[ -z "$(find out -name '.*.tmp-*')" ] || fail "the failed run left $(find out -name '.*.tmp-*')"

if [ "$failed" -eq 0 ]; then
  echo "all $cases cases passed"
else
  echo "$failed failures in $cases cases"
  exit 1
fi
