#!/usr/bin/env bash
# Train the stem detector on a GPU machine that has no network, in one unattended run.
#
#   tools/train_offline.sh wheels        # on a machine with a network: the wheels to bring, into .whl/
#   tools/train_offline.sh train         # on the GPU machine, from a copy of this checkout with .whl/
#   tools/train_offline.sh evaluate      # back here: OUT's best.pt exported, quantised, scored by condition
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
# `evaluate`, on a machine with the project's train extra, renders the run's scenes
# again from the first line of $OUT/train.log (or takes DATA), exports best.pt at
# INPUT_HW (480x800), quantises it for OpenVINO on CALIB (600) of their images (FP32
# is scored instead when the INT8 gate refuses it), and scores it as the shipped
# detector is scored: $OUT/model_eval_conditions.json (mAP50 by condition, box
# voting), $OUT/eval_end_to_end_conditions.json and ..._kmeans_conditions.json (the
# picking path end to end, stem map and K-means), EVAL_SCENES (40) scenes a condition
# from seed 20000, the figures of models/README.md's tables.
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

training_set() {   # the data.yaml a run in $1 trained on: DATA, or its scenes rendered again from its log
    local out=$1 data=$2 line args=() i
    if [[ -n ${DATA:-} ]]; then echo "$DATA"; return; fi
    line=$(head -1 "$out/train.log" 2> /dev/null) || true
    [[ $line == "tomato-edge synth "* ]] || {
        echo "$out/train.log does not start with the synth command of the run; set DATA" >&2; exit 2; }
    read -r -a args <<< "${line#tomato-edge }"
    for ((i = 0; i < ${#args[@]}; i++)); do   # the same scenes, rendered here into $data on this machine's cores
        [[ ${args[i]} == --out ]] && args[i + 1]=$data
        [[ ${args[i]} == --workers ]] && args[i + 1]=${WORKERS:-$(nproc)}
    done
    rm -rf "$data"
    "${PYTHON:-python3}" -m edge.cli "${args[@]}" > "$out/synth_again.log" 2>&1 || {
        tail -20 "$out/synth_again.log" >&2; exit 1; }
    echo "$data/data.yaml"
}

evaluate() {   # OUT's best.pt exported, quantised and scored by condition, as the shipped detector is
    local out=${OUT:-runs/offline} py=${PYTHON:-python3} work=${WORK:-/tmp/tomato_edge_offline}
    [[ -f $out/best.pt ]] || { echo "no $out/best.pt: run train first, or set OUT" >&2; exit 2; }
    local yaml scenes=${EVAL_SCENES:-40} model rc=0
    yaml=$(training_set "$out" "$work/data_again")
    "$py" -m edge.cli model export --weights "$out/best.pt" --input-hw "${INPUT_HW:-480x800}" --formats onnx \
        --out "$out/export" \
        --data "$yaml" > "$out/export.log" 2>&1 || { tail -20 "$out/export.log"; exit 1; }
    local fp32 int8
    fp32=$(ls "$out"/export/*_fp32.onnx)
    int8=${fp32%_fp32.onnx}_int8_ov.xml
    "$py" -m edge.cli model quantise --model "$fp32" --data "$yaml" --backend openvino \
        --calib-images "${CALIB:-600}" --out "$int8" > "$out/quantise.log" 2>&1 || rc=$?
    case $rc in
        0) model=$int8 ;;
        1) model=$fp32; echo "the INT8 gate refused the model (quantise.log); scoring FP32" >&2 ;;
        *) tail -20 "$out/quantise.log"; exit 1 ;;
    esac
    local common=(--conditions all --scenes "$scenes" --scene-seed 20000 --json --no-progress)
    "$py" -m edge.cli model eval --model "$model" "${common[@]}" --box-merge-iou 0.6 \
        > "$out/model_eval_conditions.json" 2> "$out/model_eval.log"
    printf 'detector:\n  model_path: %s\n' "$(realpath "$model")" > "$out/candidate.yaml"
    "$py" -m edge.cli eval end-to-end --config "$out/candidate.yaml" "${common[@]}" \
        > "$out/eval_end_to_end_conditions.json" 2> "$out/eval_end_to_end.log"
    "$py" -m edge.cli eval end-to-end --config "$out/candidate.yaml" "${common[@]}" --set stem_map=null \
        > "$out/eval_end_to_end_kmeans_conditions.json" 2>> "$out/eval_end_to_end.log"
    ls -l "$out"
}

case "${1:-}" in
    wheels) wheels ;;
    train) train ;;
    evaluate) evaluate ;;
    *) echo "usage: $0 wheels|train|evaluate (settings in the environment; see the top of this file)" >&2; exit 2 ;;
esac
