#!/usr/bin/env bash
# Tracks, highlights and gene tables on the command line: exit status (1 for
# a missing or malformed track, naming file:line; 2 for a bad option) and
# what `frame --json` says is shown. GL-free (frame and plan only).
set -u
bin=${ST_BIN:?}; data=${ST_DATA:?}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
. "$(dirname "$0")/lib.sh"
mini=(--preset mini)
map=viridis; other=magma

check missing-track 1 "$bin" frame "${mini[@]}" --track "$tmp/none.bedGraph"
expect_text missing-track-msg "$tmp/err" "$tmp/none.bedGraph: cannot open"
check malformed-track 1 "$bin" frame "${mini[@]}" --track "$data/tracks/bad_end.bedGraph"
expect_text malformed-track-msg "$tmp/err" "bad_end.bedGraph:2: end '2oo' is not a position"
check malformed-order 1 "$bin" frame "${mini[@]}" --track "$data/tracks/end_before_start.bedGraph"
expect_text malformed-order-msg "$tmp/err" "end_before_start.bedGraph:3: end 100 is before start 200"
check bad-colour-map 2 "$bin" frame "${mini[@]}" --track cpg --colour-map nope
expect_text bad-colour-map-names "$tmp/err" "the colour maps are $map"
check bad-range 2 "$bin" frame "${mini[@]}" --track cpg --track-range 90,10
check range-and-values 2 "$bin" frame "${mini[@]}" --track cpg --track-range 2,98 --track-values 0,1
check bad-highlight-colour 2 "$bin" frame "${mini[@]}" --highlight chr7 --highlight-colour mauve
check unknown-gene 1 "$bin" frame "${mini[@]}" --highlight NOSUCHGENE1
expect_text unknown-gene-msg "$tmp/err" "--highlight NOSUCHGENE1"
check bad-genes 1 "$bin" frame "${mini[@]}" --genes "$data/tracks/bad_genes.gtf"
expect_text bad-genes-msg "$tmp/err" "bad_genes.gtf:1:"

# Without --track nothing changes.
check plain 0 "$bin" frame "${mini[@]}" --scale 1 --json
expect_eq plain-track "$(jq -c '.track' "$tmp/out")" "null"
expect_eq plain-colouring "$(jq -r '.layers[0].colouring' "$tmp/out")" "chromosome"

check cpg 0 "$bin" frame "${mini[@]}" --scale 1 --json --track cpg
expect_eq cpg-name "$(jq -r '.track.name' "$tmp/out")" "CpG density"
expect_eq cpg-unit "$(jq -r '.track.unit' "$tmp/out")" "CpG/bp"
expect_eq cpg-map "$(jq -r '.track.colour_map' "$tmp/out")" "$map"
expect_eq cpg-scale "$(jq -c '.track.scale' "$tmp/out")" '{"percentiles":[2,98]}'
expect_eq cpg-level "$(jq -r '.track.level' "$tmp/out")" "locus"
expect_eq cpg-colouring "$(jq -r '.layers[0].colouring' "$tmp/out")" "track"
expect_eq cpg-ordered "$(jq '.track.range[0] < .track.range[1]' "$tmp/out")" "true"
expect_eq cpg-layer-range "$(jq -c '.layers[0].track_range == .track.range' "$tmp/out")" "true"
check cpg-values 0 "$bin" frame "${mini[@]}" --scale 2 --json --track cpg --track-values 0.005,0.03 --colour-map $other
expect_eq values-range "$(jq -c '.track.range' "$tmp/out")" "[0.005,0.03]"
expect_eq values-scale "$(jq -c '.track.scale' "$tmp/out")" '{"values":[0.005,0.03]}'
expect_eq values-map "$(jq -r '.track.colour_map' "$tmp/out")" "$other"
check cpg-level-is-layers 0 "$bin" frame "${mini[@]}" --scale 3 --json --track cpg
expect_eq cpg-level-layer "$(jq -r '.track.level == .layers[0].level' "$tmp/out")" "true"
check cpg-text 0 "$bin" frame "${mini[@]}" --scale 3 --track cpg
expect_text cpg-text-line "$tmp/out" "track CpG density: nucleosome level"

check bed-track 0 "$bin" frame "${mini[@]}" --scale 1 --json --track "$data/tracks/peaks.bed"
expect_eq bed-name "$(jq -r '.track.name' "$tmp/out")" "peaks"
expect_text bed-note "$tmp/out" "1 intervals on 1 chromosome this genome lacks (chrUn_KI270302v1) skipped"

check highlight 0 "$bin" frame "${mini[@]}" --scale 1 --json --highlight chr7:100,000-200,000 --highlight-colour 0,255,255
expect_eq highlight-list "$(jq -r ".highlights[0]" "$tmp/out")" "chr7:100,000-200,000"
expect_eq highlight-rgb "$(jq -c '.highlight_rgb' "$tmp/out")" "[0,1,1]"
check genes-highlight 0 "$bin" frame "${mini[@]}" --scale 1 --json --genes "$data/tracks/genes.gtf.gz" --highlight MYGENE
expect_text genes-highlight-label "$tmp/out" "MYGENE (protein_coding), chr7:90,001-200,000"
check plan-takes-them 0 "$bin" plan "${mini[@]}" --track cpg --highlight chr7

echo "cli tracks: $pass passed, $fail failed"
[ "$fail" = 0 ]
