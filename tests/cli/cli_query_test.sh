#!/usr/bin/env bash
# `scaletrotter query ...` as a user and a script call it: every command's
# JSON keys, the TSV and PNG files, and the exit status (0 ok, 1 a region that does
# not exist or lies outside its chromosome, 2 wrong usage), on the mini
# built-in genome (cached, as info takes it) and on a .3dg excerpt.
set -u
bin=${ST_BIN:?}; data=${ST_DATA:?}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
. "$(dirname "$0")/lib.sh"
expect_true() {  # name jq-filter (on $tmp/out): must print true
  expect_eq "$1" "$(jq -r "$2" "$tmp/out" 2>&1)" true
}
mini="--preset mini"
dipc=$data/3dg/dipc_excerpt.3dg

check help 0 "$bin" query --help
for c in distance neighbours distance-map contact-map ps radial; do check "help-$c" 0 "$bin" query $c --help; done
check no-query-command 2 "$bin" query
check unknown-query-command 2 "$bin" query frobnicate

# distance: copy i with copy i on the same chromosome; keys and numbers.
check distance-json 0 "$bin" query distance chr7:500,000 chr7:700kb $mini --json
expect_eq distance-keys "$(jq -r '.pairs[0] | keys | join(",")' "$tmp/out")" \
  "a,b,centroid_a_nm,centroid_b_nm,distance_nm,elements_a,elements_b,level,same_chromosome,separation_bp"
expect_eq distance-pairs "$(jq '.pairs | length' "$tmp/out")" 2
expect_eq distance-level "$(jq -r '.pairs[0].level' "$tmp/out")" nucleosome
expect_eq distance-separation "$(jq '.pairs[0].separation_bp' "$tmp/out")" 200000
expect_eq distance-copies "$(jq -r '[.pairs[] | "\(.a.copy)\(.b.copy)"] | join(",")' "$tmp/out")" "00,11"
# The distance is the one between the centroids it reports.
expect_true distance-is-centroids '.pairs[0] | ([.centroid_a_nm, .centroid_b_nm] | transpose | map((.[0]-.[1])*(.[0]-.[1])) | add | sqrt) - .distance_nm | fabs < 0.01'
check distance-text 0 "$bin" query distance chr7#0:500,000 chr7#1:500,000 $mini
expect_text distance-text-table "$tmp/out" "chr7#0:500,000"
check distance-other-chrom 0 "$bin" query distance chr1:1Mb chr2:1Mb $mini --json
expect_eq distance-other-chrom-pairs "$(jq '.pairs | length' "$tmp/out")" 4
expect_eq distance-other-chrom-sep "$(jq '.pairs[0].separation_bp' "$tmp/out")" null
check distance-outside 1 "$bin" query distance chr7:500,000 chr7:900Mb $mini
expect_text distance-outside-msg "$tmp/err" "outside chr7"
check distance-unknown-chrom 1 "$bin" query distance chrQ:1 chr7:1 $mini
expect_text distance-unknown-chrom-msg "$tmp/err" "no chromosome 'chrQ'"
check distance-unknown-gene 1 "$bin" query distance NOTAGENE1 chr7:1 $mini
check distance-gene-outside 1 "$bin" query distance EGFR chr7:1 $mini   # EGFR is at 55 Mb; mini chr7 is 1.6 Mb
check distance-backwards 1 "$bin" query distance chr7:600kb-500kb chr7:1 $mini
expect_text distance-backwards-msg "$tmp/err" "start before it ends"
check distance-missing-arg 2 "$bin" query distance chr7:1 $mini
check distance-gene 0 "$bin" query distance NOC2L CDK11B $mini --json
expect_eq distance-gene-name "$(jq -r '.a.gene' "$tmp/out")" NOC2L
# A .3dg file like info takes it: its loci filled with generated detail.
check distance-3dg 0 "$bin" query distance chr1:1.0Mb chr1:1.5Mb "$dipc" --json
expect_eq distance-3dg-pairs "$(jq '.pairs | length' "$tmp/out")" 2
check distance-3dg-loci 0 "$bin" query distance chr1:1.0Mb chr1:1.5Mb "$dipc" --no-generate --json
expect_eq distance-3dg-level "$(jq -r '.pairs[0].level' "$tmp/out")" locus

