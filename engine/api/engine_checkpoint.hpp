// Checkpoint and restart of Engine<D> (included at the end of
// api/engine.cpp). A checkpoint is written between two steps and holds
// everything the next step reads, so a restored run continues bitwise as the
// uninterrupted one (same thread count): every allocated particle field,
// owned and ghost (v_work: the velocity the work pass's recomputed AV
// needs); the pair count and the contact activity per pair slot; the
// contact states, body forces and mirror-ghost sources; time, step, dt, dt_first, the snapshot and
// checkpoint schedules; the guards' bounds; the recorded series; the
// snapshot index; and the deck's own values as opaque bytes.
// Scratch of the passes is not state: every pass rebuilds it before reading.
#pragma once
#include <filesystem>
#include <set>

#include "api/engine.hpp"
#include "boundaries/mirror_planes.hpp"
#include "io/checkpoint.hpp"
#include "io/snapshot_writer.hpp"
#include "particles/field_visit.hpp"

namespace sphlua {

namespace ckpt {

template <class T>
constexpr bool is_plain = std::is_arithmetic_v<T>;

// Eigen fixed-size matrices are stored as their doubles, element by element.
template <class T>
void put(CheckpointWriter& w, const std::string& name, const std::vector<T>& v) {
  if constexpr (is_plain<T>) {
    w.array(name, v);
  } else {
    std::vector<double> flat;
    flat.reserve(v.size() * T::SizeAtCompileTime);
    for (const auto& e : v)
      for (int k = 0; k < T::SizeAtCompileTime; ++k) flat.push_back(e.data()[k]);
    w.array(name, flat);
  }
}

template <class T>
void get(const CheckpointReader& r, const std::string& name, std::vector<T>& v, std::size_t n) {
  if constexpr (is_plain<T>) {
    v = r.array<T>(name, static_cast<long long>(n));
  } else {
    const auto flat = r.array<double>(name, static_cast<long long>(n) * T::SizeAtCompileTime);
    v.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < T::SizeAtCompileTime; ++k) v[i].data()[k] = flat[i * T::SizeAtCompileTime + k];
  }
}

// "name=value" lines in their order.
inline std::vector<std::pair<std::string, std::string>> lines_in_order(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    const auto eq = line.find('=');
    if (eq != std::string::npos) out.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    at = end + 1;
  }
  return out;
}

inline std::map<std::string, std::string> param_lines(const std::string& text) {
  std::map<std::string, std::string> out;
  for (auto& [k, v] : lines_in_order(text)) out[k] = v;
  return out;
}

[[noreturn]] inline void mismatch(const std::string& path, const std::string& what) {
  throw CheckpointError(CheckpointError::Kind::Mismatch, "checkpoint " + path + " was written by " + what +
                                                             ": a restart must run the same deck with the same parameters");
}

inline std::string checkpoint_file_name(const std::string& name, long step) {
  char b[32];
  std::snprintf(b, sizeof b, "_%09ld.ckpt", step);
  return name + b;
}

}  // namespace ckpt

template <int D>
void Engine<D>::set_checkpoints(CheckpointPolicy policy) {
  if (started_) throw std::logic_error("set_checkpoints: the run has already started");
  if (scene_.output.dir.empty())
    throw SceneError("checkpoint", "checkpoints need an output directory (the run writes no files)");
  if (!(policy.every >= 0) || !(policy.every_wall >= 0) || (policy.every == 0 && policy.every_wall == 0))
    throw SceneError("checkpoint", "give every > 0 (simulated time) or every_wall > 0 (seconds)");
  if (policy.keep < 1) throw SceneError("checkpoint.keep", "keep must be at least 1");
  checkpoint_ = std::move(policy);
}

