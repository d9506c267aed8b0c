#!/usr/bin/env bash
# GPU check, for a machine with an NVIDIA GPU: the same frames of the same scene timed by
# `sgolam bench` with EGL on the GPU and with EGL on Mesa's llvmpipe (the CPU path), each with the
# GL vendor and renderer it drew with; then the scene start on the GPU, the GPU test, and the GL
# a two-worker eval records in run.json. On a machine without a GPU both benches show llvmpipe.
#
# usage: benchmarks/gpu_check.sh [EPISODES=episodes/val.json] [STEPS=1000]
set -uo pipefail
cd "$(dirname "$0")/.."
EPISODES=${1:-episodes/val.json}
STEPS=${2:-1000}
MESA_EGL=${MESA_EGL:-/usr/share/glvnd/egl_vendor.d/50_mesa.json}  # glvnd's Mesa vendor: llvmpipe
# each run chooses its GL afresh; the cache is this check's own
clean=(env -u SGOLAM_GL_BACKEND -u PYOPENGL_PLATFORM -u MUJOCO_EGL_DEVICE_ID SGOLAM_CACHE_DIR="$(mktemp -d)")

nvidia-smi -L || echo "nvidia-smi -L failed: no NVIDIA GPU or driver here"
echo "== sgolam bench, EGL as installed (the GPU where NVIDIA's EGL is): $EPISODES, $STEPS steps"
"${clean[@]}" MUJOCO_GL=egl python -m sgolam_cli.cli bench --episodes "$EPISODES" --steps "$STEPS"
echo "== sgolam bench, EGL on Mesa only (llvmpipe, the CPU path)"
"${clean[@]}" MUJOCO_GL=egl __EGL_VENDOR_LIBRARY_FILENAMES="$MESA_EGL" \
  python -m sgolam_cli.cli bench --episodes "$EPISODES" --steps "$STEPS"
echo "== scene start in a spawned worker, EGL as installed"
"${clean[@]}" MUJOCO_GL=egl python benchmarks/scene_start.py scenes val 2
echo "== the GPU test (skips without an NVIDIA GPU)"
"${clean[@]}" python -m pytest -q -rs -p no:cacheprovider tests/sim/test_gl_context.py
echo "== run.json's gl of a two-worker eval"
out=$(mktemp -d)/run
"${clean[@]}" MUJOCO_GL=egl python -m sgolam_cli.cli eval episodes/minival.json --agent oracle --limit 4 \
  --workers 2 --out "$out" >/dev/null && python -c "import json, sys; print(json.load(open(sys.argv[1]))['gl'])" "$out/run.json"
