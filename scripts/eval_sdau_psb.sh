#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Run pcl_sdau_segment on every PSB dev-split cloud and score it with cloud_seg_eval.
# Usage: scripts/eval_sdau_psb.sh BUILD_DIR OUT_DIR [pcl_sdau_segment options...]
# Clouds come from BUILD_DIR/psb_samples (made once with psb_sample_clouds, 10k points).
set -e
build=$1
out=$2
shift 2
psb=${PSB_DIR:-$(dirname "$0")/../../shared/psb}
samples=$build/psb_samples
[ -d "$samples" ] || "$build/apps/psb_sample_clouds" "$psb/off" "$samples"
mkdir -p "$out"
for pcd in "$samples"/*.pcd; do
  id=$(basename "$pcd" .pcd)
  "$build/apps/pcl_sdau_segment" "$pcd" -o "$out/$id.pcd" "$@" > "$out/$id.log" 2>&1 ||
    echo "failed: $id"
done
"$build/apps/cloud_seg_eval" "$psb/off" "$psb/seg" "$samples" "$out" --csv "$out/scores.csv"
grep -h "Timings" "$out"/*.log | awk '{t += $NF} END {if (NR) printf "mean total ms per cloud: %.1f\n", t / NR}'
