// One-line run progress on stderr, redrawn in place with '\r'.
#pragma once
#include <cstdio>
#include <string>

namespace sphlua {

class ProgressLine {
 public:
  // enabled = false: every call is a no-op. `out` is for tests.
  explicit ProgressLine(bool enabled, std::FILE* out = stderr);
  // A progress line makes sense only on a terminal: true if stderr is one.
  static bool stderr_is_terminal();

  // Redraws the line, at most every 0.5 s of `wall_elapsed` (seconds since
  // the run started), so calling it every step costs nothing.
  void update(double t, double t_end, long step, double dt, double wall_elapsed);
  // Draws the last state given to update() and ends the line; idempotent.
  void finish();

  // "t = 1.23e-05 / 5.9e-05 s (21%)  step 1234  dt 3.8e-08  ETA 12 s"
  static std::string format(double t, double t_end, long step, double dt, double wall_elapsed);

 private:
  void draw(const std::string& line);

  bool enabled_;
  std::FILE* out_;
  double last_draw_ = -1e300;
  std::size_t last_len_ = 0;
  bool drawn_ = false;
  bool finished_ = false;
  std::string pending_;  // latest line not yet drawn (update() inside the 0.5 s window)
};

}  // namespace sphlua
