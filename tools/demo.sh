#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job: the
# paper's two reference maneuvers, inverse-solved, validated by flying the
# controls, with their files and plots under out/<maneuver>/, and the
# helicoidal roll within the throttle limit (the closest feasible helix,
# out/helicoidal_roll_throttle_limited/); an earlier demo's folders are
# replaced as a whole (--overwrite).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --build build --parallel "$(nproc)" --target ifd_tools
for maneuver in straight_roll helicoidal_roll; do
  echo "== ${maneuver}"
  build/bin/ifd --maneuver="${maneuver}" --output_dir="out/${maneuver}" --overwrite
done
echo "== helicoidal_roll, throttle limited to 1"
build/bin/ifd --maneuver=helicoidal_roll --limits=throttle \
  --regularization_rate=100 --output_dir=out/helicoidal_roll_throttle_limited \
  --overwrite
