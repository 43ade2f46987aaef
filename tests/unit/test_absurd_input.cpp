// Scenes no physical run has, refused or stopped with a diagnosis that
// names what is wrong: a time step that would take forever (the projected
// cost), speeds whose square overflows, bodies on top of each other; and
// the run's own record: one final snapshot, counters of a restarted run,
// a stop requested between steps.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <hdf5.h>

#include "api/simulation.hpp"
#include "diagnostics/guards.hpp"
#include "geometry/coincident.hpp"
#include "geometry/shape.hpp"
#include "io/checkpoint.hpp"
#include "test_support.hpp"

using namespace sphlua;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using TempDir = sphlua::test::TempDir;

namespace {

MaterialSpec linear(const std::string& name, double K) {
  MaterialSpec m;
  m.name = name;
  m.rho0 = 2700;
  m.eos = EosSpec::of("linear", {{"K", K}});
  return m;
}

// A 1-D aluminium bar of 40 particles.
SceneSpec bar(double K = 70e9, double v = 10, double t_end = 1e-5) {
  SceneSpec s;
  s.dim = 1;
  s.t_end = t_end;
  s.materials.push_back(linear("al", K));
  BodySpec b;
  b.name = "bar";
  b.dx = 0.01 / 40;
  b.x = lattice_fill(*make_segment(0, 0.01), 1, b.dx);
  b.v.assign(b.x.size(), Vec3{v, 0, 0});
  s.bodies.push_back(std::move(b));
  return s;
}

std::string run_error(SceneSpec s) {
  try {
    Simulation::create(std::move(s))->run();
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

std::string scene_error(SceneSpec s) {
  try {
    Simulation::create(std::move(s));
  } catch (const SceneError& e) {
    return e.option + ": " + e.what();
  }
  return "";
}

BodySpec block(const std::string& name, const Vec3& lo, const Vec3& hi, double dx, int dim = 2) {
  BodySpec b;
  b.name = name;
  b.dx = dx;
  b.x = dim == 2 ? lattice_fill(*make_rectangle(lo, hi), 2, dx) : lattice_fill(*make_box(lo, hi), 3, dx);
  b.v.assign(b.x.size(), Vec3{0, 0, 0});
  return b;
}

}  // namespace

TEST_CASE("absurd: a time step that would need more than max_projected_steps names the material", "[absurd]") {
  // K = 1e30: c = 1.9e13 m/s, dt = 3.9e-18 s, 2.6e12 steps to t_end = 1e-5 s.
  const std::string e = run_error(bar(1e30));
  CHECK_THAT(e, Contains("projected cost at step 0"));
  CHECK_THAT(e, Contains("above max_projected_steps = 1e+08"));
  CHECK_THAT(e, Contains("the sound speed c = 1.92e+13 m/s of particle"));
  CHECK_THAT(e, Contains("of body 'bar' (material 'al'"));
  CHECK_THAT(e, Contains("check the EOS parameters of material 'al'"));
  CHECK_THAT(e, Contains("sph.simulation{ max_projected_steps = N }"));
  // The same scene with the limit raised past its cost runs (a few steps).
  SceneSpec raised = bar(1e30);
  raised.guards.max_projected_steps = 1e13;
  raised.max_steps = 3;
  CHECK(run_error(raised).empty());
  // An ordinary bar (a few hundred steps) is far below the limit.
  CHECK(run_error(bar()).empty());
}

TEST_CASE("absurd: a speed that sets an absurd time step is named as the speed of its body", "[absurd]") {
  // |v| = 1e100: finite, squares to 1e200; dt = 1e-104 s.
  const std::string e = run_error(bar(70e9, 1e100));
  CHECK_THAT(e, Contains("projected cost at step 0"));
  CHECK_THAT(e, Contains("the speed |v| = 1e+100 m/s"));
  CHECK_THAT(e, Contains("check the velocity of body 'bar'"));
}

TEST_CASE("absurd: an initial speed whose square overflows is refused, naming the body", "[absurd]") {
  const std::string e = scene_error(bar(70e9, 1e300));
  CHECK_THAT(e, Contains("velocity: body 'bar': the initial velocity of particle 0, (1e+300, 0, 0) m/s, is not physical"));
}

TEST_CASE("absurd: a time step that is zero names the particle whose speed overflowed", "[absurd]") {
  // The guards on their own, on a state the scene check would refuse.
  SceneSpec s = bar();
  Particles<1> P;
  FieldSet f;
  P.allocate(3, f);
  for (std::size_t i = 0; i < 3; ++i) {
    P.x[i][0] = 0.001 * double(i);
    P.rho[i] = 2700;
    P.h[i] = 3e-4;
    P.c[i] = 5000;
    P.m[i] = 1;
  }
  P.v[1][0] = 1e300;  // finite; its square, and so |v|, is not
  const double dt = next_time_step(s, P);
  CHECK(dt == 0);
  Guards<1> g;
  g.set(s, P, 1e-8);
  try {
    g.check(s, P, 7, 1e-6, dt, [](std::size_t i) { return "particle " + std::to_string(i) + " of body 'bar'"; });
    FAIL("the guard did not fire");
  } catch (const RunError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Contains("at step 7"));
    CHECK_THAT(m, Contains("the time step is not a positive number (dt = 0)"));
    CHECK_THAT(m, Contains("the speed |v| = inf m/s (not a finite number: v = (1e+300)"));
    CHECK_THAT(m, Contains("of particle 1 of body 'bar'"));
    CHECK_THAT(m, !Contains("no sound speed, velocity or acceleration limits it"));
  }
}

TEST_CASE("absurd: coincident particles of two bodies are refused, naming both", "[absurd]") {
  SceneSpec s;
  s.dim = 2;
  s.max_steps = 1;
  s.materials.push_back(linear("al", 70e9));
  const double dx = 1e-3;
  s.bodies.push_back(block("plate", {0, 0, 0}, {20e-3, 10e-3, 0}, dx));
  // The same lattice (lower corners a whole number of spacings apart), overlapping by 3 x 4 sites.
  s.bodies.push_back(block("punch", {17e-3, 6e-3, 0}, {27e-3, 16e-3, 0}, dx));
  const std::string e = scene_error(s);
  CHECK_THAT(e, Contains("shape: body 'punch': 12 particle(s) coincide with particles of body 'plate'"));
  CHECK_THAT(e, Contains("closer than 1 % of the smaller spacing (the first: particle 0 at x = (0.0175, 0.0065))"));
  // Touching, not overlapping: accepted (sites a whole spacing apart across the face).
  s.bodies[1] = block("punch", {5e-3, 10e-3, 0}, {15e-3, 20e-3, 0}, dx);
  CHECK(scene_error(s).empty());
  // Overlapping bodies on lattices offset by half a spacing do not coincide
  // (that overlap is not what this check is for).
  s.bodies[1] = block("punch", {17.5e-3, 6.5e-3, 0}, {27.5e-3, 16.5e-3, 0}, dx);
  CHECK(!find_coincident(s.bodies, 2).has_value());
}

TEST_CASE("absurd: the final snapshot is not written twice", "[absurd]") {
  TempDir dir;
  SceneSpec s = bar();
  s.t_end = 2e-6;
  s.output.dir = dir.path.string();
  s.output.name = "bar";
  s.output.snapshot_every = 1e-6;  // the last step lands on a snapshot time
  Simulation::create(s)->run();
  std::size_t files = 0;
  for (const auto& f : fs::directory_iterator(dir.path / "bar_snapshots")) files += f.path().extension() == ".h5";
  CHECK(files == 3);  // t = 0, 1e-6, 2e-6
  const std::string xdmf = sphlua::test::slurp(dir.path / "bar.xdmf");
  std::size_t times = 0;
  for (std::size_t at = xdmf.find("<Time Value="); at != std::string::npos; at = xdmf.find("<Time Value=", at + 1)) ++times;
  CHECK(times == 3);
}

TEST_CASE("absurd: a stop flag ends the run after its step, with a checkpoint that restarts bitwise", "[absurd][checkpoint]") {
  TempDir a, b;
  auto scene = [](const fs::path& dir) {
    SceneSpec s = sphlua::test::colliding_blocks();
    s.output.dir = dir.string();
    s.output.name = "busy";
    s.max_steps = 40;
    return s;
  };
  CheckpointPolicy p;
  p.every = 1;  // never by time: only the interrupt writes one
  p.keep = 10;
  p.id = {"deckhash", ""};
  std::atomic<int> flag{0};
  int steps_seen = 0;
  auto run = Simulation::create(scene(a.path));
  run->set_checkpoints(p);
  run->set_interrupt(&flag);
  run->add_hook(1, [&](StepView& v) {
    if (v.step() == 12) flag = 2;  // "SIGINT" during step 12
    steps_seen = static_cast<int>(v.step());
  });
  const RunStats stats = run->run();
  CHECK(stats.stop_reason == "interrupted");
  CHECK(stats.steps == 13);  // the step of the flag, and one more: the checkpoint's
  CHECK(steps_seen == 13);
  REQUIRE(run->last_checkpoint() == (a.path / "checkpoints" / "busy_000000013.ckpt").string());

  // Continued from it, the run ends where the interrupted run, let go on,
  // ends: bitwise (both rebuilt the neighbour list at the checkpoint's step).
  sphlua::test::copy_snapshots(a.path, b.path, "busy");
  auto resumed = Simulation::create(scene(b.path));
  resumed->restore(run->last_checkpoint(), p.id);
  run->advance(27);  // the interrupted run, let go on (its output is closed: no run() again)
  REQUIRE(run->state().step() == 40);
  const RunStats rest = resumed->run();
  CHECK(rest.steps == 40);
  CHECK(rest.first_step == 13);
  CHECK(rest.steps_run == 27);
  CHECK(rest.neighbour_rebuilds <= rest.cumulative_neighbour_rebuilds);
  CHECK(rest.cumulative_neighbour_rebuilds >= stats.neighbour_rebuilds);
  CHECK(rest.cumulative_wall_time_s >= rest.wall_time_s);
  CHECK(resumed->state().values("x") == run->state().values("x"));
  CHECK(resumed->state().values("e") == run->state().values("e"));
}

TEST_CASE("absurd: the index and snapshot files carry no object time stamps", "[absurd][io]") {
  TempDir dir;
  SceneSpec s = bar();
  s.max_steps = 5;
  s.t_end = 0;
  s.output.dir = dir.path.string();
  s.output.name = "bar";
  auto sim = Simulation::create(s);
  sim->add_hook(1, [](StepView& v) { v.record("ke", v.kinetic_energy()); });
  sim->run();
  auto stamps = [](const fs::path& file) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(f >= 0);
    long stamped = 0, objects = 0;
    struct Count { long* stamped; long* objects; } c{&stamped, &objects};
    H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE,
             [](hid_t, const char*, const H5O_info_t* info, void* data) -> herr_t {
               auto* k = static_cast<Count*>(data);
               ++*k->objects;
               if (info->ctime || info->mtime || info->atime || info->btime) ++*k->stamped;
               return 0;
             },
             &c);
    H5Fclose(f);
    return std::pair<long, long>{stamped, objects};
  };
  const auto index = stamps(dir.path / "bar.h5");
  CHECK(index.second >= 5);  // /, /snapshots, /series, /series/ke, its t and value
  CHECK(index.first == 0);
  const auto snap = stamps(dir.path / "bar_snapshots" / "000000.h5");
  CHECK(snap.second >= 5);
  CHECK(snap.first == 0);
}