template <int D>
void Engine<D>::maybe_checkpoint() {
  if (checkpoint_.every <= 0 && checkpoint_.every_wall <= 0) return;
  // A due checkpoint is written one step later, after a forced rebuild of
  // the Verlet list: its candidates then depend on the saved positions only,
  // and a restart rebuilds the very same list (bitwise the same run).
  if (checkpoint_pending_) {
    checkpoint_pending_ = false;
    write_checkpoint();
  }
  bool due = false;
  if (checkpoint_.every > 0 && t_ >= next_checkpoint_ * (1 - 1e-12)) {
    due = true;
    while (next_checkpoint_ <= t_ * (1 + 1e-12)) next_checkpoint_ += checkpoint_.every;
  }
  if (checkpoint_.every_wall > 0 && seconds_since(last_checkpoint_wall_) >= checkpoint_.every_wall) due = true;
  if (due) {
    checkpoint_pending_ = true;
    pairs_.force_rebuild = true;
  }
}

template <int D>
void Engine<D>::write_checkpoint() {
  const auto t0 = Clock::now();
  CheckpointWriter w;
  save_state(w);
  const std::string user = checkpoint_.user_state ? checkpoint_.user_state() : std::string();
  w.bytes("user", user.data(), user.size());
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scene_.output.dir) / "checkpoints";
  const std::string name = scene_.output.name;
  const fs::path path = dir / ckpt::checkpoint_file_name(name, step_);
  try {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
    write_file_durable(path.string(), w.finish());
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string("checkpoint: ") + e.what());
  }
  last_checkpoint_ = path.string();
  // Keep the newest `keep` of this run's checkpoints (by step, in the name).
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.size() != name.size() + 15 || f.rfind(name + "_", 0) != 0 || f.compare(f.size() - 5, 5, ".ckpt") != 0) continue;
    const std::string digits = f.substr(name.size() + 1, 9);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    found.emplace_back(std::stol(digits), entry.path());
  }
  std::sort(found.begin(), found.end());
  for (std::size_t k = 0; k + static_cast<std::size_t>(checkpoint_.keep) < found.size(); ++k) fs::remove(found[k].second, ec);
  last_checkpoint_wall_ = Clock::now();
  add_time("checkpoint", seconds_since(t0));
}

template <int D>
void Engine<D>::save_state(CheckpointWriter& w) const {
  w.text("version", SPHLUA_VERSION);
  w.value<std::int32_t>("dim", D);
  w.value<std::int64_t>("particles", static_cast<std::int64_t>(P_.owned));
  w.text("name", scene_.output.name);
  w.text("deck_hash", checkpoint_.id.deck_hash);
  w.text("params", checkpoint_.id.params);

  w.value("t", t_);
  w.value("dt", dt_);
  w.value("dt_first", guards_.dt_first());
  w.value<std::int64_t>("step", step_);
  w.value("next_snapshot", next_snapshot_);
  w.value("next_checkpoint", next_checkpoint_);
  w.value<std::int64_t>("pair_evaluations", pair_evaluations_);
  // Cumulative counters, for the summary of the run that continues (optional on reading).
  w.value<std::int64_t>("stats.neighbour_rebuilds", rebuilds_before_ + pairs_.rebuilds());
  w.value("stats.wall_time_s", wall_before_ + (timing_ ? seconds_since(run_t0_) : 0.0));
  w.text("stop_reason", stop_reason_);
  w.value("guard.max_speed", guards_.max_speed());
  ckpt::put(w, "guard.domain", std::vector<Vec>{guards_.domain_lo(), guards_.domain_hi()});

  w.value<std::int64_t>("P.size", static_cast<std::int64_t>(P_.size()));
  visit_field_info(P_, [&](const FieldInfo& info, const auto& f) {
    if (info.state) ckpt::put(w, std::string("P.") + info.name, f);
  });

  // The pair list itself is not saved: it was rebuilt this step (see
  // maybe_checkpoint) and a restart rebuilds it from the same positions, in
  // the same slots; what the next step reads per pair (contact activity) is
  // saved. No per-pair values (pair forces, W): the restored run's store is
  // invalid, so its first work pass recomputes them, bitwise
  // (neighbors/pair_store.hpp).
  w.value<std::int64_t>("pairs.count", static_cast<std::int64_t>(pairs_.size()));
  w.array("active", active_);
  ckpt::put(w, "body_force", body_force_);
  ckpt::put(w, "body_pair_force", body_pair_force_);
  w.array("contact_closed", contact_closed_);
  {
    std::vector<std::int32_t> ci, cj;
    std::vector<Real> cr2;
    for (const auto& [key, r2] : cut_pairs_) { ci.push_back(key.first); cj.push_back(key.second); cr2.push_back(r2); }
    w.array("contact.cut_i", ci);
    w.array("contact.cut_j", cj);
    w.array("contact.cut_r2", cr2);
  }
  if (mirror_) {
    w.array("mirror.src", mirror_->sources());
    w.array("mirror.plane", mirror_->source_planes());
  }

  w.value<std::int64_t>("series.count", static_cast<std::int64_t>(series_.size()));
  long k = 0;
  for (const auto& [name, s] : series_) {
    const std::string key = "series." + std::to_string(k++);
    w.text(key + ".name", name);
    w.array(key + ".t", s.t);
    w.array(key + ".value", s.value);
  }
  if (writer_) {
    const SnapshotIndex idx = writer_->index();
    w.value<std::int64_t>("out.next_seq", idx.next_seq);
    w.value<std::int64_t>("out.last_step", last_snapshot_step_);
    w.value<std::int64_t>("out.count", static_cast<std::int64_t>(idx.entries.size()));
    for (std::size_t e = 0; e < idx.entries.size(); ++e) {
      const auto& s = idx.entries[e];
      const std::string key = "out." + std::to_string(e);
      w.text(key + ".group", s.group);
      w.value(key + ".time", s.time);
      w.value<std::int64_t>(key + ".particles", s.particles);
      std::string fields;
      for (const auto& f : s.fields) fields += f.name + "=" + std::to_string(f.components) + "\n";
      w.text(key + ".fields", fields);
    }
  }
}

