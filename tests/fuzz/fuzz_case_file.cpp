// libFuzzer harness for the case-file reader (io/case_file.hpp). Every input is parsed as TOML
// text, then read with each accessor type, each read on its own so that later reads still run
// after an earlier one failed, and finally finish(). Only io::CaseError may come out; any other
// exception, a sanitizer report, a leak or a timeout is a finding.
//
// Build and run (from the repository root; toml11 and Catch2 live in /usr/include):
//   clang++-14 -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
//     -fno-sanitize-recover=undefined -I include tests/fuzz/fuzz_case_file.cpp -o build-fuzz/fuzz_case_file
//   build-fuzz/fuzz_case_file -max_total_time=60 -timeout=10 -rss_limit_mb=2048 \
//     -dict=tests/fuzz/case_file.dict build-fuzz/corpus_case_file tests/fuzz/case_file_seeds
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "hilde/io/case_file.hpp"

namespace {

using hilde::io::CaseError;
using hilde::io::CaseFile;
using hilde::io::IntRange;
using hilde::io::ListLength;
using hilde::io::Range;
using hilde::io::required;

template <class F>
void attempt(F f) {
  try {
    f();
  } catch (const CaseError& e) {
    if (e.file().empty()) std::abort();  // every error must name the file
  }
}

void read_all(CaseFile& cf) {
  attempt([&] { (void)cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "Mach"); });
  attempt([&] { (void)cf.real("flow.reynolds", Range::positive(), 1e6, "Re"); });
  attempt([&] { (void)cf.real("flow.alpha", Range::any(), 0.0, "AoA"); });
  attempt([&] { (void)cf.integer("scheme.inner_iterations", IntRange::closed(1, 1000), 20, "n"); });
  attempt([&] { (void)cf.integer("grid.ni", IntRange::at_least(2), required, "ni"); });
  attempt([&] { (void)cf.boolean("scheme.viscous", true, "viscous"); });
  attempt([&] { (void)cf.string_choice("scheme.flux", {"lde", "roe", "rusanov"}, "lde", "flux"); });
  attempt([&] { (void)cf.string("title", "", "title"); });
  attempt([&] { (void)cf.path("grid.file", required, "grid"); });
  attempt([&] { (void)cf.real_list("sweep.alpha0", Range::closed(-5, 5), ListLength{.low = 1, .high = 16}, {0.5}, "a0"); });
  attempt([&] { (void)cf.real("a.b.c.d", Range::any(), 0.0, "deep"); });
  attempt([&] { (void)cf.present("flow.t_inf"); });
  attempt([&] { cf.fail("flow.mach", "cross-key check"); });
  (void)hilde::io::key_table_markdown(cf.documented_keys());
  attempt([&] { cf.finish(); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    CaseFile cf = CaseFile::from_string(text, "fuzz.toml");
    read_all(cf);
  } catch (const CaseError& e) {
    if (e.file() != "fuzz.toml") std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
