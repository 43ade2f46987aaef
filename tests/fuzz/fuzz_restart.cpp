// libFuzzer target for the restart reader: arbitrary bytes handed to
// Simulation::restore() of a small scene with every kind of state (two bodies
// in contact, strength, AV with the switch, XSPH, a mirror plane). A refusal
// (CheckpointError) is the expected outcome; a crash, a hang, an ASan/UBSan
// report is a bug. An accepted checkpoint is run for two steps, which must
// end normally or with RunError / a runtime_error, never in a crash.
//
// Input: byte 0 selects the mode, the rest is the file.
//   bit 0: with an output directory (the snapshot index is restored too)
//   bit 1: fix up the header's size and checksum first, so that mutations
//          reach the record parser instead of dying at the checksum
//
// Build and run (docs/testing.md, "Fuzzing the restart reader"):
//   cmake -S . -B build-fuzz -DSPHLUA_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
//   cmake --build build-fuzz -j2 --target fuzz_restart
//   SPHLUA_FUZZ_SEEDS=/tmp/seeds ./build-fuzz/fuzz_restart -runs=1   # writes real checkpoints as seeds
//   ./build-fuzz/fuzz_restart -max_total_time=300 tests/fuzz/restart_corpus /tmp/seeds
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "io/checkpoint.hpp"

using namespace sphlua;
namespace fs = std::filesystem;

namespace {

const fs::path& work() {
  static const fs::path p = fs::temp_directory_path() / ("sphlua_fuzz_restart_" + std::to_string(::getpid()));
  return p;
}

SceneSpec scene(bool output) {
  SceneSpec s;
  s.dim = 2;
  s.max_steps = 1000;
  s.viscosity.av_switch = AvSwitch::MorrisMonaghan;
  s.xsph.enabled = true;
  MaterialSpec m;
  m.name = "steel";
  m.rho0 = 7850;
  m.eos.params.numbers["K"] = 160e9;
  m.strength = StrengthSpec::of("von-mises", {{"mu", 80e9}, {"yield", 0.3e9}});
  s.materials.push_back(m);
  for (int k = 0; k < 2; ++k) {
    BodySpec b;
    b.name = k ? "upper" : "lower";
    b.dx = 1e-3;
    const double y0 = k ? 4.5e-3 : 0.5e-3;
    b.x = lattice_fill(*make_rectangle({-2e-3, y0, 0}, {2e-3, y0 + 3e-3, 0}), 2, b.dx);
    b.v.assign(b.x.size(), {0, k ? -200.0 : 0.0, 0});
    s.bodies.push_back(b);
  }
  s.planes.push_back({"floor", {0, 0, 0}, {0, 1, 0}, PlaneKind::FreeSlip});
  if (output) {
    s.output.dir = (work() / "out").string();
    s.output.name = "fuzz";
  }
  return s;
}

const CheckpointIdentity kId{"fuzzdeck", "v0=200\n"};

void write_seeds(const char* dir) {
  fs::create_directories(dir);
  for (int mode = 0; mode < 2; ++mode) {
    SceneSpec s = scene(true);
    s.output.dir = (work() / "seeds").string();
    auto sim = Simulation::create(s);
    CheckpointPolicy p;
    p.every = 1e-9;  // every step
    p.keep = 100;
    p.id = kId;
    p.user_state = [] { return std::string("deck values"); };
    sim->set_checkpoints(p);
    sim->advance(mode ? 12 : 2);
    std::ifstream in(sim->last_checkpoint(), std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char m : {'\x00', '\x01', '\x03'}) {
      std::ofstream(fs::path(dir) / ("seed_" + std::to_string(mode) + "_" + std::to_string(int(m))), std::ios::binary)
          << m << file;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fs::create_directories(work());
  if (const char* dir = std::getenv("SPHLUA_FUZZ_SEEDS")) write_seeds(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool output = data[0] & 1, fix = data[0] & 2;
  std::string file(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (fix && file.size() >= 28) {
    const std::uint64_t payload = file.size() - 28;
    const std::uint64_t sum = fnv1a64(file.data() + 28, payload);
    std::memcpy(file.data() + 12, &payload, 8);
    std::memcpy(file.data() + 20, &sum, 8);
  }
  const fs::path path = work() / "input.ckpt";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << file;
  auto sim = Simulation::create(scene(output));
  try {
    sim->restore(path.string(), kId);
  } catch (const CheckpointError&) {
    return 0;
  } catch (const OutputError&) {
    return 0;
  }
  try {
    sim->advance(2);
  } catch (const RunError&) {
  } catch (const std::runtime_error&) {  // e.g. the neighbour search refusing a runaway particle
  }
  return 0;
}
