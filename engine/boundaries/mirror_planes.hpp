// Rigid planes as mirror ghosts (docs/contact.md). Each step the owned
// particles within one kernel support of a plane get a mirror image behind
// it: position and velocity reflected (no-slip: velocity reversed), the
// deviatoric stress and the artificial stress reflected (M S M with
// M = I - 2 n n^T), scalars copied. The images complete the kernel sums of
// the particles near the plane exactly as a mirror-symmetric continuation of
// the body would: a symmetry plane, and a wall for as long as the body
// pushes on it. A compression-only wall (PlaneKind::Wall) lets the pairs
// with its ghosts act only while it is in contact with the body
// (boundaries/wall_contact.hpp); a bonded wall and a symmetry plane always.
// Ghost fields are refreshed at every point where passes read
// them: after the kick (velocity), before pair pass 2 (state), before the
// correction (AV parts).
#pragma once
#include <memory>
#include <type_traits>
#include <vector>

#include "api/scene.hpp"
#include "particles/field_visit.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
struct MirrorPlane {
  using Vec = typename Dim<D>::Vec;
  Vec point, n;  // n: unit normal into the material
  PlaneKind kind = PlaneKind::Wall;
  bool no_slip = false;
  Real friction = 0.0;  // Coulomb coefficient (boundaries/wall_friction.hpp)
  typename Dim<D>::Mat M;  // reflection I - 2 n n^T
  Mat3 M3;
};

template <int D>
class MirrorGhosts {
 public:
  using Vec = typename Dim<D>::Vec;
  using Mat = typename Dim<D>::Mat;

  MirrorGhosts(const std::vector<PlaneSpec>& planes, Real support) : support_(support) {
    for (const auto& ps : planes) {
      MirrorPlane<D> pl;
      for (int d = 0; d < D; ++d) { pl.point[d] = ps.point[d]; pl.n[d] = ps.normal[d]; }
      pl.n.normalize();
      pl.kind = ps.kind;
      pl.no_slip = ps.slip == PlaneSlip::NoSlip;
      pl.friction = ps.friction;
      pl.M = Mat::Identity() - 2.0 * pl.n * pl.n.transpose();
      pl.M3 = Mat3::Identity();
      pl.M3.template topLeftCorner<D, D>() = pl.M;
      planes_.push_back(pl);
    }
  }
  bool empty() const { return planes_.empty(); }
  // Which owned particle and plane each ghost mirrors: state between steps
  // (the work pass syncs ghost velocities through it before the rebuild),
  // hence saved in checkpoints.
  const std::vector<int>& sources() const { return src_; }
  const std::vector<int>& source_planes() const { return plane_of_; }
  void set_sources(std::vector<int> src, std::vector<int> plane) { src_ = std::move(src); plane_of_ = std::move(plane); }
  std::size_t planes() const { return planes_.size(); }
  const MirrorPlane<D>& plane(std::size_t k) const { return planes_[k]; }

  // Particles that crossed a plane in the drift are put back by specular
  // reflection: at finite resolution a fast impact can push one through the
  // mirror layer, and a particle behind its own mirror would be pulled on.
  void reflect_penetrating(Particles<D>& P) const {
    for (const auto& pl : planes_)
      for (std::size_t i = 0; i < P.owned; ++i) {
        const Real d = (P.x[i] - pl.point).dot(pl.n);
        if (d >= 0) continue;
        P.x[i] -= 2.0 * d * pl.n;
        const Real vn = P.v[i].dot(pl.n);
        if (vn < 0) P.v[i] -= 2.0 * vn * pl.n;
      }
  }

