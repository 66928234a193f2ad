#!/usr/bin/env bash
# The papers' experiments (docs/PAPERS.md) and the paper rows of
# docs/BENCHMARKS.md, from a Release build, run from the repository root:
#
#   scripts/paper_experiments.sh [--build build] [--psb ../shared/psb] [--out DIR] [--jobs 2]
#                                [--only bench,ablation,critical,fuzzy,sdau] [--docs docs/paper]
#                                [--ablation-rows N]
#
# bench:    every PSB dev mesh with the default and the paper preset (both methods); tables
#           OUT/tables/bench_*.md.
# ablation: the same meshes with the default and one field of the preset at a time, and the
#           preset with one field of the default (the first N rows of each method, largest
#           expected effects first); tables OUT/tables/ablation_*.md.
# critical: Zhou-Huang on the paper's shape kinds (PSB Fourleg, Octopus, Fish): automatic
#           against a stand-in for the interactive root, the resolution study, the step
#           times (Table 6); tables OUT/tables/critical_*.md and pictures.
# fuzzy:    Katz-Tal: G(k) (Fig. 6), a binary split and its fuzzy region, a hierarchy
#           (Fig. 4), a posed control skeleton (Fig. 11); tables OUT/tables/fuzzy_*.md and
#           pictures.
# sdau:     SDAU Table 1 (points, contour points, hull points, markers, the time of each stage)
#           on 10k-point clouds of PSB shapes like the paper's (ant 81, table 141, four-legged
#           animal 381, vase 361, hand 181), paper preset and default; OUT/tables/sdau_table1.md.
# Segmentations are cached per configuration (kept while the tool, its library and the
# options are unchanged; OUT defaults to BUILD/paper_experiments). Pictures come from the
# viewers' --screenshot mode under xvfb-run, reduced to 64 colours, and are copied to --docs
# when given. Times are CPU seconds on a shared machine.
set -euo pipefail

build=build psb=../shared/psb out= jobs=2 only=bench,ablation,critical,fuzzy,sdau docs= rows=99
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --psb) psb=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --docs) docs=$2; shift 2 ;;
    --ablation-rows) rows=$2; shift 2 ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 1 ;;
  esac
done
build=$(cd "$build" && pwd)
psb=$(cd "$psb" && pwd)
out=${out:-$build/paper_experiments}
mkdir -p "$out"/{seg,eval,png,tables,work}
out=$(cd "$out" && pwd)
[[ -n $docs ]] && mkdir -p "$docs"
PY=/usr/bin/python3
decompose=$build/apps/mesh_decompose
evaluate=$build/apps/mesh_seg_eval
figures=$build/bench/bench_paper_figures
viewer=$build/apps/mesh_decomp_viewer
skeleton=$build/apps/mesh_control_skeleton
for tool in "$decompose" "$evaluate" "$figures" "$skeleton"; do
  [[ -x $tool ]] || { echo "missing $tool (build first)" >&2; exit 1; }
done
wants () { [[ ",$only," == *",$1,"* ]]; }
step () { echo "== $*" >&2; }
tool_print () { cat "$decompose" "$build"/mesh_decomp/libpcl_mesh_decomp.so* 2>/dev/null | md5sum | cut -c1-12; }
tool_fingerprint=$(tool_print)