template <int D>
std::string Engine<D>::restore(const std::string& path, const CheckpointIdentity& id) {
  if (started_) throw std::logic_error("restore: the run has already started");
  const CheckpointReader r(read_checkpoint_file(path), path);
  if (r.text("version") != SPHLUA_VERSION) ckpt::mismatch(path, "sphlua " + r.text("version") + " (this is " SPHLUA_VERSION ")");
  if (r.value<std::int32_t>("dim") != D) ckpt::mismatch(path, "a " + std::to_string(r.value<std::int32_t>("dim")) + "-D run (this one is " + std::to_string(D) + "-D)");
  if (r.text("name") != scene_.output.name) ckpt::mismatch(path, "simulation '" + r.text("name") + "' (this one is '" + scene_.output.name + "')");
  if (r.text("deck_hash") != id.deck_hash) ckpt::mismatch(path, "another deck (its source differs from this one's)");
  if (r.text("params") != id.params) {
    const auto theirs = ckpt::param_lines(r.text("params")), ours = ckpt::param_lines(id.params);
    std::string diff;
    for (const auto& [k, v] : ours) {
      auto it = theirs.find(k);
      if (it == theirs.end()) diff += ", " + k + " (not in the checkpoint)";
      else if (it->second != v) diff += ", " + k + " = " + it->second + " (here " + v + ")";
    }
    for (const auto& [k, v] : theirs)
      if (!ours.count(k)) diff += ", " + k + " = " + v + " (not a parameter here)";
    ckpt::mismatch(path, "a run with other parameters: " + (diff.empty() ? std::string("?") : diff.substr(2)));
  }
  const auto n = r.value<std::int64_t>("particles");
  if (n != static_cast<std::int64_t>(P_.owned))
    ckpt::mismatch(path, "a scene of " + std::to_string(n) + " particles (this one has " + std::to_string(P_.owned) + ")");
  load_state(r);
  started_ = true;
  first_step_ = step_;
  first_pair_evaluations_ = pair_evaluations_;
  rebuilds_before_ = r.has("stats.neighbour_rebuilds") ? static_cast<long>(r.value<std::int64_t>("stats.neighbour_rebuilds")) : 0;
  wall_before_ = r.has("stats.wall_time_s") ? r.value<double>("stats.wall_time_s") : 0.0;
  if (!(wall_before_ >= 0) || rebuilds_before_ < 0) r.corrupt("bad cumulative counters");
  if (!scene_.output.dir.empty()) {
    SnapshotIndex idx;
    if (r.has("out.next_seq")) {
      idx.next_seq = static_cast<long>(r.value<std::int64_t>("out.next_seq"));
      const auto count = r.value<std::int64_t>("out.count");
      if (count < 0 || count > idx.next_seq) r.corrupt("bad snapshot count");
      for (std::int64_t e = 0; e < count; ++e) {
        const std::string key = "out." + std::to_string(e);
        XdmfSnapshot s;
        s.group = r.text(key + ".group");
        if (s.group.size() < 6 || s.group.find_first_not_of("0123456789") != std::string::npos)
          r.corrupt("bad snapshot name '" + s.group + "'");
        s.time = r.value<double>(key + ".time");
        s.particles = static_cast<long>(r.value<std::int64_t>(key + ".particles"));
        for (const auto& [f, c] : ckpt::lines_in_order(r.text(key + ".fields"))) {
          const int comps = std::atoi(c.c_str());
          if (f.empty() || f.find('/') != std::string::npos || comps < 1 || comps > 9) r.corrupt("bad snapshot field '" + f + "'");
          s.fields.push_back({f, comps});
        }
        idx.entries.push_back(std::move(s));
      }
      if (r.has("out.last_step")) last_snapshot_step_ = static_cast<long>(r.value<std::int64_t>("out.last_step"));
    }
    idx.series = series_;
    // The index and the XDMF are rewritten from the checkpoint; the snapshot
    // files they link to must be the ones the checkpointed run wrote, or
    // the continued output would point at files that are not there.
    if (const std::string problem = check_snapshot_files(scene_.output.dir, scene_.output.name, idx.entries); !problem.empty())
      throw CheckpointError(CheckpointError::Kind::Output,
                            "checkpoint " + path + " continues the output of simulation '" + scene_.output.name +
                                "' in " + scene_.output.dir + ", but " + problem +
                                ": a restart must write where the run it continues wrote");
    try {
      writer_ = std::make_unique<SnapshotWriter>(scene_.output.dir, scene_.output.name, D, std::move(idx));
    } catch (const std::runtime_error& e) {
      throw OutputError(e.what());
    }
  }
  last_checkpoint_wall_ = Clock::now();
  return r.bytes("user");
}