# neighbours
check neighbours-json 0 "$bin" query neighbours chr7:500,000-520,000 --radius 0.3um $mini --json
expect_eq neighbours-keys "$(jq -r 'keys | join(",")' "$tmp/out")" "command,copies,from,genome,level,radius_nm,region,timing_ms"
expect_eq neighbours-radius "$(jq '.radius_nm' "$tmp/out")" 300
expect_eq neighbours-from "$(jq -r '.from' "$tmp/out")" elements
expect_eq neighbours-copies "$(jq '.copies | length' "$tmp/out")" 2
expect_eq neighbours-run-keys "$(jq -r '.copies[0].runs[0] | keys | join(",")' "$tmp/out")" \
  "begin_bp,chromosome,copy,elements,end_bp,genes,label,min_distance_nm"
expect_true neighbours-within '[.copies[].runs[].min_distance_nm] | all(. <= 300)'
expect_true neighbours-counts '.copies | all(.elements == ([.runs[].elements] | add))'
# The region's own elements are not neighbours of it.
expect_true neighbours-excludes-self '.copies[0] as $c | [$c.runs[] | select(.chromosome == "chr7" and .copy == $c.region.copy and .begin_bp < 520000 and .end_bp > 500000)] | length == 0'
check neighbours-point 0 "$bin" query neighbours chr7#1:500,000 --radius 300 --level fiber $mini --json
expect_eq neighbours-point-from "$(jq -r '.from' "$tmp/out")" centroid
expect_eq neighbours-point-level "$(jq -r '.level' "$tmp/out")" fiber
expect_eq neighbours-point-copies "$(jq '.copies | length' "$tmp/out")" 1
check neighbours-text 0 "$bin" query neighbours chr7:500,000 $mini
expect_text neighbours-text-head "$tmp/out" "within 300 nm"
check neighbours-bad-radius 2 "$bin" query neighbours chr7:1 --radius 3parsecs $mini
check neighbours-bad-level 2 "$bin" query neighbours chr7:1 --level atom $mini
check neighbours-absent-level 1 "$bin" query neighbours chr1:1Mb --level fiber "$dipc" --no-generate
check neighbours-outside 1 "$bin" query neighbours chr7:99Mb $mini

# distance-map and contact-map: per copy, symmetric, zero diagonal; TSV with a units line.
check distance-map-json 0 "$bin" query distance-map chr21 --bin 100kb $mini --json -o "$tmp/map.tsv"
expect_eq map-count "$(jq '.maps | length' "$tmp/out")" 2
expect_eq map-keys "$(jq -r '.maps[0] | keys | join(",")' "$tmp/out")" "axis_begin_bp,axis_end_bp,empty_bins,first_bin,level,n,region,values"
n=$(jq '.maps[0].n' "$tmp/out")
len=$(jq '.maps[0].region.end_bp' "$tmp/out")
expect_eq map-n "$n" $(( (len + 99999) / 100000 ))
expect_eq map-region-is-chromosome "$len" "$("$bin" info $mini --json | jq '[.chromosomes[] | select(.name == "chr21")][0].end')"
expect_true map-square ".maps[0] | (.values | length) == .n and all(.values[]; length == $n)"
expect_true map-symmetric '.maps[0].values as $v | [range($v|length) as $i | range($v|length) as $j | $v[$i][$j] == $v[$j][$i]] | all'
expect_true map-diagonal '.maps[0].values as $v | [range($v|length) as $i | $v[$i][$i]] | all(. == 0)'
expect_eq map-tsv-units "$(head -1 "$tmp/map.tsv" | grep -c 'distance (nm)')" 1
expect_eq map-tsv-rows "$(grep -c '^chr21#' "$tmp/map.tsv")" $((2 * n))
check contact-map-json 0 "$bin" query contact-map chr21:0-300kb --radius 150nm --bin 50kb $mini --json
expect_true contact-values '[.maps[].values[][] | select(. != null)] | all(. == 0 or . == 1)'
expect_eq contact-radius "$(jq '.radius_nm' "$tmp/out")" 150
expect_eq contact-n "$(jq '.maps[0].n' "$tmp/out")" 6
check contact-map-text 0 "$bin" query contact-map chr21#1:0-300kb --radius 150 --bin 50kb $mini
expect_text contact-map-text-head "$tmp/out" "6 x 6 bins of 50,000 bp"
check contact-map-needs-radius 2 "$bin" query contact-map chr21 $mini
check map-bad-bin 2 "$bin" query distance-map chr21 --bin tiny $mini
check map-bad-output 2 "$bin" query distance-map chr21 $mini -o "$tmp/map.xyz"
check map-outside 1 "$bin" query distance-map chr21:0-900Mb $mini
check map-too-fine 1 "$bin" query distance-map chr21 --bin 100 $mini   # 100 bp: no level that fine, and too many bins