TEST_CASE("absurd: a restart checks that the snapshots it continues are there", "[absurd][checkpoint]") {
  TempDir a, b;
  SceneSpec s = bar();
  s.t_end = 4e-6;
  s.output.dir = a.path.string();
  s.output.name = "bar";
  s.output.snapshot_every = 1e-6;
  CheckpointPolicy p;
  p.every = 2e-6;
  p.id = {"deck", ""};
  {
    auto run = Simulation::create(s);
    run->set_checkpoints(p);
    run->run();
  }
  fs::path file;
  for (const auto& f : fs::directory_iterator(a.path / "checkpoints")) file = f.path();  // keep = 2: the newest two
  REQUIRE(!file.empty());
  auto restore_into = [&](const fs::path& dir) -> std::string {
    SceneSpec r = s;
    r.output.dir = dir.string();
    auto sim = Simulation::create(r);
    try {
      sim->restore(file.string(), p.id);
    } catch (const CheckpointError& e) {
      CHECK(e.kind == CheckpointError::Kind::Output);
      return e.what();
    }
    return "";
  };
  // Another, empty directory: every snapshot it lists is missing.
  CHECK_THAT(restore_into(b.path), Contains("snapshots it lists are missing (the first: " + (b.path / "bar_snapshots" / "000000.h5").string()));
  // A snapshot replaced by another run's (another time).
  sphlua::test::copy_snapshots(a.path, b.path, "bar");
  CHECK(restore_into(b.path).empty());
  fs::copy_file(b.path / "bar_snapshots" / "000002.h5", b.path / "bar_snapshots" / "000001.h5",
                fs::copy_options::overwrite_existing);
  CHECK_THAT(restore_into(b.path), Contains("another run wrote it"));
  // Its own directory: accepted.
  CHECK(restore_into(a.path).empty());
}

