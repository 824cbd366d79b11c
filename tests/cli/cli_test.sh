#!/usr/bin/env bash
# The command line as a user and a script call it: exit status (0 ok, 1 bad
# input, 2 wrong usage), messages naming file and line, and --json output.
set -u
bin=${ST_BIN:?}; data=${ST_DATA:?}; structures=${ST_STRUCTURES:?}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
. "$(dirname "$0")/lib.sh"
expect_help_default() {  # name file option default: the option's line in --help shows its default
  if grep -E -- "^ *(-[a-z], *)?$3( |,)" "$2" | grep -qF -- "$4"; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL $1: no '$3 ... $4' line in:"; head -60 "$2"; fi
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
check info-gss 0 "$bin" info "$tmp/mini.gss" --json --nm-per-unit 1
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

# One option vocabulary: every command that takes a genome lists the same
# options, with their defaults, in --help.
builtin_opts="--preset:human --seed:1 --threads:0"
import_opts="--format:auto --nm-per-unit:0 --nucleus-diameter:6000 --assembly --bin-size:0"
for c in generate info convert plan render tour; do
  check "help-$c" 0 "$bin" $c --help
  case $c in generate) opts=$builtin_opts ;; convert) opts=$import_opts ;; *) opts="$builtin_opts $import_opts" ;; esac
  for o in $opts; do
    name=${o%%:*}; default=${o#*:}
    if [ "$default" = "$o" ]; then expect_text "help-$c$name" "$tmp/out" "$name"
    else expect_help_default "help-$c$name" "$tmp/out" "$name" "=$default"; fi
  done
done
for c in generate convert; do
  check "help-$c-output-format" 0 "$bin" $c --help; expect_help_default "help-$c--output-format" "$tmp/out" --output-format "=auto"
done

# An imported cell with its physical scale, the same for info and plan.
cell=$structures/gm12878_cell1_chr1-9.3dg
check plan-cell 0 "$bin" plan "$cell" --nm-per-unit 1000 --assembly hg19 --json
p1000=$(jq -c .focus.point_nm "$tmp/out")
check plan-cell-2000 0 "$bin" plan "$cell" --nm-per-unit 2000 --assembly hg19 --json
p2000=$(jq -c .focus.point_nm "$tmp/out")
expect_eq plan-scales-coordinates "$(jq -n --argjson a "$p1000" --argjson b "$p2000" '[range(3) | (($b[.] - 2 * $a[.]) | fabs) <= 1e-4 * ($a[.] | fabs) + 1e-3] | all')" true
check plan-cell-fit 0 "$bin" plan "$cell" --assembly hg19 --json
expect_text plan-cell-fit-note "$tmp/err" "fitted the structure to a 6000 nm nucleus"
if [ "$(jq -c .focus.point_nm "$tmp/out")" != "$p1000" ]; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL plan-cell-fit: --nm-per-unit changed nothing"; fi
check info-cell-1000 0 "$bin" info "$cell" --nm-per-unit 1000 --assembly hg19 --json
expect_eq info-cell-assembly "$(jq -r .assembly "$tmp/out")" hg19
expect_text info-cell-note "$tmp/out" "1000 nm per unit, as given"
expect_eq plan-point-in-info-box "$(jq --argjson p "$p1000" '[range(3) as $i | .bounding_box_nm.min[$i] <= $p[$i] and $p[$i] <= .bounding_box_nm.max[$i]] | all' "$tmp/out")" true
check info-format 0 "$bin" info "$cell" --format 3dg --json
expect_eq info-format-loci "$(jq '.levels[1].count' "$tmp/out")" "$(wc -l < "$cell")"
check info-bad-format 2 "$bin" info "$cell" --format xyz
expect_text info-bad-format-msg "$tmp/err" "unknown format 'xyz'"
check bad-nm-per-unit 2 "$bin" info "$cell" --nm-per-unit ten
expect_text bad-nm-per-unit-msg "$tmp/err" "--nm-per-unit: 'ten' is not a number"
check bad-nm-per-unit-plan 2 "$bin" plan "$cell" --nm-per-unit ten
check negative-nm-per-unit 2 "$bin" render "$cell" --nm-per-unit -5 -o "$tmp/x.png"
check import-needs-file 2 "$bin" plan --preset mini --nm-per-unit 1000
expect_text import-needs-file-msg "$tmp/err" "--nm-per-unit requires GENOME"
check preset-with-file 2 "$bin" info "$cell" --preset mini
check threads 0 "$bin" info --preset mini --threads 1 --no-cache --json
expect_eq threads-chroms "$(jq '.chromosomes | length' "$tmp/out")" 46

# The old names are usage errors that name the new ones.
check info-from 2 "$bin" info "$cell" --from 3dg
expect_text info-from-msg "$tmp/err" "--format"
check convert-from 2 "$bin" convert "$tmp/mini.stg" "$tmp/y.gss" --from native
expect_text convert-from-msg "$tmp/err" "--format"
check info-old-scale 2 "$bin" info "$cell" --scale 1000
expect_text info-old-scale-msg "$tmp/err" "--nm-per-unit"
check convert-to 2 "$bin" convert "$tmp/mini.stg" "$tmp/y.out" --to gss
expect_text convert-to-msg "$tmp/err" "--output-format"
check generate-to 2 "$bin" generate --preset mini -o "$tmp/y.out" --to gss
expect_text generate-to-msg "$tmp/err" "--output-format"
check convert-output-format 0 "$bin" convert "$tmp/mini.stg" "$tmp/mini.out" --output-format gss
check info-converted 0 "$bin" info "$tmp/mini.out" --format gss --nm-per-unit 1 --json
expect_eq converted-nucleosomes "$(jq '.levels[3].count' "$tmp/out")" "$nuc"

# The frame: what the renderer is given, without GL.
check frame-atoms 0 "$bin" frame --preset mini --scale atoms --focus chr7 --size 320x180 --json
expect_eq frame-atoms-one-layer "$(jq '.layers | length' "$tmp/out")" 1
expect_eq frame-atoms-template "$(jq '.layers[0].template' "$tmp/out")" true
expect_eq frame-atoms-visible "$(jq '.layers[0].templates[0].visible_nucleosomes | length > 0' "$tmp/out")" true
expect_eq frame-atoms-viewport "$(jq -c '.view.viewport' "$tmp/out")" "[320,180]"
check frame-embedding 0 "$bin" frame --preset mini --scale 0.5 --json
expect_eq frame-embedding-mask "$(jq '.layers[1].masked_by' "$tmp/out")" 0
expect_eq frame-embedding-runs "$(jq '.layers[1].spheres[0].instances == ([.layers[1].spheres[0].runs[] | .[1] - .[0]] | add)' "$tmp/out")" true
check frame-cell 0 "$bin" frame "$cell" --nm-per-unit 1000 --assembly hg19 --scale chromosome --json
expect_eq frame-cell-palette "$(jq '.theme.palette | length' "$tmp/out")" 18
check frame-bad-size 2 "$bin" frame --preset mini --size 0x0

# Parameter presets (--params): a built-in one or a file as the viewer saves
# it; parameters given one by one win; a bad preset is a usage error.
check params-default 0 "$bin" frame --preset mini --scale 1 --json
expect_eq params-default-highlight "$(jq -c '[.layers[].highlight_amount | . * 100 | round]' "$tmp/out")" "[22]"
check params-teaching 0 "$bin" frame --preset mini --scale 1 --json --params teaching
expect_eq params-teaching-highlight "$(jq -c '[.layers[].highlight_amount | . * 100 | round]' "$tmp/out")" "[30]"
check params-override 0 "$bin" frame --preset mini --scale 1 --json --params teaching --next-highlight 0.5
expect_eq params-override-highlight "$(jq -c '[.layers[].highlight_amount | . * 100 | round]' "$tmp/out")" "[50]"
echo '{"params": {"highlight": 0.4, "fov": 30}}' >"$tmp/p.json"
check params-file 0 "$bin" frame --preset mini --scale 1 --json --params "$tmp/p.json"
expect_eq params-file-highlight "$(jq -c '[.layers[].highlight_amount | . * 100 | round]' "$tmp/out")" "[40]"
echo '{"params": {"highlight": 3}}' >"$tmp/bad.json"
check params-out-of-range 2 "$bin" plan --preset mini --params "$tmp/bad.json"
expect_text params-out-of-range-msg "$tmp/err" "highlight = 3 is outside [0, 1]"
echo '{"params": {"glow": 1}}' >"$tmp/bad2.json"
check params-unknown 2 "$bin" plan --preset mini --params "$tmp/bad2.json"
expect_text params-unknown-msg "$tmp/err" "unknown parameter 'glow'"

# Generated detail (issue 11): a structure is filled in to nucleosomes on
# load, marked generated in info, plan and the native file; --no-generate
# keeps the file's levels and says which levels cannot be drawn.
check info-generated 0 "$bin" info "$cell" --json
expect_eq info-generated-levels "$(jq .level_count "$tmp/out")" 4
expect_eq info-generated-marks "$(jq -c '[.levels[].generated]' "$tmp/out")" '[false,false,true,true]'
expect_eq info-generated-seed "$(jq -r '.levels[3].method + " " + (.levels[3].seed|tostring)' "$tmp/out")" "fractal-globule fill v1 1"
expect_text info-generated-note "$tmp/out" "fiber and nucleosome levels generated, not measured"
check info-generated-text 0 "$bin" info "$cell" --detail-seed 7
expect_text info-generated-text-line "$tmp/out" "generated (fractal-globule fill v1, seed 7)"
check info-no-generate 0 "$bin" info "$cell" --no-generate --json
expect_eq info-no-generate-levels "$(jq .level_count "$tmp/out")" 2
check plan-generated 0 "$bin" plan "$cell" --scale 4 --json
expect_eq plan-generated-detail "$(jq -r '.generated_detail | startswith("fiber and nucleosome levels generated")' "$tmp/out")" true
check plan-blank 0 "$bin" plan "$cell" --scale 3 --no-generate --json
expect_eq plan-blank-flag "$(jq -c '[.blank, .missing_levels]' "$tmp/out")" '[true,["fibers"]]'
check plan-read-levels 0 "$bin" plan "$cell" --scale 1 --json
expect_eq plan-read-levels-detail "$(jq -c .generated_detail "$tmp/out")" null
check convert-generated 0 "$bin" convert "$cell" "$tmp/cell.stg"
check info-stg-generated 0 "$bin" info "$tmp/cell.stg" --json
expect_eq info-stg-generated-marks "$(jq -c '[.levels[].generated]' "$tmp/out")" '[false,false,true,true]'
# Every format the readers know, through the command line (detected by content
# where the extension says nothing), and convert to the three written ones.
for f in ndb/gm12878_chr1_two_models.ndb n3d/gm12878_two_chromosomes_3_models.n3d nucle3d/gm12878_converter_layout.nucle3d \
         sw/gm12878_two_traces.sw g3d/gm12878_chr1_2mb.g3d cmm/chrom3d_chr18_diploid.cmm bead_pdb/nucdyn_plain.pdb \
         cndb/openmichrom_3frames.cndb; do
  n=$(basename "$f"); n=${n%.*}
  check "format-$n" 0 "$bin" info "$data/$f" --json --no-generate
  expect_eq "format-$n-loci" "$(jq '.levels[1].count > 0' "$tmp/out")" true
  cp "$data/$f" "$tmp/noext_$n"
  check "format-$n-by-content" 0 "$bin" info "$tmp/noext_$n" --json --no-generate
  check "format-$n-convert" 0 "$bin" convert "$data/$f" "$tmp/$n.3dg" --no-generate
done
check format-models 0 "$bin" info "$data/sw/gm12878_two_traces.sw" --json --model 2 --no-generate
expect_eq format-models-count "$(jq -c '[.models, .model]' "$tmp/out")" '[2,2]'
check format-model-out-of-range 1 "$bin" info "$data/sw/gm12878_two_traces.sw" --model 9
expect_text format-model-out-of-range-msg "$tmp/err" "--model 9: the file holds 2 models"
check format-cannot-write 2 "$bin" convert "$cell" "$tmp/x.ndb"
expect_text format-cannot-write-msg "$tmp/err" "writes only native, gss, 3dg"

echo "cli: $pass passed, $fail failed"
[ "$fail" = 0 ]
