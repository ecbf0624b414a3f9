#!/usr/bin/env bash
# Builds the libFuzzer harness of the Plot3D reader with clang 14 (ASan + UBSan) and runs it for a
# bounded time on a seed corpus of small valid files that it generates (ASCII, Fortran unformatted
# and raw binary, both byte orders, single and double precision, 2D and 3D). xtensor and xtl are
# found in /usr/include, the compiler's default path (naming it with -isystem breaks #include_next).
# usage: tests/fuzz/run_fuzz.sh [seconds=30] [work-dir=<repo>/build-fuzz]
# Exit status 0 when the run ends without a finding; crashing inputs go to <work-dir>/artifacts/.
set -euo pipefail
seconds=${1:-30}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${2:-$root/build-fuzz}
mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts"

clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" -isystem /usr/include/eigen3 \
  "$here/fuzz_plot3d.cpp" -o "$work/fuzz_plot3d"

/usr/bin/python3 - "$work/seeds" <<'PY'
import os, struct, sys
out = sys.argv[1]
def grid(dims):
    n = 1
    for d in dims: n *= d
    return [[0.1 * (c + 1) * k + 0.01 * c for k in range(n)] for c in range(len(dims))]
cases = {"2d": [(3, 2), (2, 2)], "3d": [(2, 3, 2)]}
for name, blocks in cases.items():
    coords = [grid(b) for b in blocks]
    text = f"{len(blocks)}\n" + "".join(" ".join(map(str, b)) + "\n" for b in blocks)
    text += "".join(" ".join(repr(v) for v in c) + "\n" for g in coords for c in g)
    open(os.path.join(out, f"{name}.ascii"), "w").write(text)
    open(os.path.join(out, f"{name}_fortran_d.ascii"), "w").write(text.replace("e", "D"))
    for order, tag in (("<", "le"), (">", "be")):
        for real, rtag in (("d", "f64"), ("f", "f32")):
            dims = b"".join(struct.pack(order + "%di" % len(b), *b) for b in blocks)
            data = [struct.pack(order + "%d%s" % (len(c), real), *c) for g in coords for c in g]
            per_block = [b"".join(data[k * len(blocks[0]):(k + 1) * len(blocks[0])]) for k in range(len(blocks))]
            raw = struct.pack(order + "i", len(blocks)) + dims + b"".join(per_block)
            rec = lambda p: struct.pack(order + "i", len(p)) + p + struct.pack(order + "i", len(p))
            fortran = rec(struct.pack(order + "i", len(blocks))) + rec(dims) + b"".join(rec(p) for p in per_block)
            open(os.path.join(out, f"{name}_raw_{tag}_{rtag}.bin"), "wb").write(raw)
            open(os.path.join(out, f"{name}_fortran_{tag}_{rtag}.bin"), "wb").write(fortran)
PY

echo "run_fuzz: fuzzing the Plot3D reader for ${seconds}s ($(ls "$work/seeds" | wc -l) seeds)"
"$work/fuzz_plot3d" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" "$work/seeds"

# The case-file reader (toml11 is heavy: about a minute to compile); its own corpus directory.
clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" "$here/fuzz_case_file.cpp" -o "$work/fuzz_case_file"
mkdir -p "$work/corpus_case_file"
echo "run_fuzz: fuzzing the case-file reader for ${seconds}s"
"$work/fuzz_case_file" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="$here/case_file.dict" -artifact_prefix="$work/artifacts/" "$work/corpus_case_file" "$here/case_file_seeds"

# The airfoil-coordinates reader, seeded with the shipped NLR 7301 coordinates (examples/data/).
clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" -isystem /usr/include/eigen3 "$here/fuzz_airfoil.cpp" -o "$work/fuzz_airfoil"
mkdir -p "$work/corpus_airfoil" "$work/seeds_airfoil"
printf 'NACA-ish\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n' > "$work/seeds_airfoil/simple.dat"
cp "$root/examples/data/nlr7301.dat" "$work/seeds_airfoil/"
echo "run_fuzz: fuzzing the airfoil reader for ${seconds}s"
"$work/fuzz_airfoil" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus_airfoil" "$work/seeds_airfoil"
