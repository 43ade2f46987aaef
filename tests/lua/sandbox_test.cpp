// The sandbox for untrusted decks: every escape attempt is stopped with a
// message naming what was refused (exit 4), ordinary decks run unchanged.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "sandbox.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string dir = "tests/lua/decks/sandbox/";

test::ExeResult sandboxed(const std::string& deck, const std::string& flags = "") {
  return test::run_sphlua("--sandbox " + flags + " " + dir + deck + " --out '" + test::scratch_dir("out").string() + "'");
}

void refused(const std::string& deck, int line, const std::string& what, const std::string& flags = "") {
  INFO(deck);
  const auto r = sandboxed(deck, flags);
  CHECK(r.status == 4);
  CHECK_THAT(r.err, Contains(dir + deck + ":" + std::to_string(line) + ": sandbox: " + what));
}

}  // namespace

TEST_CASE("the sandbox refuses programs, native code and binary chunks", "[sandbox]") {
  refused("os_execute.lua", 2, "os.execute is not allowed (no programs in the sandbox)");
  refused("io_popen.lua", 2, "io.popen is not allowed (no programs in the sandbox)");
  refused("loadlib.lua", 2, "package.loadlib is not allowed (no native code in the sandbox)");
  refused("require_c.lua", 3, "module 'lpeg' not found: the sandbox loads Lua modules from the deck's folder only");
  refused("binary_chunk.lua", 6, "load with mode 'b' is not allowed: binary chunks are refused");
  refused("string_dump.lua", 2, "string.dump is not allowed (binary chunks are refused)");
  refused("debug_library.lua", 6, "debug.sethook is not allowed (the debug library could lift the sandbox's bounds");
}

TEST_CASE("the sandbox confines files to the deck's folder and the output directory", "[sandbox]") {
  refused("read_passwd.lua", 2, "io.open('/etc/passwd') refused: a sandboxed deck reads only in its folder");
  refused("write_parent.lua", 2, "io.open('../sphlua-sandbox-x') refused: a sandboxed deck writes only in the output directory");
  refused("write_deck_folder.lua", 2, "io.open('tests/lua/decks/sandbox/os_execute.lua') refused: a sandboxed deck writes only");
  refused("dofile_outside.lua", 2, "dofile('decks/rods.lua') refused: a sandboxed deck reads only in its folder");
  CHECK_FALSE(fs::exists(fs::path(SPHLUA_SOURCE_DIR).parent_path() / "sphlua-sandbox-x"));

  const auto r = sandboxed("allowed.lua");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("allowed: ok"));
}

TEST_CASE("a symlink out of the deck's folder is resolved before the check", "[sandbox]") {
  // The link lies in the deck's own folder: only resolving it shows where it leads.
  const fs::path d = test::scratch_dir("symlink");
  fs::create_symlink("/etc/passwd", d / "data.txt");
  fs::create_directory(d / "sub");
  test::DeckOptions o;
  o.sandbox.enabled = true;
  const std::string read_link = "local f = io.open('" + (d / "data.txt").string() + "')";
  auto r = test::run_deck(test::write_file(d / "link.lua", read_link).string(), o);
  CHECK(r.kind == sphlua::lua::ErrorKind::Sandbox);
  CHECK_THAT(r.message, Contains("link.lua:1: sandbox: io.open('" + (d / "data.txt").string() + "') refused"));
  // "..": out of the folder through a directory that exists.
  const std::string dots = "local f = io.open('" + (d / "sub/../../x").string() + "')";
  r = test::run_deck(test::write_file(d / "dots.lua", dots).string(), o);
  CHECK(r.kind == sphlua::lua::ErrorKind::Sandbox);
  // The same deck outside the sandbox reads the file.
  r = test::run_deck(test::write_file(d / "plain.lua", read_link + " assert(f:read('l'))").string());
  CHECK(r.ok);
}

