# Shared by the CLI test scripts (sourced after `covis` is set): the case counters, the failure report, one run of
# covis with its exit status checked, and the closing line ctest matches ("all N cases passed").
cases=0
failed=0

fail() {
  failed=$((failed + 1))
  echo "FAIL: $1"
  sed 's/^/    stderr: /' err.txt
}

# run_covis RC ARGS...: one case; covis's stdout in out.txt, stderr in err.txt. Fails (returns 1) on another status.
run_covis() {
  want=$1
  shift
  cases=$((cases + 1))
  "$covis" "$@" >out.txt 2>err.txt
  rc=$?
  if [ "$rc" -ne "$want" ]; then fail "covis $* exited $rc, expected $want"; return 1; fi
}

# one_error_line ARGS...: stderr holds exactly one line (ARGS name the case).
one_error_line() {
  [ "$(wc -l <err.txt)" -eq 1 ] || { fail "covis $* wrote $(wc -l <err.txt) stderr lines, expected 1"; return 1; }
}

finish() {
  echo "$cases cases, $failed failed"
  [ "$failed" -eq 0 ] && echo "all $cases cases passed"
  [ "$failed" -eq 0 ]
}
