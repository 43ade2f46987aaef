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

// The "store" policy (neighbors/pair_store.hpp: W, grad W and the pair
// forces kept per pair slot between the leapfrog's pair passes; the default
// in 2-D) against "recompute": the same run, bitwise. Once with a checkpoint
// every step (the Verlet list rebuilt every step, equal checkpoint files) and
// once without (candidates reused over several steps), on the busy scene and
// on a variant with wall friction (its normal force is the momentum pass's
// pair force) and one continuum.
TEST_CASE("checkpoint: storing pair values between pair passes gives bitwise the run that recomputes them", "[checkpoint]") {
  const long steps = 40;
  const std::vector<std::string> fields = {"x", "y", "vx", "vy", "ax", "ay", "rho", "p", "e", "s_xx", "s_xy", "s_yy",
                                           "eps_p", "alpha_av", "de_av", "drho"};
  for (const bool friction : {false, true}) {
    for (const bool checkpoints : {true, false}) {
      INFO("friction " << friction << ", checkpoints " << checkpoints);
      TempDir a, b;
      auto scene = [&](const fs::path& dir, PairStorage ps) {
        SceneSpec s = busy_scene(dir.string());
        s.pair_storage = ps;
        if (friction) {
          s.planes[0].friction = 0.3;
          s.contact = ContactMode::Continuum;
        }
        return s;
      };
      auto stored = Simulation::create(scene(a.path, PairStorage::Store));
      auto recomputed = Simulation::create(scene(b.path, PairStorage::Recompute));
      CHECK_THAT(stored->describe(), Catch::Contains("kept per pair by the momentum pass"));
      CHECK_THAT(recomputed->describe(), Catch::Contains("recomputed on the old pairs"));
      // with "store" the neighbour pass's pair filter evaluates W and grad W (pair_list.hpp)
      CHECK_THAT(stored->describe(), Catch::Contains("symmetric pair list, W and grad W kept per pair"));
      CHECK_THAT(recomputed->describe(), !Catch::Contains("W and grad W kept per pair"));
      if (checkpoints) {
        stored->set_checkpoints(every_step());
        recomputed->set_checkpoints(every_step());
      }
      stored->advance(steps);
      recomputed->advance(steps);
      for (const auto& f : fields) {
        INFO(f);
        CHECK(stored->state().values(f, {}) == recomputed->state().values(f, {}));
      }
      if (checkpoints) CHECK(slurp(ckpt(a.path, steps)) == slurp(ckpt(b.path, steps)));
    }
  }
}
