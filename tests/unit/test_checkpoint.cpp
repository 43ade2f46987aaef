// Checkpoint and restart: a run restored from a checkpoint after k steps
// continues bitwise as the uninterrupted run. The comparison is between the
// checkpoint files both runs write at the same later step: a checkpoint holds
// every allocated field (owned and ghost), the pair list and per-pair state,
// contact states, schedules and series, so equal files mean equal states.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "api/simulation.hpp"
#include "io/checkpoint.hpp"
#include "test_support.hpp"

using namespace sphlua;
namespace fs = std::filesystem;
using sphlua::test::slurp;
using TempDir = sphlua::test::TempDir;

namespace {


// The shared scene of every effect with state (test_support.hpp), writing to dir.
SceneSpec busy_scene(const std::string& dir) {
  SceneSpec s = sphlua::test::colliding_blocks();
  s.output.dir = dir;
  s.output.name = "busy";
  return s;
}

CheckpointPolicy every_step(const std::string& params = "v0=300\n") {
  CheckpointPolicy p;
  p.every = 2e-8;  // every step
  p.keep = 1000;
  p.id = {"deckhash", params};
  return p;
}

fs::path ckpt(const fs::path& dir, long step) {
  char b[64];
  std::snprintf(b, sizeof b, "busy_%09ld.ckpt", step);
  return dir / "checkpoints" / b;
}

}  // namespace

TEST_CASE("checkpoint: a restored run continues bitwise as the uninterrupted one", "[checkpoint]") {
  TempDir a, b;
  const long k = 60, m = 100;  // the blocks are in contact from step ~10
  {
    auto run = Simulation::create(busy_scene(a.path.string()));
    run->set_checkpoints(every_step());
    run->advance(m);
  }
  REQUIRE(fs::exists(ckpt(a.path, k)));
  REQUIRE(fs::exists(ckpt(a.path, m)));
  CHECK(slurp(ckpt(a.path, k)) != slurp(ckpt(a.path, m)));  // the state does change

  sphlua::test::copy_snapshots(a.path, b.path, "busy");  // the output the checkpoint continues
  auto resumed = Simulation::create(busy_scene(b.path.string()));
  resumed->set_checkpoints(every_step());
  resumed->restore(ckpt(a.path, k).string(), {"deckhash", "v0=300\n"});
  CHECK(resumed->state().step() == k);
  // the contact has cut pairs at the restart (rejoining depends on them), and
  // the restored run has them
  CHECK(!resumed->state().cut_contact_pairs().empty());
  resumed->advance(m - k);
  REQUIRE(fs::exists(ckpt(b.path, m)));
  CHECK(slurp(ckpt(b.path, m)) == slurp(ckpt(a.path, m)));
  CHECK(!fs::exists(ckpt(b.path, k)));  // it did not start over
}

TEST_CASE("checkpoint: keep prunes old files, user bytes round-trip", "[checkpoint]") {
  TempDir a;
  auto run = Simulation::create(busy_scene(a.path.string()));
  CheckpointPolicy p = every_step();
  p.keep = 2;
  p.user_state = [&] { return std::string("deck\0state", 10); };
  run->set_checkpoints(p);
  run->advance(5);
  CHECK(fs::exists(ckpt(a.path, 4)));
  CHECK(fs::exists(ckpt(a.path, 5)));
  CHECK(!fs::exists(ckpt(a.path, 3)));
  CHECK(run->last_checkpoint() == ckpt(a.path, 5).string());
  auto again = Simulation::create(busy_scene(a.path.string()));
  CHECK(again->restore(ckpt(a.path, 5).string(), p.id) == std::string("deck\0state", 10));
}

TEST_CASE("checkpoint: another deck, other parameters, another scene or a damaged file are refused", "[checkpoint]") {
  TempDir a;
  {
    auto run = Simulation::create(busy_scene(a.path.string()));
    run->set_checkpoints(every_step());
    run->advance(3);
  }
  const std::string file = ckpt(a.path, 3).string();
  auto refused = [&](const CheckpointIdentity& id, SceneSpec scene, CheckpointError::Kind kind, const char* words) {
    auto sim = Simulation::create(std::move(scene));
    try {
      sim->restore(file, id);
      FAIL("restore accepted a checkpoint it must refuse");
    } catch (const CheckpointError& e) {
      CHECK(e.kind == kind);
      CHECK_THAT(e.what(), Catch::Contains(words));
    }
  };
  using K = CheckpointError::Kind;
  const SceneSpec same = busy_scene(a.path.string());
  refused({"otherdeck", "v0=300\n"}, same, K::Mismatch, "another deck");
  refused({"deckhash", "v0=200\n"}, same, K::Mismatch, "v0 = 300 (here 200)");
  SceneSpec smaller = same;
  smaller.bodies[1].x.resize(10);
  smaller.bodies[1].v.resize(10);
  refused({"deckhash", "v0=300\n"}, smaller, K::Mismatch, "particles");

  const std::string good = slurp(file);
  auto damaged = [&](const std::string& bytes, const char* words) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    refused({"deckhash", "v0=300\n"}, same, K::Corrupt, words);
  };
  damaged(good.substr(0, good.size() / 2), "truncated");
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  damaged(flipped, "checksum");
  damaged("", "not a sphlua checkpoint");
  damaged("#!/bin/sh\necho not a checkpoint\n", "not a sphlua checkpoint");
}
