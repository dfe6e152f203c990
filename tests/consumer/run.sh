#!/usr/bin/env bash
# install_consumer test: install the built project into a temporary prefix, then configure,
# build and run a consumer that uses find_package(wheelleg). Also runs the installed binary
# from an unrelated working directory. Args: BUILD_DIR CONSUMER_SRC WORK_DIR [CMAKE_ARG...]
# (the extra arguments configure the consumer: compiler and, in a sanitizer build, its flags).
set -euo pipefail
build=$1 src=$2 work=$3
shift 3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
"$work/build/consumer"
cd /
"$prefix/bin/wheelleg" stair --tread 300 --riser 120 --json | grep -q '"type": "C"'
"$prefix/bin/wheelleg" run stair_taxonomy --json >/dev/null
test -f "$prefix/share/wheelleg/data/robots/swhegpro3.json"
rm -rf "$work"
echo "1 passed, 0 failed"
