// Case-file reader (io/case_file.hpp): typed reads, defaults, and that every kind of mistake in a
// case file is reported with the file, the line, the key and what was expected. Built as its own
// executable linking hilde::toml, so hilde_unit stays free of toml11.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <hilde/io/case_file.hpp>

using hilde::io::CaseError;
using hilde::io::CaseFile;
using hilde::io::IntRange;
using hilde::io::ListLength;
using hilde::io::Range;
using hilde::io::required;
using Catch::Matchers::Contains;

namespace {

const char* const lco_case = R"(# Case E of the NLR 7301 LCO
title = "case E"

[flow]
mach = 0.768
reynolds = 1.727e6
alpha0 = 1            # integer is fine for a real

[scheme]
flux = "lde"
inner_iterations = 20
viscous = true

[sweep]
alpha0 = [0.25, 0.5, 0.75]

[output]
directory = "out/case_e"
)";

/// Runs `f` on a fresh CaseFile of `text` and returns the CaseError it throws.
template <class F>
CaseError error_of(const std::string& text, F f) {
  try {
    CaseFile cf = CaseFile::from_string(text, "case.toml");
    f(cf);
  } catch (const CaseError& e) {
    return e;
  }
  FAIL("no CaseError thrown");
  return CaseError("", 0, "", "");
}

}  // namespace

TEST_CASE("typed reads return the file's values, defaults for absent keys", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string(lco_case, "case.toml", "/cases");
  CHECK(cf.string("title", "", "case title") == "case E");
  CHECK(cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "Mach number [-]") == 0.768);
  CHECK(cf.real("flow.reynolds", Range::positive(), required, "Reynolds number [-]") == 1.727e6);
  CHECK(cf.real("flow.alpha0", Range::closed(-10, 10), 0.0, "mean angle [deg]") == 1.0);
  CHECK(cf.real("flow.t_inf", Range::positive(), 288.15, "temperature [K]") == 288.15);
  CHECK(cf.string_choice("scheme.flux", {"lde", "roe", "rusanov"}, "roe", "inviscid flux") == "lde");
  CHECK(cf.string_choice("scheme.reconstruction", {"weno5", "muscl"}, "weno5", "reconstruction") == "weno5");
  CHECK(cf.integer("scheme.inner_iterations", IntRange::at_least(1), 10, "pseudo-time iterations") == 20);
  CHECK(cf.boolean("scheme.viscous", false, "viscous terms on") == true);
  CHECK(cf.boolean("scheme.turbulence", true, "SA model on") == true);
  CHECK(cf.real_list("sweep.alpha0", Range::closed(0, 5), ListLength::at_least(1), required, "alpha_0 values [deg]") ==
        std::vector<double>{0.25, 0.5, 0.75});
  CHECK(cf.real_list("sweep.aoa", Range::any(), ListLength::any(), {}, "initial AoA values [deg]").empty());
  CHECK(cf.path("output.directory", "out", "output directory") == std::filesystem::path("/cases/out/case_e"));
  CHECK(cf.path("grid.file", "/abs/grid.x", "Plot3D grid") == std::filesystem::path("/abs/grid.x"));
  CHECK_NOTHROW(cf.finish());
}

TEST_CASE("inline tables and dotted keys are the same keys as sections", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string("flow = { mach = 0.5 }\nscheme.cfl = 2\n", "case.toml");
  CHECK(cf.real("flow.mach", Range::positive(), required, "") == 0.5);
  CHECK(cf.real("scheme.cfl", Range::positive(), 1.0, "") == 2.0);
  CHECK_NOTHROW(cf.finish());
}

