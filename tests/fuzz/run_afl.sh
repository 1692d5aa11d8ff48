#!/usr/bin/env bash
# Coverage-guided fuzzing of M-DART's readers with AFL++ (`make fuzz`).
#
#   tests/fuzz/run_afl.sh [MINUTES]     (default 10 per harness)
#   FUZZ_KINDS="png mdpart" tests/fuzz/run_afl.sh 1   (only those kinds)
#
# Builds the harnesses of tests/fuzz/fuzz.gpr with afl-gcc (apt-get install
# afl++), then runs afl-fuzz for MINUTES on each input kind in turn: scene,
# OBJ, PLY, PNG, HDR, PFM, PPM, partial renders (MDPART), render states
# (.mdstate), radiosity solutions, each from the seeds of tests/fuzz/seeds/
# of that kind (make_seeds.py).  Results go to build/fuzz/KIND/; the
# figures (execs, paths, crashes, hangs) are printed at the end.  A crash is a file in
# build/fuzz/KIND/default/crashes/: replay it with
#   build/bin/fuzz/fuzz_KIND-program FILE
# and add it to the seeds or to a unit test once fixed.
set -euo pipefail
cd "$(dirname "$0")/../.."
minutes="${1:-10}"
if ! command -v afl-fuzz >/dev/null || ! command -v afl-gcc >/dev/null; then
  echo "run_afl.sh: afl-fuzz and afl-gcc are needed: apt-get install afl++" >&2
  exit 1
fi
build="${M_DART_BUILD_DIR:-$PWD/build}"
export M_DART_BUILD_DIR="$build"
AFL_QUIET=1 gprbuild -p -q -P tests/fuzz/fuzz.gpr
bin="$build/bin/fuzz"
out="$build/fuzz"
mkdir -p "$out"
seconds=$((minutes * 60))
summary=()
for kind in ${FUZZ_KINDS:-scene obj ply png hdr pfm ppm mdpart mdstate mdrad}; do
  case $kind in
    scene) prog=fuzz_scene; ext=mdart ;;
    obj|ply) prog=fuzz_mesh; ext=$kind ;;
    png) prog=fuzz_png; ext=png ;;      # CRCs and Adler-32 repaired
    mdpart) prog=fuzz_part; ext=$kind ;;
    mdstate) prog=fuzz_state; ext=$kind ;;
    mdrad) prog=fuzz_radiosity; ext=$kind ;;
    *) prog=fuzz_image; ext=$kind ;;
  esac
  in="$out/$kind-seeds"
  work="$out/$kind-work"
  rm -rf "$in" "$out/$kind" "$work"
  mkdir -p "$in" "$work"
  for f in tests/fuzz/seeds/*."$ext"; do
    case $kind in
      scene) case $f in *use_*) continue ;; esac ;;
    esac
    cp "$f" "$in/"
  done
  case $kind in
    obj)  # the MTL beside the fuzzed OBJ (mtllib die.mtl), and its pictures
      cp tests/fuzz/seeds/die.mtl tests/fuzz/seeds/tex.png \
         tests/fuzz/seeds/tex_ga.png "$work/" ;;
    mdpart)  # the tile a fuzzed part is merged with
      cp tests/fuzz/seeds/part_bottom.mdpart "$work/other.mdpart" ;;
    mdrad)  # the scene of the solution
      cp tests/fuzz/seeds/radiosity.mdart "$work/" ;;
  esac
  echo "run_afl.sh: $kind for $minutes min ($prog)" >&2
  AFL_SKIP_CPUFREQ=1 AFL_NO_UI=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 \
    timeout $((seconds + 60)) \
    afl-fuzz -V "$seconds" -t 2000 -m none -i "$in" -o "$out/$kind" \
      -- "$bin/$prog" @@ "$work/input.$ext" >"$out/$kind.log" 2>&1 || true
  stats="$out/$kind/default/fuzzer_stats"
  if [ -f "$stats" ]; then
    get() { awk -v k="$1" '$1 == k { print $3 }' "$stats"; }
    summary+=("$(printf '%-6s execs %-9s paths %-5s crashes %-3s hangs %s' \
      "$kind" "$(get execs_done)" "$(get corpus_count)" \
      "$(get saved_crashes)" "$(get saved_hangs)")")
  else
    summary+=("$kind   did not run: see $out/$kind.log")
  fi
done
printf '%s\n' "${summary[@]}"
