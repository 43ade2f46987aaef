#include "io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace sphlua {
namespace {

constexpr double kRedrawInterval = 0.5;  // s of wall time

std::string eta_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(std::floor(s), 60.0));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(std::floor(s / 60), 60.0));
}

}  // namespace

ProgressLine::ProgressLine(bool enabled, std::FILE* out) : enabled_(enabled && out != nullptr), out_(out) {}

bool ProgressLine::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string ProgressLine::format(double t, double t_end, long step, double dt, double wall_elapsed) {
  std::string s = fmt::format("t = {:.3g} / {:.3g} s", t, t_end);
  if (t_end > 0) s += fmt::format(" ({:.0f}%)", std::clamp(100.0 * t / t_end, 0.0, 100.0));
  s += fmt::format("  step {}  dt {:.2g}", step, dt);
  // Linear extrapolation in simulated time: dt is usually steady enough.
  if (t > 0 && t_end > t) s += "  ETA " + eta_text(wall_elapsed * (t_end - t) / t);
  return s;
}

void ProgressLine::update(double t, double t_end, long step, double dt, double wall_elapsed) {
  if (!enabled_ || finished_) return;
  if (drawn_ && wall_elapsed - last_draw_ < kRedrawInterval) {
    pending_ = format(t, t_end, step, dt, wall_elapsed);
    return;
  }
  draw(format(t, t_end, step, dt, wall_elapsed));
  last_draw_ = wall_elapsed;
}

void ProgressLine::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (!pending_.empty()) draw(pending_);
  if (drawn_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

void ProgressLine::draw(const std::string& line) {
  // Blank out the tail of a longer previous line.
  const std::size_t pad = last_len_ > line.size() ? last_len_ - line.size() : 0;
  std::fprintf(out_, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
  std::fflush(out_);
  last_len_ = line.size();
  drawn_ = true;
  pending_.clear();
}

}  // namespace sphlua