TEST_CASE("a wrong type names file, line, key, expectation and the value", "[io][case_file]") {
  const CaseError e = error_of("[flow]\nmach = \"0.7\"\n", [](CaseFile& cf) {
    (void)cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "Mach number");
  });
  CHECK(e.file() == "case.toml");
  CHECK(e.line() == 2);
  CHECK(e.key() == "flow.mach");
  CHECK(std::string(e.what()) == "case.toml:2: flow.mach: expected a number in (0, 5], got a string (\"0.7\")");

  CHECK_THAT(error_of("n = 2.0\n", [](CaseFile& cf) { (void)cf.integer("n", IntRange::any(), 1, ""); }).what(),
             Contains("case.toml:1: n: expected an integer, got a floating-point number (2)"));
  CHECK_THAT(error_of("b = 1\n", [](CaseFile& cf) { (void)cf.boolean("b", false, ""); }).what(),
             Contains("case.toml:1: b: expected a boolean (true or false), got an integer (1)"));
  CHECK_THAT(error_of("s = 3\n", [](CaseFile& cf) { (void)cf.string_choice("s", {"a", "b"}, "a", ""); }).what(),
             Contains("expected a string, one of \"a\", \"b\", got an integer (3)"));
  CHECK_THAT(error_of("p = [1]\n", [](CaseFile& cf) { (void)cf.path("p", "x", ""); }).what(),
             Contains("case.toml:1: p: expected a non-empty string, got an array"));
  CHECK_THAT(error_of("p = \"\"\n", [](CaseFile& cf) { (void)cf.path("p", "x", ""); }).what(),
             Contains("case.toml:1: p: expected a non-empty string"));
  CHECK_THAT(error_of("d = 1979-05-27\n", [](CaseFile& cf) { (void)cf.real("d", Range::any(), 0, ""); }).what(),
             Contains("got a date/time"));
}

TEST_CASE("a parent that is not a table is reported at the parent", "[io][case_file]") {
  const CaseError e = error_of("\n\nflow = 3\n", [](CaseFile& cf) { (void)cf.real("flow.mach", Range::any(), 0.5, ""); });
  CHECK(e.line() == 3);
  CHECK(e.key() == "flow");
  CHECK_THAT(e.what(), Contains("expected a table (to hold 'flow.mach'), got an integer"));
}

TEST_CASE("values out of range are reported with the range", "[io][case_file]") {
  const CaseError e = error_of("[flow]\n\nmach = 7\n", [](CaseFile& cf) {
    (void)cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "");
  });
  CHECK(std::string(e.what()) == "case.toml:3: flow.mach: 7 is outside the allowed range (0, 5]");
  CHECK_THAT(error_of("m = 0\n", [](CaseFile& cf) { (void)cf.real("m", Range::positive(), 1, ""); }).what(),
             Contains("0 is outside the allowed range (0, inf)"));
  CHECK_THAT(error_of("m = nan\n", [](CaseFile& cf) { (void)cf.real("m", Range::any(), 1, ""); }).what(),
             Contains("case.toml:1: m: expected a finite number, got nan"));
  CHECK_THAT(error_of("m = -inf\n", [](CaseFile& cf) { (void)cf.real("m", Range::any(), 1, ""); }).what(),
             Contains("expected a finite number, got -inf"));
  CHECK_THAT(error_of("n = 0\n", [](CaseFile& cf) { (void)cf.integer("n", IntRange::closed(1, 100), 1, ""); }).what(),
             Contains("case.toml:1: n: 0 is outside the allowed range [1, 100]"));
}

TEST_CASE("lists: length and every entry are checked, entries named by index", "[io][case_file]") {
  const auto read = [](CaseFile& cf) {
    (void)cf.real_list("a", Range::non_negative(), ListLength{.low = 1, .high = 3}, required, "");
  };
  CHECK_THAT(error_of("a = []\n", read).what(), Contains("case.toml:1: a: has 0 entries; expected 1 to 3 entries"));
  CHECK_THAT(error_of("a = [1, 2, 3, 4]\n", read).what(), Contains("has 4 entries"));
  const CaseError e = error_of("a = [\n  1.0,\n  -2.0,\n]\n", read);
  CHECK(e.key() == "a[1]");
  CHECK(e.line() == 3);
  CHECK_THAT(e.what(), Contains("-2 is outside the allowed range [0, inf)"));
  CHECK_THAT(error_of("a = [1, \"x\"]\n", read).what(), Contains("a[1]: expected a number in [0, inf), got a string"));
  CHECK_THAT(error_of("a = 1\n", read).what(),
             Contains("expected a list of 1 to 3 entries, each in [0, inf), got an integer"));
}

