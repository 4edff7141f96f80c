#!/bin/sh
# Bad input given to each covis command must end in exactly one error line on stderr and exit status 2, before any
# work, and must leave the user's files as they were.
# usage: bad_input_test.sh COVIS WITH_TWIN(0|1) WORK_DIR
covis=$1
twin=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/cases.sh"

# expect REGEX ARGS...: exit status 2 and one stderr line matching REGEX.
expect() {
  pattern=$1
  shift
  run_covis 2 "$@" && one_error_line "$@" || return
  grep -Eq -- "$pattern" err.txt || fail "covis $*: stderr does not match '$pattern'"
}

# expect_ok REGEX ARGS...: exit status 0 and stdout matching REGEX.
expect_ok() {
  pattern=$1
  shift
  run_covis 0 "$@" || return
  grep -Eq -- "$pattern" out.txt || { fail "covis $*: stdout does not match '$pattern'"; sed 's/^/    stdout: /' out.txt; }
}

# unchanged FILE TEXT: the file still holds TEXT.
unchanged() {
  cases=$((cases + 1))
  [ "$(cat "$1")" = "$2" ] || { echo "FAIL: $1 was changed"; failed=$((failed + 1)); }
}

# Inputs: a 64x64 grey image, a 1x1 one, a PNG whose header claims 40000x40000, KITTI poses with and without
# times.txt beside them, a sequence folder.
printf 'P5\n128 128\n255\n' >img.pgm && head -c 16384 /dev/urandom >>img.pgm
printf 'P5\n1 1\n255\n\200' >tiny.pgm
# huge.png: a valid PNG (CRCs right, one IDAT) whose IHDR says 40000x40000, which OpenCV meets with its
# CV_IO_MAX_IMAGE_PIXELS assertion.
printf '\211PNG\015\012\032\012\000\000\000\015IHDR\000\000\234\100\000\000\234\100\010\000\000\000\000tgQ\331\000\000\000\014IDATx\234c\140\240\075\000\000\000d\000\001\206d\0745\000\000\000\000IEND\256B\140\202' >huge.png
mkdir -p stamped unstamped seq
i=0
while [ $i -lt 10 ]; do
  echo "1 0 0 $i 0 1 0 0 0 0 1 0" >>stamped/poses.txt
  echo "$i.0e-1" >>stamped/times.txt
  i=$((i + 1))
done
cp stamped/poses.txt unstamped/poses.txt
echo "keep me" >existing.png

# 1. Every numeric option has a range, checked before any work.
expect "option --threads must be in 0\.\.256, got '100000'" recognize --model m.pcd --scene s.pcd --threads 100000
expect "option --descr-rad must be in" recognize --model m.pcd --scene s.pcd --descr-rad 0
expect "option --cg-thresh expects a number" recognize --model m.pcd --scene s.pcd --cg-thresh nan
expect "option --runs must be in 1\.\.100" bench recognize --runs 0
expect "option --threshold must be in 0\.\.255" fast --image img.pgm --threshold 300
expect "option --nlevels must be in 1\.\.8" orb --image img.pgm --nlevels 9
expect "option --nfeatures must be in" orb --image img.pgm --nfeatures 0
expect "option --k must be in 1\.\.4" match --query img.pgm --train img.pgm --k 9
expect "option --lsh must be in 0\.\.64" match --query img.pgm --train img.pgm --lsh 12,20,999
expect "option --trees must be in 1\.\.64" match --query img.pgm --train img.pgm --trees 0
expect "option --checks must be in" match --query img.pgm --train img.pgm --checks 99999999999
expect "option --frames must be in 10\.\.2000" demo --frames 100000
expect "option --size width must be in" demo --size 100000x480
expect "option --seed must be in" demo --seed -1
expect "option --ba-window must be in" sfm --data seq --out o --ba-window 0
expect "option --features must be in" sfm --data seq --out o --features 0
expect "option --features must be in" slam --data seq --out o --features 0
expect "option --depth-range must be in" slam --data seq --out o --depth-range 0.3,1e9
expect "option --seed must be in" slam --data seq --out o --seed -5
expect "option --map-voxel must be in" slam --data seq --out o --map-voxel 0
expect "option --color-intrinsics: width and height must be in" slam --data seq --out o --color-intrinsics 525,525,319.5,239.5,1e300,480
expect "option --width must be in 16\.\.8192" synth --out o --width 100000
expect "option --frames must be in 2\.\.100000" synth --out o --frames 1
expect "option --max-dt must be in" eval ate --est stamped/poses.txt --ref stamped/poses.txt --max-dt 0
expect "option --delta must be in" eval rpe --est stamped/poses.txt --ref stamped/poses.txt --delta inf
expect "option --accel-timeout-ms must be in 1\.\.600000" info --accel-timeout-ms 0
expect "option --reset-gpio: line 4294967350 must be in 0\.\.65535" info --reset-gpio gpiochip0:4294967350
expect "option --reset-gpio expects CHIP:LINE" info --reset-gpio gpiochip0:-1
if [ "$twin" = 1 ]; then
  expect "option --size width must be in" demo-fast --size 100000x100000
  expect "option --threshold must be in 0\.\.255" cosim fast --threshold 999
  expect "option --stall must be in" cosim orb --backpressure 1 --stall 5
  expect "option --k must be in 1\.\.4" cosim match --k 0
  expect "tiny.pgm: 1x1 is too small for 8 pyramid levels" orb --image tiny.pgm --accel sim
