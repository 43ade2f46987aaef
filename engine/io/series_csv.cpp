#include "io/series_csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "io/atomic_file.hpp"

namespace sphlua {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string series_csv_text(const std::map<std::string, Series>& series) {
  std::string out = "series,t,value\n";
  for (const auto& [name, s] : series) {
    if (s.t.size() != s.value.size())
      throw std::invalid_argument(fmt::format("series '{}' has {} times but {} values", name, s.t.size(),
                                              s.value.size()));
    const std::string col = csv_field(name);
    for (size_t i = 0; i < s.t.size(); ++i) out += fmt::format("{},{:.17g},{:.17g}\n", col, s.t[i], s.value[i]);
  }
  return out;
}

void write_series_csv(const std::string& path, const std::map<std::string, Series>& series) {
  write_text_atomic(path, series_csv_text(series));
}

}  // namespace sphlua