TEST_CASE("a missing required key names the key and what it should be", "[io][case_file]") {
  const CaseError e = error_of("[flow]\n", [](CaseFile& cf) {
    (void)cf.real("flow.mach", Range::positive(), required, "free-stream Mach number [-]");
  });
  CHECK(e.line() == 0);
  CHECK(std::string(e.what()) ==
        "case.toml: flow.mach: required key is missing; expected a number in (0, inf) (free-stream Mach number [-])");
}

TEST_CASE("an invalid choice lists the allowed ones", "[io][case_file]") {
  const CaseError e = error_of("[scheme]\nflux = \"hllc\"\n", [](CaseFile& cf) {
    (void)cf.string_choice("scheme.flux", {"lde", "roe", "rusanov"}, "lde", "");
  });
  CHECK(std::string(e.what()) ==
        "case.toml:2: scheme.flux: \"hllc\" is not allowed; expected one of \"lde\", \"roe\", \"rusanov\"");
}

TEST_CASE("TOML syntax errors carry file and line", "[io][case_file]") {
  const auto parse = [](const std::string& text) {
    try {
      (void)CaseFile::from_string(text, "bad.toml");
    } catch (const CaseError& e) {
      return e;
    }
    FAIL("no CaseError");
    return CaseError("", 0, "", "");
  };
  CaseError e = parse("[flow]\nmach = 0.7 0.8\n");
  CHECK(e.file() == "bad.toml");
  CHECK(e.line() == 2);
  CHECK_THAT(e.what(), Contains("bad.toml:2: TOML syntax error"));
  CHECK_THAT(e.what(), Contains("mach = 0.7 0.8"));  // toml11's excerpt
  e = parse("a = 1\nb = 2\na = 3\n");
  CHECK(e.line() == 3);
  CHECK_THAT(e.what(), Contains("already exists"));
  e = parse("x = \"unterminated\n");
  CHECK(e.line() == 1);
  e = parse("x = " + std::string(40, '[') + std::string(40, ']') + "\n");
  CHECK_THAT(e.what(), Contains("nested deeper than 32 levels"));
  e = parse("a" + std::string(40, ' ') + [] {
    std::string k;
    for (int i = 0; i < 40; ++i) k += ".a";
    return k;
  }() + " = 1\n");
  CHECK_THAT(e.what(), Contains("tables nested deeper than 32 levels"));
  // Invalid UTF-8 is refused before toml11 sees it (its error path for it reads out of bounds;
  // this input is the fuzzer's find).
  e = parse("flow = { mach = 0.5 }\nscheme.flux = '\x87oe'\n");
  CHECK(e.line() == 2);
  CHECK_THAT(e.what(), Contains("bad.toml:2: invalid UTF-8 at byte offset 37"));
  for (const char* bad : {"\xC0\x80", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\xFF"})
    CHECK_THAT(parse(std::string("s = \"") + bad + "\"\n").what(), Contains("invalid UTF-8 at byte offset 5"));
  CHECK_NOTHROW(CaseFile::from_string("s = \"\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\"\n", "ok.toml"));
  // Brackets inside strings and comments do not count.
  CHECK_NOTHROW(CaseFile::from_string("s = \"" + std::string(100, '[') + "\" # " + std::string(100, '{') +
                                          "\nt = '''\n" + std::string(100, '[') + "'''\n",
                                      "ok.toml"));
}

TEST_CASE("finish() lists every unread key with its line and a suggestion", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string(
      "[flow]\nmahc = 0.7\nmach = 0.7\n[scheme]\ncfl = 2\n[flwo]\nx = 1\n[empty]\n[output]\n", "case.toml");
  (void)cf.real("flow.mach", Range::positive(), required, "");
  (void)cf.real("time.cfl", Range::positive(), 1.0, "");
  (void)cf.path("output.directory", "out", "");
  try {
    cf.finish();
    FAIL("finish() accepted unknown keys");
  } catch (const CaseError& e) {
    CHECK(e.key().empty());
    CHECK(e.line() == 0);
    const std::string w = e.what();
    CHECK_THAT(w, Contains("4 unknown keys"));
    CHECK_THAT(w, Contains("case.toml:2: flow.mahc (did you mean 'flow.mach'?)"));
    CHECK_THAT(w, Contains("case.toml:5: scheme.cfl (did you mean 'time.cfl'?)"));
    CHECK_THAT(w, Contains("case.toml:7: flwo.x\n"));
    CHECK_THAT(w, Contains("case.toml:8: empty"));
    CHECK_THAT(w, !Contains("output"));  // an empty section of read keys is fine
  }
  CaseFile quoted = CaseFile::from_string("\"odd key\".\"a.b\" = 1\n", "q.toml");
  CHECK_THROWS_WITH(quoted.finish(), Contains("q.toml:1: \"odd key\".\"a.b\": unknown key"));
  CaseFile one = CaseFile::from_string("[flow]\nmach = 1\nmahc = 2\n", "one.toml");
  (void)one.real("flow.mach", Range::any(), 0, "");
  CHECK_THROWS_WITH(one.finish(), Contains("one.toml:3: flow.mahc: unknown key (") &&
                                      Contains("); did you mean 'flow.mach'?"));
}

TEST_CASE("documented_keys() records every declaration once, in order", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string("[flow]\nmach = 0.7\n", "case.toml");
  (void)cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "free-stream Mach number [-]");
  (void)cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "again");
  (void)cf.string_choice("scheme.flux", {"lde", "roe"}, "lde", "inviscid flux");
  (void)cf.integer("scheme.n", IntRange::at_least(1), 3, "count");
  (void)cf.boolean("scheme.viscous", true, "viscous terms");
  (void)cf.real_list("sweep.alpha0", Range::any(), ListLength::exactly(2), {0.5, 1e6}, "values [deg]");
  const auto& docs = cf.documented_keys();
  REQUIRE(docs.size() == 5);
  CHECK(docs[0].key == "flow.mach");
  CHECK(docs[0].type == "real");
  CHECK(docs[0].required);
  CHECK(docs[0].constraint == "(0, 5]");
  CHECK(docs[0].description == "free-stream Mach number [-]");
  CHECK(docs[1].default_value == "\"lde\"");
  CHECK(docs[1].constraint == "one of \"lde\", \"roe\"");
  CHECK(docs[2].constraint == "[1, inf)");
  CHECK(docs[3].default_value == "true");
  CHECK(docs[4].default_value == "[0.5, 1e+06]");
  CHECK(docs[4].constraint == "2 entries");
  const std::string table = hilde::io::key_table_markdown(docs);
  CHECK_THAT(table, Contains("| `flow.mach` | real | required | (0, 5] | free-stream Mach number [-] |"));
  CHECK_THAT(table, Contains("| `scheme.flux` | choice | `\"lde\"` | one of \"lde\", \"roe\" | inviscid flux |"));
  // Reading one key as two types is a driver bug.
  CHECK_THROWS_AS(cf.integer("flow.mach", IntRange::any(), 1, ""), std::logic_error);
}

