#!/bin/sh
# --accel board means the board in every command: without the PL, one error line naming the missing device, exit
# status 1, and no output written; fallback to software only under auto or with --on-fault fallback. --search
# flann is what runs under auto without a board; the twin's fault injection needs --accel sim.
# usage: accel_choice_test.sh COVIS DATA_DIR WORK_DIR
covis=$1
data=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work/noboard" && cd "$work" || exit 1
. "$here/cases.sh"
box=$data/opencv-box/box.png
scene=$data/opencv-box/box_in_scene.png
board="--accel board --uio-root $work/noboard"

# expect_no_board DEVICE OUTPUT ARGS...: exit 1, one stderr line naming DEVICE, OUTPUT not created.
expect_no_board() {
  device=$1
  output=$2
  shift 2
  run_covis 1 "$@" && one_error_line "$@" || return
  grep -q -- "--accel board: no UIO device named '$device'" err.txt || fail "covis $*: stderr does not name $device"
  if [ -n "$output" ] && [ -e "$output" ]; then fail "covis $* left $output behind"; fi
}

# expect_status RC REGEX ARGS...: exit status RC and stdout+stderr matching REGEX.
expect_status() {
  want=$1
  pattern=$2
  shift 2
  run_covis "$want" "$@" || return
  cat out.txt err.txt | grep -Eq -- "$pattern" || { fail "covis $*: output does not match '$pattern'"; sed 's/^/    stdout: /' out.txt; }
}

# shellcheck disable=SC2086  # $board is several words on purpose
{
  expect_no_board fast_accel fast.csv fast --image "$box" --csv fast.csv $board
  expect_no_board orb_level_accel orb.png orb --image "$box" --out orb.png $board
  expect_no_board match_accel match.csv match --query "$box" --train "$scene" --csv match.csv $board
  expect_no_board orb_level_accel sfm-out sfm --data "$data/kitti07-mini" --frames 3 --out sfm-out $board
  expect_no_board orb_level_accel slam-out slam --data "$data/7scenes-redkitchen" --frames 3 --out slam-out $board
  expect_no_board match_accel demo-out demo --frames 10 --size 320x240 --out demo-out $board
  expect_no_board match_accel rec.json recognize --model "$data/pcl/milk.pcd" --scene "$data/pcl/milk_cartoon_all_small_clorox.pcd" --json rec.json $board
  # Under auto, and with --on-fault fallback, the same commands run in software and say so.
  expect_status 0 "ORB ran in software \(no UIO device 'orb_level_accel'" orb --image "$box" --accel auto --uio-root "$work/noboard"
  expect_status 0 "warning: ORB accelerator failed: --accel board: no UIO device" orb --image "$box" $board --on-fault fallback
  expect_status 0 "ORB: software, 8 calls \(no UIO device 'orb_level_accel'" sfm --data "$data/kitti07-mini" --frames 8 --out sfm-auto --accel auto --uio-root "$work/noboard"
  grep -q "ORB: software, 8 calls" sfm-auto/report.txt || { failed=$((failed + 1)); echo "FAIL: sfm-auto/report.txt does not say what ran"; }
  cases=$((cases + 1))
  # --search flann is the software search under auto without a board, as --accel off does.
  expect_status 0 "backend flann" match --query "$box" --train "$scene" --search flann --uio-root "$work/noboard"
  expect_status 0 "backend bf" match --query "$box" --train "$scene" --uio-root "$work/noboard"
  # Options that only mean something elsewhere are refused.
  expect_status 2 "--twin-faults / --twin-fault-seed inject faults into the twin; they need --accel sim" orb --image "$box" --accel off --twin-faults 0.001
  expect_status 2 "option --max-faults counts faults survived by falling back" orb --image "$box" $board --max-faults 3
  expect_status 2 "option --on-fault must be one of" orb --image "$box" --on-fault maybe
}

finish