template <int D>
void Engine<D>::load_state(const CheckpointReader& r) {
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) r.corrupt(what);
  };
  t_ = r.value<double>("t");
  dt_ = r.value<double>("dt");
  const double dt_first = r.value<double>("dt_first");
  step_ = static_cast<long>(r.value<std::int64_t>("step"));
  need(std::isfinite(t_) && std::isfinite(dt_) && dt_ > 0 && dt_first > 0 && step_ >= 0, "bad time, time step or step");
  next_snapshot_ = r.value<double>("next_snapshot");
  next_checkpoint_ = r.value<double>("next_checkpoint");
  pair_evaluations_ = static_cast<long>(r.value<std::int64_t>("pair_evaluations"));
  stop_reason_ = r.text("stop_reason");
  std::vector<Vec> dom;
  ckpt::get(r, "guard.domain", dom, 2);
  guards_.restore(r.value<double>("guard.max_speed"), dom[0], dom[1], dt_first);

  const auto size = r.value<std::int64_t>("P.size");
  need(size >= static_cast<std::int64_t>(P_.owned) && size <= static_cast<std::int64_t>(P_.owned) * 64 + 64,
       "bad particle array size");
  const std::size_t n = static_cast<std::size_t>(size);
  visit_field_info(P_, [&](const FieldInfo& info, auto& f) {
    if (info.state) ckpt::get(r, std::string("P.") + info.name, f, n);
  });
  const int nb = static_cast<int>(scene_.bodies.size());
  const int nm = static_cast<int>(scene_.materials.size());
  for (std::size_t i = 0; i < n; ++i)
    need(P_.body[i] >= 0 && P_.body[i] < nb && P_.material[i] >= 0 && P_.material[i] < nm, "particle body or material out of range");
  for (std::size_t i = 0; i < P_.owned; ++i)
    need(P_.body[i] == static_cast<int>(std::upper_bound(body_begin_.begin(), body_begin_.end(), i) - body_begin_.begin()) - 1,
         "particles are not in their bodies' order");
  {
    // ids: a permutation of the build order (reordered runs store arrays in their current order)
    std::vector<unsigned char> seen(P_.owned, 0);
    for (std::size_t i = 0; i < P_.owned; ++i) {
      const int q = P_.id[i];
      need(q >= 0 && static_cast<std::size_t>(q) < P_.owned && !seen[q], "particle ids are not a permutation");
      seen[q] = 1;
    }
  }

  // the pair list from the restored positions (mirror ghosts included), as
  // the checkpointed step built it
  pipe_.run(Stage::Neighbours, *ctx_);
  const auto np = static_cast<std::size_t>(r.value<std::int64_t>("pairs.count"));
  need(pairs_.size() == np, "the pair list rebuilt from the saved positions does not match the checkpoint's");
  active_ = r.array<unsigned char>("active");
  const bool contact = nb > 1 && scene_.contact == ContactMode::CompressionOnly;
  need(active_.size() == pairs_.slots() || (!contact && active_.empty()), "contact activity does not match the pair list");
  ckpt::get(r, "body_force", body_force_, static_cast<std::size_t>(nb));
  ckpt::get(r, "body_pair_force", body_pair_force_, static_cast<std::size_t>(nb * nb));
  contact_closed_ = r.array<unsigned char>("contact_closed", nb * nb);
  {
    const auto ci = r.array<std::int32_t>("contact.cut_i");
    const auto cj = r.array<std::int32_t>("contact.cut_j", static_cast<long long>(ci.size()));
    const auto cr2 = r.array<Real>("contact.cut_r2", static_cast<long long>(ci.size()));
    cut_pairs_.clear();
    for (std::size_t q = 0; q < ci.size(); ++q) {
      need(ci[q] >= 0 && ci[q] < cj[q] && static_cast<std::size_t>(cj[q]) < P_.owned &&
               P_.body[ci[q]] != P_.body[cj[q]] && cr2[q] >= 0,
           "cut contact pair out of range");
      cut_pairs_.emplace(std::pair<int, int>{ci[q], cj[q]}, cr2[q]);
    }
  }
  if (mirror_) {
    auto src = r.array<int>("mirror.src", static_cast<long long>(n - P_.owned));
    auto plane = r.array<int>("mirror.plane", static_cast<long long>(n - P_.owned));
    for (std::size_t g = 0; g < src.size(); ++g)
      need(src[g] >= 0 && src[g] < static_cast<int>(P_.owned) && plane[g] >= 0 &&
               plane[g] < static_cast<int>(mirror_->planes()),
           "mirror ghost source out of range");
    mirror_->set_sources(std::move(src), std::move(plane));
  } else {
    need(n == P_.owned, "ghost particles without mirror planes");
  }

  series_.clear();
  const auto ns = r.value<std::int64_t>("series.count");
  need(ns >= 0 && ns < 1000000, "bad series count");
  for (std::int64_t k = 0; k < ns; ++k) {
    const std::string key = "series." + std::to_string(k);
    Series s;
    s.t = r.array<double>(key + ".t");
    s.value = r.array<double>(key + ".value", static_cast<long long>(s.t.size()));
    series_[r.text(key + ".name")] = std::move(s);
  }
}

}  // namespace sphlua