TEST_CASE("documentation mode returns defaults and placeholders without throwing", "[io][case_file]") {
  CaseFile cf = CaseFile::documentation_only();
  CHECK(cf.real("flow.mach", Range{.low = 0, .high = 5, .open_low = true}, required, "") == 2.5);
  CHECK(cf.real("flow.re", Range::positive(), required, "") == 1.0);
  CHECK(cf.integer("n", IntRange::at_least(4), required, "") == 4);
  CHECK(cf.string_choice("s", {"x", "y"}, required, "") == "x");
  CHECK(cf.real_list("l", Range::closed(1, 2), ListLength::exactly(2), required, "") == std::vector<double>{1, 1});
  CHECK(cf.real("flow.t", Range::positive(), 288.15, "") == 288.15);
  CHECK_NOTHROW(cf.fail("flow.mach", "never thrown in documentation mode"));
  CHECK_NOTHROW(cf.finish());
  CHECK(cf.documented_keys().size() == 6);
}

TEST_CASE("present() and fail() for checks across keys", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string("[time]\ndt = 0.5\nend = 0.1\n", "case.toml");
  CHECK(cf.present("time.dt"));
  CHECK_FALSE(cf.present("time.cfl"));
  CHECK_FALSE(cf.present("time.dt.x"));
  const double dt = cf.real("time.dt", Range::positive(), required, "");
  const double end = cf.real("time.end", Range::positive(), required, "");
  REQUIRE(dt > end);
  CHECK_THROWS_WITH(cf.fail("time.dt", "must be smaller than time.end"),
                    "case.toml:2: time.dt: must be smaller than time.end");
  CHECK_THROWS_WITH(cf.fail("time.cfl", "x"), "case.toml: time.cfl: x");
}