  // A new ghost set: the owned particles within `grow` kernel supports of a
  // plane (grow = 1 + the Verlet skin, so that the set serves until the next
  // neighbour rebuild).
  void rebuild(Particles<D>& P, Real grow = 1.0) {
    src_.clear();
    plane_of_.clear();
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      const auto& pl = planes_[k];
      for (std::size_t i = 0; i < P.owned; ++i) {
        const Real d = (P.x[i] - pl.point).dot(pl.n);
        if (d < grow * support_ * P.h[i]) { src_.push_back(static_cast<int>(i)); plane_of_.push_back(static_cast<int>(k)); }
      }
    }
    P.resize_ghosts(src_.size());
    for (std::size_t g = 0; g < src_.size(); ++g) {
      const std::size_t i = src_[g], k = P.owned + g;
      const auto& pl = planes_[plane_of_[g]];
      P.x[k] = P.x[i] - 2.0 * (P.x[i] - pl.point).dot(pl.n) * pl.n;
    }
    sync(P, GhostSync::Made);
    // a ghost is never integrated: it follows its source
    for (std::size_t g = 0; g < src_.size(); ++g) P.fixed[P.owned + g] = 1;
    sync_velocity(P);
    sync_state(P);
  }

  // The same ghost set, moved with its sources (between neighbour rebuilds).
  void update_positions(Particles<D>& P) const {
    for (std::size_t g = 0; g < src_.size(); ++g) {
      const std::size_t i = src_[g];
      const auto& pl = planes_[plane_of_[g]];
      P.x[P.owned + g] = P.x[i] - 2.0 * (P.x[i] - pl.point).dot(pl.n) * pl.n;
    }
    sync_velocity(P);
    sync_state(P);
  }

  void sync_velocity(Particles<D>& P) const {
    for (std::size_t g = 0; g < src_.size(); ++g) {
      const auto& pl = planes_[plane_of_[g]];
      const Vec& v = P.v[src_[g]];
      P.v[P.owned + g] = pl.no_slip ? Vec(-v) : Vec(pl.M * v);
    }
  }

  // The fields the field table syncs at this point (particles/field_table.hpp):
  // rho, p, c, e, S, R, alpha_av (the AV switches set alpha in the
  // constitutive stage, before this sync).
  void sync_state(Particles<D>& P) const { sync(P, GhostSync::State); }
  // a_av, de_av (for the correction).
  void sync_av(Particles<D>& P) const { sync(P, GhostSync::Viscosity); }

 private:
  // Every allocated field of sync point `when`, from each ghost's source: a
  // scalar copied, a vector reflected (M v), a tensor reflected (M T M).
  void sync(Particles<D>& P, GhostSync when) const {
    visit_field_info(P, [&](const FieldInfo& info, auto& f) {
      if (info.ghost != when) return;
      using T = typename std::decay_t<decltype(f)>::value_type;
      for (std::size_t g = 0; g < src_.size(); ++g) {
        const std::size_t i = src_[g], k = P.owned + g;
        const auto& pl = planes_[plane_of_[g]];
        if constexpr (std::is_same_v<T, Vec>) f[k] = pl.M * f[i];
        else if constexpr (std::is_same_v<T, Mat>) f[k] = pl.M * f[i] * pl.M;
        else if constexpr (std::is_same_v<T, Mat3>) f[k] = pl.M3 * f[i] * pl.M3;
        else f[k] = f[i];
      }
    });
  }

  std::vector<MirrorPlane<D>> planes_;
  Real support_;
  std::vector<int> src_, plane_of_;
};

// The hooks of the mirror into the pipeline, one small pass per sync point.
enum class MirrorHook { Rebuild, Velocity, State, Viscosity };

template <int D>
class MirrorPass final : public Pass<D> {
 public:
  MirrorPass(std::shared_ptr<MirrorGhosts<D>> m, MirrorHook hook) : m_(std::move(m)), hook_(hook) {}
  std::string name() const override {
    switch (hook_) {
      case MirrorHook::Rebuild: return "mirror_ghosts";
      case MirrorHook::Velocity: return "mirror_sync_velocity";
      case MirrorHook::State: return "mirror_sync_state";
      case MirrorHook::Viscosity: return "mirror_sync_av";
    }
    return "?";
  }
  Stage stage() const override {
    switch (hook_) {
      case MirrorHook::Rebuild: return Stage::Neighbours;
      case MirrorHook::Velocity: return Stage::Work;
      case MirrorHook::State: return Stage::Eos;
      case MirrorHook::Viscosity: return Stage::Correction;
    }
    return Stage::Neighbours;
  }
  std::string terms() const override {
    switch (hook_) {
      case MirrorHook::Rebuild:
        return std::to_string(m_->planes()) + " rigid plane(s): reflect crossings, rebuild mirror ghosts";
      case MirrorHook::Velocity: return "ghost velocities from their sources";
      case MirrorHook::State: return "ghost rho, p, c, e, S (R, alpha_av) from their sources";
      case MirrorHook::Viscosity: return "ghost AV accelerations from their sources";
    }
    return "";
  }
  void run(StepContext<D>& ctx) override {
    switch (hook_) {
      case MirrorHook::Rebuild:
        // The ghost set changes only when the neighbour list is rebuilt
        // (the same test decides both), so the Verlet candidates stay valid.
        m_->reflect_penetrating(ctx.P);
        if (ctx.pairs.rebuild_due(ctx.P.x, ctx.P.h, ctx.P.owned)) m_->rebuild(ctx.P, 1.0 + ctx.pairs.skin);
        else m_->update_positions(ctx.P);
        break;
      case MirrorHook::Velocity: m_->sync_velocity(ctx.P); break;
      case MirrorHook::State: m_->sync_state(ctx.P); break;
      case MirrorHook::Viscosity: m_->sync_av(ctx.P); break;
    }
  }

 private:
  std::shared_ptr<MirrorGhosts<D>> m_;
  MirrorHook hook_;
};

}  // namespace sphlua
