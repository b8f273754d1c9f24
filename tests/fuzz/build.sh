#!/usr/bin/env bash
# Build the libFuzzer harness tests/fuzz/fuzz_spec.c with clang, linking the
# library sources directly (ASan + UBSan + libFuzzer). The ordinary gcc/meson
# build does not need clang. Installs clang and libclang-rt-14-dev through
# apt-get when they are missing (as scripts/setup.sh does for the rest).
#   tests/fuzz/build.sh [OUTDIR]     (default build-fuzz) -> OUTDIR/fuzz_spec
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-build-fuzz}
CC=${FUZZ_CC:-clang}

need=()
command -v "$CC" >/dev/null 2>&1 || need+=(clang)
if ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  need+=(libclang-rt-14-dev)
fi
if [ ${#need[@]} -gt 0 ]; then
  echo "fuzz: installing ${need[*]}"
  SUDO=; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get install -y --no-install-recommends "${need[@]}" >/dev/null
fi

mkdir -p "$out"
# util.c's build id (meson.build makes it the same way)
python3 scripts/build_id.py "$out/build_id.h" src/*.c src/*.h src/cli/*.c src/cli/*.h include/isotune.h
# The library sources: every src/*.c (the lib_src list of meson.build).
srcs=$(ls src/*.c)
flags=(-std=c11 -D_POSIX_C_SOURCE=200809L -O1 -g -fno-omit-frame-pointer
       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Iinclude -Isrc -I"$out" $(pkg-config --cflags yaml-0.1 json-c nlopt)
       $(pkg-config --cflags ipopt 2>/dev/null || true))
libs=($(pkg-config --libs yaml-0.1 json-c nlopt) -llapack -lblas -lm -ldl -lpthread)
# shellcheck disable=SC2086
"$CC" "${flags[@]}" -o "$out/fuzz_spec" tests/fuzz/fuzz_spec.c $srcs "${libs[@]}"
echo "fuzz: built $out/fuzz_spec"
