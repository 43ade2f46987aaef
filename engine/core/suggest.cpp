#include "core/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace sphlua {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool begins(const std::string& name, const std::string& prefix) {
  if (prefix.size() >= name.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (lower(name[i]) != lower(prefix[i])) return false;
  return true;
}

// Words that are not typos of the name meant, so edit distance misses them
// (or, worse, finds a wrong one: "t" is one edit from "dt").
// Each applies only where its name is known.
constexpr std::pair<const char*, const char*> kSynonyms[] = {
    {"t", "time"},          {"now", "time"},        {"timestep", "dt"},  {"time_step", "dt"},
    {"delta_t", "dt"},      {"nstep", "step"},      {"istep", "step"},   {"n_step", "step"},
    {"plastic_strain", "eps_p"}, {"pressure", "p"}, {"density", "rho"},  {"position", "x"},
    {"velocity", "v"},      {"mass", "m"},          {"sound_speed", "c"}, {"mises", "von_mises"},
};

}  // namespace

int edit_distance(const std::string& a, const std::string& b) {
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
  const auto is_known = [&](const std::string& name) { return std::find(known.begin(), known.end(), name) != known.end(); };
  for (const auto& [synonym, name] : kSynonyms)
    if (word == synonym && is_known(name)) return std::string(name);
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
  if (best || word.empty()) return best;
  // An abbreviation: the one name it begins.
  std::optional<std::string> begun;
  for (const auto& k : known) {
    if (!begins(k, word) || k == begun) continue;
    if (begun) return std::nullopt;
    begun = k;
  }
  return begun;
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
  return suggestion_in_groups(word, {{"known", std::move(known)}});
}

std::string suggestion_in_groups(const std::string& word,
                                 const std::vector<std::pair<std::string, std::vector<std::string>>>& groups) {
  std::vector<std::string> all;
  std::string listed;
  for (auto [label, names] : groups) {
    if (names.empty()) continue;
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    all.insert(all.end(), names.begin(), names.end());
    listed += (listed.empty() ? "" : "; ") + label + ": " + join(names);
  }
  if (all.empty()) return "(none known)";
  std::string s = "(";
  if (auto c = closest(word, all)) s += "did you mean '" + *c + "'? ";
  return s + listed + ")";
}

}  // namespace sphlua
