#!/usr/bin/env bash
# The command line as a user and a script call it: exit status (0 ok, 1 bad
# input, 2 wrong usage), messages naming file and line, and --json output.
set -u
bin=${ST_BIN:?}; data=${ST_DATA:?}; structures=${ST_STRUCTURES:?}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
pass=0; fail=0
check() {  # name expected_status command...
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

check help 0 "$bin" --help
for c in generate info convert; do check "help-$c" 0 "$bin" $c --help; done
check no-subcommand 2 "$bin"
check unknown-option 2 "$bin" info --frobnicate
check unknown-preset 2 "$bin" generate --preset nope -o "$tmp/x.stg"
expect_text unknown-preset-msg "$tmp/err" "unknown preset 'nope'"
check convert-needs-two 2 "$bin" convert only-one.gss
check missing-file 1 "$bin" info "$tmp/none.gss"
expect_text missing-file-msg "$tmp/err" "$tmp/none.gss: cannot open"
check malformed 1 "$bin" info "$data/malformed/wrong_count.gss"
expect_text malformed-msg "$tmp/err" "wrong_count.gss:6: <cs>1 block from line 2 declares <lt>3</lt> but has 2 unit lines"
check malformed-3dg 1 "$bin" info "$data/malformed/inf.3dg"
expect_text malformed-3dg-msg "$tmp/err" "inf.3dg:2: coordinate 'inf' is not finite"

check generate 0 "$bin" generate --preset mini --seed 3 -o "$tmp/mini.stg"
test -f "$tmp/mini.stg" && ! ls "$tmp"/mini.stg.tmp.* >/dev/null 2>&1; expect_eq no-temp-left $? 0
check info-json 0 "$bin" info "$tmp/mini.stg" --json
expect_eq chromosomes "$(jq '.chromosomes | length' "$tmp/out")" 46
expect_eq levels "$(jq -r '[.levels[].name] | join(",")' "$tmp/out")" "chromosome,locus,fiber,nucleosome"
expect_eq chr1-copies "$(jq -r '[.chromosomes[] | select(.name=="chr1") | .copy] | join(",")' "$tmp/out")" "maternal,paternal"
nuc=$(jq '.levels[3].count' "$tmp/out")
check convert-gss 0 "$bin" convert "$tmp/mini.stg" "$tmp/mini.gss"
check info-gss 0 "$bin" info "$tmp/mini.gss" --json --scale 1
expect_eq gss-nucleosomes "$(jq '.levels[3].count' "$tmp/out")" "$nuc"
expect_eq gss-bp "$(jq '[.chromosomes[].bp_covered] | add' "$tmp/out")" "$("$bin" info "$tmp/mini.stg" --json | jq '[.chromosomes[].bp_covered] | add')"
check convert-3dg 0 "$bin" convert "$tmp/mini.stg" "$tmp/mini.3dg"
check convert-bad-ext 2 "$bin" convert "$tmp/mini.stg" "$tmp/mini.xyz"

check info-dipc 0 "$bin" info "$data/3dg/dipc_excerpt.3dg" --json
expect_eq dipc-loci "$(jq '.levels[1].count' "$tmp/out")" 32
expect_eq dipc-chroms "$(jq -r '[.chromosomes[] | "\(.name):\(.copy)"] | join(",")' "$tmp/out")" "chr1:maternal,chr1:paternal"
check info-real-cell 0 "$bin" info "$structures/gm12878_cell1_chr1-9.3dg" --json
expect_eq real-cell-chroms "$(jq '.chromosomes | length' "$tmp/out")" 18
expect_eq real-cell-loci "$(jq '.levels[1].count' "$tmp/out")" "$(wc -l < "$structures/gm12878_cell1_chr1-9.3dg")"
check info-text 0 "$bin" info "$data/gss/single_level_0based.gss"
expect_text info-note "$tmp/err" "fitted the structure to a 6000 nm nucleus"
expect_text info-summary "$tmp/out" "chromosomes: 2"

check builtin-first 0 "$bin" info --preset mini
expect_text builtin-generated "$tmp/err" "generated and cached"
check builtin-second 0 "$bin" info --preset mini
expect_text builtin-cached "$tmp/err" "loaded from cache"
printf 'garbage' > "$(ls "$XDG_CACHE_HOME"/scaletrotter/*.stg | head -1)"
check builtin-corrupt 0 "$bin" info --preset mini
expect_text builtin-regenerated "$tmp/err" "regenerating"

echo "cli: $pass passed, $fail failed"
[ "$fail" = 0 ]