# ps: genome-wide and per chromosome with the slope.
check ps-json 0 "$bin" query ps $mini --json -o "$tmp/ps.tsv"
expect_eq ps-keys "$(jq -r 'keys | join(",")' "$tmp/out")" \
  "bead_bp,beads,chromosomes,command,contact_radius_nm,elements_per_bead,fit_max_bp,fit_min_bp,genome,genome_wide,level,median_step_nm"
expect_eq ps-chromosomes "$(jq '.chromosomes | length' "$tmp/out")" 23
expect_true ps-bins '.genome_wide.bins | length > 5'
expect_true ps-pairs-add-up '([.chromosomes[].bins[].pairs] | add) == ([.genome_wide.bins[].pairs] | add)'
expect_eq ps-tsv-header "$(sed -n 2p "$tmp/ps.tsv")" "$(printf 'chromosome\ts_bp\ts_min_bp\ts_max_bp\tpairs\tcontacts\tp')"
check ps-radius 0 "$bin" query ps --radius 200nm --bin 50kb $mini --json
expect_eq ps-radius-value "$(jq '.contact_radius_nm' "$tmp/out")" 200
expect_eq ps-bead "$(jq '.bead_bp' "$tmp/out")" 50000
check ps-text 0 "$bin" query ps $mini
expect_text ps-text-slope "$tmp/out" "slope over 0.5-7 Mb"
check ps-bad-radius 2 "$bin" query ps --radius -5 $mini
check ps-3dg 0 "$bin" query ps "$dipc" --no-generate --json
expect_eq ps-3dg-level "$(jq -r '.level' "$tmp/out")" locus

# radial
check radial-json 0 "$bin" query radial $mini --json -o "$tmp/radial.tsv"
expect_eq radial-keys "$(jq -r 'keys | join(",")' "$tmp/out")" "command,copies,genome,level,rho,scale_nm"
expect_eq radial-copies "$(jq '.copies | length' "$tmp/out")" 46
expect_eq radial-copy-keys "$(jq -r '.copies[0] | keys | join(",")' "$tmp/out")" "chromosome,copy,genes_per_mb,mean_radius,mean_radius_nm"
expect_eq radial-tsv-rows "$(grep -vc '^#' "$tmp/radial.tsv")" 47
check radial-text 0 "$bin" query radial $mini
expect_text radial-text-rho "$tmp/out" "Spearman rho"
check radial-bad-output 2 "$bin" query radial $mini -o "$tmp/radial.txt"
# A track's top decile (ties at the threshold included): CpG-rich DNA lies
# inward in the built-in genomes (gene-dense territories are central).
check radial-track 0 "$bin" query radial $mini --track cpg --json
expect_eq radial-track-keys "$(jq -r '.track | keys | join(",")' "$tmp/out")" "all_mean_radius,elements_with_value,name,threshold,top_elements,top_fraction,top_mean_radius"
expect_eq radial-track-decile "$(jq '.track.top_elements * 10 >= .track.elements_with_value and .track.top_elements * 4 < .track.elements_with_value' "$tmp/out")" true
expect_eq radial-track-inward "$(jq '.track.top_mean_radius < .track.all_mean_radius' "$tmp/out")" true
check radial-track-missing 1 "$bin" query radial $mini --track "$tmp/none.bedGraph"

# PNG figures through st_plot: files that are PNGs of a plausible size.
expect_png() {  # name file min_width
  local w
  w=$(od -An -tu1 -j16 -N4 "$2" 2>/dev/null | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  if [ "$(head -c 4 "$2" 2>/dev/null | od -An -c | tr -d ' ')" = "211PNG" ] && [ "${w:-0}" -ge "$3" ]; then pass=$((pass+1));
  else fail=$((fail+1)); echo "FAIL $1: $2 is not a PNG at least $3 wide (width ${w:-none})"; fi
}
check distance-map-png 0 "$bin" query distance-map chr21 --bin 50kb $mini -o "$tmp/map.png"
expect_png distance-map-png-file "$tmp/map.png" 1200   # two 600 px panels side by side
check contact-map-png 0 "$bin" query contact-map chr21#0 --radius 150nm --bin 50kb $mini -o "$tmp/contact.png"
expect_png contact-map-png-file "$tmp/contact.png" 600
check ps-png 0 "$bin" query ps $mini -o "$tmp/ps.png"
expect_png ps-png-file "$tmp/ps.png" 900
check radial-png 0 "$bin" query radial $mini -o "$tmp/radial.png"
expect_png radial-png-file "$tmp/radial.png" 1000

echo "cli_query_test: $pass passed, $fail failed"
[ "$fail" = 0 ]
