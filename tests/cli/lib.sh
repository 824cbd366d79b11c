# The checks the CLI test scripts share (sourced): each counts into pass and
# fail, and the script ends with `finish`. Needs $tmp, a scratch folder.
pass=0; fail=0
check() {  # name expected_status command...: runs it, output in $tmp/out and $tmp/err
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
  if [ "$got" = "$want" ]; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL $name: status $got, expected $want"; cat "$tmp/err"; fi
}
expect_text() {  # name file text
  if grep -qF -- "$3" "$2"; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL $1: '$3' not in output:"; head -20 "$2"; fi
}
expect_eq() {  # name got want
  if [ "$2" = "$3" ]; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL $1: got '$2', expected '$3'"; fi
}