# run_config NAME METHOD "OPTIONS" IDS...: OUT/seg/NAME/<id>.seg and <id>.csv (time, memory).
run_config () {
  local name=$1 method=$2 options=$3; shift 3
  local dir=$out/seg/$name print="$tool_fingerprint $method $options"
  if [[ ! -f $dir/.fingerprint || $(cat "$dir/.fingerprint") != "$print" ]]; then
    rm -rf "$dir"; mkdir -p "$dir"; echo "$print" > "$dir/.fingerprint"
  fi
  local todo=() id
  for id in "$@"; do [[ -s $dir/$id.seg ]] || todo+=("$id"); done
  [[ ${#todo[@]} -eq 0 ]] && return 0
  step "$name: ${#todo[@]} meshes (--method $method $options)"
  printf '%s\n' "${todo[@]}" | xargs -P "$jobs" -I{} sh -c \
    "'$decompose' --method $method $options '$psb/off/{}.off' -o '$dir/{}.seg' --csv '$dir/{}.csv' -q >/dev/null 2>'$dir/{}.log' || echo 'failed: $name {}' >&2"
}

# evaluate_config NAME IDS: OUT/eval/NAME.csv, mesh_seg_eval per model (redone when stale).
evaluate_config () {
  local name=$1 ids=$2 csv=$out/eval/$1.csv
  if [[ ! -s $csv || -n $(find "$out/seg/$name" -newer "$csv" | head -1) ]]; then
    "$evaluate" "$psb/off" "$psb/seg" "$out/seg/$name" --ids "$ids" --csv "$csv" >/dev/null
  fi
}

# table NAME:LABEL...: a markdown row per configuration: means over its models, the 1-RI of
# each cross-validation fold (fold f: positions f and f + 4 of each category), CPU and memory.
table () {
  "$PY" - "$out" "$@" <<'EOF'
import csv, os, statistics, sys
out = sys.argv[1]
print('| configuration | 1-RI | HD | GCE | LCE | CD | #seg | 1-RI per fold 1 / 2 / 3 / 4 | CPU s per mesh | peak MB |')
print('|---|---|---|---|---|---|---|---|---|---|')
for spec in sys.argv[2:]:
    name, label = spec.split(':', 1)
    rows = [r for r in csv.DictReader(open(os.path.join(out, 'eval', name + '.csv'))) if r['level'] == 'model']
    def mean(key):
        values = [float(r[key]) for r in rows if r[key] not in ('', 'nan')]
        return statistics.mean(values) if values else float('nan')
    folds = []
    for f in range(1, 5):
        sel = [float(r['1-RI']) for r in rows if (int(r['id']) - 1) % 20 + 1 in (f, f + 4)]
        folds.append('%.3f' % statistics.mean(sel) if sel else '-')
    cpu, mem = [], []
    for r in rows:
        p = os.path.join(out, 'seg', name, r['id'] + '.csv')
        if os.path.exists(p):
            last = open(p).read().strip().splitlines()[-1].split(',')
            cpu.append(float(last[6]))
            mem.append(float(last[7]))
    print('| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.1f | %s | %.2f | %.0f |' % (
        label, mean('1-RI'), mean('HD'), mean('GCE'), mean('LCE'), mean('CD'), mean('segments'),
        ' / '.join(folds), statistics.mean(cpu) if cpu else float('nan'), max(mem) if mem else float('nan')))
EOF
}

# picture NAME TOOL-ARGS...: OUT/png/NAME.png from the viewer's screenshot mode (64 colours).
picture () {
  local name=$1 png=$out/png/$1.png; shift
  if ! command -v xvfb-run >/dev/null || [[ ! -x $viewer ]]; then
    echo "no xvfb-run or viewer: $name skipped" >&2; return 0
  fi
  xvfb-run -a -s "-screen 0 800x600x24" "$viewer" "$@" --size 320,240 --screenshot "$png" >/dev/null 2>&1 ||
    { echo "screenshot failed: $name" >&2; return 0; }
  "$PY" -c "import sys; from PIL import Image; Image.open(sys.argv[1]).convert('RGB').quantize(64).save(sys.argv[1], optimize=True)" "$png" 2>/dev/null || true
  [[ -n $docs ]] && cp "$png" "$docs/"
  return 0
}

all_ids=()
for f in "$psb"/off/*.off; do all_ids+=("$(basename "$f" .off)"); done
all_spec=$(printf '%s,' "${all_ids[@]}"); all_spec=${all_spec%,}
shape_ids=(381 382 383 384 385 386 387 388 121 122 123 124 125 126 127 128 221 222 223 224 225 226 227 228)
shape_spec=381-388,121-128,221-228

# ---- bench and ablation: default, paper, one field at a time ------------------------------
# NAME|OPTIONS|LABEL; the first two of each method are the bench rows, all are ablation rows.
fuzzy_configs=(
  "fuzzy_default||default"
  "fuzzy_paper|--paper|paper preset"
  "fuzzy_noleaf|--leaf-merge-concavity 0|default + leaf_merge_concavity 0"
  "fuzzy_gap0|--gap-exponent 0|default + gap_exponent 0 (largest drop)"
  "fuzzy_soft|--hard-update false|default + hard_update false (probability-weighted update)"
  "fuzzy_component|--component-distances true|default + component_distances true (one table)"
  "fuzzy_pair|--farthest-pair true|default + farthest_pair true (binary start)"
  "fuzzy_nosplit|--split-components false|default + split_components false"
  "fuzzy_crumb0|--crumb-retries 0|default + crumb_retries 0"
  "fuzzy_area0|--min-patch-area 0|default + min_patch_area 0 (no crumb merging)"
  "fuzzy_conc0|--min-boundary-concavity 0|default + min_boundary_concavity 0"
  "fuzzy_faces1|--min-patch-faces 1|default + min_patch_faces 1"
  "fuzzy_range|--dihedral-spread range|default + dihedral_spread range"
  "fuzzy_avg1|--average-samples 1|default + average_samples 1 (printed probabilities)"
  "fuzzy_plain|--area-weighted false|default + area_weighted false (plain sums)"
  "fuzzy_iter20|--iterations 20|default + iterations 20"
)
critical_configs=(
  "critical_default||default"
  "critical_paper|--paper|paper preset"
  "critical_rootflood|--root-flood false|default + root_flood false"
  "critical_sigma1|--subdivision-factor 1|default + subdivision_factor 1"
  "critical_nosimp|--simplification false|default + simplification false"
  "critical_order|--highest-maximum-last false|default + highest_maximum_last false"
  "critical_p_rootflood|--paper --root-flood true|paper + root_flood true (the default's)"
  "critical_p_sigma4|--paper --subdivision-factor 4|paper + subdivision_factor 4 (the default's)"
  "critical_p_seed|--paper --flood-order seed_distance|paper + flood_order seed_distance (the default's)"
)
# run_rows KIND METHOD FIRST LAST: configurations FIRST..LAST of METHOD, table OUT/tables/KIND_METHOD.md.
run_rows () {
  local kind=$1 method=$2 first=$3 last=$4 c name options label
  declare -n configs=${method}_configs
  local specs=()
  for c in "${configs[@]:$first:$((last - first + 1))}"; do
    IFS='|' read -r name options label <<< "$c"
    run_config "$name" "$method" "$options" "${all_ids[@]}"
    evaluate_config "$name" "$all_spec"
    specs+=("$name:$label")
  done
  table "${specs[@]}" > "$out/tables/${kind}_$method.md"
  step "wrote $out/tables/${kind}_$method.md"
}
if wants bench; then
  for method in critical fuzzy; do run_rows bench "$method" 0 1; done
fi

# ---- critical: root, resolution, times -------------------------------------------------------
if wants critical; then
  # The paper's interactive root is a user's pick; the stand-in, fixed and reproducible: the
  # input vertex half way along the tree diameter (the automatic root is one end of it).
  "$figures" centre-root $(for i in "${shape_ids[@]}"; do echo "$psb/off/$i.off"; done) > "$out/work/centre_roots.txt"
  run_config critical_root_auto critical "--paper" "${shape_ids[@]}"
  mkdir -p "$out/seg/critical_root_centre"
  for i in "${shape_ids[@]}"; do
    v=$(awk -v id="$i" '$1 == id { print $2 }' "$out/work/centre_roots.txt")
    run_config "critical_root_centre_$i" critical "--paper --root-vertex $v" "$i"
    cp "$out/seg/critical_root_centre_$i/$i".{seg,csv} "$out/seg/critical_root_centre/"
  done
  run_config critical_shapes_default critical "" "${shape_ids[@]}"
  for name in critical_root_auto critical_root_centre critical_shapes_default; do evaluate_config "$name" "$shape_spec"; done
  "$PY" - "$out" critical_shapes_default:"default, automatic root" critical_root_auto:"paper, automatic root" \
    critical_root_centre:"paper, centre root" > "$out/tables/critical_root.md" <<'EOF'
import csv, os, statistics, sys
out = sys.argv[1]
kinds = [('38', 'Fourleg'), ('12', 'Octopus'), ('22', 'Fish')]
print('| configuration | ' + ' | '.join('%s 1-RI / #seg' % k for _, k in kinds) + ' | all 1-RI |')
print('|---|---|---|---|---|')
for spec in sys.argv[2:]:
    name, label = spec.split(':', 1)
    rows = [r for r in csv.DictReader(open(os.path.join(out, 'eval', name + '.csv'))) if r['level'] == 'model']
    cells = []
    for prefix, _ in kinds:
        sel = [r for r in rows if r['id'][:2] == prefix]
        cells.append('%.3f / %.1f' % (statistics.mean(float(r['1-RI']) for r in sel),
                                      statistics.mean(float(r['segments']) for r in sel)))
    print('| %s | %s | %.3f |' % (label, ' | '.join(cells), statistics.mean(float(r['1-RI']) for r in rows)))
humans = [r for r in csv.DictReader(open(os.path.join(out, 'eval', sys.argv[2].split(':')[0] + '.csv'))) if r['level'] == 'model']
print('| humans (#seg) | ' + ' | '.join('%.1f' % statistics.mean(float(r['human_segments']) for r in humans if r['id'][:2] == p) for p, _ in kinds) + ' | |')
EOF
  step "wrote $out/tables/critical_root.md"

  # Resolution: the paper preset from the coarse input to dense sampling.
  res_configs=("nosub|--paper --subdivide false|0|no subdivision" "s4|--paper --subdivision-factor 4|4|4"
               "s2|--paper --subdivision-factor 2|2|2" "s1|--paper|1|1 (the preset)" "s05|--paper --subdivision-factor 0.5|0.5|0.5")
  : > "$out/work/resolution_steps.txt"
  for c in "${res_configs[@]}"; do
    IFS='|' read -r tag options factor label <<< "$c"
    run_config "critical_res_$tag" critical "$options" "${shape_ids[@]}"
    evaluate_config "critical_res_$tag" "$shape_spec"
    steps=$out/work/steps_$tag.txt
    if [[ ! -s $steps || $out/seg/critical_res_$tag/.fingerprint -nt $steps ]]; then
      if [[ $tag == nosub ]]; then flags=(--paper --no-subdivide); else flags=(--paper --sigma-factor "$factor"); fi
      "$figures" steps "${flags[@]}" --repeats 1 $(for i in "${shape_ids[@]}"; do echo "$psb/off/$i.off"; done) > "$steps"
    fi
    echo "critical_res_$tag|$label|$steps" >> "$out/work/resolution_steps.txt"
  done
  "$PY" - "$out" > "$out/tables/critical_resolution.md" <<'EOF'
import csv, os, statistics, sys
out = sys.argv[1]
print('| sigma (mean edge lengths) | working faces / input | maxima | saddles | parts | 1-RI | human #seg | CPU ms per mesh |')
print('|---|---|---|---|---|---|---|---|')
for line in open(os.path.join(out, 'work', 'resolution_steps.txt')):
    name, label, steps = line.strip().split('|')
    rows = [r for r in csv.DictReader(open(os.path.join(out, 'eval', name + '.csv'))) if r['level'] == 'model']
    s = [l.split() for l in open(steps) if not l.startswith('mesh ')]
    m = lambda i: statistics.mean(float(x[i]) for x in s)
    print('| %s | %.2f | %.0f | %.0f | %.1f | %.3f | %.1f | %.0f |' % (
        label, statistics.mean(float(x[4]) / float(x[2]) for x in s), m(11), m(12), m(13),
        statistics.mean(float(r['1-RI']) for r in rows), statistics.mean(float(r['human_segments']) for r in rows), m(10)))
EOF
  step "wrote $out/tables/critical_resolution.md"

  # Table 6: the time of each step, paper preset, one model per kind and every model's mean.
  steps6=$out/work/steps_table6.txt
  [[ -s $steps6 ]] || "$figures" steps --paper --repeats 3 "$psb/off/384.off" "$psb/off/122.off" "$psb/off/222.off" > "$steps6"
  "$PY" - "$steps6" "$out/work/steps_s1.txt" > "$out/tables/critical_table6.md" <<'EOF'
import statistics, sys
print('| model | vertices | faces | working vertices | subdivision ms | topology ms | geodesic tree ms | critical points ms | flooding ms | segment () ms | maxima | saddles | parts |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for l in open(sys.argv[1]):
    x = l.split()
    if x[0] == 'mesh':
        continue
    print('| ' + ' | '.join([x[0], x[1], x[2], x[3]] + x[5:11] + x[11:14]) + ' |')
s = [l.split() for l in open(sys.argv[2]) if not l.startswith('mesh ')]
m = lambda i: '%.0f' % statistics.mean(float(x[i]) for x in s)
print('| mean of the 24 (1 run) | ' + ' | '.join([m(1), m(2), m(3)] + ['%.1f' % statistics.mean(float(x[i]) for x in s) for i in range(5, 11)] + [m(11), m(12), m(13)]) + ' |')
EOF
  step "wrote $out/tables/critical_table6.md"

  for i in 384 122 222; do
    v=$(awk -v id="$i" '$1 == id { print $2 }' "$out/work/centre_roots.txt")
    picture "critical_paper_auto_$i" "$psb/off/$i.off" --method critical --paper
    picture "critical_paper_centre_$i" "$psb/off/$i.off" --method critical --paper --root-vertex "$v"
  done
  picture critical_paper_nosub_384 "$psb/off/384.off" --method critical --paper --subdivide false
  picture critical_paper_points_384 "$psb/off/384.off" --method critical --paper --show critical
fi

# ---- fuzzy: G(k), binary split, hierarchy, posed skeleton -----------------------------------
if wants fuzzy; then
  for i in 384 1; do
    [[ -s $out/work/gk_$i.txt ]] || "$figures" gk "$psb/off/$i.off" --max-k 20 > "$out/work/gk_$i.txt"
  done
  "$PY" - "$out" <<'EOF'
import os, sys
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
out = sys.argv[1]
fig, ax = plt.subplots(figsize=(4.2, 2.6), dpi=90)
rows = []
for i, label in (('384', 'PSB 384 (four-legged)'), ('1', 'PSB 1 (human)')):
    data = [l.split() for l in open(os.path.join(out, 'work', 'gk_%s.txt' % i)) if l[0].isdigit()]
    k = [int(x[0]) for x in data][1:]
    g = [float(x[1]) for x in data][1:]
    ax.plot(k, g, marker='o', markersize=3, label=label)
    rows.append((label, data, [l for l in open(os.path.join(out, 'work', 'gk_%s.txt' % i)) if l.startswith('# paper')][0]))
ax.set_xlabel('k')
ax.set_ylabel('G(k)')
ax.set_xticks(range(2, 21, 2))
ax.legend(fontsize=7)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(out, 'png', 'fuzzy_gk.png'))
with open(os.path.join(out, 'tables', 'fuzzy_gk.md'), 'w') as f:
    f.write('| k | ' + ' | '.join('G(k) %s' % r[0] for r in rows) + ' |\n|---|' + '---|' * len(rows) + '\n')
    for j in range(1, 16):
        f.write('| %d | ' % (j + 1) + ' | '.join('%.1f' % float(r[1][j][1]) if j < len(r[1]) else '' for r in rows) + ' |\n')
    for r in rows:
        f.write('\n%s: %s' % (r[0], r[2].strip('# \n')))
    f.write('\n')
EOF
  "$PY" -c "import sys; from PIL import Image; Image.open(sys.argv[1]).convert('RGB').quantize(64).save(sys.argv[1], optimize=True)" "$out/png/fuzzy_gk.png" 2>/dev/null || true
  [[ -n $docs ]] && cp "$out/png/fuzzy_gk.png" "$docs/"
  step "wrote $out/tables/fuzzy_gk.md"

  # The exact farthest pair of every root split (paper preset): runs needed, and whether the
  # preset's bound reaches it.
  pairs=$out/work/farthest_pairs.txt
  [[ -s $pairs ]] || "$figures" pair $(for i in "${all_ids[@]}"; do echo "$psb/off/$i.off"; done) > "$pairs"
  "$PY" - "$pairs" > "$out/tables/fuzzy_pairs.md" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith('mesh ')]
runs = [int(r[2]) for r in rows if not r[2].startswith('>')]
within = sum(int(r[3]) for r in rows)
same = sum(abs(float(r[4]) - float(r[5])) <= 1e-9 * float(r[5]) for r in rows)
print('%d root splits: the exact farthest pair took %d to %d Dijkstra runs (median %d%s); the bound of 64 '
      'runs proved it exact on %d and found a pair as far apart as the exact one on %d.' % (
      len(rows), min(runs), max(runs), statistics.median(runs),
      '' if len(runs) == len(rows) else ', %d beyond the limit' % (len(rows) - len(runs)), within, same))
EOF
  picture fuzzy_paper_binary_384 "$psb/off/384.off" --method fuzzy --paper -k 2 --show fuzzy
  picture fuzzy_paper_binary_labels_384 "$psb/off/384.off" --method fuzzy --paper -k 2
  for level in 1 2 3; do
    picture "fuzzy_paper_level${level}_384" "$psb/off/384.off" --method fuzzy --paper --level "$level"
  done
  # The hierarchy's size per level, paper preset and default.
  "$decompose" --method fuzzy --paper "$psb/off/384.off" -o "$out/work/384_paper.seg" -q > "$out/work/384_paper.txt" 2>&1 || true
  for level in 1 2 3 4 5; do
    "$decompose" --method fuzzy --paper --level "$level" "$psb/off/384.off" -o "$out/work/384_paper_level$level.seg" -q >/dev/null 2>&1 || true
  done
  {
    printf 'Parts per level of the paper preset'"'"'s hierarchy on PSB 384:'
    for level in 1 2 3 4 5; do
      printf ' level %d: %d;' "$level" "$(sort -u "$out/work/384_paper_level$level.seg" | wc -l)"
    done
    printf ' leaves: %d (%s).\n' "$(sort -u "$out/work/384_paper.seg" | wc -l)" \
      "$(grep -o 'tree [0-9]* nodes, depth [0-9]*' "$out/work/384_paper.txt" || echo 'tree not reported')"
  } > "$out/tables/fuzzy_levels.md"

  # Fig. 11: the control skeleton of the star-shaped hierarchy, posed.
  prefix=$out/work/skeleton_384
  "$skeleton" "$psb/off/384.off" -o "$prefix" --paper >/dev/null 2>&1
  "$PY" - "$prefix" > "$out/work/pose_384.txt" <<'EOF'
import json, sys
joints = json.load(open(sys.argv[1] + '_skeleton.json'))['joints']
by_index = {j['index']: j for j in joints}
def subtree(j):
    return len(j.get('faces', [])) + sum(subtree(by_index[c]) for c in j.get('children', []))
# Turn the root's four largest subtrees (the limbs and the head) about z, alternately both ways.
children = sorted((j for j in joints if j['parent'] == 0), key=lambda j: (-subtree(j), j['index']))
print('# the four largest subtrees of the root joint, turned about z by +-35 degrees')
for n, j in enumerate(children[:4]):
    print('%d 0 0 1 %d' % (j['index'], 35 if n % 2 == 0 else -35))
EOF
  "$skeleton" "$psb/off/384.off" -o "$prefix" --paper --pose "$out/work/pose_384.txt" --posed "${prefix}_posed.off" >/dev/null 2>&1
  picture fuzzy_skeleton_rest_384 "$psb/off/384.off" --seg "${prefix}_joints.seg"
  picture fuzzy_skeleton_posed_384 "${prefix}_posed.off" --seg "${prefix}_joints.seg"
fi
# ---- sdau: Table 1 -------------------------------------------------------------------------
if wants sdau; then
  clouds=$out/work/clouds
  sdau=$build/apps/pcl_sdau_segment
  [[ -s $clouds/381.pcd ]] || "$build/apps/psb_sample_clouds" "$psb/off" "$clouds" --ids 81,141,181,361,381 >/dev/null
  "$PY" - "$sdau" "$clouds" "$out/work" > "$out/tables/sdau_table1.md" <<'EOF'
import re, subprocess, sys
sdau, clouds, work = sys.argv[1:4]
stages = ['knn', 'normals', 'curvature', 'contour', 'hull', 'clustering', 'geodesic markers',
          'growing', 'merging', 'total']
print('| model | preset | points | contour points | hull points | markers | parts | ' +
      ' | '.join(s.replace('knn', 'kNN') + ' ms' for s in stages) + ' |')
print('|---' * (7 + len(stages)) + '|')
for model in ['81', '141', '381', '361', '181']:
    for preset in ['paper', 'default']:
        runs = []
        for _ in range(3):  # best of 3 by total time, one thread
            command = [sdau, f'{clouds}/{model}.pcd', '-o', f'{work}/sdau_{model}.pcd', '--threads', '1']
            text = subprocess.run(command + (['--paper'] if preset == 'paper' else []),
                                  capture_output=True, text=True, check=True).stdout
            counts = re.search(r'(\d+) parts from (\d+) markers \((\d+) contour points, (\d+) hull points\)', text)
            times = re.search(r'Timings \(ms\): (.*)', text).group(1)
            ms = {k: float(v) for k, v in re.findall(r'([a-z]+(?: [a-z]+)?) ([0-9.]+)', times)}
            points = re.search(r': (\d+) points in', text).group(1)
            runs.append((ms['total'], [points, counts.group(3), counts.group(4), counts.group(2),
                                       counts.group(1)] + ['%.1f' % ms[k] for k in stages]))
        print(f'| {model} | {preset} | ' + ' | '.join(min(runs)[1]) + ' |')
EOF
  # Pictures: the four-legged animal as the preset and the default decompose it (markers
  # shown), and the default's skeleton stages.
  cloud_viewer=$build/apps/sdau_viewer
  if command -v xvfb-run >/dev/null && [[ -x $cloud_viewer ]]; then
    for preset in paper default; do
      flag=; [[ $preset == paper ]] && flag=--paper
      "$sdau" "$clouds/381.pcd" -o "$out/work/sdau_381_$preset.pcd" $flag -q
    done
    shoot () {
      local name=$1 png=$out/png/$1.png; shift
      xvfb-run -a -s "-screen 0 800x600x24" "$cloud_viewer" "$@" --size 320,240 --screenshot "$png" >/dev/null 2>&1 ||
        { echo "screenshot failed: $name" >&2; return 0; }
      "$PY" -c "import sys; from PIL import Image; Image.open(sys.argv[1]).convert('RGB').quantize(64).save(sys.argv[1], optimize=True)" "$png" 2>/dev/null || true
      [[ -n $docs ]] && cp "$png" "$docs/"
      return 0
    }
    shoot sdau_paper_381 "$out/work/sdau_381_paper.pcd" --labels --show markers
    shoot sdau_default_381 "$out/work/sdau_381_default.pcd" --labels --show markers
    for stage in initial contracted smoothed simplified; do
      shoot "sdau_skeleton_${stage}_381" "$out/work/sdau_381_default.pcd" --labels --show "skeleton=$stage"
    done
  else
    echo "no xvfb-run or sdau_viewer: SDAU pictures skipped" >&2
  fi
fi
# ---- ablation (last: the longest part) ------------------------------------------------------
if wants ablation; then
  for method in critical fuzzy; do
    declare -n all_configs=${method}_configs
    last=$(( ${#all_configs[@]} < rows ? ${#all_configs[@]} - 1 : rows - 1 ))
    run_rows ablation "$method" 0 "$last"
  done
fi
step "done: tables in $out/tables, pictures in $out/png"