// Not run by ctest (hidden): what the coincidence check costs on a scene of
// 1e6 particles, against the lattice fill of the same scene. Run with
//   build/unit_tests "[.cost]" -s
TEST_CASE("absurd: cost of the coincidence check on 1e6 particles", "[.cost]") {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const double dx = 1e-4;
  // An impact: a 1000 x 900 plate and a disc of 5e4 particles resting on it
  // (the boxes overlap in a thin slab).
  auto t0 = Clock::now();
  std::vector<BodySpec> impact{block("plate", {0, 0, 0}, {0.1, 0.09, 0}, dx)};
  BodySpec disc;
  disc.name = "disc";
  disc.dx = dx;
  disc.x = lattice_fill(*make_disc({0.05, 0.09 + 0.0126, 0}, 0.0126), 2, dx);
  impact.push_back(std::move(disc));
  const double fill = seconds(t0);
  t0 = Clock::now();
  const bool found = find_coincident(impact, 2).has_value();
  const double check = seconds(t0);
  // The worst case: a ring around a disc, 5e5 particles each, their boxes the same.
  std::vector<BodySpec> nested(2);
  nested[0].name = "core";
  nested[0].dx = dx;
  nested[0].x = lattice_fill(*make_disc({0, 0, 0}, 0.0399), 2, dx);
  nested[1].name = "ring";
  nested[1].dx = dx;
  nested[1].x = lattice_fill(*make_ring({0, 0, 0}, 0.04, 0.0564), 2, dx);
  t0 = Clock::now();
  const bool found_nested = find_coincident(nested, 2).has_value();
  const double check_nested = seconds(t0);
  WARN("impact: " << impact[0].x.size() + impact[1].x.size() << " particles, fill " << fill << " s, check " << check
                  << " s; nested: " << nested[0].x.size() + nested[1].x.size() << " particles, check " << check_nested << " s");
  CHECK(!found);
  CHECK(!found_nested);
}