fi

# 2. Trajectories: identical ones give 0; real stamps against frame indices are refused, not paired by accident.
expect_ok "ate_rmse_m 0\.000000" eval ate --est stamped/poses.txt --ref stamped/poses.txt
expect_ok "ate_rmse_m 0\.000000" eval ate --est unstamped/poses.txt --ref unstamped/poses.txt
expect "unstamped/poses.txt is KITTI without time stamps" eval ate --est unstamped/poses.txt --ref stamped/poses.txt
expect "unstamped/poses.txt is KITTI without time stamps" eval rpe --est stamped/poses.txt --ref unstamped/poses.txt
expect_ok "ate_rmse_m 0\.000000" eval ate --est unstamped/poses.txt --est-times stamped/times.txt --ref stamped/poses.txt

# 3. Outputs: an existing file needs --force; two outputs, or an output and an input, never name one file.
expect "--out 'existing.png' exists; pass --force" fast --image img.pgm --out existing.png
unchanged existing.png "keep me"
expect "--out and --save name the same file" orb --image img.pgm --save f.png --out f.png
expect "--out and --json name the same file" recognize --model m.pcd --scene s.pcd --json f.json --out ./f.json
expect "output --out 'img.pgm' is the input --image" fast --image img.pgm --out img.pgm --force
expect "output --csv 'img.pgm' is the input --train" match --query tiny.pgm --train img.pgm --csv img.pgm --force
expect "--csv 'existing.png' exists; pass --force" match --query img.pgm --train img.pgm --csv existing.png
unchanged existing.png "keep me"
expect "output folder --out 'seq' holds the input --data" sfm --data seq --out seq --force
expect "output folder --out 'seq/' holds the input --data" slam --data seq --out seq/ --force
touch seq/calib.txt
expect "output folder --out 'seq' holds the input --calib" sfm --data camera:0 --calib seq/calib.txt --out seq --force
if [ "$twin" = 1 ]; then
  expect "--out 'existing.png' exists; pass --force" demo-fast --out existing.png
  unchanged existing.png "keep me"
fi

# 4. Files that would crash a decoder or fill memory: one line naming the file.
expect "header declares 40000x40000 pixels" fast --image huge.png
expect "header declares 40000x40000 pixels" orb --image huge.png
expect "header declares 40000x40000 pixels" match --query huge.png --train img.pgm
expect "tiny.pgm: 1x1 is too small for ORB" match --query tiny.pgm --train img.pgm
expect "tiny.pgm: 1x1 is too small for 8 pyramid levels" orb --image tiny.pgm --accel off
expect "/dev/zero:1: line longer than" eval ate --est /dev/zero --ref stamped/poses.txt
ln -s /dev/zero zero.yml
expect "feature file zero.yml is not a regular file" match --query zero.yml --train img.pgm

finish
