#!/usr/bin/env bash
# Writes a PSB .cla of McGill's articulated classes without the models that are byte-identical
# copies of shrec10_nonrigid meshes (96 files, see ../shared/data/mcgill_3dsb/SOURCE.md), so that
# the default configuration, chosen on shrec10_nonrigid, can be checked on models it never saw.
#   scripts/mcgill_without_shrec10.sh [OUT.cla] [DATA_DIR]
# Defaults: OUT = results/mcgill_articulated_without_shrec10.cla, DATA_DIR = ../shared/data.
# Use: bof_benchmark --dataset DATA_DIR/mcgill_3dsb --cla OUT.cla ...
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/mcgill_articulated_without_shrec10.cla}
data=${2:-../shared/data}
mcgill=$data/mcgill_3dsb
shrec=$data/shrec10_nonrigid
for d in "$mcgill/meshes" "$shrec/meshes"; do
  [[ -d $d ]] || { echo "error: $d: no such folder" >&2; exit 1; }
done
[[ -f $mcgill/mcgill_articulated.cla ]] || { echo "error: $mcgill/mcgill_articulated.cla missing" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
(cd "$shrec/meshes" && md5sum -- *) | awk '{print $1}' | sort -u > "$tmp/shrec.md5"
# Numeric ids N of McGill meshes meshes/bN.off whose content is also a SHREC'10 mesh.
(cd "$mcgill/meshes" && md5sum -- b*.off) | sort -k1,1 |
  join -o 1.2 - "$tmp/shrec.md5" | sed 's/^b//; s/\.off$//' | sort -n > "$tmp/dups"
# Rewrite the .cla: drop duplicate ids, recount each class and the total.
awk -v dupfile="$tmp/dups" '
  BEGIN { while ((getline l < dupfile) > 0) dup[l] = 1 }
  NR == 1 { header = $0; next }
  NR == 2 { nclasses = $1; next }
  NF == 3 { cls = ++nc; name[cls] = $1 " " $2; next }
  NF == 1 && cls { if (!($1 in dup)) { ids[cls] = ids[cls] $1 "\n"; cnt[cls]++; total++ } }
  END {
    print header; print nc, total; print ""
    for (c = 1; c <= nc; c++) { print name[c], cnt[c] + 0; printf "%s", ids[c]; print "" }
  }' "$mcgill/mcgill_articulated.cla" > "$out"
echo "wrote $out: $(wc -l < "$tmp/dups") duplicates removed, $(sed -n 2p "$out" | awk '{print $2}') models" >&2
