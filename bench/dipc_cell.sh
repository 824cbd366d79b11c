#!/usr/bin/env bash
# A whole Dip-C cell drawn by ScaleTrotter and, where a peer is given, by
# PyMOL as spheres, at 1280x720 on the same machine in the same run (issue 9).
# The cell: data/structures/gm12878_cell1_chr1-9.3dg (33,575 beads), as
# ScaleTrotter reads it and as a PDB of one carbon per bead for PyMOL,
# scaled so that PyMOL's carbon radius (1.7 A) is half the median bead
# spacing, as ScaleTrotter's beads are.
# Usage: bench/dipc_cell.sh [BIN...] [-- PEER_SCRIPT]   PEER_SCRIPT: a script
# taking FILE.pdb that prints "PYMOL ... refresh_ms=N" (the project's peer tool).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cell=$here/data/structures/gm12878_cell1_chr1-9.3dg
bins=(); peer=""
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then peer=${2:-}; break; fi
  bins+=("$1"); shift
done
[ ${#bins[@]} -eq 0 ] && bins=("$here/build/release/scaletrotter")
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
# ScaleTrotter fits the cell to a 6000 nm nucleus and gives a bead half the
# median spacing (1.21 units of this file) as radius; 1.7 A / (1.21 / 2) = 2.81 A per unit.
pdb=$(mktemp --suffix .pdb)
awk -F'\t' 'BEGIN { s = 2.81 } {
  n++; if (!($1 in id)) id[$1] = substr("ABCDEFGHIJKLMNOPQRSTUVWXYZ", ++k, 1)
  printf "HETATM%5d  C   BED %s%4d    %8.3f%8.3f%8.3f  1.00  0.00           C\n", n % 100000, id[$1], n % 10000, $3 * s, $4 * s, $5 * s
} END { print "END" }' "$cell" > "$pdb"
# The views: the cell about as large on screen as PyMOL's `orient` makes it
# (scale 0.3 with the chromosome level's representation), and the chromosome level.
views=("--scale 0.3 --offset 0.7" "--scale 1")
for round in 1 2; do
  for bin in "${bins[@]}"; do
    for v in "${views[@]}"; do
      # shellcheck disable=SC2086
      line=$("$bin" render "$cell" --no-generate $v --size 1280x720 --repeat 15 2>&1 | grep -E "^[0-9]+ frames")
      echo "round $round | $bin | $v | $line"
    done
  done
  [ -n "$peer" ] && echo "round $round | peer | $(bash "$peer" "$pdb" | tail -1)"
done
rm -f "$pdb"
