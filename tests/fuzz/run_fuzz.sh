#!/usr/bin/env bash
# Builds the fuzzers with clang + libFuzzer + ASan (outside the CMake build) and runs each on
# its seed corpus for SECONDS. Usage: tests/fuzz/run_fuzz.sh SECONDS [FORMAT...]
# Formats: nrrd nii mha dcm tif layout (volume headers, DICOM through GDCM's parse, TIFF
# through OpenImageIO and libtiff: fuzz_loader.cpp) and scene sequence set (scene
# files, sequence files, --set overrides, fuzz_scene.cpp) and table seg (label tables and 3D
# Slicer segmentations, fuzz_labels.cpp); default: all. Exits non-zero if any fuzzer found a crash;
# the crashing input is saved as tests/fuzz/crashes/<format>-crash-<hash>, which
# tests/io/fuzz_crashes_test.cpp, tests/scene_file/fuzz_crashes_test.cpp and
# tests/labels/fuzz_crashes_test.cpp then replay in the normal test suite.
set -euo pipefail

seconds=${1:?usage: run_fuzz.sh SECONDS [FORMAT...]}
shift
formats=("$@")
[[ ${#formats[@]} -gt 0 ]] || formats=(nrrd nii mha dcm tif layout scene sequence set table seg)

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${VSEEDS_FUZZ_BUILD_DIR:-${TMPDIR:-/tmp}/vseeds-build-fuzz}
mkdir -p "$build/obj" "$here/crashes"

cxx=${CXX_FUZZ:-clang++}
# A compiler cache, where installed, serves a fresh clone's objects (paths hashed relative to it).
launcher=()
if command -v ccache >/dev/null; then launcher=(env CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true ccache); fi
flags=(-std=c++20 -g -O1 -fno-omit-frame-pointer -DGLM_FORCE_XYZW_ONLY -DVSEEDS_SANITIZED -I"$root"
       -isystem /usr/include/nifti -isystem /usr/include/gdcm-3.0
       $(pkg-config --cflags OpenImageIO | sed 's|-I/usr/include/opencv4||'))
libs=(-lteem -lnifti2 -lznz -lgdcmMSFF -lgdcmDSED -lgdcmCommon
      $(pkg-config --libs OpenImageIO) -lz -ltbb -lpthread)

# The core folders the loaders and the scene reader need (core/layers.txt: the scene reader
# loads label maps too, so labels/ is among them; nothing from view/ up),
# instrumented for coverage and ASan; rebuilt only when changed.
sources=()
for folder in util volume maps scene io labels scene_file; do sources+=("$root"/core/$folder/*.cpp); done
objects=()
for src in "${sources[@]}"; do
  rel="${src#$root/core/}"
  obj="$build/obj/${rel//\//_}"; obj="${obj%.cpp}.o"
  if [[ ! -f "$obj" || "$src" -nt "$obj" || -n "$(find "$root/core" -name '*.h' -newer "$obj" -print -quit)" ]]; then
    echo "run_fuzz: compiling $(basename "$src")"
    "${launcher[@]}" "$cxx" "${flags[@]}" -fsanitize=fuzzer-no-link,address -c "$src" -o "$obj"
  fi
  objects+=("$obj")
done

status=0
for format in "${formats[@]}"; do
  corpus="$here/corpus/$format"
  [[ -d "$corpus" ]] || { echo "run_fuzz: no seed corpus $corpus" >&2; exit 2; }
  binary="$build/fuzz_$format"
  case "$format" in
    scene|sequence|set) harness="$here/fuzz_scene.cpp" ;;
    table|seg) harness="$here/fuzz_labels.cpp" ;;
    *) harness="$here/fuzz_loader.cpp" ;;
  esac
  "$cxx" "${flags[@]}" -fsanitize=fuzzer,address -DVSEEDS_FUZZ_FORMAT="\"$format\"" \
    "$harness" "${objects[@]}" "${libs[@]}" -o "$binary"
  # New inputs go to a scratch copy so the committed seed corpus stays small.
  work="$build/corpus-$format"
  mkdir -p "$work"
  echo "run_fuzz: fuzzing $format for ${seconds}s"
  # Artifacts land in the build folder first: the DICOM loader parses in a forked child, which
  # inherits libFuzzer's memory limit and writes an artifact when it trips it, though the parent
  # only sees a refused file. Only a run that fails keeps its artifacts for the replay tests.
  artifacts="$build/artifacts-$format"
  rm -rf "$artifacts"
  mkdir -p "$artifacts"
  # malloc_limit makes any absurd allocation a reported crash, not just an OOM later.
  if ! ASAN_OPTIONS=fast_unwind_on_malloc=0 LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0" \
       "$binary" "$work" "$corpus" -max_total_time="$seconds" -timeout=10 \
       -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=4096 \
       -artifact_prefix="$artifacts/$format-" -print_final_stats=1 >"$build/fuzz_$format.log" 2>&1; then
    cp "$artifacts"/* "$here/crashes/" 2>/dev/null || true
    echo "run_fuzz: $format fuzzer FOUND A CRASH (see $build/fuzz_$format.log):" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$build/fuzz_$format.log" | head -n 5 >&2 || true
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz_$format.log" | tail -n 2 | sed "s/^/run_fuzz: $format: /"
  fi
done
exit $status
