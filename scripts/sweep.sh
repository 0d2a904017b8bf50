#!/usr/bin/env bash
# A parameter sweep with plain bash: one case at several values of one field, every run's
# summary.json collected into one CSV. For grids, several fields or a Dask cluster use
# `sphfloat sweep SWEEP.yaml`.
#
#   scripts/sweep.sh                                   # the defaults below
#   PARAM=numerics.dx VALUES="0.01 0.005" scripts/sweep.sh
#
# Environment: CASE, PARAM, VALUES (space-separated), SETS (overrides of every run, space-separated
# PATH=VALUE), OUT (sweep folder), SPHFLOAT and PYTHON (the commands to use).
set -euo pipefail

CASE=${CASE:-cases/dam_break.yaml}
PARAM=${PARAM:-fluid.sound_speed}
VALUES=${VALUES:-"20 30 40"}
SETS=${SETS:-"time.t_end=0.05 output.vtu=false"}
OUT=${OUT:-runs/sweep-$(basename "$CASE" .yaml)-$(date +%Y%m%d-%H%M%S)}
SPHFLOAT=${SPHFLOAT:-sphfloat}
PYTHON=${PYTHON:-python3}

extra=()
for s in $SETS; do extra+=(--set "$s"); done

mkdir -p "$OUT"
for value in $VALUES; do
    dir="$OUT/$PARAM=$value"
    code=0
    # word splitting of $SPHFLOAT is wanted: it may be "python -m sph_floating.cli"
    $SPHFLOAT run "$CASE" --quiet --out "$dir" --set "$PARAM=$value" "${extra[@]}" || code=$?
    case $code in
        0|1) ;;                # completed, or unstable: summary.json is written either way
        130) exit 130 ;;       # Ctrl-C: stop the sweep
        *) echo "sweep.sh: $PARAM=$value: bad case or command line (exit $code)" >&2; exit "$code" ;;
    esac
done

# One row per run: the swept value, then every summary key (nested dicts as a.b, lists joined).
$PYTHON -c '
import csv, json, pathlib, sys
out, param = pathlib.Path(sys.argv[1]), sys.argv[2]
def flat(d, pre=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flat(v, pre + k + ".")
        else:
            yield pre + k, "; ".join(map(str, v)) if isinstance(v, list) else v
rows = []
for path in sorted(out.glob("*/summary.json")):
    rows.append({param: path.parent.name.split("=", 1)[1], **dict(flat(json.loads(path.read_text())))})
keys = list(dict.fromkeys(k for r in rows for k in r))
with open(out / "summary.csv", "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=keys, restval="")
    w.writeheader()
    w.writerows(rows)
print(out / "summary.csv")
' "$OUT" "$PARAM"
