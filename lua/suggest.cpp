#include "suggest.hpp"

#include <algorithm>
#include <cctype>

namespace sphlua::lua {

int edit_distance(const std::string& a, const std::string& b) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance between the first i chars of a and the first j of b.
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& known) {
  // Allow about one edit per three letters: "hxd" -> "hdx", but not "dim" -> "dt".
  const int limit = std::max(1, std::min(3, static_cast<int>(word.size()) / 3));
  std::optional<std::string> best;
  int best_d = limit + 1;
  for (const auto& k : known) {
    const int d = edit_distance(word, k);
    if (d < best_d && d < static_cast<int>(std::max(word.size(), k.size()))) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

std::string join(const std::vector<std::string>& words, const char* separator) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) s += separator;
    s += words[i];
  }
  return s;
}

std::string suggestion(const std::string& word, std::vector<std::string> known) {
  if (known.empty()) return "(none known)";
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  std::string s = "(";
  if (auto c = closest(word, known)) s += "did you mean '" + *c + "'? ";
  return s + "known: " + join(known) + ")";
}

}  // namespace sphlua::lua
