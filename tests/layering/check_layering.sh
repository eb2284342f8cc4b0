#!/usr/bin/env bash
# The library's folders are layers: a folder includes only itself and the folders below it.
#   core  <-  model  <-  control  <-  analysis  <-  sim   (<- config, rt <- monitor)
#                          control  <-  embedded  (with config/ and the C ABI's header c/: the
#                                       exported firmware headers; never sim/ or rt/)
#   sim, c  <-  pil   (the processor-in-the-loop runs)
# (model is the plant and the human; control the laws, which see only nominal models; analysis
# studies signals, transfer functions and loops; sim runs scenarios and judges their runs with
# analysis' metrics.) Fails listing every include that points upwards or sideways,
# e.g. a model/ header that includes sim/simulation_parameters.hpp.
# Usage: check_layering.sh SOURCE_DIR
set -euo pipefail
root=$1
declare -A allowed=(
  [core]="core"
  [model]="core model"
  [control]="core model control"
  [sim]="core model control analysis sim"
  [analysis]="core model control analysis"
  # The live monitor of `seaforce run` sits on top: the real-time runner, the configuration
  # (gain changes go through apply_override) and what those stand on.
  [monitor]="core model control analysis sim config rt monitor"
  # The C ABI (include/seaforce/c): its real-time half sees the laws only, so that it compiles
  # for the microcontroller; its desktop half builds images from a scenario's configuration.
  [c]="core model control config c"
  # Processor-in-the-loop runs: the simulator on the host, the C ABI's frames to the firmware.
  [pil]="core model control analysis sim c pil"
  [embedded]="core control config c embedded"
)
status=0
for area in "${!allowed[@]}"; do
  for dir in "$root/include/seaforce/$area" "$root/src/$area"; do
    [[ -d $dir ]] || continue
    while IFS= read -r hit; do
      file=${hit%%:*}
      rest=${hit#*:}
      line=${rest%%:*}
      target=$(sed -E 's|.*#include "seaforce/([a-z_]+)/.*|\1|' <<<"$rest")
      if [[ " ${allowed[$area]} " != *" $target "* ]]; then
        echo "${file#"$root"/}:$line: $area/ includes $target/ (allowed: ${allowed[$area]})"
        status=1
      fi
    done < <(grep -rnE '#include "seaforce/[a-z_]+/' "$dir" || true)
  done
done
exit $status
