// sph.simulation{...} -> simulation handle, and its methods: body (bodies.cpp),
// on_step (hooks.cpp), run, series, state, report.
#include <cctype>
#include <filesystem>
#include <type_traits>

#include <fmt/format.h>

#include "api/run_stats_fields.hpp"
#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "interrupt.hpp"
#include "model_params.hpp"
#include "models/registry.hpp"
#include "options.hpp"
#include "suggest.hpp"
#include "summary.hpp"

namespace sphlua::lua {

namespace {

SimState& self(lua_State* L, const char* method) {
  const auto& h = check_handle<SimulationHandle>(
      L, 1, simulation_type, "self", (std::string("a simulation (write sim:") + method + "(...), with a colon)").c_str());
  return DeckContext::get(L).sim(h.id);
}

// The name doubles as the output file stem, so keep it to safe characters.
bool is_file_stem(const std::string& s) {
  if (s.empty() || s[0] == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

// `key = false | true | { settings }`: a boolean switches an optional effect
// off or on with its defaults, a table switches it on with settings.
template <class ReadSettings>
void read_switch(OptionReader& opt, const char* key, bool& enabled, const char* example, ReadSettings read) {
  switch (opt.type(key)) {
    case LUA_TNIL: return;
    case LUA_TBOOLEAN: enabled = *opt.boolean(key); return;
    case LUA_TTABLE: {
      OptionReader t = opt.table(key);
      enabled = true;
      read(t);
      t.finish();
      return;
    }
    default: {
      opt.push(key);
      const std::string got = type_name(opt.state(), -1);
      opt.fail(key, std::string("must be false, true or a table ") + example + ", got " + got);
    }
  }
}

void read_effects(OptionReader& opt, SceneSpec& sc) {
  read_switch(opt, "viscosity", sc.viscosity.enabled, "{ alpha = 1, beta = 1, eta = 0.1 }", [&](OptionReader& t) {
    sc.viscosity.alpha = t.number("alpha", sc.viscosity.alpha, Range::non_negative());
    sc.viscosity.beta = t.number("beta", sc.viscosity.beta, Range::non_negative());
    sc.viscosity.eta = t.number("eta", sc.viscosity.eta, Range::positive());
    sc.viscosity.av_switch = t.choice("switch", kAvSwitchWords)
                                 .value_or(AvSwitch::None);
    sc.viscosity.alpha_min = t.number("alpha_min", sc.viscosity.alpha_min, Range::non_negative());
    sc.viscosity.decay = t.number("decay", sc.viscosity.decay, Range::positive());
    sc.viscosity.shock_xi = t.number("shock_xi", sc.viscosity.shock_xi, Range::positive());
  });
  read_switch(opt, "artificial_stress", sc.artificial_stress.enabled, "{ eps = 0.3, n = 4 }", [&](OptionReader& t) {
    sc.artificial_stress.eps = t.number("eps", sc.artificial_stress.eps, Range::non_negative());
    sc.artificial_stress.n = t.number("n", sc.artificial_stress.n, Range::positive());
  });
  read_switch(opt, "xsph", sc.xsph.enabled, "{ eps = 0.5 }", [&](OptionReader& t) {
    sc.xsph.eps = t.number("eps", sc.xsph.eps, Range{0.0, 1.0, false, false});
  });
}

void read_correction(OptionReader& opt, CorrectionSpec& c) {
  switch (opt.type("correction")) {
    case LUA_TNIL: return;
    case LUA_TSTRING: c.kind = *opt.choice("correction", kCorrectionWords); return;
    case LUA_TTABLE: {
      OptionReader t = opt.table("correction");
      const auto kind = t.choice("kind", kCorrectionWords);
      if (!kind) throw OptionError("missing required " + t.name("kind") + " ('off' or 'shaw-reid')");
      c.kind = *kind;
      if (c.kind == CorrectionKind::ShawReid) {
        c.lambda = t.number("lambda", c.lambda, Range::positive());
        c.form = t.choice("form", kCorrectionFormWords)
                     .value_or(c.form);
        c.limiter = t.choice("limiter", kCorrectionLimiterWords)
                        .value_or(c.limiter);
        c.shock_xi = t.number("shock_xi", c.shock_xi, Range::positive());
      }
      t.finish();
      return;
    }
    default:
      opt.fail("correction", "must be 'off', 'shaw-reid' or a table { kind = 'shaw-reid', lambda = 1, form = 'paper', "
                             "limiter = 'shock' }");
  }
}

void read_output(OptionReader& opt, OutputSpec& out) {
  if (!opt.has("output")) return;
  OptionReader t = opt.table("output");
  out.snapshot_every = t.number("every", out.snapshot_every, Range::non_negative());
  if (auto fields = t.strings("fields")) out.fields = *fields;
  out.progress = t.boolean("progress").value_or(out.progress);
  t.finish();
}

// domain = { min = {..}, max = {..} }, max_speed = v: stability guards.
void read_guards(OptionReader& opt, SceneSpec& sc) {
  if (opt.has("domain")) {
    OptionReader t = opt.table("domain");
    const auto lo = t.vector("min", sc.dim), hi = t.vector("max", sc.dim);
    if (!lo || !hi) throw OptionError("option 'domain' needs both 'min' and 'max' corners, e.g. domain = { min = {-1, -1}, max = {1, 1} }");
    t.finish();
    for (int d = 0; d < sc.dim; ++d)
      if (!((*lo)[d] < (*hi)[d]))
        opt.fail("domain", "needs min < max in every component (component " + std::to_string(d + 1) + ": " +
                               number_text((*lo)[d]) + " >= " + number_text((*hi)[d]) + ")");
    sc.guards.domain_given = true;
    sc.guards.domain_min = *lo;
    sc.guards.domain_max = *hi;
  }
  sc.guards.max_speed = opt.number("max_speed", 0.0, Range::positive());
  sc.guards.dt_collapse = opt.number("dt_collapse", sc.guards.dt_collapse, Range{0.0, 1.0, true, true});
  sc.guards.max_projected_steps = opt.number("max_projected_steps", sc.guards.max_projected_steps, Range::positive());
}

int simulation(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  if (lua_gettop(L) != 1) throw OptionError("expects one table of options: sph.simulation{ dim = ..., ... }");
  OptionReader opt(L, 1);
  auto sim = std::make_unique<SimState>();
  SceneSpec& sc = sim->scene;

  const auto dim = opt.integer("dim");
  if (!dim) throw OptionError("missing required option 'dim' (1, 2 or 3)");
  if (*dim < 1 || *dim > 3) opt.fail("dim", "must be 1, 2 or 3, got " + std::to_string(*dim));
  sc.dim = static_cast<int>(*dim);

  // The name is the stem of the output files: two simulations of one name
  // would overwrite each other's. A given name must be new; the default,
  // the deck's file name, gets _2, _3, ... for the second, third, ...
  const auto taken = [&](const std::string& name) -> const SimState* {
    for (const auto& other : ctx.sims)
      if (other->name == name) return other.get();
    return nullptr;
  };
  const std::string stem = std::filesystem::path(ctx.config.path).stem().string();
  const auto given = opt.string("name");
  const std::string base = is_file_stem(stem) ? stem : "run";
  sim->name = given.value_or(base);
  for (int k = 2; !given && taken(sim->name); ++k) sim->name = base + "_" + std::to_string(k);
  if (!is_file_stem(sim->name))
    opt.fail("name", "'" + sim->name + "' names the output files: use letters, digits, '-', '_' and '.'");
  if (const SimState* other = taken(sim->name))
    opt.fail("name", "'" + sim->name + "' is already the name of the simulation at " + site_name(other->site) +
                         ": the name is the stem of the output files, and two simulations of one name would "
                         "overwrite each other's output (give each its own 'name')");
  sc.kernel = opt.choice("kernel", kKernelWords)
                  .value_or(sc.kernel);
  sc.integrator = opt.choice("integrator", kIntegratorWords)
                      .value_or(sc.integrator);
  sc.hdx = opt.number("hdx", sc.hdx, Range::positive());
  sc.cfl = opt.number("cfl", sc.cfl, Range::fraction());
  sc.dt = opt.number("dt", 0.0, Range::positive());
  sc.t_end = opt.number("t_end", 0.0, Range::positive());
  sc.max_steps = static_cast<long>(opt.integer("max_steps", Range::at_least(1)).value_or(0));
  if (sc.t_end == 0 && sc.max_steps == 0)
    throw OptionError("needs 't_end' (the simulated time to reach) or 'max_steps'");
  sc.gravity = opt.vector("gravity", sc.dim).value_or(sc.gravity);
  read_effects(opt, sc);
  read_correction(opt, sc.correction);
  sc.contact = opt.choice("contact", kContactWords)
                   .value_or(sc.contact);
  // The volume form suits neighbours of very different masses (docs/formulation.md 3).
  sc.volume_continuity = opt.choice<bool>("continuity", {{"mass", false}, {"volume", true}}).value_or(false);
  // The smoothing length: hdx x the body's spacing throughout, or following
  // the density (docs/smoothing.md).
  sc.smoothing = opt.choice("smoothing", kSmoothingWords)
                     .value_or(sc.smoothing);
  // Randles-Libersky correction of the velocity gradient (needs strength; the engine checks).
  sc.gradient_correction = opt.boolean("gradient_correction").value_or(false);
  if (opt.has("planar")) {
    sc.planar = *opt.choice<Planar>("planar", {{"plane-strain", Planar::Strain}, {"plane-stress", Planar::Stress}});
    if (sc.dim != 2) opt.fail("planar", "applies to dim = 2 only (this simulation has dim = " + std::to_string(sc.dim) + ")");
  }
  // Verlet skin (fraction of the support): longer candidate lists against
  // fewer rebuilds; 0 rebuilds every step. Up to 1: beyond it the candidate
  // lists grow 4x (2-D) to 8x (3-D) for nothing.
  sc.neighbour_skin = opt.number("neighbour_skin", sc.neighbour_skin, Range{0.0, 1.0, false, false});
  // particle reordering along a Morton curve: every N steps (0 = never)
  sc.reorder_every = static_cast<long>(opt.integer("reorder_every", Range::at_least(0)).value_or(sc.reorder_every));
  read_output(opt, sc.output);
  read_guards(opt, sc);
  // the optional passes a host or the engine registered, by name (models/registry.hpp)
  for (const PassModel& m : pass_models()) {
    if (!opt.has(m.name)) continue;
    OptionReader t = opt.table(m.name);
    sc.passes.push_back({m.name, read_params(t, m.params, std::string("pass '") + m.name + "'")});
    t.finish();
    for (const auto& w : implausible_params(m.params, sc.passes.back().params))
      ctx.warn(L, std::string("sph.simulation: ") + m.name + ": " + w);
  }
  opt.finish();

  sim->id = static_cast<int>(ctx.sims.size());
  sim->site = where(L);
  // Every option given here maps to this call, for SceneErrors from the engine.
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    lua_pop(L, 1);
    sim->option_sites[lua_tostring(L, -1)] = sim->site;  // finish() ensured string keys
  }
  ctx.sims.push_back(std::move(sim));
  new_handle<SimulationHandle>(L, simulation_type, static_cast<int>(ctx.sims.size() - 1));
  return 1;
}

// The call site that set the option a SceneError names. The engine names
// material and body options bare ("rho0", "dx") and says whose they are in the
// message ("material 'al': ..."), so that is tried first; otherwise the option
// path ("viscosity.alpha", "output.fields") and its ever shorter prefixes; else
// the sph.simulation call.
std::string site_for(const SimState& sim, std::string option, const std::string& message) {
  static const std::pair<const char*, const char*> owners[] = {
      {"material", "materials."}, {"body", "bodies."}, {"plane", "planes."}};
  for (const auto& [owner, list] : owners) {
    const std::string prefix = std::string(owner) + " '";
    if (message.rfind(prefix, 0) != 0) continue;
    const auto end = message.find('\'', prefix.size());
    if (end == std::string::npos) continue;
    const std::string key = list + message.substr(prefix.size(), end - prefix.size());
    if (auto it = sim.option_sites.find(key); it != sim.option_sites.end()) return it->second;
  }
  while (!option.empty()) {
    if (auto it = sim.option_sites.find(option); it != sim.option_sites.end()) return it->second;
    const auto cut = option.find_last_of(".[");
    if (cut == std::string::npos) break;
    option.resize(cut);
  }
  return sim.site;
}

// A SceneError names one body by its deck line (site_for); another body it
// names ("... of body 'plate'") gets its line too.
std::string with_body_sites(const SimState& sim, std::string message) {
  bool first = true;
  for (std::size_t b = 0; b < sim.scene.bodies.size() && b < sim.body_sites.size(); ++b) {
    const std::string quoted = "body '" + sim.scene.bodies[b].name + "'";
    const auto at = message.find(quoted);
    if (at == std::string::npos) continue;
    if (at == 0 && first) { first = false; continue; }  // the one the site names
    message.insert(at + quoted.size(), " (added at " + site_name(sim.body_sites[b]) + ")");
  }
  return message;
}

std::string interrupted_text() { return "interrupted by " + interrupt::signal_name(interrupt::received()); }

// summary.json says "running" while the run is going: a run that is killed
// leaves that, not the summary of an earlier run.
void mark_running(DeckContext& ctx) {
  ctx.record.running = true;
  if (ctx.config.out_dir.empty()) return;
  try {
    std::error_code ec;
    std::filesystem::create_directories(ctx.config.out_dir, ec);  // the engine would create it next
    write_summary(std::filesystem::path(ctx.config.out_dir) / "summary.json", ctx.record);
  } catch (const std::exception& e) {
    throw DeckError(ErrorKind::Output, "sphlua: cannot write the summary: " + std::string(e.what()));
  }
}

// Hands the particle arrays to the engine; the deck-side scene keeps the rest.
SceneSpec take_scene(SimState& sim) {
  std::vector<BodySpec> bodies = std::move(sim.scene.bodies);
  sim.scene.bodies.clear();
  SceneSpec scene = sim.scene;
  for (const BodySpec& b : bodies) {  // everything but the per-particle arrays
    BodySpec kept;
    kept.name = b.name;
    kept.material = b.material;
    kept.dx = b.dx;
    kept.fixed = b.fixed;
    kept.site_volume = b.site_volume;
    kept.h_spacing = b.h_spacing;
    kept.rotated_lattice = b.rotated_lattice;
    sim.scene.bodies.push_back(std::move(kept));
  }
  scene.bodies = std::move(bodies);
  return scene;
}

int sim_run(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  SimState& sim = self(L, "run");
  if (lua_gettop(L) != 1) throw OptionError("takes no arguments");
  if (sim.run_started) throw OptionError("was already called for this simulation (a simulation runs once)");
  if (ctx.running)
    throw OptionError("cannot start inside a callback of simulation '" + ctx.running->name +
                      "', which is running (run the simulations one after the other)");
  check_overrides_consumed(ctx);  // before anything runs
  if (sim.scene.bodies.empty()) throw OptionError("the simulation has no bodies (add them with sim:body{...})");
  sim.run_started = true;

  SceneSpec scene = take_scene(sim);
  scene.output.dir = ctx.config.dry_run ? std::string() : ctx.config.out_dir;  // a dry run writes nothing
  scene.output.name = sim.name;
  scene.output.progress = scene.output.progress || ctx.config.progress;
  if (ctx.config.steps > 0) {  // --steps: a fixed number of steps, whatever the deck's end time
    scene.t_end = 0.0;
    scene.max_steps = ctx.config.steps;
    scene.max_steps_reason = "steps";
  }
  if (interrupt::received()) throw DeckError(ErrorKind::Interrupted, where(L) + "sim:run: " + interrupted_text());
  try {
    sim.engine = Simulation::create(std::move(scene));
  } catch (const SceneError& e) {
    throw DeckError(ErrorKind::Option, site_for(sim, e.option, e.what()) + "option '" + e.option + "': " +
                                           with_body_sites(sim, e.what()));
  }

  if (ctx.config.dry_run) {
    std::string text = sim.engine->describe();
    if (!text.empty() && text.back() != '\n') text += '\n';
    ctx.out << text << std::flush;
    ctx.dry_run_done = true;
    throw DryRunStop{};
  }

  install_hooks(ctx, sim);
  install_host_hooks(ctx, sim);
  setup_checkpoints(ctx, sim, L);
  ctx.record.run_attempted = true;
  ctx.record.stats.reset();
  ctx.record.failed_step = -1;
  ctx.record.run_error.clear();
  // From here on the output directory is this run's: a summary left by an
  // earlier run there would describe output that is being replaced.
  mark_running(ctx);
  sim.engine->set_interrupt(interrupt::flag());
  RunStats stats;
  try {
    ActiveThread active(ctx, L);  // callbacks run on this thread
    const interrupt::EngineRun engine_run;
    struct Running {
      DeckContext& ctx;
      Running(DeckContext& c, const SimState& s) : ctx(c) { ctx.running = &s; }
      ~Running() { ctx.running = nullptr; }
    } running(ctx, sim);
    stats = sim.engine->run();
  } catch (const std::exception& e) {
    // Where the run stopped, for the summary.
    ctx.record.running = false;
    RunStats partial = sim.engine->stats();
    partial.stop_reason = "error";
    ctx.record.stats = partial;
    ctx.record.failed_step = partial.steps;
    // A callback's error may reach us rewrapped by the engine: report the original.
    if (!sim.hook_error.empty()) {
      ctx.record.run_error = sim.hook_error;
      throw DeckError(ErrorKind::Script, sim.hook_error);
    }
    ctx.record.run_error = e.what();
    if (dynamic_cast<const RunError*>(&e)) throw DeckError(ErrorKind::Run, where(L) + "sim:run: " + e.what());
    if (dynamic_cast<const OutputError*>(&e)) throw DeckError(ErrorKind::Output, where(L) + "sim:run: output failed: " + e.what());
    if (const auto* d = dynamic_cast<const DeckError*>(&e)) throw DeckError(d->kind(), d->what());
    throw;
  }
  ctx.record.running = false;
  ctx.record.stats = stats;
  sim.stats = stats;
  if (stats.stop_reason == "interrupted") {
    std::string text = fmt::format("sim:run: {} at step {}, t = {:g} s: ", interrupted_text(), stats.steps, stats.t_final);
    const std::string ckpt = sim.engine->last_checkpoint();
    if (!ctx.config.out_dir.empty())
      text += ckpt.empty() ? "wrote the final snapshot and the series (the deck writes no checkpoints)"
                           : "wrote checkpoint " + ckpt + ", the final snapshot and the series; continue with --restart " + ckpt;
    throw DeckError(ErrorKind::Interrupted, where(L) + text);
  }
  push_stats(L, stats);
  return 1;
}

Simulation& engine_of(SimState& sim, const char* method) {
  if (!sim.engine) throw OptionError(std::string("sim:") + method + "() is available only after sim:run()");
  return *sim.engine;
}

// sim:series(name) -> t, v
int sim_series(lua_State* L) {
  SimState& sim = self(L, "series");
  const auto& all = engine_of(sim, "series").series();
  if (lua_type(L, 2) != LUA_TSTRING)
    throw OptionError("argument #1 must be the series name (a string), got " + type_name(L, 2));
  const std::string name = lua_tostring(L, 2);
  const auto it = all.find(name);
  if (it == all.end()) {
    std::vector<std::string> names;
    for (const auto& entry : all) names.push_back(entry.first);
    throw OptionError("no series '" + name + "' was recorded " + suggestion(name, names));
  }
  push_array(L, it->second.t);
  push_array(L, it->second.value);
  return 2;
}

int sim_state(lua_State* L) {
  SimState& sim = self(L, "state");
  push_view(L, sim.id, &engine_of(sim, "state").state());
  return 1;
}

// sim:report(name, value): a metric for summary.json
int sim_report(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  self(L, "report");
  if (lua_type(L, 2) != LUA_TSTRING || lua_rawlen(L, 2) == 0)
    throw OptionError("argument #1 must be the metric's name (a non-empty string), got " + type_name(L, 2));
  ctx.record.metrics[lua_tostring(L, 2)] = to_number(L, 3, "argument #2 (the metric's value)");
  return 0;
}

int sim_tostring(lua_State* L) {
  const SimState& sim = self(L, "tostring");
  lua_pushstring(L, fmt::format("simulation '{}' ({}-D, {} bodies)", sim.name, sim.scene.dim, sim.scene.bodies.size()).c_str());
  return 1;
}

int sim_field(lua_State* L) {
  const SimState& sim = self(L, "name");
  const std::string key = lua_tostring(L, 2);
  if (key == "name") lua_pushstring(L, sim.name.c_str());
  else if (key == "dim") lua_pushinteger(L, sim.scene.dim);
  else return 0;
  return 1;
}

const BodyHandle& body_self(lua_State* L) {
  return check_handle<BodyHandle>(L, 1, body_type, "self", "a body (from sim:body)");
}

int body_field(lua_State* L) {
  const BodyHandle& b = body_self(L);
  const BodySpec& spec = DeckContext::get(L).sim(b.sim).scene.bodies.at(static_cast<std::size_t>(b.index));
  const std::string key = lua_tostring(L, 2);
  if (key == "name") lua_pushstring(L, spec.name.c_str());
  else if (key == "index") lua_pushinteger(L, b.index + 1);
  else return 0;
  return 1;
}

int body_tostring(lua_State* L) {
  const BodyHandle& b = body_self(L);
  const BodySpec& spec = DeckContext::get(L).sim(b.sim).scene.bodies.at(static_cast<std::size_t>(b.index));
  lua_pushstring(L, ("body '" + spec.name + "'").c_str());
  return 1;
}

}  // namespace

void push_stats(lua_State* L, const RunStats& s) {
  lua_createtable(L, 0, 14);
  visit_run_stats(s, [L](const char* name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>) {
      lua_pushstring(L, value.c_str());
    } else if constexpr (std::is_integral_v<T>) {
      lua_pushinteger(L, static_cast<lua_Integer>(value));
    } else if constexpr (std::is_floating_point_v<T>) {
      lua_pushnumber(L, value);
    } else {  // pass_time_s: pass name -> seconds
      lua_createtable(L, 0, static_cast<int>(value.size()));
      for (const auto& [pass, seconds] : value) {
        lua_pushnumber(L, seconds);
        lua_setfield(L, -2, pass.c_str());
      }
    }
    lua_setfield(L, -2, name);
  });
}

SimState& building_simulation(lua_State* L, const char* method, const char* too_late, const char* usage) {
  DeckContext& ctx = DeckContext::get(L);
  const auto& h = check_handle<SimulationHandle>(L, 1, simulation_type, "self",
                                                 fmt::format("a simulation (write {}{{...}}, with a colon)", method).c_str());
  SimState& sim = ctx.sim(h.id);
  if (sim.run_started) throw OptionError(fmt::format("{} before sim:run()", too_late));
  if (lua_gettop(L) != 2) throw OptionError(usage);
  return sim;
}

void register_simulation(lua_State* L, int sph) {
  static const luaL_Reg sim_meta[] = {{"__tostring", guarded<"tostring", sim_tostring>}, {nullptr, nullptr}};
  static const luaL_Reg sim_methods[] = {
      {"body", guarded<"sim:body", sim_body>},
      {"plane", guarded<"sim:plane", sim_plane>},
      {"on_step", guarded<"sim:on_step", sim_on_step>},
      {"checkpoint", guarded<"sim:checkpoint", sim_checkpoint>},
      {"run", guarded<"sim:run", sim_run>},
      {"series", guarded<"sim:series", sim_series>},
      {"state", guarded<"sim:state", sim_state>},
      {"report", guarded<"sim:report", sim_report>},
      {nullptr, nullptr}};
  define_type(L, simulation_type, "simulation", sim_meta, sim_methods, sim_field, {"dim", "name"});

  static const luaL_Reg body_meta[] = {{"__tostring", guarded<"tostring", body_tostring>}, {nullptr, nullptr}};
  define_type(L, body_type, "body", body_meta, nullptr, body_field, {"index", "name"});

  lua_pushcfunction(L, (guarded<"sph.simulation", simulation>));
  lua_setfield(L, sph, "simulation");
}

}  // namespace sphlua::lua