TEST_CASE("driver mistakes are logic errors, not case errors", "[io][case_file]") {
  CaseFile cf = CaseFile::from_string("", "case.toml");
  CHECK_THROWS_AS(cf.real("m", Range::positive(), 0.0, ""), std::logic_error);
  CHECK_THROWS_AS(cf.integer("n", IntRange::closed(1, 3), 5, ""), std::logic_error);
  CHECK_THROWS_AS(cf.string_choice("s", {"a"}, "b", ""), std::logic_error);
  CHECK_THROWS_AS(cf.real_list("l", Range::any(), ListLength::exactly(1), {}, ""), std::logic_error);
  CHECK_THROWS_AS(cf.real("flow..mach", Range::any(), 0.0, ""), std::logic_error);
  CHECK_THROWS_AS(cf.real("flow.mach number", Range::any(), 0.0, ""), std::logic_error);
  CHECK_THROWS_AS(cf.real("", Range::any(), 0.0, ""), std::logic_error);
}

TEST_CASE("open() reads a file and resolves paths against its directory", "[io][case_file]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hilde_case_file_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "case.toml";
  {
    std::ofstream(file) << "[grid]\nfile = \"grids/o.x\"\nmahc = 1\n";
  }
  CaseFile cf = CaseFile::open(file);
  CHECK(cf.name() == file.string());
  CHECK(cf.path("grid.file", required, "") == dir / "grids/o.x");
  try {
    cf.finish();
    FAIL("unknown key accepted");
  } catch (const CaseError& e) {
    CHECK(e.file() == file.string());
    CHECK(e.key() == "grid.mahc");
    CHECK(e.line() == 3);
    CHECK(std::string(e.what()) == file.string() +
                                       ":3: grid.mahc: unknown key (misspelt, or not read by this driver; "
                                       "--list-keys shows the known ones)");
  }
  std::filesystem::remove_all(dir);
  CHECK_THROWS_WITH(CaseFile::open(dir / "missing.toml"),
                    (dir / "missing.toml").string() + ": cannot open the case file");
}

TEST_CASE("Range, IntRange and ListLength describe themselves", "[io][case_file]") {
  CHECK(Range::closed(0, 1).describe() == "[0, 1]");
  CHECK(Range{.low = 0, .high = 1, .open_high = true}.describe() == "[0, 1)");
  CHECK(Range::non_negative().describe() == "[0, inf)");
  CHECK(Range{.high = 0, .open_high = true}.describe() == "(-inf, 0)");
  CHECK(Range{.low = 0, .high = 5, .open_low = true}.contains(5));
  CHECK_FALSE(Range{.low = 0, .high = 5, .open_low = true}.contains(0));
  CHECK(IntRange::any().describe() == "any");
  CHECK(IntRange{.high = 3}.describe() == "(-inf, 3]");
  CHECK(ListLength::exactly(1).describe() == "1 entry");
  CHECK(ListLength::at_least(2).describe() == "at least 2 entries");
}
