#!/usr/bin/env bash
# After tests/build_rules/arm_build.sh linked the board images into OUT_DIR: where each
# image's static RAM goes (its largest objects), and the Cortex-M4 sizes of the big firmware
# objects, the map's capacity included. Sizes come from arm-none-eabi-nm -S (symbol sizes of
# the linked image, and of a probe object with one array per measured type).
# usage: board_ram.sh OUT_DIR [SOURCE_DIR]
set -euo pipefail
out=$1
src_dir=${2:-$(cd "$(dirname "$0")/.." && pwd)}
for elf in "$out"/*.elf; do
  [ -e "$elf" ] || { echo "no board image in $out"; exit 1; }
  name=$(basename "$elf" .elf)
  echo "$name board: largest static objects (bytes)"
  arm-none-eabi-nm -C -S -t d --size-sort "$elf" | awk '$3 ~ /^[bBdD]$/ {n = $2 + 0; $1 = ""; $2 = ""; $3 = ""; sub(/^ +/, ""); printf "  %8d  %s\n", n, $0}' | tail -6 | sort -rn
done
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
cat > "$probe/sizes.cpp" <<'CPP'
#include "target/apps/nav_board.h"
#include "target/apps/slam_board.h"
// One array per type: its symbol size is the type's size on the board.
char size_of_LineMap[sizeof(icam::slam::LineMap)];
char size_of_MapLine_x_capacity[sizeof(icam::slam::MapLine) * icam::slam::kMaxMapLines];
char map_capacity_lines[icam::slam::kMaxMapLines];
char size_of_OrthoSlam[sizeof(icam::slam::OrthoSlam)];
char size_of_HeadingEstimator[sizeof(icam::heading::HeadingEstimator)];
char size_of_ScipClient[sizeof(icam::drivers::ScipClient)];
char size_of_MapPublisher[sizeof(icam::drivers::MapPublisher<icam::slam::kMaxMapLines>)];
char size_of_WallSensor[sizeof(icam::nav::WallSensor)];
char size_of_scan_scratch[sizeof(icam::heading::HeadingStorage<icam::apps::kScanCapacity>)];
char scan_capacity_values[icam::apps::kScanCapacity];
char size_of_SlamBoard[sizeof(icam::apps::SlamBoard)];
char size_of_NavBoard[sizeof(icam::apps::NavBoard)];
CPP
arm-none-eabi-g++ -mcpu=cortex-m4 -mthumb -Os -std=c++17 -fno-exceptions -fno-rtti -I"$src_dir" \
  -c "$probe/sizes.cpp" -o "$probe/sizes.o"
echo "cortex-m4 sizes (bytes):"
arm-none-eabi-nm -S -t d "$probe/sizes.o" | awk '{printf "  %-28s %8d\n", $4, $2 + 0}'
