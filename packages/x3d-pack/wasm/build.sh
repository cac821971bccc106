#!/bin/sh
# Builds src/kernels.wasm from kernels.c (clang and lld with the wasm32 target: Debian 12's
# clang-14 and lld-14; the committed module is Debian clang 14.0.6's, and another compiler
# may emit other bytes). `build.sh --check` builds into a temporary file and fails if it
# differs from the committed one. CLANG names another compiler.
# -mbulk-memory: the zeroing loops compile to memory.fill, not to a memset this build has not;
# -mnontrapping-fptoint: float-to-integer conversions saturate in one instruction instead of a
# range check around a trapping one (the quantisation's and the cell keys' conversions: twice
# as fast). No -ffast-math: the arithmetic must be JavaScript's, bit for bit.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cc=${CLANG:-$(command -v clang-14 || command -v clang || echo clang)}
out="$here/../src/kernels.wasm"
[ "${1:-}" = "--check" ] && out=$(mktemp)
"$cc" --target=wasm32 -O3 -std=c11 -Wall -Wextra -Werror -mbulk-memory -mnontrapping-fptoint -nostdlib \
	-ffile-prefix-map="$here"=. \
	-Wl,--no-entry -Wl,--strip-all -Wl,--initial-memory=1048576 -Wl,--max-memory=4294967296 \
	-o "$out" "$here/kernels.c"
if [ "${1:-}" = "--check" ]; then
	if cmp -s "$out" "$here/../src/kernels.wasm"; then
		echo "x3d-pack: src/kernels.wasm is kernels.c's"; rm -f "$out"
	else
		echo "x3d-pack: src/kernels.wasm is not what kernels.c builds to with $("$cc" --version | head -1): run packages/x3d-pack/wasm/build.sh (the committed module is Debian clang 14.0.6's)" >&2
		rm -f "$out"; exit 1
	fi
fi
