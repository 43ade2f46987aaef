// An in-process parameter sweep: the rods deck (decks/rods.lua) at 20 values
// of the artificial viscosity's alpha, reading each run's ke_recovery (the
// kinetic energy that comes back after the elastic impact) from the result,
// without files and without parsing output. AV dissipates: the more alpha, the
// less comes back.
//
//   rods_sweep [DECK] [name=value ...] [--out DIR]   (default DECK: decks/rods.lua)
//
// --out DIR: each run writes the files the sphlua executable would (to
// DIR/run_<k>); without it nothing is written.
#include <sphlua/deck.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string path = "decks/rods.lua";
  std::string out;
  std::vector<std::string> fixed;  // name=value for every run (e.g. n=50 for a quick look)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a.find('=') == std::string::npos) path = a;
    else fixed.push_back(a);
  }
  sphlua::Deck base(path);
  base.arguments(fixed);

  const int runs = 20;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  std::printf("%8s  %12s  %6s\n", "alpha", "ke_recovery", "steps");
  double previous = 2.0, engine = 0.0;
  int failures = 0;
  for (int k = 0; k < runs; ++k) {
    const double alpha = 0.1 * (k + 1);
    sphlua::Deck deck = base;  // a Deck is a recipe: copy it, change one parameter
    deck.set("alpha", alpha);
    if (!out.empty()) deck.output(out + "/run_" + std::to_string(k));
    try {
      const sphlua::DeckResult r = deck.run();
      const double recovery = r.metric("ke_recovery");
      std::printf("%8.2f  %12.6f  %6ld\n", alpha, recovery, r.stats->steps);
      engine += r.stats->wall_time_s;
      // Physics, not just plumbing: a fraction of the energy, falling with alpha.
      if (!(recovery > 0 && recovery <= 1.0 && recovery < previous)) ++failures;
      previous = recovery;
    } catch (const sphlua::DeckError& e) {  // the same message the sphlua executable prints
      std::fprintf(stderr, "%s\n", e.what());
      return e.exit_code();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf("%d runs in process: wall %.3f s, cpu %.3f s, of which the engine's runs %.3f s\n", runs, wall, cpu,
              engine);
  if (failures) std::fprintf(stderr, "rods_sweep: %d runs out of the expected trend\n", failures);
  return failures ? 1 : 0;
}
