#!/usr/bin/env bash
# Train the stem detector on a GPU machine that has no network, in one unattended run.
#
#   tools/train_offline.sh wheels        # on a machine with a network: the wheels to bring, into .whl/
#   tools/train_offline.sh train         # on the GPU machine, from a copy of this checkout with .whl/
#
# The GPU machine needs Python 3.12 (WHEEL_PYTHON for another) with PyTorch (CUDA),
# torchvision, NumPy, OpenCV, SciPy, PyYAML, tqdm, matplotlib and psutil, as a CUDA
# image usually has them; `wheels` fetches the rest at this checkout's pinned versions
# (constraints.txt): ultralytics and the project's own small dependencies, about 5 MB.
# `train` installs them beside the checkout (nothing system-wide), renders the
# training scenes itself on every core (`tomato-edge synth`: the same seed gives the
# same set anywhere, so the set need not travel), and trains at the paper's batch of
# 64 for at most MINUTES of wall-clock time, ultralytics' `time` budget, which fits
# the epochs and the learning-rate schedule to that time. What comes back is small:
#   $OUT/best.pt, $OUT/last.pt   (weights, optimiser stripped; about 5 MB each)
#   $OUT/results.csv, $OUT/args.yaml, $OUT/train.log, $OUT/synth.log
# Then, on any machine: regenerate the set with the command in $OUT/train.log's first
# lines and export, quantise and evaluate as docs/training.md step 3 says.
#
# Settings (environment): OUT (the checkout's runs/offline), DATA (a data.yaml on that
# machine, your own photos: no scenes rendered), SCENES (8000), SEED (1400000),
# PROFILE (default+training+training_row_behind), IMGSZ (800), BATCH (64),
# MINUTES (5), DEVICE (0; "cpu" runs it on the CPU), WORKERS (the cores), ARCH
# (fastmlca-n; yolov8n for the baseline), INIT (for fastmlca-n the shipped weights,
# models/stem_fastmlca_n.pt, else none; "none" trains from scratch), PYTHON (python3),
# WORK (/tmp/tomato_edge_offline: the packages, the scenes and the run; emptied of
# scenes first), WHEEL_DIR (the checkout's .whl: installed when it holds wheels).
set -euo pipefail
[[ -z ${OUT:-} ]] || OUT=$(realpath -m "$OUT")      # as given, from where it was given
[[ -z ${WORK:-} ]] || WORK=$(realpath -m "$WORK")
[[ -z ${DATA:-} ]] || DATA=$(realpath -m "$DATA")
[[ -z ${WHEEL_DIR:-} ]] || WHEEL_DIR=$(realpath -m "$WHEEL_DIR")
cd "$(dirname "$0")/.."

WHEELS=(ultralytics ultralytics-thop pydantic pydantic_core annotated-types typing-inspection pyserial)

pinned() {   # NAME==VERSION as constraints.txt pins NAME, else as the project's environment (PYTHON) has it
    local v
    v=$(grep -i -E "^${1//[-_]/[-_]}==" constraints.txt | head -1 | cut -d= -f3)
    [[ -n $v ]] || v=$("${PYTHON:-python3}" -c \
        "import importlib.metadata as m, sys; print(m.version(sys.argv[1]))" "$1" 2> /dev/null) || {
        echo "$1 is neither pinned in constraints.txt nor installed for ${PYTHON:-python3};" \
             "run this with PYTHON=the project's environment's python" >&2
        return 1
    }
    echo "$1==$v"
}

wheels() {
    mkdir -p .whl
    local specs=() name
    for name in "${WHEELS[@]}"; do specs+=("$(pinned "$name")"); done
    "${PYTHON:-python3}" -m pip download --quiet --no-deps --only-binary=:all: \
        --python-version "${WHEEL_PYTHON:-3.12}" --implementation cp \
        --platform manylinux_2_28_x86_64 --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 \
        -d .whl "${specs[@]}"
    du -sh .whl >&2
}

train() {
    local out=${OUT:-runs/offline} work=${WORK:-/tmp/tomato_edge_offline}
    local data=$work/data site=$work/site run=$work/runs/offline
    local py=${PYTHON:-python3} workers=${WORKERS:-$(nproc)} arch=${ARCH:-fastmlca-n}
    local init=${INIT:-$([[ $arch == fastmlca-n ]] && echo models/stem_fastmlca_n.pt || echo none)}
    mkdir -p "$out" "$site"
    local wheel_dir=${WHEEL_DIR:-.whl}
    if compgen -G "$wheel_dir/*.whl" > /dev/null; then
        "$py" -m pip install --quiet --no-index --no-deps --no-compile --no-cache-dir --upgrade \
            --target "$site" "$wheel_dir"/*.whl
    fi
    # The project runs from this checkout, its two renamed packages linked in as installed.
    ln -sfn "$PWD/models" "$site/tomato_edge_models"
    ln -sfn "$PWD/tools" "$site/tomato_edge_tools"
    export PYTHONPATH="$site:$PWD${PYTHONPATH:+:$PYTHONPATH}" YOLO_OFFLINE=1 PYTHONUNBUFFERED=1
    local yaml=${DATA:-$data/data.yaml}
    local synth=(synth --out "$data" --count "${SCENES:-8000}" --seed "${SEED:-1400000}" --workers "$workers"
                 --condition "${PROFILE:-default+training+training_row_behind}")
    local fit=(model train --data "$yaml" --arch "$arch" --imgsz "${IMGSZ:-800}"
               --batch "${BATCH:-64}" --workers "$workers" --cache ram --device "${DEVICE:-0}"
               --colour-balance grey_world --project "$work/runs" --name offline --exist-ok
               --hyp "time=$("$py" -c "print(${MINUTES:-5} / 60)")")
    [[ $init == none ]] || fit+=(--init-weights "$init")
    if [[ -n ${DATA:-} ]]; then
        echo "# data: $DATA" | tee "$out/train.log"
        : > "$out/synth.log"
    else
        echo "tomato-edge ${synth[*]}" | tee "$out/train.log"
    fi
    echo "tomato-edge ${fit[*]}" | tee -a "$out/train.log"
    if [[ -z ${DATA:-} ]]; then
        rm -rf "$data"
        "$py" -m edge.cli "${synth[@]}" > "$out/synth.log" 2>&1 || { tail -20 "$out/synth.log"; exit 1; }
        tail -1 "$out/synth.log"
    fi
    "$py" -m edge.cli "${fit[@]}" >> "$out/train.log" 2>&1 || { tail -40 "$out/train.log"; exit 1; }
    cp "$run/weights/best.pt" "$run/weights/last.pt" "$run/results.csv" "$run/args.yaml" "$out/"
    tail -3 "$out/train.log"
    ls -l "$out"
}

case "${1:-}" in
    wheels) wheels ;;
    train) train ;;
    *) echo "usage: $0 wheels|train (settings in the environment; see the top of this file)" >&2; exit 2 ;;
esac