TEST_CASE("the sandbox bounds instructions and memory and names the flag to raise them", "[sandbox]") {
  refused("loop_top.lua", 3,
          "the deck's top level exceeded its bound of 1000000 Lua instructions (raise it with --sandbox-instructions N)",
          "--sandbox-instructions 1000000");
  refused("loop_callback.lua", 5,
          "a callback (sim:on_step, shape predicate or velocity function) exceeded its bound of 1000000 Lua "
          "instructions per call (raise it with --sandbox-instructions N)",
          "--sandbox-instructions 1000000");
  refused("loop_predicate.lua", 4, "a callback (sim:on_step, shape predicate or velocity function) exceeded",
          "--sandbox-instructions 1000000");
  const auto p = sandboxed("too_many_particles.lua");
  CHECK(p.status == 4);
  CHECK_THAT(p.err, Contains("too_many_particles.lua:4: sim:body: body 'cube': sandbox: the lattice would hold about "
                             "1.01e+09 particles, above the bound of 1e+07 (raise it with --sandbox-particles N)"));
  const auto r = sandboxed("memory_bomb.lua", "--sandbox-memory 64");
  CHECK(r.status == 4);
  CHECK_THAT(r.err, Contains("memory_bomb.lua: sandbox: the deck's Lua memory exceeded its bound of 64 MB (raise it with --sandbox-memory MB)"));
  const auto h = sandboxed("memory_handles.lua", "--sandbox-memory 16");
  CHECK(h.status == 4);
  CHECK_THAT(h.err, Contains("sandbox: the deck's Lua memory exceeded its bound of 16 MB"));
  // A bound flag alone switches the sandbox on.
  const auto b = test::run_sphlua("--sandbox-memory 64 " + dir + "os_execute.lua --dry-run");
  CHECK(b.status == 4);
}

TEST_CASE("a deck asks for the sandbox on its first line, and cannot leave it", "[sandbox]") {
  const auto r = test::run_sphlua(dir + "marker.lua --dry-run");
  CHECK(r.status == 4);
  CHECK_THAT(r.err, Contains("marker.lua:5: sandbox: os.execute is not allowed"));
  CHECK(sphlua::lua::deck_requests_sandbox("-- sphlua: sandbox\nprint(1)"));
  CHECK(sphlua::lua::deck_requests_sandbox("#!/usr/bin/env sphlua\n--sphlua:sandbox  \r\n"));
  CHECK_FALSE(sphlua::lua::deck_requests_sandbox("print(1)\n-- sphlua: sandbox\n"));
  CHECK_FALSE(sphlua::lua::deck_requests_sandbox("-- sphlua: sandbox off\n"));
  // Outside the sandbox a deck has all of Lua.
  const auto full = test::run_text("full.lua", "assert(debug.traceback and package.loadlib and os.getenv('HOME'))");
  CHECK(full.ok);
}

TEST_CASE("the shipped decks run unchanged in the sandbox", "[sandbox]") {
  for (const char* deck : {"decks/plate.lua", "decks/rings.lua", "decks/taylor2d.lua"}) {
    INFO(deck);
    const auto r = test::run_sphlua(std::string("--sandbox ") + deck + " --dry-run");
    CHECK(r.status == 0);
    CHECK(r.err.empty());
  }
  // The rods for real, at low resolution: the same metrics to the last bit.
  const fs::path in = test::scratch_dir("rods-sandbox"), out = test::scratch_dir("rods-plain");
  const auto a = test::run_sphlua("--sandbox decks/rods.lua n=50 --out '" + in.string() + "'");
  const auto b = test::run_sphlua("decks/rods.lua n=50 --out '" + out.string() + "'");
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const auto sa = nlohmann::json::parse(test::read_file(in / "summary.json"));
  const auto sb = nlohmann::json::parse(test::read_file(out / "summary.json"));
  CHECK(sa["sandbox"] == true);
  CHECK(sb["sandbox"] == false);
  CHECK(sa["metrics"] == sb["metrics"]);
  CHECK(sa["steps"] == sb["steps"]);
}
